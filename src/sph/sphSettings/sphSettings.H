/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sphSettings

Description
    The settings of the SPH liquid, read and checked once from
    constant/sphProperties (the keywords and their meaning are listed in
    sph.H): kernel and resolution, equation of state, the viscous term and
    its prefactor, the wall velocity, the shear-rate correction, time-step
    numbers, wall dummies and loads, body forces, the Verlet skin and the
    rotational periodicity.  Every choice is an enum, read here; the hot
    loops never compare words.

SourceFiles
    sphSettings.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphSettings_H
#define slurry_sphSettings_H

#include "particleModel.H"
#include "sphKernels.H"
#include "taitEquation.H"
#include "sectorPeriodicity.H"
#include "viscousIntegration.H"
#include "dictionary.H"

#include <memory>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                         Class sphSettings Declaration
\*---------------------------------------------------------------------------*/

class sphSettings
{
public:

    //- The viscous term of the momentum equation ('viscousTerm')
    enum class viscousForm { monaghanCleary, morris };

    //- The prefactor of the viscous sum ('viscousCalibration')
    enum class calibrationForm { continuum, squareLattice, none };

    //- The no-slip velocity of the dummies ('wallVelocity')
    enum class wallVelocityForm { morris, adami };

    //- Velocity gradient of the shear rate ('shearRateCorrection')
    enum class shearRateForm { none, kernelGradient, quadraticFit, cubicFit };


    // Public data

        kernels::kernelType kernel;
        int dim;

        //- Particle spacing dx and smoothing length h [m]
        scalar dx;
        scalar h;

        taitEquation eos;

        viscousForm viscous;

        //- Explicit or implicit (backward Euler) viscous term
        viscousIntegration integration;

        //- Prefactor of the viscous sum: xi of monaghanCleary, or the
        //  factor of morris (1 in the continuum limit)
        scalar xi;
        calibrationForm calibration;

        wallVelocityForm wallVelocity;

        //- Cap of Morris's extrapolation factor beta
        scalar betaMax;

        shearRateForm shearRate;

        //- Density diffusion coefficient delta
        scalar delta;
        scalar maxDensityVariation;

        //- Time-step numbers: CFL, viscous, force
        scalar cfl;
        scalar viscousNumber;
        scalar forceNumber;

        //- Depth of the dummies behind a wall [m]
        scalar wallDepth;

        //- Wall-load write interval [steps]
        label loadInterval;

        //- Monaghan wall repulsion: range over dx (0: none), D over c0^2
        scalar repulsionDistance;
        scalar repulsionStrength;

        //- Body force per unit mass of the liquid, added to gravity
        vec3 bodyForce;

        //- Fresh start in hydrostatic equilibrium below a surface point
        bool hydrostatic;
        vec3 surface;

        //- Skin of the Verlet list over h, as read
        scalar skinByH;

        //- The domain's (sphDemProperties) or, without one, this
        //  dictionary's (an SPH set alone); null: none
        std::shared_ptr<const sectorPeriodicity> sector;


    // Constructors

        //- Read and check the settings of d (constant/sphProperties)
        sphSettings(const dictionary& d, const solverContext& context);


    // Member functions

        bool morrisWallVelocity() const
        {
            return wallVelocity == wallVelocityForm::morris;
        }

        bool wallRepulsion() const { return repulsionDistance > 0; }

        //- The keyword of the viscous term, of the calibration
        const char* viscousName() const;
        const char* calibrationName() const;

        //- The shear-rate correction as writeInfo describes it
        const char* shearRateDescription() const;


private:

    // Private member functions

        void readPeriodicity(const dictionary& d, const solverContext& c);
        void readForces(const dictionary& d);
        void readResolution(const dictionary& d);
        void readEquationOfState(const dictionary& d);
        void readViscousTerm(const dictionary& d);
        void readShearRateCorrection(const dictionary& d);
        void readTimeStep(const dictionary& d);
        void readWallsAndSearch(const dictionary& d);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
