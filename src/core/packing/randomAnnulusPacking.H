/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry

Description
    A random packing of equal spheres in an annulus about the z axis: the
    centres at rMin <= r <= rMax, 0 <= theta < angle, zMin <= z <= zMax,
    at least minDistance apart, the sector rotationally periodic (its
    images turned by +-angle count as neighbours; the whole ring when
    angle is 2 pi) and z periodic or bounded.  zMin == zMax gives one
    plane (2D discs).

    The start packing of solids without the order of a lattice: a
    lattice's rings and layers slide over each other as rows in shear and
    lock when they come into line, so a lattice start adds a jam whose
    time is set by the lattice spacing rather than by the slurry.

    Method: the centres start uniformly at random (area-weighted in r),
    then sweeps push every pair closer than the push distance (minDistance
    times 1 + 1e-3) apart, each sphere by half the overlap along the line
    of centres (Jacobi: all displacements from the positions of the sweep
    before), and the centres are put back into the region (r and a
    bounded z clamped, theta and a periodic z wrapped), until no pair is
    closer than minDistance.  Random sequential addition alone jams at a
    volume fraction of 0.38 in 3D; the relaxation packed 0.41 (65 wt% of
    ore in water; 0.44 counting the clearance) in about 110 sweeps and
    jams at 0.60 (80 wt%), near random close packing (0.64); it gives up
    after maxSweeps, or as jammed when the
    sum of the overlaps has shrunk by less than stallReduction over the
    last stallSweeps sweeps.

    Deterministic: the same seed gives the same packing on any thread
    count (the random numbers are the raw bits of std::mt19937_64, whose
    sequence the C++ standard fixes; the sweeps are Jacobi).

    Neighbours are found on a grid of (r, theta, z) cells at least the
    push distance wide, periodic in theta and in a periodic z; this needs
    rMin at least minDistance (no cell at the axis) and, when z is
    periodic, zMax - zMin at least minDistance.

    Free of OpenFOAM.

SourceFiles
    randomAnnulusPacking.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_randomAnnulusPacking_H
#define slurry_randomAnnulusPacking_H

#include "particleField.H"

#include <cstdint>
#include <string>
#include <vector>

namespace Foam
{
namespace slurry
{

//- The region of the centres
struct annulusRegion
{
    double rMin = 0;
    double rMax = 0;

    //- Sector angle [rad]; 2 pi for the whole ring
    double angle = 0;

    double zMin = 0;
    double zMax = 0;

    bool periodicZ = false;

    //- What is wrong with the region for a packing of that distance, or
    //  an empty string
    std::string check(double minDistance) const;
};


//- The packing and how it was reached
struct randomPacking
{
    std::vector<vec3> centres;

    //- Smallest centre distance, periodic images included [m]
    double closest = 0;

    int sweeps = 0;

    //- No pair closer than minDistance
    bool converged = false;

    //- Given up as jammed before maxSweeps
    bool stalled = false;
};


//- Sweeps over which the overlaps must shrink by stallReduction
constexpr int stallSweeps = 500;
constexpr double stallReduction = 0.05;


//- count centres of the region at least minDistance apart (check()
//  must be empty)
randomPacking packAnnulusRandomly
(
    const annulusRegion& region,
    long count,
    double minDistance,
    std::uint64_t seed,
    int maxSweeps = 20000
);

//- Smallest distance of the centres in the region, periodic images
//  included, over pairs closer than cutoff (cutoff if none is)
double closestCentres
(
    const annulusRegion& region,
    const std::vector<vec3>& centres,
    double cutoff
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
