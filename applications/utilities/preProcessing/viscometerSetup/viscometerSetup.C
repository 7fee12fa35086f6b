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
      - fill {gap}: the annulus of liquid for system/fillDict.
    The case dictionaries use it as
    \verbatim
        #include "viscometerGeometry"         // in constant/
        dimension   $viscometer.dimension;
        domain      { $:viscometer.domain; }
        #remove     viscometer
    \endverbatim
    (from system/fillDict: #include "../constant/viscometerGeometry").

    Scenes: annulus2D (a cross-section of infinite cylinders) and slab3D
    (a slab of the annulus periodic along the axis, slabThickness deep,
    default 8 particle spacings).  The bob is centred on the origin, its
    axis z.

Usage
    \b viscometerSetup [-case dir]

    constant/viscometerProperties (entries used here):
    \verbatim
        scene        annulus2D;     // annulus2D slab3D
        innerRadius  0.01333;       // bob [m]
        outerRadius  0.014459;      // cup [m]
        length       0.04;          // immersed bob length [m]
        resolution   10;            // particles across the gap, default 10
        slabThickness 0.001;        // slab3D only [m], optional
        speeds       (3.5 ... 350); // [rpm]: the fastest sets c0
        bobWall      bob;           // optional, default bob
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "mathematicalConstants.H"
#include "inputChecks.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

void writeVector(Ostream& os, const scalar x, const scalar y, const scalar z)
{
    os  << '(' << x << ' ' << y << ' ' << z << ')';
}


void writeCylinder
(
    Ostream& os,
    const word& name,
    const scalar radius,
    const word& fluidSide,
    const word& drive
)
{
    os  << "        " << name << nl
        << "        {" << nl
        << "            type        cylinder;" << nl
        << "            centre      (0 0 0);" << nl
        << "            axis        (0 0 1);" << nl
        << "            radius      " << radius << ";" << nl
        << "            fluidSide   " << fluidSide << ";" << nl;
    if (!drive.empty())
    {
        os  << "            motion" << nl
            << "            {" << nl
            << "                origin  (0 0 0);" << nl
            << "                axis    (0 0 1);" << nl
            << "                drive   " << drive << ";" << nl
            << "            }" << nl;
    }
    os  << "        }" << nl;
}

} // End anonymous namespace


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

    const word scene = slurry::input::readChoice
    (
        dict, "scene", {"annulus2D", "slab3D", "sector3D", "cupAndBob3D"}
    );
    if (scene == "sector3D" || scene == "cupAndBob3D")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'scene " << scene << "' in dictionary " << dict.name()
            << ": viscometerSetup builds annulus2D and slab3D scenes; the"
            << " sector needs rotational periodicity and the cup-and-bob"
            << " scene a free surface, which the solver does not have yet"
            << nl << exit(FatalIOError);
    }
    const scalar Ri =
        slurry::input::readPositive(dict, "innerRadius", "bob radius [m]");
    const scalar Ro =
        slurry::input::readPositive(dict, "outerRadius", "cup radius [m]");
    if (!(Ro > Ri))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'outerRadius' " << Ro << " in dictionary " << dict.name()
            << " must exceed 'innerRadius' " << Ri << nl
            << exit(FatalIOError);
    }
    slurry::input::readPositive(dict, "length", "immersed bob length [m]");
    const label resolution =
        dict.found("resolution")
      ? slurry::input::readLabelAtLeast
        (
            dict, "resolution", 4, "particles across the gap"
        )
      : 10;
    const scalarList speeds(dict.get<scalarList>("speeds"));
    scalar maxRpm = 0;
    for (const scalar s : speeds)
    {
        maxRpm = max(maxRpm, s);
    }
    if (!(maxRpm > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'speeds' in dictionary " << dict.name()
            << " has no positive speed [rpm]" << nl << exit(FatalIOError);
    }
    const word bobWall = dict.getOrDefault<word>("bobWall", "bob");

    const scalar dx = (Ro - Ri)/resolution;
    const scalar margin = 8*dx;
    const scalar half = Ro + margin;
    const scalar V = maxRpm*constant::mathematical::twoPi/60*Ri;

    const bool slab = (scene == "slab3D");
    scalar depth = 0;
    if (slab)
    {
        depth = slurry::input::readPositiveOrDefault
        (
            dict, "slabThickness", 8*dx, "slab thickness [m]"
        );
        // A whole number of layers
        depth = max(label(1), label(std::round(depth/dx)))*dx;
    }

    const fileName file = runTime.path()/runTime.constant()/"viscometerGeometry";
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
            << "    dimension       " << (slab ? 3 : 2) << ";" << nl
            << "    domain" << nl << "    {" << nl
            << "        min         ";
        writeVector(os, -half, -half, 0);
        os  << ";" << nl << "        max         ";
        writeVector(os, half, half, depth);
        os  << ";" << nl
            << "        periodic    (" << (slab ? "z" : "") << ");" << nl
            << "    }" << nl
            << "    particleSpacing " << dx << ";    // gap / " << resolution
            << nl
            << "    referenceVelocity " << V << ";   // bob rim speed at "
            << maxRpm << " rpm" << nl
            << "    sphWalls" << nl << "    {" << nl;
        writeCylinder(os, bobWall, Ri, "outside", bobWall);
        writeCylinder(os, "cup", Ro, "inside", word::null);
        os  << "    }" << nl
            << "    fill" << nl << "    {" << nl
            << "        gap" << nl << "        {" << nl
            << "            type        annulus;" << nl
            << "            centre      (0 0 0);" << nl
            << "            innerRadius " << Ri << ";" << nl
            << "            outerRadius " << Ro << ";" << nl
            << "            spacing     " << dx << ";" << nl;
        if (slab)
        {
            os  << "            zMin        0;" << nl
                << "            zMax        " << depth << ";" << nl;
        }
        os  << "        }" << nl << "    }" << nl << "}" << nl;
    }

    Info<< "Viscometer " << scene << ": bob " << Ri << " m, cup " << Ro
        << " m, " << resolution << " particles across the gap (spacing "
        << dx << " m)";
    if (slab)
    {
        Info<< ", slab " << depth << " m deep";
    }
    Info<< nl << "Reference velocity " << V << " m/s (" << maxRpm
        << " rpm)" << nl << "Wrote " << file << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
