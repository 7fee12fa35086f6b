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

    Each particle set is filled region by region:
      - box: a regular lattice of the given spacing (cell-centred: the
        first layer sits half a spacing inside the region; an axis of zero
        extent, as z in 2D, gets one layer); 'packing hexagonal' (2D) puts
        rows about dx sqrt(3)/2 apart, alternate rows shifted by dx/2;
      - annulus: rings about the z axis between innerRadius and
        outerRadius (a whole number of rings about dx sqrt(3)/2 apart, or
        'rings' of them evenly, each with round(2 pi r/dx) particles, or
        'perRing' on every ring (the stagger then exact round the ring;
        'spacing' is then not used round the ring), over the sector
        0 <= theta < 'angle' [deg] only or the whole ring, alternate rings
        staggered by half an angle step: locally hexagonal), in 3D
        repeated along z between centre.z + zMin and centre.z + zMax, a
        spacing apart or in 'layers' layers evenly, alternate layers then
        staggered by half a step too (a start packing of solids, see
        viscometer::gapPacking); with 'arrangement random' instead
        'count' centres at random between innerRadius and outerRadius
        (and zMin and zMax in 3D), at least 'minDistance' apart,
        reproducible by 'seed' (packAnnulusRandomly: a start packing of
        solids without rings and layers to lock into); the sector and z
        are periodic as the domain of constant/sphDemProperties is, and
        the range must then be the domain's.
    Each particle gets its volume (field 'volume'), from which SPH sets
    its mass.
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
#include "randomAnnulusPacking.H"
#include "domainInput.H"
#include "mathematicalConstants.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

//- What the fill needs of the domain (constant/sphDemProperties, read
//  as the solver reads it)
struct domainInfo
{
    label dimension = 3;
    bool periodicZ = false;
    scalar zMin = 0;
    scalar zMax = 0;

    //- Rotational periodicity (null: none)
    std::shared_ptr<const slurry::sectorPeriodicity> sector;
};


//- Rings of an annulus about the z axis (layers along z in 3D)
void fillAnnulusLattice
(
    const dictionary& region,
    const label dimension,
    std::vector<slurry::vec3>& points,
    std::vector<scalar>& volumes
)
{
    slurry::input::checkEntries
    (
        region,
        {"type", "arrangement", "centre", "innerRadius", "outerRadius",
         "spacing", "rings", "perRing", "angle", "zMin", "zMax", "layers"}
    );
    const vector c = slurry::input::readVector(region, "centre", "centre [m]");
    const scalar ri =
        slurry::input::readNonNegative(region, "innerRadius", "inner radius [m]");
    const scalar ro =
        slurry::input::readPositive(region, "outerRadius", "outer radius [m]");
    const scalar dx =
        slurry::input::readPositive(region, "spacing", "spacing [m]");
    const label perRing =
        region.found("perRing")
      ? slurry::input::readLabelAtLeast
        (
            region, "perRing", 1, "number of particles on every ring"
        )
      : 0;
    if (!(ro > ri + (perRing ? 0 : dx)))
    {
        FatalIOErrorInFunction(region)
            << "Entries 'innerRadius' " << ri << " and 'outerRadius' " << ro
            << " in dictionary " << region.name()
            << ": the gap must exceed "
            << (perRing ? word("zero") : "one spacing (" + name(dx) + ")")
            << nl << exit(FatalIOError);
    }

    std::vector<scalar> zs{c.z()};
    scalar depth = 1;
    bool stagger = false;     // alternate layers turned by half a step
    if (dimension == 3)
    {
        depth = dx;
        const scalar z0 = c.z() + region.get<scalar>("zMin");
        const scalar z1 = c.z() + region.get<scalar>("zMax");
        if (region.found("layers"))
        {
            stagger = true;
            const label nz = slurry::input::readLabelAtLeast
            (
                region, "layers", 1, "number of layers along z"
            );
            if (!(z1 > z0))
            {
                FatalIOErrorInFunction(region)
                    << "Entries 'zMin' and 'zMax' in dictionary "
                    << region.name() << ": expected zMin < zMax" << nl
                    << exit(FatalIOError);
            }
            depth = (z1 - z0)/nz;
        }
        const label nz = label(std::floor((z1 - z0)/depth + 1e-9));
        if (nz < 1)
        {
            FatalIOErrorInFunction(region)
                << "Entries 'zMin' and 'zMax' in dictionary " << region.name()
                << " span less than one spacing" << nl << exit(FatalIOError);
        }
        zs.clear();
        for (label k = 0; k < nz; ++k)
        {
            zs.push_back(z0 + (k + 0.5)*depth);
        }
    }

    // Rings about dx sqrt(3)/2 apart (a whole number across the gap):
    // with alternate rings staggered by half a spacing the packing is
    // locally hexagonal, which the viscous sums see isotropically
    const label nr =
        region.found("rings")
      ? slurry::input::readLabelAtLeast(region, "rings", 1, "number of rings")
      : max
        (
            label(1),
            label(std::round((ro - ri)/(dx*std::sqrt(3.0)/2)))
        );
    // A sector 0 <= theta < angle (rotational periodicity) or the whole
    const scalar sector =
        slurry::input::readInRangeOrDefault
        (
            region, "angle", SMALL, 360, 360, "sector angle [deg]"
        )*constant::mathematical::pi/180;
    const scalar dr = (ro - ri)/nr;
    for (label k = 0; k < nr; ++k)
    {
        const scalar r = ri + (k + 0.5)*dr;
        const label nTheta =
            perRing ? perRing : max(label(1), label(std::round(sector*r/dx)));
        const scalar dTheta = sector/nTheta;
        for (std::size_t l = 0; l < zs.size(); ++l)
        {
            const scalar z = zs[l];
            const label turn = (k + (stagger ? label(l) : 0)) % 2;
            for (label j = 0; j < nTheta; ++j)
            {
                const scalar theta = (j + 0.5*turn)*dTheta;
                points.push_back
                (
                    slurry::vec3
                    (
                        c.x() + r*std::cos(theta),
                        c.y() + r*std::sin(theta),
                        z
                    )
                );
                volumes.push_back(r*dTheta*dr*depth);
            }
        }
    }
}


//- Centres at random in an annulus about the z axis, apart by minDistance
void fillAnnulusRandom
(
    const dictionary& region,
    const domainInfo& domain,
    std::vector<slurry::vec3>& points,
    std::vector<scalar>& volumes
)
{
    slurry::input::checkEntries
    (
        region,
        {"type", "arrangement", "centre", "innerRadius", "outerRadius",
         "count", "minDistance", "seed", "angle", "zMin", "zMax"}
    );
    const vector c = slurry::input::readVector(region, "centre", "centre [m]");
    if (mag(vector(c.x(), c.y(), 0)) > 0)
    {
        FatalIOErrorInFunction(region)
            << "Entry 'centre' in dictionary " << region.name()
            << ": a random annulus is about the z axis, expected (0 0 z)"
            << nl << exit(FatalIOError);
    }
    slurry::annulusRegion g;
    g.rMin = slurry::input::readPositive
    (
        region, "innerRadius", "smallest radius of the centres [m]"
    );
    g.rMax = slurry::input::readPositive
    (
        region, "outerRadius", "largest radius of the centres [m]"
    );
    const label count = slurry::input::readLabelAtLeast
    (
        region, "count", 1, "number of particles"
    );
    const scalar minDistance = slurry::input::readPositive
    (
        region, "minDistance", "smallest centre distance [m]"
    );
    const label seed = region.getOrDefault<label>("seed", 1);
    const scalar angleDeg = slurry::input::readInRangeOrDefault
    (
        region, "angle", SMALL, 360, 360, "sector angle [deg]"
    );
    g.angle = angleDeg*constant::mathematical::pi/180;
    const slurry::sectorPeriodicity* sector = domain.sector.get();
    if
    (
        angleDeg < 360
     && (
            !sector || mag(g.angle - sector->angle()) > 1e-9*g.angle
         || sector->axis() != 2 || sector->origin().norm() > 0
        )
    )
    {
        FatalIOErrorInFunction(region)
            << "Entry 'angle' " << angleDeg << " in dictionary "
            << region.name() << ": a random packing of a sector needs the"
            << " domain's rotationalPeriodicity of the same angle about the"
            << " z axis through the origin (constant/sphDemProperties has "
            << (
                   sector
                 ? name(sector->angle()*180/constant::mathematical::pi)
                 + " deg about axis " + name(sector->axis())
                 : word("none")
               )
            << ")" << nl << exit(FatalIOError);
    }
    g.zMin = g.zMax = c.z();
    if (domain.dimension == 3)
    {
        g.zMin = c.z() + region.get<scalar>("zMin");
        g.zMax = c.z() + region.get<scalar>("zMax");
        g.periodicZ = domain.periodicZ;
        if
        (
            g.periodicZ
         && (
                mag(g.zMin - domain.zMin) > 1e-9*minDistance
             || mag(g.zMax - domain.zMax) > 1e-9*minDistance
            )
        )
        {
            FatalIOErrorInFunction(region)
                << "Entries 'zMin' and 'zMax' in dictionary " << region.name()
                << ": the domain is periodic along z, so a random packing"
                << " must span its z range " << domain.zMin << " to "
                << domain.zMax << nl << exit(FatalIOError);
        }
    }
    const std::string wrong = g.check(minDistance);
    if (!wrong.empty())
    {
        FatalIOErrorInFunction(region)
            << "Dictionary " << region.name() << ": " << wrong.c_str() << nl
            << exit(FatalIOError);
    }

    const slurry::randomPacking p =
        slurry::packAnnulusRandomly(g, count, minDistance, std::uint64_t(seed));
    if (!p.converged)
    {
        FatalIOErrorInFunction(region)
            << "Dictionary " << region.name() << ": " << count
            << " centres do not fit " << minDistance << " apart (closest "
            << p.closest << " after " << p.sweeps << " sweeps"
            << (p.stalled ? ", jammed" : "") << "): the fraction is beyond"
            << " a random packing of that distance"
            << nl << exit(FatalIOError);
    }
    Info<< "    random annulus: " << count << " centres, closest "
        << p.closest << " (" << p.closest/minDistance << " minDistance) after "
        << p.sweeps << " sweeps" << nl;

    const scalar volume =
        0.5*g.angle*(sqr(g.rMax) - sqr(g.rMin))
       *(domain.dimension == 3 ? g.zMax - g.zMin : 1)/count;
    for (const slurry::vec3& x : p.centres)
    {
        points.push_back(x);
        volumes.push_back(volume);
    }
}


//- Lattice points of a box region
void fillBox
(
    const dictionary& region,
    const label dimension,
    std::vector<slurry::vec3>& points,
    std::vector<scalar>& volumes
)
{
    slurry::input::checkEntries
    (
        region, {"type", "min", "max", "spacing", "packing"}
    );
    const vector lo = slurry::input::readVector(region, "min", "corner [m]");
    const vector hi = slurry::input::readVector(region, "max", "corner [m]");
    const scalar dx =
        slurry::input::readPositive(region, "spacing", "lattice spacing [m]");
    const bool hexagonal =
        region.found("packing")
     && slurry::input::readChoice
        (
            region, "packing", {"square", "hexagonal"}
        ) == "hexagonal";

    if (hexagonal)
    {
        // 2D: rows along x, about dx sqrt(3)/2 apart (stretched to fill
        // the height exactly), alternate rows shifted by dx/2
        if (dimension != 2)
        {
            FatalIOErrorInFunction(region)
                << "Entry 'packing hexagonal' in dictionary " << region.name()
                << ": hexagonal packing is 2D only" << nl
                << exit(FatalIOError);
        }
        const label nx = label(std::floor((hi.x() - lo.x())/dx + 1e-9));
        const label ny = max
        (
            label(1),
            label(std::round((hi.y() - lo.y())/(dx*std::sqrt(3.0)/2)))
        );
        const scalar dy = (hi.y() - lo.y())/ny;
        for (label j = 0; j < ny; ++j)
        {
            for (label i = 0; i < nx; ++i)
            {
                points.push_back
                (
                    slurry::vec3
                    (
                        lo.x() + (i + 0.25 + 0.5*(j % 2))*dx,
                        lo.y() + (j + 0.5)*dy,
                        lo.z()
                    )
                );
                volumes.push_back(dx*dy);
            }
        }
        return;
    }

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
                volumes.push_back(std::pow(dx, dimension));
            }
        }
    }
}


slurry::particleSet fillSet
(
    const word& name,
    const dictionary& dict,
    const domainInfo& domain
)
{
    const label dimension = domain.dimension;
    slurry::input::checkEntries
    (
        dict,
        {"regions", "velocity", "velocityJitter", "seed", "scalarFields"}
    );

    std::vector<slurry::vec3> points;
    std::vector<scalar> volumes;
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
            slurry::input::readChoice(e.dict(), "type", {"box", "annulus"});
        if (type == "box")
        {
            fillBox(e.dict(), dimension, points, volumes);
        }
        else if
        (
            e.dict().found("arrangement")
         && slurry::input::readChoice
            (
                e.dict(), "arrangement", {"lattice", "random"}
            ) == "random"
        )
        {
            fillAnnulusRandom(e.dict(), domain, points, volumes);
        }
        else
        {
            fillAnnulusLattice(e.dict(), dimension, points, volumes);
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
    set.add<double>("volume", slurry::outputAndRestart, 0).values() = volumes;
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
    // and periodicity
    domainInfo domain;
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
        domain.dimension = props.getOrDefault<label>("dimension", 3);
        if (props.found("domain"))
        {
            const slurry::domainBox box = slurry::readDomain(props);
            domain.periodicZ = box.periodic(2);
            domain.zMin = box.min().z();
            domain.zMax = box.max().z();
            domain.sector = slurry::readSector(props);
        }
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
        sets.push_back(fillSet(e.keyword(), e.dict(), domain));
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
