/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Robust scalar root finding, free of OpenFOAM:

      - brentRoot: Brent's (1973) method on a bracket [a, b] with f(a) and
        f(b) of opposite signs (or one of them zero): inverse quadratic
        interpolation and secant steps, falling back to bisection whenever
        they would leave the bracket or converge slowly, so it never fails
        on a continuous f and needs at most about (log2((b-a)/tol))^2
        evaluations, typically 10-20.
      - logBracket: for an increasing f on x > 0, search a bracket by
        factors of 10 around a guess.

    Reference:
    \verbatim
        Brent, R. P. (1973). Algorithms for Minimization without
        Derivatives. Prentice-Hall, chapter 4.
    \endverbatim

SourceFiles
    bracketedRoot.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_bracketedRoot_H
#define slurry_bracketedRoot_H

#include <cmath>
#include <limits>

namespace Foam
{
namespace slurry
{

//- Result of a root search
struct rootResult
{
    //- The root estimate
    double x = 0;

    //- f at x
    double fx = 0;

    //- Number of evaluations of f
    int evaluations = 0;

    //- True if the bracket shrank below the tolerance (or f(x) = 0)
    bool converged = false;
};


//- Brent's method on [a, b], fa = f(a), fb = f(b) of opposite signs (not
//  checked here: the caller brackets); xTol is the absolute tolerance on x
template<class Function>
inline rootResult brentRoot
(
    Function&& f,
    double a,
    double b,
    double fa,
    double fb,
    const double xTol,
    const int maxEvaluations = 200
)
{
    rootResult res;
    const double macheps = std::numeric_limits<double>::epsilon();

    double c = b;
    double fc = fb;
    double d = b - a;
    double e = d;

    for (int iter = 0; iter < maxEvaluations; ++iter)
    {
        if ((fb > 0 && fc > 0) || (fb < 0 && fc < 0))
        {
            // Root between a and b: c becomes the other end
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if (std::abs(fc) < std::abs(fb))
        {
            // b is the best estimate
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }

        const double tol = 2*macheps*std::abs(b) + 0.5*xTol;
        const double m = 0.5*(c - b);

        if (std::abs(m) <= tol || fb == 0)
        {
            res.x = b;
            res.fx = fb;
            res.converged = true;
            return res;
        }

        if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb))
        {
            // Interpolation: secant (a == c) or inverse quadratic
            const double s = fb/fa;
            double p, q;
            if (a == c)
            {
                p = 2*m*s;
                q = 1 - s;
            }
            else
            {
                const double qq = fa/fc;
                const double r = fb/fc;
                p = s*(2*m*qq*(qq - r) - (b - a)*(r - 1));
                q = (qq - 1)*(r - 1)*(s - 1);
            }
            if (p > 0)
            {
                q = -q;
            }
            else
            {
                p = -p;
            }

            if (2*p < std::fmin(3*m*q - std::abs(tol*q), std::abs(e*q)))
            {
                e = d;
                d = p/q;
            }
            else
            {
                d = m;
                e = m;
            }
        }
        else
        {
            d = m;
            e = m;
        }

        a = b;
        fa = fb;
        b += (std::abs(d) > tol) ? d : (m > 0 ? tol : -tol);
        fb = f(b);
        ++res.evaluations;
    }

    res.x = b;
    res.fx = fb;
    res.converged = false;
    return res;
}


//- Bracket of a root of f, increasing on x > 0: lo < hi with f(lo) <= 0
//  <= f(hi), searched from guess by factors of 10 within [xMin, xMax].
//  Returns false if f keeps its sign over the whole range.
template<class Function>
inline bool logBracket
(
    Function&& f,
    const double guess,
    const double xMin,
    const double xMax,
    double& lo,
    double& hi,
    double& fLo,
    double& fHi
)
{
    double x = guess;
    double fx = f(x);

    if (fx <= 0)
    {
        lo = x;
        fLo = fx;
        for (x = 10*lo; x <= xMax; x *= 10)
        {
            fx = f(x);
            if (fx >= 0)
            {
                hi = x;
                fHi = fx;
                return true;
            }
            lo = x;
            fLo = fx;
        }
        return false;
    }

    hi = x;
    fHi = fx;
    for (x = 0.1*hi; x >= xMin; x *= 0.1)
    {
        fx = f(x);
        if (fx <= 0)
        {
            lo = x;
            fLo = fx;
            return true;
        }
        hi = x;
        fHi = fx;
    }
    return false;
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
