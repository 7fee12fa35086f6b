/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleFill.H"
#include "fillRegion.H"
#include "inputChecks.H"
#include "hdf5Checkpoint.H"
#include "Random.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The points of every region of the set and the volume of each
void fillRegions
(
    const dictionary& regions,
    const slurry::fillDomain& domain,
    std::vector<slurry::vec3>& points,
    std::vector<scalar>& volumes
)
{
    for (const entry& e : regions)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(regions)
                << "Entry '" << e.keyword() << "' in " << regions.name()
                << " must be a region sub-dictionary" << nl
                << exit(FatalIOError);
        }
        slurry::fillRegion::New(e.dict(), domain)->fill(points, volumes);
    }
}


//- Uniform velocities, perturbed by the jitter; ids in order; 2D: z = 0
void setMotion
(
    const dictionary& dict,
    const label dimension,
    const std::vector<slurry::vec3>& points,
    slurry::particleSet& set
)
{
    const vector U0 =
        slurry::input::readVector(dict, "velocity", "velocity");
    const scalar jitter = dict.found("velocityJitter")
        ? slurry::input::readNonNegative
          (
              dict, "velocityJitter", "velocity perturbation [m/s]"
          )
        : 0;
    Random rng(dict.getOrDefault<label>("seed", 1));

    slurry::vec3* x = set.position();
    slurry::vec3* v = set.velocity();
    std::int64_t* id = set.id();
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        x[i] = points[i];
        for (direction a = 0; a < 3; ++a)
        {
            v[i][a] = U0[a];
            if (jitter > 0)
            {
                v[i][a] += jitter*(2*rng.sample01<scalar>() - 1);
            }
        }
        if (dimension == 2)
        {
            x[i][2] = 0;
            v[i][2] = 0;
        }
        id[i] = std::int64_t(i);
    }
}


//- The uniform fields of 'scalarFields'
void addScalarFields(const dictionary& dict, slurry::particleSet& set)
{
    if (const dictionary* fields = dict.findDict("scalarFields"))
    {
        // Fields with these names are physical magnitudes: must be > 0
        const wordList positive
        ({
            "density", "mass", "radius", "diameter", "volume", "viscosity"
        });
        for (const entry& e : *fields)
        {
            const word& field = e.keyword();
            const scalar value =
                positive.found(field)
              ? slurry::input::readPositive(*fields, field, field.c_str())
              : fields->get<scalar>(field);
            set.add<double>(field, slurry::outputAndRestart, value);
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleFill::particleFill
(
    const dictionary& fillDict,
    const fillDomain& domain
)
{
    input::checkEntries(fillDict, {"particleSets"});
    const dictionary& setsDict = input::subDict(fillDict, "particleSets");

    Info<< "Filling particle sets" << nl;
    for (const entry& e : setsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(setsDict)
                << "Entry '" << e.keyword() << "' in " << setsDict.name()
                << " must be a particle set sub-dictionary" << nl
                << exit(FatalIOError);
        }
        sets_.push_back(fillSet(e.keyword(), e.dict(), domain));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::slurry::particleSet Foam::slurry::particleFill::fillSet
(
    const word& name,
    const dictionary& dict,
    const fillDomain& domain
)
{
    input::checkEntries
    (
        dict,
        {"regions", "velocity", "velocityJitter", "seed", "scalarFields"}
    );

    std::vector<vec3> points;
    std::vector<scalar> volumes;
    fillRegions(input::subDict(dict, "regions"), domain, points, volumes);

    particleSet set(name, points.size());
    set.add<double>("volume", outputAndRestart, 0).values() = volumes;
    setMotion(dict, domain.dimension, points, set);
    addScalarFields(dict, set);

    Info<< "    " << name << ": " << set.size() << " particles" << nl;
    return set;
}


Foam::fileName Foam::slurry::particleFill::write(const Time& runTime) const
{
    std::vector<const particleSet*> ptrs;
    for (const auto& s : sets_)
    {
        ptrs.push_back(&s);
    }
    hdf5Checkpoint::runState state;
    state.time = runTime.value();
    state.timeIndex = 0;
    state.deltaT = runTime.deltaTValue();
    state.deltaT0 = runTime.deltaTValue();

    const fileName file = runTime.timePath()/hdf5Checkpoint::fileName_;
    hdf5Checkpoint::write(file, ptrs, state);
    return file;
}


// ************************************************************************* //
