/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    viscometerSetup

Group
    grpSlurryPreProcessing

Description
    Turns the description of a virtual coaxial-cylinder viscometer,
    constant/viscometerProperties, into its geometry: writes
    constant/viscometerGeometry, one dictionary 'viscometer' that the
    case's dictionaries take their sizes, walls and fill regions from
    (as a mesh generator writes the mesh the solver reads):
      - dimension, domain {min max periodic}: for sphDemProperties;
      - particleSpacing (gap / resolution) and referenceVelocity (the
        bob's rim speed at the fastest speed, so c0 = 10 V): for
        sphProperties;
      - sphWalls {bob cup}: the bob turns with the drive 'bob' that the
        solver's speed schedule sets (viscometerControl), the cup is
        fixed;
      - fill {gap}: the annulus of liquid for system/fillDict;
      - gravity, immersedLength, bottomGap (cupAndBob3D);
      - with solids (solidsMassFraction > 0, every scene):
        demWalls {bob cup} (material wallMaterial), fillSolids {gap}:
        rings (and in slab3D layers) of spheres whose volume fraction
        gives the mass fraction with the liquid's density
        (referenceDensity of sphProperties) and the solids' (the density
        of the material of the solids set in demProperties), packed by
        viscometer::gapPacking (equal counts per ring, alternate rings
        and layers staggered, centres at least 1.02 d apart),
        couplingOptions for couplingProperties, included there as
        '$:viscometer.couplingOptions;' (annulus2D: depth 2 d/3, so that
        a sphere of the layer counts for the area of its disc and the 2D
        fluid fraction is the discs' area fraction; slab3D: empty) and
        solidsMassFraction (for rheologyProperties).
        sector3D: the sector's share of the packing (perRing a multiple
        of the number of sectors), the box round the sector wide enough
        for the images of the coupling's search (2 h_c + d beyond the
        seams).  cupAndBob3D: the gap's packing from the bob's end to the
        free surface, and under the bob viscometer::bottomPacking's rings
        and layers (the core near the axis, where a ring's spheres would
        not clear each other or their images, left to the liquid); the
        DEM walls closed as the liquid's, the bob at its end and the cup
        at its bottom.
        'solidsArrangement random' puts the gap's spheres (the same
        count) at random instead, at least 1.02 d apart and clear of the
        walls (packAnnulusRandomly through fillParticles): no rings and
        layers that lock into each other when the shear slides them into
        line; in cupAndBob3D likewise under the bob (the lattice's count
        over its span of radii and heights).
    The case dictionaries use it as
    \verbatim
        #include "viscometerGeometry"         // in constant/
        dimension   $viscometer.dimension;
        domain      { $:viscometer.domain; }
        #remove     viscometer
    \endverbatim
    (from system/fillDict: #include "../constant/viscometerGeometry").

    Scenes: annulus2D (a cross-section of infinite cylinders), slab3D
    (a slab of the annulus periodic along the axis, slabThickness deep,
    default 10 particle spacings: more than two SPH cut-offs for
    h <= 2.5 dx; with solids at least two coupling supports, 4 hByD d
    with hByD of couplingProperties' fluidFraction, default 3, as the
    coupling's search needs) and sector3D (the slab cut to a sector 0 <= theta <
    sectorAngle, rotationally periodic: the domain holds the
    rotationalPeriodicity entry that the liquid, the solids and the
    coupling share (sphOptions, included in sphProperties as
    '$:viscometer.sphOptions;', is empty); by default the narrowest sector with
    360/angle a divisor of 360 whose arc at the bob spans three gaps) and
    cupAndBob3D (the whole cup: the liquid from the cup's bottom at z =
    -bottomGap to a free surface at z = length, the bob closed at its end
    z = 0 (a flat end), cup and bob open above; 'gravity' (0 0 -9.81) for
    sphDemProperties, and the reference velocity at least sqrt(2 g H) so
    that c0 holds the hydrostatic head to 0.5 %; both heights are rounded
    to whole spacings, written as immersedLength and bottomGap; with
    'sectorAngle' the cup is cut to that sector, rotationally periodic,
    its bottom reaching the axis).
    The bob is centred on the origin, its axis z.

Usage
    \b viscometerSetup [-case dir]

    constant/viscometerProperties (entries used here):
    \verbatim
        scene        annulus2D;     // annulus2D slab3D sector3D cupAndBob3D
        innerRadius  0.01333;       // bob [m]                   (1)
        outerRadius  0.014459;      // cup [m]                   (1)
        length       0.04;          // immersed bob length [m]   (1)
        bottomGap    0.01333;       // cupAndBob3D: bob end to cup bottom [m] (1)
        resolution   10;            // particles across the gap, default 10
        slabThickness 0.001;        // slab3D, sector3D [m], optional (with
                                    // solids at least 4 h_c)
        sectorAngle  15;            // sector3D, cupAndBob3D [deg], optional
        speeds       (3.5 ... 350); // [rpm]: the fastest sets c0 (1)
        bobWall      bob;           // optional, default bob
        solidsMassFraction 0.3;     // optional, default 0 (pure liquid)
        solidsSet    solids;        // optional, default solids
        wallMaterial steel;         // optional, default steel (demProperties)
        solidsArrangement random;   // optional: lattice (default) or random
        solidsSeed   1;             // optional, default 1 (random)
    \endverbatim
    (1) Optional: DIN 53019 / ISO 3219 proportions (Ro/Ri 1.0847, L 3 Ri,
        bob 13.33 mm or five solids diameters across the gap) and the
        paper's eight speeds, from the reader the solver and flowCurve
        share (viscometerSpec).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "mathematicalConstants.H"
#include "inputChecks.H"
#include "viscometerSpec.H"
#include "gapPacking.H"
#include "bottomPacking.H"
#include "geometryEntries.H"

using namespace Foam;
using namespace Foam::viscometerSetup;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write constant/viscometerGeometry (domain, spacing, walls, fill)"
        " from constant/viscometerProperties"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"

    IOdictionary dict
    (
        IOobject
        (
            "viscometerProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    // The description, DIN 53019 proportions for what is missing (the
    // reader of the solver and flowCurve too); with solids the default
    // radii keep five diameters across the gap, known once demProperties
    // can be read (it includes the geometry written below)
    namespace vm = slurry::viscometer;
    vm::viscometerSpec spec = vm::readViscometerSpec(dict, 0);
    const word scene = spec.scene;
    const word bobWall = dict.getOrDefault<word>("bobWall", "bob");
    const bool cup = (scene == "cupAndBob3D");
    const bool sector =
        (scene == "sector3D") || (cup && dict.found("sectorAngle"));
    const bool slab = (scene == "slab3D") || (scene == "sector3D");
    const bool threeD = slab || cup;

    // The geometry of the description
    scalar Ri = 0, Ro = 0, dx = 0, margin = 0, half = 0, V = 0, maxRpm = 0;
    scalar depth = 0, angle = 360;
    label S = 1;            // sectors round the axis
    scalar xMin = 0, xMax = 0, yMin = 0, yMax = 0, zMin = 0, zMax = 0;
    scalar fillLength = 0, fillBottom = 0;   // cupAndBob3D: liquid column
    scalar minSlab = 0;     // slab3D with solids: two coupling supports
    scalar solidsReach = 0; // with solids: the coupling's support and a diameter
    const scalar g = 9.81;
    scalar vRim = 0;
    label resolution = 0;
    auto derive = [&]()
    {
        const scalar pi = constant::mathematical::pi;
        Ri = spec.innerRadius;
        Ro = spec.outerRadius;
        resolution = spec.resolution;
        maxRpm = 0;
        for (const scalar v : spec.speeds)
        {
            maxRpm = max(maxRpm, v);
        }
        dx = (Ro - Ri)/resolution;
        // (a sector's box holds the images of the coupling's search too)
        margin = max(8*dx, sector ? solidsReach : 0.0);
        half = Ro + margin;
        V = maxRpm*constant::mathematical::twoPi/60*Ri;
        vRim = V;

        if (cup)
        {
            // The liquid from the cup's bottom (z = -bottomGap) to the
            // free surface (z = length), the bob's end at z = 0; both
            // heights whole numbers of spacings; headroom above
            fillLength = max(label(1), label(std::round(spec.length/dx)))*dx;
            fillBottom =
                max(label(1), label(std::round(spec.bottomGap/dx)))*dx;
            zMin = -fillBottom - margin;
            zMax = fillLength + margin + 0.1*fillLength;
            // c0 = 10 V must also hold the hydrostatic head: density
            // varies by g H/c0^2 < 0.5 %
            V = max(V, std::sqrt(2*g*(fillLength + fillBottom)));
        }
        if (slab)
        {
            depth = slurry::input::readPositiveOrDefault
            (
                dict, "slabThickness", max(10*dx, minSlab), "slab thickness [m]"
            );
            // A whole number of layers (by default at least minSlab)
            label nLayers = max(label(1), label(std::round(depth/dx)));
            if (!dict.found("slabThickness") && nLayers*dx < minSlab)
            {
                nLayers = label(std::ceil(minSlab/dx - 1e-9));
            }
            depth = nLayers*dx;
        }

        // The sector: 360/angle a whole number; by default the narrowest
        // sector of a divisor of 360 whose arc at the bob spans three gaps
        // (the flow does not vary round the axis, the seams are periodic)
        angle = 360;
        S = 1;
        if (sector)
        {
            S = 2;
            for (label k = 2; k <= 360; ++k)
            {
                if (360 % k == 0 && 2*pi*Ri/k >= 3*(Ro - Ri))
                {
                    S = k;
                }
            }
            angle = 360.0/S;
            if (dict.found("sectorAngle"))
            {
                angle = slurry::input::readInRange
                (
                    dict, "sectorAngle", SMALL, 180, "sector angle [deg]"
                );
                S = label(std::round(360/angle));
            }
        }

        // Domain: round the annulus (margin for the dummies), or a box
        // round the sector and its images beyond the seams
        xMin = yMin = -half;
        xMax = yMax = half;
        if (sector)
        {
            // (the cup's bottom reaches the axis)
            const scalar rIn = cup ? 0.0 : max(Ri - margin, 0.0);
            const scalar spread = margin/max(rIn, margin);  // [rad] past a seam
            const scalar a0 = -spread, a1 = angle*pi/180 + spread;
            xMin = yMin = GREAT;
            xMax = yMax = -GREAT;
            const label n = 720;
            for (label k = 0; k <= n; ++k)
            {
                const scalar a = a0 + (a1 - a0)*k/n;
                for (const scalar r : {rIn, half})
                {
                    xMin = min(xMin, r*std::cos(a));
                    xMax = max(xMax, r*std::cos(a));
                    yMin = min(yMin, r*std::sin(a));
                    yMax = max(yMax, r*std::sin(a));
                }
            }
            xMin -= margin;
            xMax += margin;
            yMin -= margin;
            yMax += margin;
        }
    };
    derive();

    const fileName file = runTime.path()/runTime.constant()/"viscometerGeometry";
    const scalar c = slurry::input::readInRangeOrDefault
    (
        dict, "solidsMassFraction", 0, 0.95, 0, "solids mass fraction [-]"
    );
    const word solidsSet = dict.getOrDefault<word>("solidsSet", "solids");
    const word wallMaterial =
        dict.getOrDefault<word>("wallMaterial", "steel");
    const bool randomSolids =
        dict.found("solidsArrangement")
     && slurry::input::readChoice
        (
            dict, "solidsArrangement", {"lattice", "random"}
        ) == "random";
    const label solidsSeed = dict.getOrDefault<label>("solidsSeed", 1);

    // The solids' rings (and layers), filled in once the case
    // dictionaries that include the geometry can be read
    struct solidsFill
    {
        scalar d = 0;
        vm::gapPacking packing;

        //- cupAndBob3D: under the bob
        vm::bottomPacking bottom;
    };

    auto write = [&](const solidsFill* solids)
    {
        OFstream os(file);
        os.precision(10);
        os  << "/*--------------------------------*- C++ -*----------------------------------*\\" << nl
            << "  Written by viscometerSetup from constant/viscometerProperties:" << nl
            << "  do not edit, run viscometerSetup again" << nl
            << "\\*---------------------------------------------------------------------------*/" << nl
            << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object viscometerGeometry; }" << nl << nl
            << "viscometer" << nl << "{" << nl
            << "    scene           " << scene << ";" << nl
            << "    dimension       " << (threeD ? 3 : 2) << ";" << nl
            << "    domain" << nl << "    {" << nl
            << "        min         ";
        writeVector(os, xMin, yMin, cup ? zMin : 0);
        os  << ";" << nl << "        max         ";
        writeVector(os, xMax, yMax, cup ? zMax : depth);
        os  << ";" << nl
            << "        periodic    (" << (slab ? "z" : "") << ");" << nl;
        if (sector)
        {
            // (the domain's: the liquid, the solids and the coupling
            // share it)
            os  << "        rotationalPeriodicity { axis (0 0 1); angle "
                << angle << "; }" << nl;
        }
        os  << "    }" << nl
            << "    particleSpacing " << dx << ";    // gap / " << resolution
            << nl
            << "    referenceVelocity " << V << ";   // ";
        if (V > vRim)
        {
            os  << "sqrt(2 g H), above the bob rim speed at " << maxRpm
                << " rpm (" << vRim << ")" << nl;
        }
        else
        {
            os  << "bob rim speed at " << maxRpm << " rpm" << nl;
        }
        os  << "    solidsMassFraction " << c << ";" << nl
            << "    sphOptions" << nl << "    {" << nl << "    }" << nl;
        if (cup)
        {
            os  << "    gravity         (0 0 " << -g << ");" << nl
                << "    immersedLength  " << fillLength << ";   // "
                << label(std::round(fillLength/dx)) << " spacings" << nl
                << "    bottomGap       " << fillBottom << ";" << nl;
        }
        os  << "    sphWalls" << nl << "    {" << nl;
        // (cupAndBob3D: the bob closed at its end z = 0, the cup at its
        // bottom; both open above the domain)
        const scalar top = cup ? zMax + 1 : 0;
        writeCylinder
        (
            os, bobWall, Ri, "outside", bobWall, word::null,
            0.0, top
        );
        writeCylinder
        (
            os, "cup", Ro, "inside", word::null, word::null,
            cup ? -fillBottom : 0.0, top
        );
        os  << "    }" << nl
            << "    fill" << nl << "    {" << nl;
        annulusFill gap;
        gap.innerRadius = Ri;
        gap.outerRadius = Ro;
        gap.spacing = dx;
        gap.angle = sector ? angle : 0;
        gap.hasZ = slab || cup;
        gap.zMax = cup ? fillLength : depth;
        writeAnnulusFill(os, "gap", gap);
        if (cup)
        {
            // Under the bob: the gap's rings continued towards the axis
            const label nGap =
                max(label(1), label(std::round((Ro - Ri)/(dx*std::sqrt(3.0)/2))));
            const scalar dr = (Ro - Ri)/nGap;
            const label nIn = label(std::floor(Ri/dr + 1e-9));
            annulusFill bottom = gap;
            bottom.innerRadius = Ri - nIn*dr;
            bottom.rings = nIn + nGap;
            bottom.zMin = -fillBottom;
            bottom.zMax = 0;
            writeAnnulusFill(os, "bottom", bottom);
        }
        os  << "    }" << nl;
        // (couplingProperties includes it: present also before the solids
        // are known)
        os  << "    couplingOptions" << nl << "    {" << nl;
        if (solids && !threeD)
        {
            os  << "        depth       " << 2*solids->d/3
                << ";   // 2 d/3: eps is the discs' area fraction" << nl;
        }
        os  << "    }" << nl;
        if (solids)
        {
            const vm::gapPacking& p = solids->packing;
            const scalar dr = p.rings > 1 ? p.ringSpacing() : p.lastRing - Ri;
            os  << "    solidsVolumeFraction " << p.volumeFraction << ";   // "
                << p.count()/S << " spheres of " << solids->d << " m, "
                << p.rings << " rings x " << p.perRing/S << " x " << p.layers
                << " layers" << (sector ? " in the sector" : "")
                << (cup ? " in the gap" : "") << nl
                << "    demWalls" << nl << "    {" << nl;
            // (cupAndBob3D: the bob closed at its end, the cup at its
            // bottom, as the liquid's walls)
            const scalar top = cup ? zMax + 1 : 0;
            writeCylinder
            (
                os, bobWall, Ri, "outside", bobWall, wallMaterial, 0.0, top
            );
            writeCylinder
            (
                os, "cup", Ro, "inside", word::null, wallMaterial,
                cup ? -fillBottom : 0.0, top
            );
            os  << "    }" << nl
                << "    fillSolids" << nl << "    {" << nl;
            // At random: the centres from touching the bob to touching the
            // cup; in the cup from the lattice's first to its last layer,
            // clear of the packing under the bob
            const scalar R = 0.5*solids->d;
            annulusFill gap;
            gap.angle = sector ? angle : 0;
            gap.hasZ = slab || cup;
            gap.zMax = cup ? fillLength : depth;
            if (randomSolids)
            {
                const scalar zEdge = cup ? 0.5*fillLength/p.layers : 0;
                gap.innerRadius = Ri + R;
                gap.outerRadius = Ro - R;
                gap.count = p.count()/S;
                gap.minDistance = vm::packingClearance*solids->d;
                gap.seed = solidsSeed;
                gap.zMin = zEdge;
                gap.zMax -= zEdge;
            }
            else
            {
                gap.innerRadius = p.firstRing - 0.5*dr;
                gap.outerRadius = p.lastRing + 0.5*dr;
                gap.spacing = solids->d;
                gap.rings = p.rings;
                gap.perRing = p.perRing/S;
                gap.layers = p.layers;
            }
            writeAnnulusFill(os, "gap", gap);
            if (cup)
            {
                // Under the bob at random: the lattice's count over its
                // span of radii and heights
                const vm::bottomPacking& b = solids->bottom;
                annulusFill bottom = gap;
                if (randomSolids)
                {
                    bottom.innerRadius = b.firstRing;
                    bottom.outerRadius = b.lastRing;
                    bottom.count = b.count;
                    bottom.seed = solidsSeed + 1;
                    bottom.zMin = b.zFirst;
                    bottom.zMax = b.zLast;
                }
                else
                {
                    const scalar dz =
                        b.layers > 1 ? b.layerSpacing() : b.spacing;
                    bottom.innerRadius = b.firstRing - 0.5*b.spacing;
                    bottom.outerRadius = b.lastRing + 0.5*b.spacing;
                    bottom.spacing = b.spacing;
                    bottom.rings = b.rings;
                    bottom.perRing = 0;
                    bottom.layers = b.layers;
                    bottom.zMin = b.zFirst - 0.5*dz;
                    bottom.zMax = b.zLast + 0.5*dz;
                }
                writeAnnulusFill(os, "bottom", bottom);
            }
            os  << "    }" << nl;
        }
        os  << "}" << nl;
    };

    write(nullptr);

    solidsFill solids;
    if (c > 0)
    {
        // The densities of the other dictionaries (which can include the
        // geometry now)
        IOdictionary sphDict
        (
            IOobject("sphProperties", runTime.constant(), runTime,
                IOobject::MUST_READ, IOobject::NO_WRITE)
        );
        IOdictionary demDict
        (
            IOobject("demProperties", runTime.constant(), runTime,
                IOobject::MUST_READ, IOobject::NO_WRITE)
        );
        const scalar rhoL = slurry::input::readPositive
        (
            sphDict, "referenceDensity", "liquid density [kg/m^3]"
        );
        const dictionary& setDict = slurry::input::subDict(demDict, solidsSet);
        const scalar R = slurry::input::readPositive
        (
            setDict, "radius", "solids radius [m]"
        );
        const word material = setDict.get<word>("material");
        const dictionary& mat = slurry::input::subDict
        (
            slurry::input::subDict(demDict, "materials"), material
        );
        const scalar rhoS = slurry::input::readPositive
        (
            mat, "density", "solids density [kg/m^3]"
        );
        const scalar d = 2*R;

        // slab3D: the coupling's search needs two supports (2 h_c each)
        // in the periodic length; sector3D: its images to a support
        // beyond the seams in the box
        if (threeD)
        {
            scalar hc = 3*d;
            if (isFile(runTime.path()/runTime.constant()/"couplingProperties"))
            {
                IOdictionary couplingDict
                (
                    IOobject("couplingProperties", runTime.constant(),
                        runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
                );
                const dictionary* ff = couplingDict.findDict("fluidFraction");
                if (ff && ff->found("h"))
                {
                    hc = slurry::input::readPositive
                    (
                        *ff, "h", "coupling smoothing length [m]"
                    );
                }
                else if (ff && ff->found("hByD"))
                {
                    hc = d*slurry::input::readPositive
                    (
                        *ff, "hByD", "coupling smoothing length over diameter [-]"
                    );
                }
            }
            minSlab = slab ? 4*hc*(1 + 1e-9) : 0;
            solidsReach = 2*hc + d;
        }

        spec = vm::readViscometerSpec(dict, d);
        derive();
        if (slab && depth < minSlab*(1 - 1e-6))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'slabThickness' in dictionary " << dict.name()
                << ": a slab of " << depth << " m is thinner than the two"
                << " coupling supports (4 h_c = " << minSlab << " m) the"
                << " coupling's periodic search needs; give at least that"
                << " or leave the entry out" << nl << exit(FatalIOError);
        }
        vm::writeInfo(Info, spec);
        solids.d = d;
        const scalar phi = (c/rhoS)/(c/rhoS + (1 - c)/rhoL);
        if (!((Ro - Ri) >= d))
        {
            FatalIOErrorInFunction(demDict)
                << "The solids (diameter " << d << " m) do not fit in the"
                << " gap of " << Ro - Ri << " m" << nl << exit(FatalIOError);
        }
        solids.packing = vm::packGap
        (
            Ri, Ro, d, phi, slab ? depth : (cup ? fillLength : 0),
            sector ? int(S) : 1
        );
        const vm::gapPacking& p = solids.packing;
        if (cup && p.count() > 0)
        {
            // Under the bob: clear of its end face and of the gap's first
            // layer (fillLength/(2 layers) above the end) by the packing's
            // clearance
            const scalar zFirstGap = 0.5*fillLength/p.layers;
            const scalar zTop =
                -max(0.5*vm::packingClearance*d, vm::packingClearance*d - zFirstGap);
            solids.bottom = vm::packBottom
            (
                Ro, -fillBottom, fillBottom, zTop, d, phi,
                angle*constant::mathematical::pi/180
            );
            const vm::bottomPacking& b = solids.bottom;
            if
            (
                b.count == 0 || b.closest < vm::packingClearance*d
             || std::abs(b.volumeFraction/phi - 1) > 0.01
            )
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'solidsMassFraction " << c << "' in dictionary "
                    << dict.name() << ": a volume fraction of " << phi
                    << " does not fit in rings and layers of spheres of "
                    << d << " m under the bob (bottom gap " << fillBottom
                    << " m): the nearest packing holds a fraction of "
                    << b.volumeFraction << " with closest centres "
                    << b.closest/d << " d (within 1 % and at least "
                    << vm::packingClearance << " d needed)"
                    << nl << exit(FatalIOError);
            }
        }
        if
        (
            p.count() == 0
         || (!randomSolids && p.closest < vm::packingClearance*d)
         || std::abs(p.volumeFraction/phi - 1) > 0.01
        )
        {
            // (random: the lattice's count, fillParticles says whether it
            // fits at random)
            FatalIOErrorInFunction(dict)
                << "Entry 'solidsMassFraction " << c << "' in dictionary "
                << dict.name() << ": a volume fraction of " << phi
                << " does not fit in staggered rings"
                << (threeD ? " and layers" : "") << " of spheres of " << d
                << " m in the gap: the nearest packing holds "
                << p.volumeFraction << " with closest centres "
                << p.closest/d << " d (within 1 % and at least "
                << vm::packingClearance << " d needed)"
                << nl << exit(FatalIOError);
        }
        write(&solids);
        Info<< "Solids: mass fraction " << c << " with densities " << rhoS
            << " and " << rhoL << " kg/m^3: volume fraction " << phi
            << " (target " << std::round(p.count()*phi/p.volumeFraction/S)
            << " spheres of " << d << " m); " << p.count()/S << " spheres in "
            << p.rings << " rings (" << p.perRing/S << " per ring, "
            << p.layers << (p.layers == 1 ? " layer" : " layers")
            << (sector ? ", in the sector" : "")
            << "), volume fraction " << p.volumeFraction
            << ", closest centres " << p.closest/d << " d" << nl;
        if (randomSolids)
        {
            Info<< "Solids of the gap: that count at random (seed "
                << solidsSeed << "), centres at least "
                << vm::packingClearance << " d apart (fillParticles)" << nl;
        }
        if (cup)
        {
            const vm::bottomPacking& b = solids.bottom;
            Info<< "Solids under the bob: " << b.count << " spheres in "
                << b.rings << " rings (from r = " << b.firstRing << " m) x "
                << b.layers << " layers, volume fraction "
                << b.volumeFraction << ", closest centres at least "
                << b.closest/d << " d" << nl;
        }
    }

    if (!(c > 0))
    {
        vm::writeInfo(Info, spec);
    }
    Info<< "Viscometer " << scene << ": bob " << Ri << " m, cup " << Ro
        << " m, " << resolution << " particles across the gap (spacing "
        << dx << " m)";
    if (slab)
    {
        Info<< ", slab " << depth << " m deep";
    }
    if (cup)
    {
        Info<< ", liquid from " << -fillBottom << " to " << fillLength
            << " m (bob end at 0, free surface at " << fillLength << " m)";
    }
    if (sector)
    {
        Info<< ", sector of " << angle << " deg";
    }
    Info<< nl << "Reference velocity " << V << " m/s (" << maxRpm
        << " rpm)" << nl << "Wrote " << file << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
