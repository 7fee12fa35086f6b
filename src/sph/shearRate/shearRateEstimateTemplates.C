/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "shearRateEstimate.H"
#include "noSlipVelocity.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Kernel>
void Foam::slurry::shearRateEstimate::addFitSample
(
    const Kernel& K,
    const std::size_t a,
    const std::size_t b,
    const vec3& d,
    const double r,
    const sphPairFields& fluid,
    const dummyFields& dummies,
    velocityFit& fit
) const
{
    // Sample: a fluid neighbour, or the wall where the segment to a dummy
    // crosses it (no-slip: the wall's velocity)
    const std::size_t nFA = fluid.nFluidAll;
    const vec3* x = fluid.x;
    const vec3* v = fluid.v;
    double Vb;
    vec3 s, dv;
    if (b < nFA)
    {
        Vb = fluid.m[b]/fluid.rho[b];
        s = -d;
        dv = v[b] - v[a];
    }
    else
    {
        const std::size_t w = b - nFA;
        const int wi = dummies.wall[w];
        Vb = dummies.mass[w]/dummies.rho[w];
        const scalar da = extrapolationDistance
        (
            dummies.fluidDistance[wi*fluid.nFluid + a], 0.01*settings_.dx
        );
        s = -(da/(da + dummies.depth[w]))*d;
        dv = dummies.poses[wi].velocityAt(x[a] + s) - v[a];
    }
    const double invH = 1/settings_.h;
    s *= invH;
    const double wt = Vb*K.W(r);
    if (b >= nFA)
    {
        fit.addWallPoint(dummies.wall[b - nFA], wt, s);
    }
    fit.add(s, dv, wt);
}


template<class Kernel>
void Foam::slurry::shearRateEstimate::gradientSums
(
    const Kernel& K,
    const std::size_t a,
    const verletList& list,
    const minimumImage& separation,
    const sphPairFields& fluid,
    const dummyFields& dummies,
    Eigen::Matrix3d& G,
    Eigen::Matrix3d& M,
    velocityFit& fit
) const
{
    const std::size_t nFA = fluid.nFluidAll;
    const vec3* x = fluid.x;
    const vec3* v = fluid.v;
    const bool correct =
        (settings_.shearRate == sphSettings::shearRateForm::kernelGradient);
    const bool fitting =
        settings_.shearRate == sphSettings::shearRateForm::quadraticFit
     || settings_.shearRate == sphSettings::shearRateForm::cubicFit;
    const double rc2 = K.support()*K.support();

    for (std::size_t k = list.begin(a); k < list.end(a); ++k)
    {
        const std::size_t b = list[k];
        const vec3 d = separation(x[a], x[b]);
        const double r2 = d.squaredNorm();
        if (r2 >= rc2)
        {
            continue;
        }
        const double r = std::sqrt(r2);
        if (fitting)
        {
            addFitSample(K, a, b, d, r, fluid, dummies, fit);
        }
        const double F = K.F(r);
        const vec3 gradW = F*d;
        double Vb;
        vec3 vb;
        if (b < nFA)
        {
            Vb = fluid.m[b]/fluid.rho[b];
            vb = v[b];
        }
        else
        {
            const std::size_t w = b - nFA;
            Vb = dummies.mass[w]/dummies.rho[w];
            vb = dummyVelocity(a, w, fluid, dummies);
        }
        G.noalias() += Vb*(vb - v[a])*gradW.transpose();
        if (correct)
        {
            M.noalias() -= Vb*d*gradW.transpose();
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Kernel>
void Foam::slurry::shearRateEstimate::correct
(
    const Kernel& K,
    const verletList& list,
    const minimumImage& separation,
    const sphPairFields& fluid,
    const dummyFields& dummies,
    const label nWalls,
    const rheologyModel& rheology,
    scalar* gammaDot,
    scalar* mu
)
{
    const std::size_t nF = fluid.nFluid;
    const int fitOrder =
        settings_.shearRate == sphSettings::shearRateForm::quadraticFit ? 2
      : settings_.shearRate == sphSettings::shearRateForm::cubicFit ? 3
      : 0;

    // The fits' shear rate midway to each wall, per wall and fluid
    // particle (the particle's own where it sees no dummy of that wall)
    if (fitOrder > 0)
    {
        wallShearRate_.resize(nWalls*nF);
        wallViscosity_.resize(nWalls*nF);
    }
    else
    {
        wallShearRate_.clear();
        wallViscosity_.clear();
    }

    #pragma omp parallel for schedule(static) if(nF >= neighbourThreshold)
    for (std::size_t a = 0; a < nF; ++a)
    {
        Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
        Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
        velocityFit fit(settings_.dim, fitOrder);
        gradientSums(K, a, list, separation, fluid, dummies, G, M, fit);
        gammaDot[a] = particleShearRate(a, nF, nWalls, G, M, fit);
    }

    rheology.correct(gammaDot, mu, nF);
    if (fitOrder > 0)
    {
        rheology.correct
        (
            wallShearRate_.data(), wallViscosity_.data(), nWalls*nF
        );
    }
}


// ************************************************************************* //
