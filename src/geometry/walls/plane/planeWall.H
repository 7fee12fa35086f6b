/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::walls::plane

Description
    A plane wall through 'point' whose 'normal' points into the fluid.
    Dummy particles (SPH) need the normal along a coordinate axis: they
    form a lattice over the domain box in the other directions, aligned
    with a fill that starts half a spacing inside the box.

Usage
    \verbatim
        floor { type plane; point (0 0 0); normal (0 1 0); motion {...} }
    \endverbatim

SourceFiles
    planeWall.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_planeWall_H
#define slurry_planeWall_H

#include "wall.H"

namespace Foam
{
namespace slurry
{
namespace walls
{

class plane
:
    public wall
{
    vec3 point_;
    vec3 normal_;

public:

    TypeName("plane");

    plane(const word& name, const dictionary& dict, const domainBox& domain);

    scalar signedDistance0(const vec3& x0) const override
    {
        return (x0 - point_).dot(normal_);
    }

    void dummyParticles
    (
        const scalar dx,
        const label nLayers,
        std::vector<vec3>& x0,
        std::vector<scalar>& volume
    ) const override;

    void surface
    (
        std::vector<vec3>& points,
        std::vector<std::vector<label>>& faces
    ) const override;

    vec3 torqueCentre() const override
    {
        return motion_.moving() ? motion_.origin() : point_;
    }

    void writeInfo(Ostream& os) const override;
};

} // End namespace walls
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
