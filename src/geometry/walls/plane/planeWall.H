/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::planeWall

Description
    A plane wall through 'point' whose 'normal' points into the fluid.
    Dummy particles (SPH) need the normal along a coordinate axis: they
    continue the lattice of the fluid particles nearest the wall (found at
    the first start: layer spacing twice the distance of that row from the
    wall, the same tangential offset for a square packing, alternating by
    dx/2 for a hexagonal one), over the domain box in the other
    directions.  A sphere touches it (sphereContacts(), for the DEM walls)
    when its centre is closer than its radius on the normal's side.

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
#include "surfaceContact.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                         Class planeWall Declaration
\*---------------------------------------------------------------------------*/

class planeWall final
:
    public wall
{
    // Private data

        vec3 point_;
        vec3 normal_;


public:

    //- Runtime type information
    TypeName("plane");


    // Constructors

        planeWall
        (
            const word& name,
            const dictionary& dict,
            const domainBox& domain
        );


    // Access

        const vec3& point() const { return point_; }

        //- Unit normal, towards the fluid (the particles)
        const vec3& normal() const { return normal_; }


    // Member functions

        scalar signedDistance0(const vec3& x0) const override
        {
            return (x0 - point_).dot(normal_);
        }

        //- The contact of the sphere (x0, R) in the reference frame
        //  written to c[0], their number returned (0 or 1)
        int sphereContacts
        (
            const vec3& x0,
            const scalar R,
            surfaceContact* c
        ) const
        {
            const double d = (x0 - point_).dot(normal_);
            if (!(d < R))
            {
                return 0;
            }
            c[0].feature = 0;
            c[0].distance = d;
            c[0].normal = normal_;
            c[0].point = x0 - d*normal_;
            return 1;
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


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
