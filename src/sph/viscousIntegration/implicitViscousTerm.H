/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::implicitViscousTerm

Description
    The viscous sum of the SPH liquid (viscousTerm morris or
    monaghanCleary, sph.H) frozen at one state: its pair coefficients at
    fixed positions, densities and viscosities, so that the viscous
    acceleration of any velocity field v is linear,
    \f[
        a_a(v) = \sum_b s_{ab} P_{ab}(v_a - v_b)
               + \sum_w s_{aw} P_{aw}(\beta_{aw} v_a + g_{aw})
    \f]
    with b the fluid neighbours (their sector images turned), w the
    dummies, P the identity (morris) or the projection on r_ab
    (monaghanCleary: \f$ P = r r^T \f$), beta and g the dummies' no-slip
    velocity of 'wallVelocity' (morris: \f$ g = (1-\beta) v_{w,a} - v_w
    \f$; adami: beta 1, \f$ g = -v_{ghost} \f$, held at the evaluation's
    fluid velocities).

    As a linearOperator it is the backward-Euler system times the masses,
    \f$ A x = m_a [x_a - \Delta t\, a_a(x)]_{g=0} \f$, symmetric (the
    pair terms satisfy m_a s_ab = m_b s_ba, a rotation's inverse is its
    transpose) and positive definite (s < 0: the diagonal dominates).  It
    is solved for the step's viscous increment
    \f$ \delta = v^{n+1} - v^* \f$, \f$ A\delta = \Delta t\, m_a a_a(v^*)
    \f$, so that a solver's relative tolerance measures the error against
    the viscous impulse of the step (not against the velocity, which in a
    steady shear flow is many times larger).

    Rows hold the same pairs, in the same order, as the explicit sums
    (the Verlet list within the support 2h).

SourceFiles
    implicitViscousTermTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_implicitViscousTerm_H
#define slurry_implicitViscousTerm_H

#include "linearOperator.H"
#include "sphForceFields.H"
#include "sphPairFields.H"
#include "sphSectorImages.H"
#include "dummyWalls.H"
#include "wallLoad.H"
#include "verletList.H"
#include "minimumImage.H"

#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                   Struct implicitViscousPairs Declaration
\*---------------------------------------------------------------------------*/

//- The pair coefficients of the rows, kept by the caller from step to step
//  (their memory is reused, not allocated and faulted in at every step)
struct implicitViscousPairs
{
    //- Of each fluid row, at the row's offset in the Verlet list: the
    //  counts of fluid and of dummy pairs, neighbour, coefficient s,
    //  separation r_ab
    std::vector<std::uint32_t> nFluidPairs, nWallPairs;
    std::vector<std::uint32_t> b;
    std::vector<double> s;
    std::vector<vec3> r;

    //- Of the dummy pairs (after the row's fluid pairs): beta and g
    std::vector<double> beta;
    std::vector<vec3> g;

    //- The velocities with their images (scratch of apply)
    std::vector<vec3> xAll;
};


/*---------------------------------------------------------------------------*\
                    Class implicitViscousTerm Declaration
\*---------------------------------------------------------------------------*/

template<class Kernel, class Viscous>
class implicitViscousTerm
:
    public linearOperator
{
    // Private data

        const verletList& list_;
        const sphPairFields& fluid_;
        const dummyFields& dummies_;
        const sphSectorImages& images_;

        //- Time step of the backward-Euler system
        double dt_;

        //- The coefficients (the caller's storage)
        implicitViscousPairs& p_;


    // Private member functions

        //- P_ab x of one pair
        static inline vec3 project(const vec3& r, const vec3& x)
        {
            return Viscous::projected ? vec3(r.dot(x)*r) : x;
        }

        //- The viscous acceleration of every fluid particle for the
        //  velocities v (with images), with or without the dummies'
        //  constant parts g
        void accelerations
        (
            const vec3* vAll,
            const bool withConstants,
            vec3* acc
        ) const;


public:

    // Constructors

        //- The coefficients of the state of the force pass (the fields'
        //  viscosities mu and muWall, m/rho, the constants' xi, eta^2,
        //  wall velocity and support)
        implicitViscousTerm
        (
            const Kernel& K,
            const verletList& list,
            const minimumImage& separation,
            const sphPairFields& fluid,
            const dummyFields& dummies,
            const sphSectorImages& images,
            const forceFields& fields,
            const forceConstants& c,
            const double dt,
            implicitViscousPairs& storage
        );


    // Member functions

        //- 3 unknowns per fluid particle
        std::size_t size() const override { return 3*fluid_.nFluid; }

        //- y = A x (x, y: nFluid vec3 as 3 nFluid doubles)
        void apply(const double* x, double* y) const override;

        void diagonal(double* d) const override;

        //- The right-hand side of the increment's system for the
        //  velocities vStar after the kicks: dt m_a a_a(vStar)
        void rightHandSide(const vec3* vStar, vec3* b) const;

        //- The viscous acceleration of every fluid particle at v
        void acceleration(const vec3* v, vec3* acc) const;

        //- The viscous loads of the fluid at v on each wall (added to
        //  loads: force -m_a a_aw on the wall of dummy w, its torque
        //  about the wall's centre, the suspension's share)
        void addWallLoads
        (
            const vec3* v,
            const forceFields& fields,
            std::vector<wallLoad>& loads
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#ifdef NoRepository
    #include "implicitViscousTermTemplates.C"
#endif

#endif

// ************************************************************************* //
