/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "settlingVelocity.H"
#include "bracketedRoot.H"
#include "error.H"
#include "IOstreams.H"

#include <cmath>
#include <functional>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam::slurry;

//- Stop unless value > 0 and finite
void requirePositive(const char* fn, const char* name, const double value)
{
    if (!(value > 0) || !std::isfinite(value))
    {
        FatalErrorInFunction
            << fn << ": " << name << " = " << value << " must be > 0"
            << Foam::nl << Foam::exit(Foam::FatalError);
    }
}


void checkSphere
(
    const char* fn,
    const double d,
    const double rhoP,
    const double rhoF,
    const double g
)
{
    requirePositive(fn, "the particle diameter d [m]", d);
    requirePositive(fn, "the particle density rhoP [kg/m^3]", rhoP);
    requirePositive(fn, "the fluid density rhoF [kg/m^3]", rhoF);
    requirePositive(fn, "the gravitational acceleration g [m/s^2]", g);
}


//- Increasing speed function: its root in u > 0 (bracket, then Brent in
//  ln u); stops with a message naming fn if there is none in
//  [1e-30, 1e8] m/s
double solveSpeed
(
    const char* fn,
    const std::function<double(double)>& residual,
    int& evaluations
)
{
    evaluations = 0;
    auto counted = [&](double u) { ++evaluations; return residual(u); };

    double lo = 0, hi = 0, fLo = 0, fHi = 0;
    if (!logBracket(counted, 1e-2, 1e-30, 1e8, lo, hi, fLo, fHi))
    {
        FatalErrorInFunction
            << fn << ": no settling speed in [1e-30, 1e8] m/s (the drag"
            << " does not balance the weight in that range)"
            << Foam::nl << Foam::exit(Foam::FatalError);
    }
    if (fLo == 0)
    {
        return lo;
    }
    if (fHi == 0)
    {
        return hi;
    }

    const rootResult r = brentRoot
    (
        [&](double x) { return counted(std::exp(x)); },
        std::log(lo), std::log(hi), fLo, fHi, 1e-13
    );
    if (!r.converged)
    {
        FatalErrorInFunction
            << fn << ": the settling speed did not converge in "
            << r.evaluations << " iterations" << Foam::nl
            << Foam::exit(Foam::FatalError);
    }
    return std::exp(r.x);
}


//- Terminal velocity with the viscosity a function of gammaDot = u/d
settling::terminalResult terminal
(
    const char* fn,
    const dragModel& drag,
    const double d,
    const double rhoP,
    const double rhoF,
    const std::function<double(double)>& viscosity,
    const double g
)
{
    checkSphere(fn, d, rhoP, rhoF, g);

    settling::terminalResult res;

    const double W =
        dragLaw::sphereVolume(d)*std::abs(rhoP - rhoF)*g;

    if (W == 0)
    {
        // Neutrally buoyant: does not settle
        res.mu = viscosity(0);
        return res;
    }

    auto mu = [&](double u)
    {
        const double gammaDot = settling::characteristicShearRate(u, d);
        const double m = viscosity(gammaDot);
        if (!(m > 0) || !std::isfinite(m))
        {
            FatalErrorInFunction
                << fn << ": the viscosity at the characteristic shear rate "
                << gammaDot << " 1/s is " << m << ", it must be > 0 and"
                << " finite" << Foam::nl << Foam::exit(Foam::FatalError);
        }
        return m;
    };

    const double u = solveSpeed
    (
        fn,
        [&](double uu)
        {
            return drag.betaNoCheck(d, 1, rhoF, mu(uu), uu)*uu/W - 1;
        },
        res.evaluations
    );

    res.u = u;
    res.gammaDot = settling::characteristicShearRate(u, d);
    res.mu = mu(u);
    res.Re = rhoF*d*u/res.mu;
    res.Cd = W/(0.5*rhoF*dragLaw::projectedArea(d)*u*u);
    return res;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

double Foam::slurry::settling::stokesTerminalVelocity
(
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g
)
{
    checkSphere("stokesTerminalVelocity", d, rhoP, rhoF, g);
    requirePositive("stokesTerminalVelocity", "the viscosity mu [Pa s]", mu);
    return (rhoP - rhoF)*g*d*d/(18*mu);
}


double Foam::slurry::settling::archimedesNumber
(
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g
)
{
    checkSphere("archimedesNumber", d, rhoP, rhoF, g);
    requirePositive("archimedesNumber", "the viscosity mu [Pa s]", mu);
    return rhoF*std::abs(rhoP - rhoF)*g*d*d*d/(mu*mu);
}


double Foam::slurry::settling::dallavalleTerminalReynolds(const double Ar)
{
    if (!(Ar >= 0) || !std::isfinite(Ar))
    {
        FatalErrorInFunction
            << "dallavalleTerminalReynolds: the Archimedes number Ar = "
            << Ar << " must be >= 0" << nl << exit(FatalError);
    }
    // 0.63 Re + 4.8 sqrt(Re) = sqrt(4 Ar/3), a quadratic in sqrt(Re)
    const double rhs = std::sqrt(4*Ar/3);
    const double sqrtRe =
        (-4.8 + std::sqrt(23.04 + 2.52*rhs))/1.26;
    return sqrtRe*sqrtRe;
}


double Foam::slurry::settling::dallavalleTerminalVelocity
(
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g
)
{
    const double Ar = archimedesNumber(d, rhoP, rhoF, mu, g);
    return dallavalleTerminalReynolds(Ar)*mu/(rhoF*d);
}


Foam::slurry::settling::terminalResult
Foam::slurry::settling::terminalVelocity
(
    const dragModel& drag,
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g
)
{
    const char* fn = "terminalVelocity (Newtonian)";
    requirePositive(fn, "the viscosity mu [Pa s]", mu);
    return terminal(fn, drag, d, rhoP, rhoF, [mu](double) { return mu; }, g);
}


Foam::slurry::settling::terminalResult
Foam::slurry::settling::terminalVelocityPowerLaw
(
    const dragModel& drag,
    const double d,
    const double rhoP,
    const double rhoF,
    const double K,
    const double n,
    const double g
)
{
    const char* fn = "terminalVelocityPowerLaw";
    requirePositive(fn, "the consistency index K [Pa s^n]", K);
    requirePositive(fn, "the flow behaviour index n [-]", n);
    return terminal
    (
        fn, drag, d, rhoP, rhoF,
        [K, n](double gammaDot) { return K*std::pow(gammaDot, n - 1); },
        g
    );
}


Foam::slurry::settling::terminalResult
Foam::slurry::settling::terminalVelocity
(
    const dragModel& drag,
    const double d,
    const double rhoP,
    const double rhoF,
    const rheologyModel& rheology,
    const double g
)
{
    return terminal
    (
        "terminalVelocity (rheologyModel)", drag, d, rhoP, rhoF,
        [&rheology](double gammaDot) { return rheology.viscosity(gammaDot); },
        g
    );
}


double Foam::slurry::settling::richardsonZakiExponent(const double ReT)
{
    if (!(ReT >= 0) || !std::isfinite(ReT))
    {
        FatalErrorInFunction
            << "richardsonZakiExponent: the terminal Reynolds number Re_t = "
            << ReT << " must be >= 0" << nl << exit(FatalError);
    }
    if (ReT < 0.2)
    {
        return 4.65;
    }
    if (ReT < 1)
    {
        return 4.35*std::pow(ReT, -0.03);
    }
    if (ReT < 500)
    {
        return 4.45*std::pow(ReT, -0.1);
    }
    return 2.39;
}


double Foam::slurry::settling::garsideAlDibouniExponent(const double ReT)
{
    if (!(ReT >= 0) || !std::isfinite(ReT))
    {
        FatalErrorInFunction
            << "garsideAlDibouniExponent: the terminal Reynolds number Re_t = "
            << ReT << " must be >= 0" << nl << exit(FatalError);
    }
    // (5.1 - n)/(n - 2.7) = A  =>  n = (5.1 + 2.7 A)/(1 + A)
    const double A = 0.1*std::pow(ReT, 0.9);
    return (5.1 + 2.7*A)/(1 + A);
}


Foam::slurry::settling::hinderedResult
Foam::slurry::settling::hinderedSettlingVelocity
(
    const dragModel& drag,
    const double d,
    const double rhoP,
    const double rhoF,
    const double mu,
    const double g,
    const double phi,
    const buoyancyConvention buoyancy
)
{
    const char* fn = "hinderedSettlingVelocity";
    checkSphere(fn, d, rhoP, rhoF, g);
    requirePositive(fn, "the viscosity mu [Pa s]", mu);
    if (!(phi >= 0 && phi < 1))
    {
        FatalErrorInFunction
            << fn << ": the solids fraction phi = " << phi
            << " must be in [0, 1)" << nl << exit(FatalError);
    }

    hinderedResult res;
    res.phi = phi;
    res.eps = 1 - phi;

    const terminalResult t = terminalVelocity(drag, d, rhoP, rhoF, mu, g);
    res.uT = t.u;
    res.ReT = t.Re;

    const double eps = res.eps;
    const double W =
        (buoyancy == buoyancyConvention::mixture ? eps : 1.0)
       *dragLaw::sphereVolume(d)*std::abs(rhoP - rhoF)*g;

    if (W == 0)
    {
        return res;
    }

    // Unknown: u = superficial slip = particle velocity (vessel frame)
    const double u = solveSpeed
    (
        fn,
        [&](double uu)
        {
            const double ur = uu/eps;
            return drag.betaNoCheck(d, eps, rhoF, mu, ur)*ur/W - 1;
        },
        res.evaluations
    );

    res.u = u;
    res.ur = u/eps;
    res.Re = rhoF*d*u/mu;
    res.ratio = u/res.uT;
    return res;
}


// ************************************************************************* //
