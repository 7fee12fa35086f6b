/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscometer

Description
    The start packing of equal spheres (diameter d) in the gap between a
    bob of radius Ri and a cup of radius Ro at a given volume fraction:
    'rings' rings about the axis, their centres evenly from Ri + d/2 to
    Ro - d/2 (one ring: mid-gap), each with the same number 'perRing' of
    spheres at equal angles, alternate rings turned by half an angle
    step; in 3D 'layers' such layers evenly over a slab periodic along
    the axis, alternate layers turned by half a step too.

    Equal counts on every ring keep the stagger exact round the whole
    ring: with counts growing with the radius the spheres of neighbouring
    rings drift in and out of line, and they overlap where they line up
    if the rings are closer than d.

    Two forms:
      - annulus2D (depth 0): one layer of spheres standing for a layer of
        depth 2 d/3, so a sphere counts for the area of its disc and the
        volume fraction is the discs' area fraction of the gap;
      - slab3D (depth > 0): the spheres' volume fraction of the slab.

    Of the rings x layers arrangements whose count is within 1 % of the
    target, the one whose closest centres are furthest apart is taken.
    A packing fits when the closest centres are at least 1.02 d apart.

    Plain functions of plain numbers, for viscometerSetup and for tests.

SourceFiles
    gapPacking.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_gapPacking_H
#define slurry_viscometer_gapPacking_H

namespace Foam
{
namespace slurry
{
namespace viscometer
{

//- Rings x layers of spheres in the gap
struct gapPacking
{
    int rings = 0;
    int perRing = 0;
    int layers = 1;

    //- Radii of the first and the last ring's centres [m]
    double firstRing = 0;
    double lastRing = 0;

    //- Volume fraction of the spheres placed (2D: their discs' area
    //  fraction) [-]
    double volumeFraction = 0;

    //- Distance of the closest centres [m] (periodic images included)
    double closest = 0;

    long count() const
    {
        return long(rings)*perRing*layers;
    }

    //- Radial distance of neighbouring rings [m] (0 for one ring)
    double ringSpacing() const
    {
        return rings > 1 ? (lastRing - firstRing)/(rings - 1) : 0;
    }
};


//- Smallest centre distance of a packing (depth 0: one layer, 2D)
double closestCentres(const gapPacking& p, double depth);

//- The packing of spheres of diameter d at volume fraction phi in the
//  gap Ri < r < Ro (depth 0: annulus2D; depth > 0: a slab that deep,
//  periodic along the axis).  Check p.closest >= 1.02 d for a fit.  With
//  sectors > 1 the count per ring is a multiple of it, so that a sector
//  of 360/sectors degrees holds perRing/sectors of every ring and the
//  packing repeats round the axis.
gapPacking packGap
(
    double Ri,
    double Ro,
    double d,
    double phi,
    double depth,
    int sectors = 1
);

//- Smallest centre distance of a fitting packing, over d
constexpr double packingClearance = 1.02;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
