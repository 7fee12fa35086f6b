/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::walls::cylinder

Description
    An infinite circular cylinder (a viscometer bob or cup, a pipe) of
    'radius' about the line through 'centre' along 'axis'; 'fluidSide'
    says whether the fluid is inside or outside it.

    Dummy particles (SPH) form rings of spacing dx behind the surface:
    radius R - (k + 1/2) dx (fluid outside) or R + (k + 1/2) dx (fluid
    inside), round(2 pi r/dx) particles per ring, one layer per dx along
    the axis over the domain box in 3D.  The axis must be z in 2D and a
    coordinate axis in 3D.

Usage
    \verbatim
        bob
        {
            type        cylinder;
            centre      (0 0 0);
            axis        (0 0 1);
            radius      0.01333;
            fluidSide   outside;        // inside | outside
            motion      { origin (0 0 0); axis (0 0 1); omega constant 10; }
        }
    \endverbatim

SourceFiles
    cylinderWall.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_cylinderWall_H
#define slurry_cylinderWall_H

#include "wall.H"

namespace Foam
{
namespace slurry
{
namespace walls
{

class cylinder
:
    public wall
{
    vec3 centre_;
    vec3 axis_;
    scalar radius_;
    bool fluidInside_;

    //- Distance from the axis
    scalar radial(const vec3& x) const
    {
        const vec3 d = x - centre_;
        return (d - d.dot(axis_)*axis_).norm();
    }

public:

    TypeName("cylinder");

    cylinder(const word& name, const dictionary& dict, const domainBox& domain);

    scalar radius() const { return radius_; }
    bool fluidInside() const { return fluidInside_; }

    scalar signedDistance0(const vec3& x0) const override
    {
        const scalar r = radial(x0);
        return fluidInside_ ? radius_ - r : r - radius_;
    }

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

    vec3 torqueCentre() const override { return centre_; }

    void writeInfo(Ostream& os) const override;
};

} // End namespace walls
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
