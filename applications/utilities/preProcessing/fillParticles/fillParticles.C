/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    fillParticles

Group
    grpSlurryPreProcessing

Description
    Creates the initial particles of a case from system/fillDict and writes
    them as the start state <startTime>/particles.h5 that sphDemFoam reads.

    Each particle set is filled region by region on a regular lattice of
    the given spacing (cell-centred: the first layer sits half a spacing
    inside the region; an axis of zero extent, as z in 2D, gets one layer).
    Velocities are uniform, optionally with a uniform random perturbation
    of amplitude velocityJitter per component (reproducible by seed).
    In a 2D case (dimension 2 in constant/sphDemProperties) the z
    components of positions and velocities are zero.
    Further uniform initial fields can be given by name.

Usage
    \b fillParticles [-case dir]

    system/fillDict:
    \verbatim
        particleSets
        {
            grains
            {
                regions
                {
                    block
                    {
                        type    box;
                        min     (0.01 0.01 0.01);    // [m]
                        max     (0.09 0.05 0.09);    // [m]
                        spacing 0.01;                // [m]
                    }
                }
                velocity        (0 1 0);    // [m/s]
                velocityJitter  0.2;        // optional [m/s], default 0
                seed            1;          // optional, default 1
                scalarFields    { radius 0.001; }   // optional
            }
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "Random.H"
#include "inputChecks.H"
#include "hdf5Checkpoint.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

//- Lattice points of a box region
void fillBox(const dictionary& region, std::vector<slurry::vec3>& points)
{
    slurry::input::checkEntries(region, {"type", "min", "max", "spacing"});
    const vector lo = slurry::input::readVector(region, "min", "corner [m]");
    const vector hi = slurry::input::readVector(region, "max", "corner [m]");
    const scalar dx =
        slurry::input::readPositive(region, "spacing", "lattice spacing [m]");

    label n[3];
    for (direction a = 0; a < 3; ++a)
    {
        const scalar L = hi[a] - lo[a];
        if (L < 0)
        {
            FatalIOErrorInFunction(region)
                << "Entries 'min' " << lo << " and 'max' " << hi
                << " in dictionary " << region.name()
                << ": max must not be below min" << nl << exit(FatalIOError);
        }
        n[a] = (L == 0) ? 1 : label(std::floor(L/dx + 1e-9));
        if (n[a] < 1)
        {
            FatalIOErrorInFunction(region)
                << "Region " << region.name() << " is thinner than one"
                << " spacing (" << dx << ") along axis " << label(a)
                << nl << exit(FatalIOError);
        }
    }

    for (label k = 0; k < n[2]; ++k)
    {
        for (label j = 0; j < n[1]; ++j)
        {
            for (label i = 0; i < n[0]; ++i)
            {
                const label ijk[3] = {i, j, k};
                slurry::vec3 p;
                for (direction a = 0; a < 3; ++a)
                {
                    p[a] =
                        (hi[a] == lo[a])
                      ? lo[a]
                      : lo[a] + (ijk[a] + 0.5)*dx;
                }
                points.push_back(p);
            }
        }
    }
}


slurry::particleSet fillSet
(
    const word& name,
    const dictionary& dict,
    const label dimension
)
{
    slurry::input::checkEntries
    (
        dict,
        {"regions", "velocity", "velocityJitter", "seed", "scalarFields"}
    );

    std::vector<slurry::vec3> points;
    const dictionary& regions = slurry::input::subDict(dict, "regions");
    for (const entry& e : regions)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(regions)
                << "Entry '" << e.keyword() << "' in " << regions.name()
                << " must be a region sub-dictionary" << nl
                << exit(FatalIOError);
        }
        const word type =
            slurry::input::readChoice(e.dict(), "type", {"box"});
        if (type == "box")
        {
            fillBox(e.dict(), points);
        }
    }

    const vector U0 = slurry::input::readVector(dict, "velocity", "velocity");
    const scalar jitter = dict.found("velocityJitter")
        ? slurry::input::readNonNegative
          (
              dict, "velocityJitter", "velocity perturbation [m/s]"
          )
        : 0;
    Random rng(dict.getOrDefault<label>("seed", 1));

    slurry::particleSet set(name, points.size());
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

    Info<< "    " << name << ": " << set.size() << " particles" << nl;
    return set;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Create the initial particles of a slurryFoam case from"
        " system/fillDict; writes <startTime>/particles.h5"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"

    IOdictionary fillDict
    (
        IOobject
        (
            "fillDict",
            runTime.system(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    slurry::input::checkEntries(fillDict, {"particleSets"});

    // The case's dimension (2D: z of positions and velocities is zero)
    label dimension = 3;
    {
        IOdictionary props
        (
            IOobject
            (
                "sphDemProperties",
                runTime.constant(),
                runTime,
                IOobject::READ_IF_PRESENT,
                IOobject::NO_WRITE
            )
        );
        dimension = props.getOrDefault<label>("dimension", 3);
    }
    const dictionary& setsDict =
        slurry::input::subDict(fillDict, "particleSets");

    Info<< "Filling particle sets" << nl;
    std::vector<slurry::particleSet> sets;
    for (const entry& e : setsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(setsDict)
                << "Entry '" << e.keyword() << "' in " << setsDict.name()
                << " must be a particle set sub-dictionary" << nl
                << exit(FatalIOError);
        }
        sets.push_back(fillSet(e.keyword(), e.dict(), dimension));
    }

    std::vector<const slurry::particleSet*> ptrs;
    for (const auto& s : sets)
    {
        ptrs.push_back(&s);
    }
    slurry::hdf5Checkpoint::runState state;
    state.time = runTime.value();
    state.timeIndex = 0;
    state.deltaT = runTime.deltaTValue();
    state.deltaT0 = runTime.deltaTValue();

    const fileName file = runTime.timePath()/slurry::hdf5Checkpoint::fileName_;
    slurry::hdf5Checkpoint::write(file, ptrs, state);
    Info<< "Written " << file << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
