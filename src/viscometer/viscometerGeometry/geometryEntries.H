/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscometer

Description
    The entries viscometerGeometry writes into constant/viscometerGeometry:
    a vector, a cylinder wall (sphWalls, demWalls) and an annulus fill
    region (fill, fillSolids) of fillParticles, as a lattice of rings or
    at random.

SourceFiles
    geometryEntries.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_geometryEntries_H
#define slurry_viscometer_geometryEntries_H

#include "Ostream.H"
#include "word.H"

namespace Foam
{
namespace slurry
{
namespace viscometer
{

//- (x y z)
void writeVector(Ostream& os, scalar x, scalar y, scalar z);

//- A cylinder about the z axis, closed between a0 and a1 when a1 > a0,
//  with a material (DEM) and turned by a drive when they are not empty
void writeCylinder
(
    Ostream& os,
    const word& name,
    scalar radius,
    const word& fluidSide,
    const word& drive,
    const word& material,
    scalar a0 = 0,
    scalar a1 = 0
);


//- An annulus region of fillParticles about the z axis
struct annulusFill
{
    scalar innerRadius = 0;
    scalar outerRadius = 0;

    // Lattice (count == 0): the spacing, and the rings, per-ring count
    // and layers when they are > 0
    scalar spacing = 0;
    label rings = 0;
    label perRing = 0;
    label layers = 0;

    // At random (count > 0): the radii and heights bound the centres
    label count = 0;
    scalar minDistance = 0;
    label seed = 1;

    //- Sector angle [deg]; 0: the whole ring
    scalar angle = 0;

    //- 3D: the heights
    bool hasZ = false;
    scalar zMin = 0;
    scalar zMax = 0;
};

//- The region's sub-dictionary, at the indentation of a fill region
void writeAnnulusFill(Ostream& os, const word& name, const annulusFill& f);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
