/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::wall

Description
    Abstract base of the analytic walls (plane, cylinder), selected by the
    keyword 'type' of a wall's dictionary, with an optional prescribed
    motion (wallMotion):
    \verbatim
        walls
        {
            bob
            {
                type        cylinder;
                centre      (0 0 0);
                axis        (0 0 1);
                radius      0.01333;
                fluidSide   outside;     // the liquid is outside the bob
                motion      { origin (0 0 0); axis (0 0 1); omega constant 10; }
            }
            cup { type cylinder; centre (0 0 0); axis (0 0 1); radius 0.01446; fluidSide inside; }
        }
    \endverbatim

    Geometry is described in the wall's reference frame (t = 0); the
    current frame is the reference frame moved by the motion's pose.  A
    wall gives
      - the signed distance of a point, positive on the fluid side, used to
        detect particles that crossed it;
      - layers of dummy particles behind it on a lattice of spacing dx
        (the SPH wall boundary);
      - a surface for VTK output.

SourceFiles
    wall.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_wall_H
#define slurry_wall_H

#include "wallMotion.H"
#include "domainBox.H"
#include "runTimeSelectionTables.H"

#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                            Class wall Declaration
\*---------------------------------------------------------------------------*/

class wall
{
public:

    //- How the dummy layers continue the fluid's packing behind a wall:
    //  the first layer lies 'firstDepth' behind the wall, the next ones
    //  'spacing' apart; 'offset' places the lattice along the tangential
    //  axes (fraction of dx); 'stagger' shifts alternate layers by dx/2
    //  (hexagonal packing); 'sectors' > 1 asks a curved wall for the
    //  dummies of one sector 0 <= theta < 2 pi/sectors only, each ring
    //  holding a whole number of spacings in it (rotational periodicity;
    //  set by the model, not stored)
    struct dummyLayout
    {
        scalar spacing;
        scalar firstDepth;
        vec3 offset;
        bool stagger;
        label sectors = 1;
    };


protected:

    // Protected data

        word name_;
        wallMotion motion_;
        domainBox domain_;


    // Protected member functions

        //- A unit coordinate axis (0, 1, 2) equal to +-v, or -1
        static int coordinateAxis(const vec3& v);


public:

    //- Runtime type information
    TypeName("wall");


    declareRunTimeSelectionTable
    (
        autoPtr,
        wall,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const domainBox& domain
        ),
        (name, dict, domain)
    );


    // Constructors

        wall(const word& name, const dictionary& dict, const domainBox& domain);

        static autoPtr<wall> New
        (
            const word& name,
            const dictionary& dict,
            const domainBox& domain
        );

        virtual ~wall() = default;


    // Member functions

        const word& name() const { return name_; }
        const wallMotion& motion() const { return motion_; }

        //- Signed distance in the reference frame, > 0 on the fluid side
        virtual scalar signedDistance0(const vec3& x0) const = 0;

        //- Signed distance of x at the given pose
        scalar signedDistance(const vec3& x, const wallMotion::pose& p) const
        {
            return signedDistance0
            (
                p.rotation.transpose()*(x - p.origin) + motion_.origin()
            );
        }

        //- Default layout: close-packed layers dx sqrt(3)/2 apart,
        //  staggered
        static dummyLayout closePacked(const scalar dx)
        {
            const scalar s = 0.8660254037844386*dx;
            return {s, 0.5*s, vec3::Constant(0.5), true};
        }

        //- The layout that continues the packing of the fluid particles x
        //  (reference positions) behind this wall; the default ignores
        //  them and returns closePacked
        virtual dummyLayout fitLayout
        (
            const vec3* x,
            const std::size_t n,
            const scalar dx
        ) const
        {
            return closePacked(dx);
        }

        //- Reference positions and volumes of the layers of dummy
        //  particles behind the wall covering 'depth'
        virtual void dummyParticles
        (
            const scalar dx,
            const scalar depth,
            const dummyLayout& layout,
            std::vector<vec3>& x0,
            std::vector<scalar>& volume
        ) const = 0;

        //- Surface in the reference frame: points and polygons
        virtual void surface
        (
            std::vector<vec3>& points,
            std::vector<std::vector<label>>& faces
        ) const = 0;

        //- Point about which the torque on the wall is reported
        virtual vec3 torqueCentre() const { return motion_.origin(); }

        virtual void writeInfo(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
