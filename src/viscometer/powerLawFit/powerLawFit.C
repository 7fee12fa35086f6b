/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "powerLawFit.H"
#include "studentT.H"
#include "error.H"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::slurry::viscometer::powerLawFitResult
Foam::slurry::viscometer::fitPowerLaw
(
    const std::vector<double>& gammaDot,
    const std::vector<double>& tau,
    const double confidence
)
{
    const std::size_t N = gammaDot.size();
    if (tau.size() != N)
    {
        FatalErrorInFunction
            << "Power-law fit: " << label(N) << " shear rates but "
            << label(tau.size()) << " shear stresses" << nl
            << exit(FatalError);
    }
    if (N < 2)
    {
        FatalErrorInFunction
            << "Power-law fit tau = K gammaDot^n with " << label(N)
            << " point(s): at least 2 are needed (3 or more for a"
            << " confidence interval)" << nl << exit(FatalError);
    }
    if (!(confidence > 0 && confidence < 1))
    {
        FatalErrorInFunction
            << "Power-law fit: confidence level " << confidence
            << ": expected 0 < confidence < 1" << nl << exit(FatalError);
    }
    for (std::size_t i = 0; i < N; ++i)
    {
        if
        (
            !(gammaDot[i] > 0) || !std::isfinite(gammaDot[i])
         || !(tau[i] > 0) || !std::isfinite(tau[i])
        )
        {
            FatalErrorInFunction
                << "Power-law fit: point " << label(i + 1) << " has shear"
                << " rate " << gammaDot[i] << " 1/s and shear stress "
                << tau[i] << " Pa: both must be finite and > 0 (the fit"
                << " is made in log-log)" << nl << exit(FatalError);
        }
    }

    // Design matrix [1, ln gammaDot] and ln tau
    Eigen::MatrixXd X(N, 2);
    Eigen::VectorXd y(N);
    for (std::size_t i = 0; i < N; ++i)
    {
        X(i, 0) = 1;
        X(i, 1) = std::log(gammaDot[i]);
        y(i) = std::log(tau[i]);
    }

    const double xMin = X.col(1).minCoeff();
    const double xMax = X.col(1).maxCoeff();
    if (!(xMax - xMin > 1e-12*std::max(1.0, std::abs(xMax))))
    {
        FatalErrorInFunction
            << "Power-law fit: all " << label(N) << " points have the same"
            << " shear rate " << gammaDot[0] << " 1/s: at least 2"
            << " distinct shear rates are needed" << nl << exit(FatalError);
    }

    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    const Eigen::Vector2d beta = qr.solve(y);

    powerLawFitResult fit;
    fit.K = std::exp(beta(0));
    fit.n = beta(1);
    fit.nPoints = N;
    fit.confidence = confidence;

    const Eigen::VectorXd residual = y - X*beta;
    const double ssRes = residual.squaredNorm();
    const double ssTot = (y.array() - y.mean()).matrix().squaredNorm();
    fit.rSquared = ssTot > 0 ? 1 - ssRes/ssTot : 1;

    const double nan = std::numeric_limits<double>::quiet_NaN();
    fit.hasInterval = N > 2;
    fit.tQuantile = nan;
    fit.seN = nan;
    fit.seLnK = nan;
    fit.nLow = nan;
    fit.nHigh = nan;
    fit.KLow = nan;
    fit.KHigh = nan;

    if (fit.hasInterval)
    {
        const double dof = double(N - 2);
        const double s2 = ssRes/dof;
        const Eigen::Matrix2d XtX = X.transpose()*X;
        const Eigen::Matrix2d cov =
            s2*XtX.ldlt().solve(Eigen::Matrix2d::Identity());

        fit.seLnK = std::sqrt(std::max(0.0, cov(0, 0)));
        fit.seN = std::sqrt(std::max(0.0, cov(1, 1)));
        fit.tQuantile = studentTQuantile(0.5 + 0.5*confidence, dof);

        fit.nLow = fit.n - fit.tQuantile*fit.seN;
        fit.nHigh = fit.n + fit.tQuantile*fit.seN;
        fit.KLow = std::exp(beta(0) - fit.tQuantile*fit.seLnK);
        fit.KHigh = std::exp(beta(0) + fit.tQuantile*fit.seLnK);
    }

    return fit;
}


// ************************************************************************* //
