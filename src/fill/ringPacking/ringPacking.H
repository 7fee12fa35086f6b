/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::ringPacking

Description
    A start packing of equal spheres (diameter d) at a given volume
    fraction as rings about the z axis, alternate rings turned by half an
    angle step, in layers along the axis, alternate layers turned too: the
    parameters of an annulus lattice region (annulusLattice, fillParticles'
    'rings', 'perRing', 'layers').  Two designs:

      - packAnnulusRings: the gap between radii Ri and Ro (the viscometer's
        gap); 'rings' rings, their centres evenly from Ri + d/2 to
        Ro - d/2 (one ring: mid-gap), each with the same number 'perRing'
        of spheres at equal angles; in 3D 'layers' such layers evenly over
        a slab periodic along the axis.  Equal counts on every ring keep
        the stagger exact round the whole ring: with counts growing with
        the radius the spheres of neighbouring rings drift in and out of
        line, and they overlap where they line up if the rings are closer
        than d.  annulus2D (depth 0): one layer of spheres standing for a
        layer of depth 2 d/3, so a sphere counts for the area of its disc
        and the volume fraction is the discs' area fraction of the gap.
        Of the rings x layers arrangements whose count is within 1 % of the
        target, the one whose closest centres are furthest apart is taken.

      - packDiscRings: the disc r < Ro between two heights (the liquid under
        the bob of the whole cup), or its sector of 'angle' (rotationally
        periodic).  Rings s apart inwards from Ro - d/2, each with
        round(angle r/s) spheres (at least one, perRing 0), in layers from
        zBottom + d/2 to zTop; the spacing s follows from the volume
        fraction; rings too near the axis for their spheres to clear each
        other (or their own images, in a sector) are left out, so the core
        holds liquid only.  The closest centres are at least min(dr, dz,
        the smallest chord of a ring).

    A packing fits when the closest centres are at least
    packingClearance d = 1.02 d apart.

    Plain functions of plain numbers, free of OpenFOAM.

SourceFiles
    ringPacking.C
    discRingPacking.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_ringPacking_H
#define slurry_ringPacking_H

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Struct ringPacking Declaration
\*---------------------------------------------------------------------------*/

struct ringPacking
{
    int rings = 0;

    //- Spheres on every ring (0: round(angle r/spacing) on each ring)
    int perRing = 0;

    int layers = 0;

    //- Radii of the first and the last ring's centres [m]
    double firstRing = 0;
    double lastRing = 0;

    //- Spacing along a ring when perRing is 0 [m]
    double spacing = 0;

    //- Heights of the first and the last layer (packDiscRings) [m]
    double zFirst = 0;
    double zLast = 0;

    //- Spheres placed (in the sector)
    long count = 0;

    //- Volume fraction of the spheres placed (2D: their discs' area
    //  fraction) [-]
    double volumeFraction = 0;

    //- Distance of the closest centres, periodic images included (a
    //  lower bound for packDiscRings) [m]
    double closest = 0;

    //- Radial distance of neighbouring rings [m] (0 for one ring)
    double ringSpacing() const
    {
        return rings > 1 ? (lastRing - firstRing)/(rings - 1) : 0;
    }

    //- Axial distance of neighbouring layers [m] (0 for one layer)
    double layerSpacing() const
    {
        return layers > 1 ? (zLast - zFirst)/(layers - 1) : 0;
    }
};


//- Smallest centre distance of a fitting packing, over d
constexpr double packingClearance = 1.02;


//- Take p as the best of the packings tried for the target count when
//  its count is nearer (deviations below 1 % count as 1 %), or as near
//  with its closest centres further apart
void keepIfBetter
(
    const ringPacking& p,
    double target,
    ringPacking& best,
    double& bestDeviation
);

//- Smallest centre distance of an annulus packing of equal counts per
//  ring (depth 0: one layer, 2D; depth > 0: layers over a periodic slab)
double closestCentres(const ringPacking& p, double depth);

//- The packing of spheres of diameter d at volume fraction phi in the
//  gap Ri < r < Ro (depth 0: annulus2D; depth > 0: a slab that deep,
//  periodic along the axis).  Check p.closest >= 1.02 d for a fit.  With
//  sectors > 1 the count per ring is a multiple of it, so that a sector
//  of 360/sectors degrees holds perRing/sectors of every ring and the
//  packing repeats round the axis.
ringPacking packAnnulusRings
(
    double Ri,
    double Ro,
    double d,
    double phi,
    double depth,
    int sectors = 1
);

//- Spheres on a ring of radius r with the spacing s in a sector of
//  'angle' [rad] (2 pi: the whole ring), as annulusLattice places them
int spheresOnRing(double r, double s, double angle);

//- The packing of the disc r < Ro from zBottom + d/2 to zTop (the
//  highest centre), of volume fraction phi of the disc from zBottom to
//  zBottom + H, in a sector of 'angle' [rad]
ringPacking packDiscRings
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

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
