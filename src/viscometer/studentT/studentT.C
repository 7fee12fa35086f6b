/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "studentT.H"
#include "error.H"

#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Continued fraction of I_x(a, b) (modified Lentz), converges fast for
//  x < (a + 1)/(a + b + 2)
double betaContinuedFraction(const double a, const double b, const double x)
{
    const double tiny = 1e-300;
    const double eps = 1e-16;
    const int maxIter = 10000;

    auto guard = [tiny](const double v)
    {
        return std::abs(v) < tiny ? tiny : v;
    };

    double c = 1;
    double d = 1/guard(1 - (a + b)*x/(a + 1));
    double f = d;

    for (int m = 1; m <= maxIter; ++m)
    {
        // Even term d_{2m}
        double num = m*(b - m)*x/((a + 2*m - 1)*(a + 2*m));
        d = 1/guard(1 + num*d);
        c = guard(1 + num/c);
        f *= c*d;

        // Odd term d_{2m+1}
        num = -(a + m)*(a + b + m)*x/((a + 2*m)*(a + 2*m + 1));
        d = 1/guard(1 + num*d);
        c = guard(1 + num/c);
        const double delta = c*d;
        f *= delta;

        if (std::abs(delta - 1) < eps)
        {
            return f;
        }
    }

    FatalErrorInFunction
        << "Continued fraction of the incomplete beta function I_x(a, b)"
        << " did not converge for a = " << a << ", b = " << b
        << ", x = " << x << Foam::nl << Foam::exit(Foam::FatalError);
    return f;
}


//- Upper tail P(T > t) for t >= 0
double upperTail(const double t, const double nu)
{
    return
        0.5*Foam::slurry::viscometer::regularisedIncompleteBeta
        (
            0.5*nu, 0.5, nu/(nu + t*t)
        );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

double Foam::slurry::viscometer::regularisedIncompleteBeta
(
    const double a,
    const double b,
    const double x
)
{
    if (!(a > 0) || !(b > 0) || !(x >= 0 && x <= 1))
    {
        FatalErrorInFunction
            << "Incomplete beta function I_x(a, b) with a = " << a
            << ", b = " << b << ", x = " << x
            << ": expected a > 0, b > 0 and 0 <= x <= 1"
            << nl << exit(FatalError);
    }
    if (x == 0 || x == 1)
    {
        return x;
    }

    // x^a (1 - x)^b / B(a, b)
    const double front = std::exp
    (
        std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b)
      + a*std::log(x) + b*std::log1p(-x)
    );

    if (x < (a + 1)/(a + b + 2))
    {
        return front*betaContinuedFraction(a, b, x)/a;
    }
    return 1 - front*betaContinuedFraction(b, a, 1 - x)/b;
}


double Foam::slurry::viscometer::studentTCdf(const double t, const double nu)
{
    if (!(nu > 0) || std::isnan(t))
    {
        FatalErrorInFunction
            << "Student's t distribution at t = " << t << " with " << nu
            << " degrees of freedom: expected nu > 0" << nl
            << exit(FatalError);
    }
    if (std::isinf(t))
    {
        return t > 0 ? 1 : 0;
    }
    const double tail = upperTail(std::abs(t), nu);
    return t >= 0 ? 1 - tail : tail;
}


double Foam::slurry::viscometer::studentTQuantile
(
    const double p,
    const double nu
)
{
    if (!(p > 0 && p < 1) || !(nu > 0))
    {
        FatalErrorInFunction
            << "Student's t quantile for p = " << p << " with " << nu
            << " degrees of freedom: expected 0 < p < 1 and nu > 0"
            << nl << exit(FatalError);
    }
    if (p == 0.5)
    {
        return 0;
    }
    if (p < 0.5)
    {
        return -studentTQuantile(1 - p, nu);
    }

    // Solve upperTail(t) = q on the tail, which keeps its relative
    // accuracy for p close to 1 (1 - p would not)
    const double q = 1 - p;
    double lo = 0;
    double hi = 1;
    while (upperTail(hi, nu) > q)
    {
        lo = hi;
        hi *= 2;
        if (!std::isfinite(hi))
        {
            FatalErrorInFunction
                << "Student's t quantile for p = " << p << " with " << nu
                << " degrees of freedom is too large to represent"
                << nl << exit(FatalError);
        }
    }

    for (int iter = 0; iter < 200 && hi - lo > 1e-15*hi; ++iter)
    {
        const double mid = 0.5*(lo + hi);
        if (upperTail(mid, nu) > q)
        {
            lo = mid;
        }
        else
        {
            hi = mid;
        }
    }
    return 0.5*(lo + hi);
}


// ************************************************************************* //
