/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "shearRateEstimate.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::slurry::shearRateEstimate::particleShearRate
(
    const std::size_t a,
    const std::size_t nF,
    const label nWalls,
    Eigen::Matrix3d& G,
    const Eigen::Matrix3d& M,
    const velocityFit& fit
)
{
    const double invH = 1/settings_.h;
    const sphSettings::shearRateForm form = settings_.shearRate;
    if
    (
        form == sphSettings::shearRateForm::quadraticFit
     || form == sphSettings::shearRateForm::cubicFit
    )
    {
        // (the SPH gradient G stays where the fit is singular)
        Eigen::Matrix3d Gfit;
        velocityFit::coefficients X;
        const bool ok = fit.gradient(invH, Gfit, X);
        if (ok)
        {
            G = Gfit;
        }
        const Eigen::Matrix3d D = 0.5*(G + G.transpose());
        const double gammaDotA = std::sqrt(2*D.cwiseProduct(D).sum());
        for (label wi = 0; wi < nWalls; ++wi)
        {
            wallShearRate_[wi*nF + a] = gammaDotA;
        }
        if (ok)
        {
            // The fit's gradient midway to each wall (half the mean
            // crossing point)
            fit.wallShearRates(invH, X, wallShearRate_.data() + a, nF);
        }
    }
    else if (form == sphSettings::shearRateForm::kernelGradient)
    {
        if (settings_.dim == 2)
        {
            const Eigen::Matrix2d M2 = M.topLeftCorner<2, 2>();
            if (std::abs(M2.determinant()) > 1e-6)
            {
                G.topLeftCorner<2, 2>() = G.topLeftCorner<2, 2>()*M2.inverse();
            }
        }
        else if (std::abs(M.determinant()) > 1e-6)
        {
            G = G*M.inverse();
        }
    }
    const Eigen::Matrix3d D = 0.5*(G + G.transpose());
    return std::sqrt(2*D.cwiseProduct(D).sum());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::shearRateEstimate::shearRateEstimate
(
    const sphSettings& settings
)
:
    settings_(settings)
{}


void Foam::slurry::shearRateEstimate::mixWallViscosity
(
    const rheologyModel& carrier,
    const double* r,
    const double* X,
    const std::size_t nF
)
{
    const std::size_t n = wallShearRate_.size();
    if (n == 0 || nF == 0)
    {
        return;
    }
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::size_t a = k % nF;
        wallViscosity_[k] = r[a]*carrier.viscosity(X[a]*wallShearRate_[k]);
    }
}


// ************************************************************************* //
