/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscometer

Description
    Least-squares fit of a power law \f$ \tau = K \dot\gamma^n \f$ to a flow
    curve, as the straight line
    \f[
        \ln \tau = \ln K + n \ln \dot\gamma
    \f]
    over N points (ordinary least squares in log-log, Eigen's
    column-pivoting Householder QR).  Returned with the fit:
      - rSquared: the coefficient of determination of the log fit,
        \f$ 1 - SS_{res}/SS_{tot} \f$ of ln tau (1 for a perfect fit, also
        when all stresses are equal);
      - the standard errors of n and ln K from the residual variance
        \f$ s^2 = SS_{res}/(N - 2) \f$ and \f$ s^2 (X^T X)^{-1} \f$;
      - the confidence intervals (default 95 %): n +- t se(n), and
        K exp(+- t se(ln K)) (the intercept's interval, exp-transformed,
        so it is not symmetric about K), with t the Student-t quantile
        for N - 2 degrees of freedom (studentT.H).
    N = 2 fits exactly and leaves no degree of freedom: hasInterval is
    false and the interval bounds are NaN.  N < 2, sizes that differ,
    values that are not finite and > 0, or fewer than two distinct shear
    rates stop with a FatalError.

SourceFiles
    powerLawFit.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_powerLawFit_H
#define slurry_viscometer_powerLawFit_H

#include <cstddef>
#include <vector>

namespace Foam
{
namespace slurry
{
namespace viscometer
{

//- The result of fitPowerLaw
struct powerLawFitResult
{
    //- Consistency index K [Pa s^n]
    double K;

    //- Flow behaviour index n [-]
    double n;

    //- Coefficient of determination of the log-log fit [-]
    double rSquared;

    //- Number of points N
    std::size_t nPoints;

    //- Whether standard errors and intervals exist (N > 2)
    bool hasInterval;

    //- Confidence level of the intervals, e.g. 0.95
    double confidence;

    //- Student-t quantile t(1/2 + confidence/2; N - 2)
    double tQuantile;

    //- Standard error of n
    double seN;

    //- Standard error of ln K
    double seLnK;

    //- Confidence interval of n
    double nLow;
    double nHigh;

    //- Confidence interval of K [Pa s^n]
    double KLow;
    double KHigh;
};


//- Fit tau = K gammaDot^n; gammaDot [1/s] and tau [Pa] all > 0
powerLawFitResult fitPowerLaw
(
    const std::vector<double>& gammaDot,
    const std::vector<double>& tau,
    const double confidence = 0.95
);

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
