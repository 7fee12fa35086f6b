/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::cylinderWall

Description
    A circular cylinder (a viscometer bob or cup, a pipe) of 'radius' about
    the line through 'centre' along 'axis'; 'fluidSide' says whether the
    fluid is inside or outside it.  Infinite, or in 3D closed by flat ends
    at the axial coordinates of 'extent' (a0 a1), measured along the axis
    from 'centre': a bob of finite length with its end face (fluid
    outside), a cup with its bottom (fluid inside; an end beyond the
    domain leaves that side open, e.g. a free surface).  With an extent
    the signed distance is the exact one of the closed cylinder (to the
    side, the end faces or the rim edges).

    The contacts of a sphere with it (sphereContacts(), for the DEM
    walls; features 0 the side, 1 and 2 the end faces at a0 and a1, 3 and
    4 their rim edges): infinite, the side; closed with the particles
    outside (a bob with its end face), the nearest of side, end faces and
    rim edges; closed with the particles inside (a cup with its bottom),
    every face within reach (a sphere in the corner touches both).

    Dummy particles (SPH) form rings behind the surface, the layout's
    spacing apart: radius R - (firstDepth + k spacing) (fluid outside) or
    R + (firstDepth + k spacing) (fluid inside), round(2 pi r/dx) particles
    per ring, one layer per dx along the axis over the domain box in 3D.
    Closed ends continue the same rings towards the axis, in layers dx
    apart along it starting dx/2 behind the end face; of that lattice the
    points in the solid within 'depth' of the surface are kept (a rim
    edge gets a rounded band, no point twice).  The axis must be z in 2D
    and a coordinate axis in 3D.

Usage
    \verbatim
        bob
        {
            type        cylinder;
            centre      (0 0 0);
            axis        (0 0 1);
            radius      0.01333;
            fluidSide   outside;        // inside | outside
            extent      (0 1);          // optional (3D): closed from a0 to a1 [m]
            motion      { origin (0 0 0); axis (0 0 1); omega constant 10; }
        }
    \endverbatim

SourceFiles
    cylinderWall.C
    cylinderWallI.H

\*---------------------------------------------------------------------------*/

#ifndef slurry_cylinderWall_H
#define slurry_cylinderWall_H

#include "wall.H"
#include "surfaceContact.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class cylinderWall Declaration
\*---------------------------------------------------------------------------*/

class cylinderWall final
:
    public wall
{
    // Private data

        vec3 centre_;
        vec3 axis_;
        scalar radius_;
        bool fluidInside_;

        //- Closed by end faces at the axial coordinates a0_ < a1_
        bool closed_;
        scalar a0_, a1_;


    // Private member functions

        //- Distance from the axis
        scalar radial(const vec3& x) const
        {
            const vec3 d = x - centre_;
            return (d - d.dot(axis_)*axis_).norm();
        }

        //- Signed distance to the closed cylinder, < 0 inside it
        scalar closedDistance(const vec3& x) const;

        //- The dummies of the closed cylinder: the ring lattice in the
        //  solid within depth of the surface
        void closedDummies
        (
            const scalar dx,
            const scalar depth,
            const dummyLayout& layout,
            std::vector<vec3>& x0,
            std::vector<scalar>& volume
        ) const;

        //- Contact of the sphere (x0, R) with the side of the infinite
        //  cylinder: true if touching, with c filled
        inline bool sideContact
        (
            const vec3& x0,
            const scalar R,
            surfaceContact& c
        ) const;

        //- Contacts of the sphere (x0, R) inside the closed cylinder (at
        //  axial coordinate a, radius r along the unit u): side and ends
        //  within reach, their number
        inline int insideContacts
        (
            const vec3& x0,
            const scalar R,
            const scalar a,
            const scalar r,
            const vec3& u,
            surfaceContact* c
        ) const;

        //- Contact of the sphere (x0, R) outside the closed cylinder with
        //  the nearest of side, end faces and rim edges
        inline bool outsideContact
        (
            const vec3& x0,
            const scalar R,
            const scalar a,
            const scalar r,
            const vec3& u,
            surfaceContact& m
        ) const;


public:

    //- Runtime type information
    TypeName("cylinder");


    // Constructors

        cylinderWall
        (
            const word& name,
            const dictionary& dict,
            const domainBox& domain
        );


    // Access

        const vec3& centre() const { return centre_; }
        const vec3& axis() const { return axis_; }
        scalar radius() const { return radius_; }
        bool fluidInside() const { return fluidInside_; }
        bool closed() const { return closed_; }

        //- Axial coordinates of the end faces (closed())
        scalar a0() const { return a0_; }
        scalar a1() const { return a1_; }


    // Member functions

        scalar signedDistance0(const vec3& x0) const override
        {
            const scalar d =
                closed_ ? closedDistance(x0) : radial(x0) - radius_;
            return fluidInside_ ? -d : d;
        }

        //- The contacts of the sphere (x0, R) in the reference frame,
        //  written to c[0 ..), their number returned (at most 3)
        inline int sphereContacts
        (
            const vec3& x0,
            const scalar R,
            surfaceContact* c
        ) const;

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

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#include "cylinderWallI.H"

#endif

// ************************************************************************* //
