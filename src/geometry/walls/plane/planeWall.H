/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::walls::plane

Description
    A plane wall through 'point' whose 'normal' points into the fluid.
    Dummy particles (SPH) need the normal along a coordinate axis: they
    continue the lattice of the fluid particles nearest the wall (found at
    the first start: layer spacing twice the distance of that row from the
    wall, the same tangential offset for a square packing, alternating by
    dx/2 for a hexagonal one), over the domain box in the other
    directions.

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

    dummyLayout fitLayout
    (
        const vec3* x,
        const std::size_t n,
        const scalar dx
    ) const override;

    void dummyParticles
    (
        const scalar dx,
        const scalar depth,
        const dummyLayout& layout,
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
