/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::shearRateEstimate

Description
    Shear rate \f$ \dot\gamma = \sqrt{2 D:D} \f$ of every fluid particle
    from the velocity gradient that 'shearRateCorrection' chooses (see
    sph.H): the SPH gradient
    \f$ \nabla v_a = \sum_b V_b (v_b - v_a)\otimes\nabla_a W_{ab} \f$, the
    dummies carrying the no-slip velocity of 'wallVelocity'; times the
    inverse of \f$ \sum_b V_b (x_b - x_a)\otimes\nabla_a W_{ab} \f$
    (kernelGradient, Bonet & Lok 1999); or the linear part of a
    least-squares polynomial fit (quadraticFit, cubicFit; velocityFit),
    which also gives the shear rate midway to each wall and its
    viscosity, the dummies' in the viscous term.  Then the viscosity of
    every particle from the rheology model.

SourceFiles
    shearRateEstimateI.H
    shearRateEstimate.C
    shearRateEstimateTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_shearRateEstimate_H
#define slurry_shearRateEstimate_H

#include "sphSettings.H"
#include "sphPairFields.H"
#include "dummyWalls.H"
#include "velocityFit.H"
#include "rheologyModel.H"

#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                      Class shearRateEstimate Declaration
\*---------------------------------------------------------------------------*/

class shearRateEstimate
{
    // Private data

        const sphSettings& settings_;

        //- quadraticFit, cubicFit: the fit's shear rate midway to each
        //  wall and its viscosity, the dummies' in the viscous term
        //  [w*nF + a] (empty otherwise)
        std::vector<scalar> wallShearRate_;
        std::vector<scalar> wallViscosity_;


    // Private member functions

        //- The velocity of dummy w in the SPH gradient of particle a (the
        //  no-slip velocity of 'wallVelocity')
        inline vec3 dummyVelocity
        (
            const std::size_t a,
            const std::size_t w,
            const sphPairFields& fluid,
            const dummyFields& dummies
        ) const;

        //- Add the fit's sample of neighbour b at separation d, distance r
        template<class Kernel>
        void addFitSample
        (
            const Kernel& K,
            const std::size_t a,
            const std::size_t b,
            const vec3& d,
            const double r,
            const sphPairFields& fluid,
            const dummyFields& dummies,
            velocityFit& fit
        ) const;

        //- The SPH sums of particle a (G, and M for kernelGradient) and
        //  the samples of the fit
        template<class Kernel>
        void gradientSums
        (
            const Kernel& K,
            const std::size_t a,
            const verletList& list,
            const minimumImage& separation,
            const sphPairFields& fluid,
            const dummyFields& dummies,
            Eigen::Matrix3d& G,
            Eigen::Matrix3d& M,
            velocityFit& fit
        ) const;

        //- The shear rate of particle a from its sums (and, with a fit,
        //  the fit's rates midway to the walls)
        scalar particleShearRate
        (
            const std::size_t a,
            const std::size_t nF,
            const label nWalls,
            Eigen::Matrix3d& G,
            const Eigen::Matrix3d& M,
            const velocityFit& fit
        );


public:

    // Constructors

        explicit shearRateEstimate(const sphSettings& settings);


    // Member functions

        //- Shear rate and viscosity of the fluid particles
        template<class Kernel>
        void correct
        (
            const Kernel& K,
            const verletList& list,
            const minimumImage& separation,
            const sphPairFields& fluid,
            const dummyFields& dummies,
            const label nWalls,
            const rheologyModel& rheology,
            scalar* gammaDot,
            scalar* mu
        );

        //- The fits' wall viscosities as the mixture's (mixtureViscosity):
        //  r_a mu(X_a gammaDot) with the coupling's relative viscosity r
        //  and shear-rate factor X of particle a; nothing without a fit
        void mixWallViscosity
        (
            const rheologyModel& carrier,
            const double* r,
            const double* X,
            const std::size_t nF
        );

        //- The viscosity of the fit's wall shear rate [w*nF + a], or null
        //  (no fit)
        const scalar* wallViscosity
        (
            const label nWalls,
            const std::size_t nF
        ) const
        {
            return
                wallViscosity_.size() == std::size_t(nWalls)*nF
              ? wallViscosity_.data()
              : nullptr;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#include "shearRateEstimateI.H"

#ifdef NoRepository
    #include "shearRateEstimateTemplates.C"
#endif

#endif

// ************************************************************************* //
