/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    viscometerSetup

Group
    grpSlurryPreProcessing

Description
    Refuses a case whose system/controlDict selects no function object of
    type viscometer (the speed schedule: without it the bob never turns),
    naming the entry to add.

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
        speed schedule sets (the 'viscometer' function object of
        system/controlDict, viscometerControl), the cup is fixed;
      - fill {gap}: the annulus of liquid for system/fillDict;
      - gravity, immersedLength, bottomGap (cupAndBob3D);
      - with solids (solidsMassFraction > 0, every scene):
        demWalls {bob cup} (material wallMaterial), fillSolids {gap}:
        rings (and in slab3D layers) of spheres whose volume fraction
        gives the mass fraction with the liquid's density
        (referenceDensity of sphProperties) and the solids' (the density
        of the material of the solids set in demProperties), packed by
        packAnnulusRings (ringPacking: equal counts per ring, alternate
        rings and layers staggered, centres at least 1.02 d apart),
        couplingOptions for couplingProperties, included there as
        '$:viscometer.couplingOptions;' (annulus2D: depth 2 d/3, so that
        a sphere of the layer counts for the area of its disc and the 2D
        fluid fraction is the discs' area fraction; slab3D: empty) and
        solidsMassFraction (for rheologyProperties).
        sector3D: the sector's share of the packing (perRing a multiple
        of the number of sectors), the box round the sector wide enough
        for the images of the coupling's search (2 h_c + d beyond the
        seams).  cupAndBob3D: the gap's packing from the bob's end to the
        free surface, and under the bob packDiscRings' rings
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

See also
    Foam::slurry::viscometer::viscometerGeometry
    Foam::slurry::viscometer::viscometerSpec
    Foam::slurry::ringPacking

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "viscometerGeometry.H"
#include "duplicateEntries.H"

using namespace Foam;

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

    // A keyword given twice in a dictionary of the case is an error
    slurry::input::refuseDuplicateEntriesInCase(args.path());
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

    // The speed schedule is the controlDict's 'viscometer' function
    // object: without it the bob would never turn
    bool scheduled = false;
    if (const dictionary* fns = runTime.controlDict().findDict("functions"))
    {
        for (const entry& e : *fns)
        {
            scheduled = scheduled
             || (
                    e.isDict()
                 && e.dict().getOrDefault<word>("type", "") == "viscometer"
                );
        }
    }
    if (!scheduled)
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "Dictionary " << runTime.controlDict().name() << " has no"
            << " function object of type viscometer: the speed schedule of "
            << dict.name() << " would not run and the bob would not turn."
            << nl << "Add to system/controlDict:" << nl
            << "    functions" << nl << "    {" << nl
            << "        viscometer" << nl << "        {" << nl
            << "            type    viscometer;" << nl
            << "            libs    (\"libslurryFunctionObjects.so\");" << nl
            << "        }" << nl << "    }" << nl << exit(FatalIOError);
    }

    const slurry::viscometer::viscometerGeometry geometry(dict, runTime);
    const fileName file =
        runTime.path()/runTime.constant()/"viscometerGeometry";
    geometry.write(file);
    geometry.writeInfo(Info);

    Info<< "Wrote " << file << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
