/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::lubricationSystem

Description
    The lubrication forces of a step, integrated implicitly: the near-field
    resistance of every pair of spheres (and sphere and wall) within the
    outer cut-off (lubricationResistance.H) acts on the relative velocity
    of their surfaces,

        u_c = v_i - v_j + l_i n x w_i + l_j n x w_j      (n from j to i)
        f   = X n n.u_c + Y (I - n n) u_c                 (on j; -f on i)

    with the torques l_i n x f on i and l_j n x f on j (the levers l from
    the centres to the middle of the gap), so its dissipation u_c.f is
    never negative and the pair keeps its angular momentum.  Stacked over the translations and rotations
    U of all spheres, u_c = B U and the forces are -B^T C B U; backward
    Euler over the step,

        (M + dt B^T C B) dU = -dt B^T C (B U* - u_w)

    (M the masses and moments of inertia, U* the velocities after the
    step's contacts, gravity and drag, u_w the walls' surface velocities)
    is symmetric positive definite, solved matrix-free by conjugate
    gradients (conjugateGradientSolver) preconditioned with the inverses
    of the spheres' 6 x 6 blocks (translation and spin, which a film's
    shear couples: point Jacobi needed tens of iterations where the
    blocks need a few).  The
    resistance diverges as 1/h (squeeze), so an explicit force would need
    steps of m h/(6 pi mu a^2); implicitly any step is stable and the
    relative velocity of a close pair relaxes instead of reversing.

    Images of rotational periodicity: a pair whose second sphere is an
    image (turned by Q) sees Q v_j and Q w_j, and j gets the turned-back
    force Q^T f.  Pair forces are equal and opposite: the solids' momentum
    changes only by the walls' forces, which are kept for the wall loads.

    Free of OpenFOAM: plain arrays in, plain arrays out.

SourceFiles
    lubricationSystem.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_lubricationSystem_H
#define slurry_granular_lubricationSystem_H

#include "linearOperator.H"
#include "conjugateGradientSolver.H"
#include "lubricationResistance.H"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/Cholesky>
#include <cstdint>
#include <vector>

namespace Foam
{
namespace slurry
{
namespace granular
{

typedef Eigen::Vector3d lubVec;
typedef Eigen::Matrix3d lubMat;

//- A pair of spheres within the outer cut-off
struct lubricationPair
{
    std::uint32_t i;
    std::uint32_t j;

    //- Index of j's turn in the turns given to solve() (-1: j itself)
    int turn;

    //- Unit vector from (the image of) j to i
    lubVec n;

    //- Levers from the centres to the middle of the gap (their sum the
    //  distance of the centres: the angular momentum is kept)
    double ai;
    double aj;
    lubricationCoefficients c;
};


//- A sphere within the outer cut-off of a wall
struct lubricationWallLink
{
    std::uint32_t i;
    std::int32_t wall;

    //- Unit normal from the wall to the centre, the nearest point of the
    //  wall, and the wall's velocity there
    lubVec n;
    lubVec point;
    lubVec uWall;

    //- Lever: the distance of the centre from the wall
    double a;
    lubricationCoefficients c;
};


/*---------------------------------------------------------------------------*\
                      Class lubricationSystem Declaration
\*---------------------------------------------------------------------------*/

class lubricationSystem
:
    public linearOperator
{
    // Private data

        std::size_t n_;
        double dt_;
        const double* mass_;
        const double* inertia_;
        const std::vector<lubricationPair>* pairs_;
        const std::vector<lubricationWallLink>* walls_;
        const std::vector<lubMat>* turns_;

        //- The 6 x 6 blocks of every sphere (its translation and spin)
        //  and their Cholesky factors: the block-Jacobi preconditioner,
        //  exact for a sphere whose only film is a wall's
        std::vector<Eigen::Matrix<double, 6, 6>> block_;
        std::vector<Eigen::LLT<Eigen::Matrix<double, 6, 6>>> blockFactor_;

        //- The spheres with a film: their indices (global_), the local
        //  index of every sphere (-1: none), their films, masses and
        //  moments of inertia (kept between steps: no allocation)
        std::vector<std::uint32_t> global_;
        std::vector<std::int32_t> localOf_;
        std::vector<lubricationPair> localPairs_;
        std::vector<lubricationWallLink> localWalls_;
        std::vector<double> localMass_;
        std::vector<double> localInertia_;


    // Private member functions

        //- The surface velocity of a pair, from the stacked U
        lubVec pairVelocity(const lubricationPair& p, const double* U) const;

        //- The surface velocity of a sphere at a wall, less the wall's
        lubVec wallVelocity(const lubricationWallLink& w, const double* U) const;

        //- y += s B^T C (B x) (x, y stacked)
        void addResistance(const double* x, const double s, double* y) const;

        //- The factors of the diagonal blocks of M + dt B^T C B
        void factorBlocks();


public:

    //- The outcome of a step's solve
    struct result
    {
        conjugateGradientSolver::result solve;
        std::size_t pairs = 0;
        std::size_t wallLinks = 0;

        //- Largest |dU|/|U*| of a sphere's translation (a diagnostic)
        double largestChange = 0;
    };


    // Constructors

        lubricationSystem();


    // Member functions

        std::size_t size() const override { return 6*n_; }

        //- y = (M + dt B^T C B) x
        void apply(const double* x, double* y) const override;

        void diagonal(double* d) const override;

        //- Block Jacobi (the spheres' 6 x 6 blocks)
        bool preconditions() const override { return true; }
        void precondition(const double* r, double* z) const override;

        //- The step: v and w (n spheres, translations and rotations) are
        //  the velocities after the step's other forces on entry and
        //  after the lubrication on return; mass and inverse moment of
        //  inertia per sphere; turns of the images.  Only the spheres
        //  with a film enter the solve.
        result solve
        (
            const std::size_t n,
            const double dt,
            const double* mass,
            const double* inverseInertia,
            const std::vector<lubricationPair>& pairs,
            const std::vector<lubricationWallLink>& walls,
            const std::vector<lubMat>& turns,
            const conjugateGradientSolver& solver,
            lubVec* v,
            lubVec* w
        );

        //- The force on a wall's link (indexed as given to solve) from the
        //  velocities after solve()
        //  (the liquid's film drags the wall with the sphere)
        lubVec wallForce
        (
            const lubricationWallLink& l,
            const lubVec* v,
            const lubVec* w
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
