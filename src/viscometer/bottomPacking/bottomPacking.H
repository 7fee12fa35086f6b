/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscometer

Description
    The start packing of equal spheres (diameter d) under the bob of the
    whole cup (cupAndBob3D): the liquid between the cup's bottom and the
    bob's end, a disc of radius Ro and height H, or its sector of 'angle'
    (rotationally periodic), at a given volume fraction.  Rings about the
    axis dr apart from r0 to Ro - d/2, each with round(angle r/s) spheres
    (at least one), alternate rings turned by half a step, in layers dz
    apart from the cup's bottom + d/2 to zTop below the bob's end,
    alternate layers turned too: fillParticles' annulus with 'rings' and
    'layers'.  The spacings s = dr = dz follow from the volume fraction;
    rings too near the axis for their spheres to clear each other (or
    their own images, in a sector) are left out, so the core r < r0 holds
    liquid only.
    The closest centres are at least min(dr, dz, the smallest chord of a
    ring): spheres of neighbouring rings are dr apart radially, of
    neighbouring layers dz along the axis.  A packing fits when that is at
    least 1.02 d (as gapPacking's).

    Plain functions of plain numbers, for viscometerSetup and for tests.

SourceFiles
    bottomPacking.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_bottomPacking_H
#define slurry_viscometer_bottomPacking_H

namespace Foam
{
namespace slurry
{
namespace viscometer
{

//- Rings x layers of spheres under the bob
struct bottomPacking
{
    int rings = 0;
    int layers = 0;

    //- The first and the last ring's radius [m]
    double firstRing = 0;
    double lastRing = 0;

    //- The spacing along a ring (fillParticles' 'spacing') [m]
    double spacing = 0;

    //- The first and the last layer's height [m]
    double zFirst = 0;
    double zLast = 0;

    //- Spheres placed (in the sector) and their volume fraction of the
    //  region under the bob (its sector) [-]
    long count = 0;
    double volumeFraction = 0;

    //- Lower bound of the centres' distance (attained by neighbouring
    //  rings or layers, or along a ring) [m]
    double closest = 0;

    double ringSpacing() const
    {
        return rings > 1 ? (lastRing - firstRing)/(rings - 1) : 0;
    }
    double layerSpacing() const
    {
        return layers > 1 ? (zLast - zFirst)/(layers - 1) : 0;
    }
};


//- Spheres on a ring of radius r with the spacing s in a sector of
//  'angle' [rad] (2 pi: the whole ring), as fillParticles places them
int spheresOnRing(double r, double s, double angle);

//- The packing under the bob: the disc r < Ro from zBottom + d/2 to
//  zTop (the highest centre), of volume fraction phi of the disc from
//  zBottom to zBottom + H, in a sector of 'angle' [rad]
bottomPacking packBottom
(
    double Ro,
    double zBottom,
    double H,
    double zTop,
    double d,
    double phi,
    double angle
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
