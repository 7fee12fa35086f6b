/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::viscousIntegration

Description
    How the SPH liquid integrates its viscous term in time
    ('viscousIntegration' in constant/sphProperties):
      - explicit (default): in the leapfrog with the pressure, the time
        step held below C_visc rho0 h^2/mu_max;
      - implicit: backward Euler for the viscous term alone, after the
        leapfrog's kicks of pressure, gravity and coupling, with the
        viscosity of the step's evaluation (lagged) or Picard-iterated:
        \f[
            v^{n+1} - \Delta t\, L_\mu(v^{n+1}) = v^* + \Delta t\, b_w
        \f]
        L_mu the viscous sum of the selected viscousTerm (linear in v at
        fixed mu, positions and densities), b_w the dummies' prescribed
        velocities.  Times the masses the system is symmetric positive
        definite (m_a c_ab = m_b c_ba, the diagonal dominant), so it is
        solved matrix-free by preconditioned conjugate gradients
        (conjugateGradientSolver); the viscous time-step limit is dropped.
        A steady state is that of the explicit scheme (L v + a_p = 0 at
        any step); transients are first order in the viscous part.

Usage
    constant/sphProperties:
    \verbatim
        viscousIntegration  implicit;   // optional: explicit | implicit
        implicitCoeffs                  // optional, implicit only
        {
            tolerance        1e-6;      // relative residual |r|/|b| of CG
            maxIterations    500;       // CG iterations per solve
            picardIterations 1;         // solves per step (1: lagged mu)
        }
    \endverbatim

SourceFiles
    viscousIntegration.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscousIntegration_H
#define slurry_viscousIntegration_H

#include "dictionary.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                     Class viscousIntegration Declaration
\*---------------------------------------------------------------------------*/

struct viscousIntegration
{
    // Public data

        //- Backward Euler for the viscous term (else explicit)
        bool implicit = false;

        //- Relative residual |M A v - M b|/|M b| of a solve
        scalar tolerance = 1e-6;

        //- Conjugate-gradient iterations allowed per solve
        label maxIterations = 500;

        //- Solves per step: 1 takes the viscosity of the step's
        //  evaluation; each further one the viscosity of the last solve's
        //  velocities
        label picardIterations = 1;


    // Member functions

        //- Read 'viscousIntegration' and 'implicitCoeffs' of d
        void read(const dictionary& d);

        //- The keyword of the integration
        const char* name() const { return implicit ? "implicit" : "explicit"; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
