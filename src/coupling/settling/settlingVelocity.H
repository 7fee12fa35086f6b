/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::settling

Description
    Settling velocities from the drag laws, for validation and set-up
    (not for hot loops): the terminal velocity of a single sphere in a
    Newtonian or non-Newtonian liquid, the steady settling velocity of a
    homogeneous suspension, and the Richardson-Zaki correlations.

    Terminal velocity of a single sphere (eps = 1).  The speed u >= 0 with
    \f[
        \beta(d, 1, \rho_f, \mu, u)\, u = V_p |\rho_p - \rho_f| g,
        \qquad V_p = \pi d^3/6
    \f]
    (the particle moves along g if rhoP > rhoF, against it otherwise; the
    drag balances gravity plus the hydrostatic buoyancy -V_p grad(p) =
    -rhoF V_p g).  Non-Newtonian liquid: the viscosity is the apparent
    viscosity at the characteristic shear rate of the sphere,
    \f[
        \dot\gamma_{char} = u/d, \qquad
        \mu_{app} = \mu(\dot\gamma_{char})
                  = K (u/d)^{n-1} \text{ (power law)}
    \f]
    our convention for the validation (published definitions differ by
    factors of order 1, e.g. 2u/d; compare with care), so that for the
    power law Re = rhoF u d/mu_app = rhoF u^(2-n) d^n / K.  The drag
    model's Newtonian correlation is evaluated with mu_app.

    Root finding: the drag is increasing in u for every law here (also with
    a power-law mu_app, n > 0), so the root is bracketed by factors of 10
    from a guess in ln(u), then Brent's method in ln(u) to a relative
    accuracy of about 1e-13 (bracketedRoot.H).

    Homogeneous suspension (hindered settling) at solids fraction phi,
    eps = 1 - phi, steady, no net volume flux (closed bottom: batch
    settling): with v_p the particle and u_f the fluid velocity,
    phi v_p + eps u_f = 0, so the superficial slip eps (u_f - v_p) = -v_p:
    the particle velocity in the vessel frame u_s, the velocity
    Richardson & Zaki measured, IS the superficial slip.  The interstitial
    slip passed to the drag law is u_r = u_s/eps.  Force balance per
    particle, buoyancy convention:
      - mixture (default; validation.md 5): the particle feels -V_p grad(p)
        and grad(p) carries the mixture weight, so
        beta(d, eps, rhoF, mu, u_r) u_r = eps V_p (rhoP - rhoF) g;
      - hydrostatic: only Archimedes' buoyancy,
        beta u_r = V_p (rhoP - rhoF) g (codes that put -rhoF V_p g on the
        particle; with Di Felice's law this is NOT consistent with
        Richardson-Zaki: u_s/u_t is 40-90 % too high at phi = 0.3-0.5).
    Richardson & Zaki: u_s = u_t eps^n with n from the terminal Re_t,
    d/D -> 0 (no wall correction):
        n = 4.65 (Re_t < 0.2), 4.35 Re_t^-0.03 (0.2 <= Re_t < 1),
            4.45 Re_t^-0.1 (1 <= Re_t < 500), 2.39 (Re_t >= 500);
    Garside & Al-Dibouni (1977): (5.1 - n)/(n - 2.7) = 0.1 Re_t^0.9.

    References:
    \verbatim
        Richardson, J. F., & Zaki, W. N. (1954). Sedimentation and
        fluidisation: Part I. Trans. Inst. Chem. Eng. 32, 35-53.
        Garside, J., & Al-Dibouni, M. R. (1977). Velocity-voidage
        relationships for fluidization and sedimentation in solid-liquid
        systems. Ind. Eng. Chem. Process Des. Dev. 16(2), 206-214.
        Di Felice, R. (1994). Int. J. Multiphase Flow 20(1), 153-159.
    \endverbatim

SourceFiles
    settlingVelocity.C
    bracketedRoot.H

\*---------------------------------------------------------------------------*/

#ifndef slurry_settlingVelocity_H
#define slurry_settlingVelocity_H

#include "dragModel.H"
#include "rheologyModel.H"

namespace Foam
{
namespace slurry
{
namespace settling
{

// * * * * * * * * * * * * * * * * Data Types  * * * * * * * * * * * * * * * //

//- How the particle is buoyed in a suspension (see Description)
enum class buoyancyConvention
{
    mixture,        //!< -V_p grad(p), grad(p) = rho_mix g: drag = eps W
    hydrostatic     //!< Archimedes only: drag = W
};


//- A single sphere's terminal velocity
struct terminalResult
{
    //- Settling speed [m/s], >= 0 (along g if rhoP > rhoF)
    double u = 0;

    //- Reynolds number rhoF d u/mu [-]
    double Re = 0;

    //- Viscosity used [Pa s]: mu, or the apparent one at gammaDot
    double mu = 0;

    //- Characteristic shear rate u/d [1/s] the viscosity was taken at
    double gammaDot = 0;

    //- Drag coefficient F/(1/2 rhoF (pi d^2/4) u^2) at the solution [-]
    double Cd = 0;

    //- Number of drag evaluations
    int evaluations = 0;
};


//- Steady settling of a homogeneous suspension
struct hinderedResult
{
    //- Solids and fluid fraction [-]
    double phi = 0;
    double eps = 1;

    //- Particle velocity in the vessel frame = superficial slip [m/s]
    double u = 0;

    //- Interstitial slip u/eps [m/s] (the u_r of the drag law)
    double ur = 0;

    //- Reynolds number eps rhoF d u_r/mu = rhoF d u/mu [-]
    double Re = 0;

    //- Single-particle terminal velocity, same drag law [m/s], and its Re
    double uT = 0;
    double ReT = 0;

    //- u/uT [-]
    double ratio = 0;

    //- Number of drag evaluations (this solve only)
    int evaluations = 0;
};


// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- The characteristic shear rate of a sphere of diameter d settling at
//  speed u: gammaDot_char = u/d [1/s] (our validation convention)
inline double characteristicShearRate(const double u, const double d)
{
    return u/d;
}


//- Richardson-Zaki velocity u_t eps^n, eps = 1 - phi
inline double richardsonZakiVelocity
(
    const double uT,
    const double phi,
    const double n
)
{
    return uT*std::pow(1 - phi, n);
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- Stokes terminal velocity (rhoP - rhoF) g d^2/(18 mu) [m/s] (signed)
double stokesTerminalVelocity
(
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g
);

//- Archimedes number rhoF |rhoP - rhoF| g d^3/mu^2 [-]
double archimedesNumber
(
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g
);

//- Terminal Reynolds number of the Dallavalle drag in closed form:
//  0.63 Re + 4.8 sqrt(Re) = sqrt(4 Ar/3)
double dallavalleTerminalReynolds(const double Ar);

//- Terminal speed of the Dallavalle drag in closed form [m/s]
double dallavalleTerminalVelocity
(
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g
);

//- Terminal velocity in a Newtonian liquid of viscosity mu
terminalResult terminalVelocity
(
    const dragModel& drag,
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g
);

//- Terminal velocity in a power-law liquid, mu_app = K (u/d)^(n-1)
//  (unregularised)
terminalResult terminalVelocityPowerLaw
(
    const dragModel& drag,
    const double d,
    const double rhoP,
    const double rhoF,
    const double K,
    const double n,
    const double g
);

//- Terminal velocity in a liquid of any rheology model, mu_app =
//  rheology.viscosity(u/d) (with the model's regularisation)
terminalResult terminalVelocity
(
    const dragModel& drag,
    const double d,
    const double rhoP,
    const double rhoF,
    const rheologyModel& rheology,
    const double g
);

//- Richardson-Zaki exponent n(Re_t), d/D -> 0
double richardsonZakiExponent(const double ReT);

//- Garside & Al-Dibouni exponent n(Re_t)
double garsideAlDibouniExponent(const double ReT);

//- Steady settling velocity of a homogeneous suspension of spheres at
//  solids fraction phi in [0, 1) in a Newtonian liquid
hinderedResult hinderedSettlingVelocity
(
    const dragModel& drag,
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g,
    const double phi,
    const buoyancyConvention buoyancy = buoyancyConvention::mixture
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace settling
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
