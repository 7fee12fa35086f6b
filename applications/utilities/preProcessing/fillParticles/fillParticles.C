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

    Each particle set is filled region by region (fillRegion, selected
    by the region's 'type'):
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
        ringPacking); with 'arrangement random' instead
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

See also
    Foam::slurry::particleFill
    Foam::slurry::fillRegion
    Foam::slurry::fillRegions::boxRegion
    Foam::slurry::fillRegions::annulusLattice
    Foam::slurry::fillRegions::randomAnnulus

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "fillDomain.H"
#include "particleFill.H"
#include "duplicateEntries.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Create the initial particles of a slurryFoam case from"
        " system/fillDict; writes <startTime>/particles.h5"
    );
    argList::noParallel();

    #include "setRootCase.H"

    // A keyword given twice in a dictionary of the case is an error
    slurry::input::refuseDuplicateEntriesInCase(args.path());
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

    const slurry::fillDomain domain(runTime);
    const slurry::particleFill fill(fillDict, domain);
    const fileName file = fill.write(runTime);

    Info<< "Written " << file << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
