/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::granular

Description
    Hertz-Mindlin contact formulas as inline functions of plain numbers: the
    first layer of the DEM contact physics, free of OpenFOAM so that hot
    loops and tests use them directly.  All quantities in SI units.

    Effective properties of a contact between bodies 1 and 2:
    \f[
        \frac{1}{Y^*} = \frac{1-\nu_1^2}{Y_1} + \frac{1-\nu_2^2}{Y_2}, \quad
        \frac{1}{G^*} = \frac{2(2-\nu_1)(1+\nu_1)}{Y_1}
                      + \frac{2(2-\nu_2)(1+\nu_2)}{Y_2}, \quad
        \frac{1}{R^*} = \frac{1}{R_1} + \frac{1}{R_2}, \quad
        \frac{1}{m^*} = \frac{1}{m_1} + \frac{1}{m_2}
    \f]
    (the G* form is the standard \f$ (2-\nu)/G \f$ with \f$ G = Y/(2(1+\nu))
    \f$).  A rigid body has Y = infinity (constant granular::rigid); a plane
    wall has R = m = infinity: its terms vanish.

    Normal (Hertz) and tangential (Mindlin) stiffness at overlap
    \f$ \delta_n \f$:
    \f[
        k_n = \tfrac{4}{3} Y^* \sqrt{R^* \delta_n}, \quad
        F_n = k_n \delta_n = \tfrac{4}{3} Y^* \sqrt{R^*}\, \delta_n^{3/2},
        \quad
        k_t = 8 G^* \sqrt{R^* \delta_n}
    \f]
    Viscoelastic damping (Tsuji et al. 1992, the EDEM / LIGGGHTS 'hertz'
    form):
    \f[
        \gamma = 2 \sqrt{5/6}\, |\beta| \sqrt{S m^*}, \quad
        S_n = 2 Y^* \sqrt{R^* \delta_n}, \quad
        S_t = 8 G^* \sqrt{R^* \delta_n}, \quad
        \beta = \frac{\ln e}{\sqrt{\ln^2 e + \pi^2}}
    \f]
    With this damping the input restitution e is recovered exactly when the
    total normal force may become attractive near the end of a contact; see
    contactLaw.H for the clipped variant.

    Time scales:
    \f[
        \Delta t_R = \frac{\pi R \sqrt{\rho/G}}{0.1631\nu + 0.8766}, \qquad
        t_c = 2.8683 \left(\frac{m^{*2}}{R^* Y^{*2} v}\right)^{1/5}
    \f]
    (Rayleigh time step; duration of an elastic Hertz impact at normal
    approach speed v, whose coefficient 2.8683 = 2 I (15/16)^{2/5},
    \f$ I = \int_0^1 (1-x^{5/2})^{-1/2} dx = 1.471638 \f$, is the 2.87 of
    the literature), and the maximum overlap and force of that impact
    \f[
        \delta_{max} = \left(\frac{15 m^* v^2}{16 Y^* \sqrt{R^*}}\right)^{2/5},
        \qquad F_{max} = \tfrac{4}{3} Y^* \sqrt{R^*}\, \delta_{max}^{3/2}
    \f]

    References:
    \verbatim
        Tsuji, Y., Tanaka, T., Ishida, T. (1992). Lagrangian numerical
        simulation of plug flow of cohesionless particles in a horizontal
        pipe. Powder Technology, 71, 239-250.

        Chung, Y.C., Ooi, J.Y. (2011). Benchmark tests for verifying
        discrete element modelling codes at particle impact level.
        Granular Matter, 13, 643-656.
    \endverbatim

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_hertzMindlin_H
#define slurry_granular_hertzMindlin_H

#include <cmath>
#include <limits>

namespace Foam
{
namespace slurry
{
namespace granular
{

// * * * * * * * * * * * * * * * * Constants * * * * * * * * * * * * * * * //

//- Young's modulus (or radius, or mass) of a rigid plane wall
constexpr double rigid = std::numeric_limits<double>::infinity();

//- pi (the header stays free of OpenFOAM's constants)
constexpr double demPi = 3.14159265358979323846;

//- 2 sqrt(5/6): prefactor of the viscoelastic damping
constexpr double dampingPrefactor = 1.8257418583505538;

//- Coefficient of the Hertz contact duration, 2 I (15/16)^(2/5)
constexpr double hertzDurationCoeff = 2.8682656991953315;


// * * * * * * * * * * * * * Effective properties  * * * * * * * * * * * * //

//- (1 - nu^2)/Y of one body (zero when rigid)
inline double normalCompliance(const double Y, const double nu)
{
    return (1 - nu*nu)/Y;
}


//- 2(2 - nu)(1 + nu)/Y = (2 - nu)/G of one body (zero when rigid)
inline double shearCompliance(const double Y, const double nu)
{
    return 2*(2 - nu)*(1 + nu)/Y;
}


//- Effective Young's modulus Y* of two bodies
inline double effectiveYoungsModulus
(
    const double Y1, const double nu1,
    const double Y2, const double nu2
)
{
    return 1/(normalCompliance(Y1, nu1) + normalCompliance(Y2, nu2));
}


//- Effective shear modulus G* of two bodies
inline double effectiveShearModulus
(
    const double Y1, const double nu1,
    const double Y2, const double nu2
)
{
    return 1/(shearCompliance(Y1, nu1) + shearCompliance(Y2, nu2));
}


//- Effective radius R*; R2 = granular::rigid (infinity) for a plane
inline double effectiveRadius(const double R1, const double R2)
{
    return 1/(1/R1 + 1/R2);
}


//- Effective mass m*; m2 = granular::rigid (infinity) for a wall
inline double effectiveMass(const double m1, const double m2)
{
    return 1/(1/m1 + 1/m2);
}


//- Shear modulus of an isotropic material
inline double shearModulus(const double Y, const double nu)
{
    return Y/(2*(1 + nu));
}


// * * * * * * * * * * * * * * * Contact terms * * * * * * * * * * * * * * //

//- Damping ratio beta = ln e / sqrt(ln^2 e + pi^2), in (-1, 0]; 0 for e = 1
inline double dampingBeta(const double e)
{
    const double l = std::log(e);
    return l/std::sqrt(l*l + demPi*demPi);
}


//- Hertz normal stiffness k_n = 4/3 Y* sqrt(R* delta)
inline double hertzNormalStiffness
(
    const double Ystar,
    const double Rstar,
    const double overlap
)
{
    return (4.0/3.0)*Ystar*std::sqrt(Rstar*overlap);
}


//- Hertz elastic normal force 4/3 Y* sqrt(R*) delta^(3/2)
inline double hertzNormalForce
(
    const double Ystar,
    const double Rstar,
    const double overlap
)
{
    return hertzNormalStiffness(Ystar, Rstar, overlap)*overlap;
}


//- Mindlin tangential stiffness k_t = S_t = 8 G* sqrt(R* delta)
inline double mindlinTangentialStiffness
(
    const double Gstar,
    const double Rstar,
    const double overlap
)
{
    return 8*Gstar*std::sqrt(Rstar*overlap);
}


//- Damping coefficient gamma = 2 sqrt(5/6) |beta| sqrt(S m*) (>= 0) for a
//  contact stiffness S (S_n = 2 Y* sqrt(R* delta), S_t = k_t)
inline double viscoelasticDamping
(
    const double beta,
    const double S,
    const double mstar
)
{
    return dampingPrefactor*std::fabs(beta)*std::sqrt(S*mstar);
}


// * * * * * * * * * * * * * * * * Time scales * * * * * * * * * * * * * * //

//- Rayleigh time step pi R sqrt(rho/G)/(0.1631 nu + 0.8766)
inline double rayleighTimeStep
(
    const double R,
    const double rho,
    const double G,
    const double nu
)
{
    return demPi*R*std::sqrt(rho/G)/(0.1631*nu + 0.8766);
}


//- Duration of an elastic Hertz impact at normal approach speed v
inline double hertzContactTime
(
    const double mstar,
    const double Rstar,
    const double Ystar,
    const double v
)
{
    return
        hertzDurationCoeff
       *std::pow(mstar*mstar/(Rstar*Ystar*Ystar*v), 0.2);
}


//- Maximum overlap of an elastic Hertz impact at approach speed v
inline double hertzMaxOverlap
(
    const double mstar,
    const double Rstar,
    const double Ystar,
    const double v
)
{
    return std::pow(15*mstar*v*v/(16*Ystar*std::sqrt(Rstar)), 0.4);
}


//- Maximum force of an elastic Hertz impact at approach speed v
inline double hertzMaxForce
(
    const double mstar,
    const double Rstar,
    const double Ystar,
    const double v
)
{
    return hertzNormalForce
    (
        Ystar, Rstar, hertzMaxOverlap(mstar, Rstar, Ystar, v)
    );
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
