/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    What every drag law of the unresolved SPH-DEM coupling shares, free of
    OpenFOAM (usable in hot loops and testable on its own):

      - the conventions of the arguments (below);
      - sphere geometry (projected area, volume) and the particle Reynolds
        number on the superficial slip;
      - dragSweepInputs, the raw per-particle arrays of a batch evaluation;
      - sweepDrag, the OpenMP loop of every model's batch methods, with
        the model's formula inlined.

    Conventions (all drag laws, all call sites)
    -------------------------------------------
    Every law is written as F = beta u_r, the force on ONE particle
    [N], collinear with the slip, with the drag coefficient beta [kg/s]
    (beta >= 0, finite also at u_r = 0, for implicit integration):

      d      particle diameter [m], > 0
      eps    fluid fraction (porosity) at the particle [-], in (0, 1]
      rhoF   fluid density at the particle [kg/m^3], > 0
      mu     dynamic viscosity of the carrier at the particle [Pa s], > 0.
             For a non-Newtonian carrier pass the LOCAL APPARENT viscosity
             mu(gammaDot) of the rheology model at the fluid's own shear
             rate (SPH velocity gradient) interpolated to the particle; the
             laws are Newtonian correlations evaluated with that viscosity.
      u_r    INTERSTITIAL slip velocity u_f - u_p [m/s]: u_f the fluid
             (interstitial, i.e. SPH particle) velocity interpolated to the
             particle, u_p the particle velocity.  The superficial slip is
             U_s = eps u_r.
      Re     eps rhoF d |u_r| / mu, the particle Reynolds number on the
             superficial slip (Di Felice 1994; Beetstra et al. 2007; the
             Wen-Yu part of Gidaspow 1994).

    F is the drag alone: the pressure-gradient force -V_p grad(p) is a
    separate term (pressureGradientForce.H).  The reaction on the fluid is
    -F (spread with the normalised weights of fluidFractionSweeps.H).

SourceFiles
    dragLaw.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_dragLaw_H
#define slurry_dragLaw_H

#include "particleField.H"

#include <cmath>
#include <cstddef>

namespace Foam
{
namespace slurry
{
namespace dragLaw
{

// * * * * * * * * * * * * * * * * Constants * * * * * * * * * * * * * * * //

constexpr double pi = 3.14159265358979323846;


// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- Projected (frontal) area of a sphere, pi d^2/4 [m^2]
inline double projectedArea(const double d)
{
    return 0.25*pi*d*d;
}


//- Volume of a sphere, pi d^3/6 [m^3]
inline double sphereVolume(const double d)
{
    return pi*d*d*d/6.0;
}


//- Particle Reynolds number on the superficial slip, eps rhoF d |u_r|/mu
inline double superficialReynolds
(
    const double d,
    const double eps,
    const double rhoF,
    const double mu,
    const double magUr
)
{
    return eps*rhoF*d*magUr/mu;
}

} // End namespace dragLaw


/*---------------------------------------------------------------------------*\
                      Struct dragSweepInputs Declaration
\*---------------------------------------------------------------------------*/

//- Per-particle inputs of a batch drag evaluation: n values in each array
//  (no array may be null; fill a uniform value where it is constant)
struct dragSweepInputs
{
    //- Number of particles
    std::size_t n = 0;

    //- Particle diameters [m]
    const double* d = nullptr;

    //- Fluid fraction at the particles [-], in (0, 1]
    const double* eps = nullptr;

    //- Fluid density at the particles [kg/m^3]
    const double* rhoF = nullptr;

    //- (Apparent) dynamic viscosity at the particles [Pa s]
    const double* mu = nullptr;

    //- Interstitial slip u_f - u_p at the particles [m/s]
    const vec3* ur = nullptr;
};


// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- The drag coefficient beta of particle i as the sweep's result
inline void storeDrag
(
    double* beta,
    const std::size_t i,
    const double b,
    const vec3&
)
{
    beta[i] = b;
}


//- The drag force beta u_r of particle i as the sweep's result
inline void storeDrag
(
    vec3* F,
    const std::size_t i,
    const double b,
    const vec3& ur
)
{
    F[i] = b*ur;
}


//- out[i] = f(d, eps, rhoF, mu, |u_r|) of particle i (out: double*, beta)
//  or that times u_r (out: vec3*, the force): the OpenMP loop of every
//  dragModel::betaSweep and forceSweep
template<class Formula, class Result>
inline void sweepDrag
(
    const Formula& f,
    const dragSweepInputs& in,
    Result* out
)
{
    const std::size_t n = in.n;
    #pragma omp parallel for schedule(static) if (n > parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        const vec3& ur = in.ur[i];
        storeDrag
        (
            out, i, f(in.d[i], in.eps[i], in.rhoF[i], in.mu[i], ur.norm()), ur
        );
    }
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
