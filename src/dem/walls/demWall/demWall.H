/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::demWall

Description
    A wall of the DEM model (the 'walls' dictionary of constant/
    demProperties): a plane or a cylinder of the geometry library (see
    wall, plane, cylinder) or a triangulated surface read from an STL or
    OBJ file through OpenFOAM's triSurface, made of a DEM material and
    moved by a prescribed motion (wallMotion: rotation and translation with
    Function1 speeds).

    Geometry is held in the wall's reference frame (t = 0); a particle at x
    is seen at \f$ x_0 = R^T (x - o) + o_0 \f$ for the pose (R, o) at time
    t, and a contact found there is mapped back.  The contact geometry:
      - plane: signed distance \f$ d = (x_0 - p)\cdot n \f$ of the centre,
        normal n (towards the particles), closest point \f$ x_0 - d n \f$;
      - cylinder of radius \f$ R_c \f$: \f$ d = R_c - r \f$ for particles
        inside (a drum, a cup), \f$ d = r - R_c \f$ outside (a bob), r the
        distance from the axis, normal along the radius towards the
        particles; with an 'extent' (a0 a1) closed by flat ends there
        (axial coordinates from the centre): particles outside (a bob
        with its end face) touch the nearest of side, end faces and rim
        edges (features 0, 1-2, 3-4), particles inside (a cup with its
        bottom) every face within reach, the side and the ends (a sphere
        in the corner touches both);
      - triSurface: the contacts of triMesh (faces, edges and vertices,
        each touched feature once, two-sided).
    A particle of radius R touches when d < R; the overlap is R - d.  The
    plane and the cylinder are those of the geometry library (planeWall,
    cylinderWall: their signed distances and sphere contacts).  The
    effective radius of a wall contact is the particle's (the wall is flat
    on the particle's scale, as in LIGGGHTS' primitive and mesh walls).

Usage
    \verbatim
        walls
        {
            floor   { type plane; point (0 0 0); normal (0 0 1); material steel; }
            drum
            {
                type         cylinder;
                centre       (0 0 0);
                axis         (0 0 1);
                radius       0.05;
                particleSide inside;        // inside | outside
                extent       (0 0.1);       // optional: closed ends [m]
                material     steel;
                motion { origin (0 0 0); axis (0 0 1); omega constant 3; }
            }
            hopper
            {
                type        triSurface;
                file        "hopper.stl";   // in constant/triSurface
                scale       0.001;          // optional, default 1
                material    steel;
            }
        }
    \endverbatim

    \table
        Property     | Description                              | Required
        type         | plane, cylinder or triSurface            | yes
        material     | a material of 'materials'                | yes
        motion       | prescribed motion (wallMotion)           | no
        point normal | plane: a point and the normal            | plane
        centre axis radius | cylinder                           | cylinder
        particleSide | cylinder: inside or outside (or fluidSide) | cylinder
        extent       | cylinder: closed from a0 to a1 along the axis [m] | no
        file         | triSurface: STL/OBJ file, relative to constant/triSurface | triSurface
        scale        | triSurface: factor on the points         | no (1)
    \endtable

    The torque on a wall is reported about its motion origin (moved with
    the wall); for a fixed plane about its point, for a fixed cylinder
    about its centre, for a fixed triSurface about the centre of its
    bounding box.

SourceFiles
    demWall.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_demWall_H
#define slurry_granular_demWall_H

#include "planeWall.H"
#include "cylinderWall.H"
#include "demTriMesh.H"
#include "materialTable.H"

#include <memory>

namespace Foam
{
class Time;

namespace slurry
{
namespace granular
{

/*---------------------------------------------------------------------------*\
                           Class demWall Declaration
\*---------------------------------------------------------------------------*/

class demWall
{
public:

    enum class shapeType { plane, cylinder, triSurface };


private:

    // Private data

        word name_;
        shapeType shape_;
        label material_;

        //- The analytic wall of the geometry library (plane, cylinder),
        //  and the one of its two kinds it is (the other null)
        autoPtr<slurry::wall> analytic_;
        const planeWall* plane_;
        const cylinderWall* cylinder_;

        //- The motion of a triSurface wall
        std::unique_ptr<wallMotion> surfaceMotion_;

        // triSurface
        fileName file_;
        double scale_;
        std::unique_ptr<triMesh> mesh_;

        //- The motion's rotation leaves the geometry unchanged
        bool rotationInvariant_;

        vec3 torqueCentre0_;


    // Private member functions

        //- Read the triSurface wall's file and motion
        void readSurface(const dictionary& dict, const Time& runTime);

        //- The analytic wall of the geometry library, from the DEM entries
        void makeAnalytic(const dictionary& dict, const domainBox& domain);


public:

    // Constructors

        //- From the wall's dictionary; materials are looked up in table
        demWall
        (
            const word& name,
            const dictionary& dict,
            const domainBox& domain,
            const materialTable& table,
            const Time& runTime
        );


    // Access

        const word& name() const { return name_; }
        shapeType shape() const { return shape_; }
        bool isSurface() const { return shape_ == shapeType::triSurface; }
        label material() const { return material_; }
        const wallMotion& motion() const;
        bool moving() const { return motion().moving(); }
        bool rotationInvariant() const { return rotationInvariant_; }
        const triMesh& mesh() const { return *mesh_; }
        triMesh& mesh() { return *mesh_; }
        const vec3& torqueCentre0() const { return torqueCentre0_; }


    // Geometry (reference frame)

        //- Signed distance of a centre from a plane or cylinder, positive
        //  on the particles' side
        double distance(const vec3& x0) const
        {
            return
                plane_
              ? plane_->signedDistance0(x0)
              : cylinder_->signedDistance0(x0);
        }

        //- The contacts of the sphere (x0, R) with a plane or cylinder
        //  written to c[0 ..), their number returned (at most 3): one for
        //  a plane or an infinite cylinder; a closed cylinder with the
        //  particles outside (a bob with its end face) gives the nearest
        //  of side (feature 0), end faces (1: a0, 2: a1) and rim edges (3,
        //  4); with the particles inside (a cup with its bottom) every
        //  face within reach, side and ends, each a contact (a sphere in
        //  the corner touches both)
        int contacts(const vec3& x0, const double R, surfaceContact* c) const
        {
            return
                plane_
              ? plane_->sphereContacts(x0, R, c)
              : cylinder_->sphereContacts(x0, R, c);
        }

        //- Largest displacement of the wall's geometry near the particles
        //  between the poses a and b (for the neighbour-list skin), with
        //  lever the largest distance of a particle from the motion origin
        double displacement
        (
            const wallMotion::pose& a,
            const wallMotion::pose& b,
            double lever
        ) const;


    // Output

        //- Surface in the reference frame
        void surface
        (
            std::vector<vec3>& points,
            std::vector<std::vector<label>>& faces
        ) const;

        void writeInfo(Ostream& os, const materialTable& table) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
