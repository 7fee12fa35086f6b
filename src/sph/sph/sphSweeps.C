/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The particle sweeps of the SPH model, templated on the kernel and the
    dimension (dispatched once per evaluation): wall extrapolation, shear
    rate, and the continuity/momentum sums.  Each sweep gathers into the
    particle it visits (full neighbour lists), so no atomics are needed.

    The Verlet list holds the pairs to 2h + skin of its build, each row in
    ascending order: the sweeps skip the pairs now beyond the support 2h
    (their kernel terms are zero), so a sum visits the same pairs in the
    same order whenever the list was built.

\*---------------------------------------------------------------------------*/

#include "sph.H"

#include <Eigen/Dense>

#ifdef _OPENMP
    #include <omp.h>
#endif

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Minimum-image separation a - b of the pair sweeps: domainBox::separation
//  to the bit for every pair closer than about half a periodic length (all
//  pairs within the support: the same image shift, then the same
//  subtraction), cheaper on the pairs of the skin, which are only tested.
//  The division by the length becomes a product and std::nearbyint (a
//  library call without SSE4.1) the 2^52 + 2^51 rounding (round to nearest
//  even, as nearbyint in the default mode, for |s| < 2^51); the components
//  stay in registers (a vec3 written per axis and read whole stalls on
//  store forwarding)
class minimumImage
{
    double L_[3], invL_[3];
    bool periodic_[3];

    static double roundToNearest(const double s)
    {
        constexpr double shift = 6755399441055744.0;   // 2^52 + 2^51
        return (s + shift) - shift;
    }

public:

    explicit minimumImage(const Foam::slurry::domainBox& box)
    {
        for (int k = 0; k < 3; ++k)
        {
            L_[k] = box.length()[k];
            invL_[k] = 1/L_[k];
            periodic_[k] = k < box.dimension() && box.periodic(k);
        }
    }

    Foam::slurry::vec3 operator()
    (
        const Foam::slurry::vec3& a,
        const Foam::slurry::vec3& b
    ) const
    {
        double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
        if (periodic_[0]) d0 -= L_[0]*roundToNearest(d0*invL_[0]);
        if (periodic_[1]) d1 -= L_[1]*roundToNearest(d1*invL_[1]);
        if (periodic_[2]) d2 -= L_[2]*roundToNearest(d2*invL_[2]);
        return Foam::slurry::vec3(d0, d1, d2);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::evaluate
(
    const vec3* v,
    const scalar* rho
)
{
    switch (kernel_)
    {
        case kernels::kernelType::wendlandC2:
            dispatch<kernels::wendlandC2>(v, rho);
            break;
        case kernels::kernelType::wendlandC4:
            dispatch<kernels::wendlandC4>(v, rho);
            break;
        case kernels::kernelType::cubicSpline:
            dispatch<kernels::cubicSpline>(v, rho);
            break;
    }
}


std::pair<Foam::scalar, Foam::scalar>
Foam::slurry::particleModels::sph::latticeShearResponse() const
{
    switch (kernel_)
    {
        case kernels::kernelType::wendlandC4:
            return dim_ == 2
              ? latticeShearResponse<kernels::wendlandC4, 2>()
              : latticeShearResponse<kernels::wendlandC4, 3>();
        case kernels::kernelType::cubicSpline:
            return dim_ == 2
              ? latticeShearResponse<kernels::cubicSpline, 2>()
              : latticeShearResponse<kernels::cubicSpline, 3>();
        default:
            return dim_ == 2
              ? latticeShearResponse<kernels::wendlandC2, 2>()
              : latticeShearResponse<kernels::wendlandC2, 3>();
    }
}


template<template<int> class Kernel, int Dim>
Foam::scalar Foam::slurry::particleModels::sph::etaResponse() const
{
    // Isotropic (continuum) response of both viscous sums relative to the
    // Laplacian: the radial moment with and without the eta^2 term,
    // int F r^(d+3)/(r^2 + eta^2) dr / int F r^(d+1) dr (Simpson's rule)
    const Kernel<Dim> K(h_);
    const scalar eta2 = 0.01*h_*h_;
    const label n = 4000;
    const scalar dr = 2*h_/n;
    scalar num = 0, den = 0;
    for (label k = 0; k <= n; ++k)
    {
        const scalar r = k*dr;
        const scalar w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        const scalar Fr = K.F(r)*std::pow(r, Dim + 1);
        den += w*Fr;
        num += w*Fr*r*r/(r*r + eta2);
    }
    return num/den;
}


Foam::scalar Foam::slurry::particleModels::sph::etaResponse() const
{
    switch (kernel_)
    {
        case kernels::kernelType::wendlandC4:
            return dim_ == 2
              ? etaResponse<kernels::wendlandC4, 2>()
              : etaResponse<kernels::wendlandC4, 3>();
        case kernels::kernelType::cubicSpline:
            return dim_ == 2
              ? etaResponse<kernels::cubicSpline, 2>()
              : etaResponse<kernels::cubicSpline, 3>();
        default:
            return dim_ == 2
              ? etaResponse<kernels::wendlandC2, 2>()
              : etaResponse<kernels::wendlandC2, 3>();
    }
}


template<template<int> class Kernel, int Dim>
std::pair<Foam::scalar, Foam::scalar>
Foam::slurry::particleModels::sph::latticeShearResponse() const
{
    // Particle a at the origin of a full lattice, velocity v = (y^2, 0, 0):
    // the exact Laplacian is (2, 0, 0)
    const Kernel<Dim> K(h_);
    const scalar eta2 = 0.01*h_*h_;
    const scalar V = std::pow(dx_, Dim);
    const label n = label(std::ceil(2*h_/dx_)) + 1;
    const label nz = (Dim == 3) ? n : 0;
    scalar cleary = 0, morris = 0;
    for (label i = -n; i <= n; ++i)
    {
        for (label j = -n; j <= n; ++j)
        {
            for (label k = -nz; k <= nz; ++k)
            {
                const vec3 xb(i*dx_, j*dx_, k*dx_);
                const scalar r2 = xb.squaredNorm();
                if (r2 == 0 || r2 >= 4*h_*h_)
                {
                    continue;
                }
                const vec3 d = -xb;                      // x_a - x_b
                const scalar F = K.F(std::sqrt(r2));
                const vec3 vab(-xb[1]*xb[1], 0, 0);      // v_a - v_b
                cleary += 2*V*vab.dot(d)/(r2 + eta2)*F*d[0];
                morris += 2*V*F*r2/(r2 + eta2)*vab[0];
            }
        }
    }
    return {cleary/2, morris/2};
}


template<template<int> class Kernel>
void Foam::slurry::particleModels::sph::dispatch
(
    const vec3* v,
    const scalar* rho
)
{
    // With rotational periodicity the images' data follow their sources'
    v = withImages(v, vAll_);
    rho = withImages(rho, rhoAll_);

    if (dim_ == 2)
    {
        const Kernel<2> K(h_);
        wallPass(K, v, rho);
        if (!rheology_->isNewtonian())
        {
            shearRatePass(K, v, rho);
        }
        forcePass(K, v, rho);
    }
    else
    {
        const Kernel<3> K(h_);
        wallPass(K, v, rho);
        if (!rheology_->isNewtonian())
        {
            shearRatePass(K, v, rho);
        }
        forcePass(K, v, rho);
    }
}


template<class Kernel>
void Foam::slurry::particleModels::sph::wallPass
(
    const Kernel& K,
    const vec3* v,
    const scalar* rhoF
)
{
    const std::size_t nF = set_.size();
    const std::size_t nFA = nFluidAll();
    const std::size_t nW = wx0_.size();   // (the dummies; images after)
    const minimumImage separation(context_.domain);
    const vec3 g = context_.gravity + bodyForce_;   // (per unit mass)
    const verletList& list = *list_;
    const double rc2 = K.support()*K.support();

    // Fluid pressure from the densities being evaluated
    // (with a coupling the density is the superficial one, eps rho, and
    // the equation of state takes the liquid's own, rho)
    double* P = set_.get<double>("pressure").begin();
    const double* eps =
        set_.found("fluidFraction")
      ? set_.get<double>("fluidFraction").begin()
      : nullptr;
    #pragma omp parallel for schedule(static) if(nF >= parallelThreshold)
    for (std::size_t i = 0; i < nF; ++i)
    {
        P[i] = eos_.pressure(eps ? rhoF[i]/eps[i] : rhoF[i]);
    }
    const double* PA = withImages(P, pAll_);

    #pragma omp parallel for schedule(static) if(nW >= parallelThreshold)
    for (std::size_t w = 0; w < nW; ++w)
    {
        const std::size_t i = nFA + w;
        double sumW = 0, sumP = 0;
        vec3 sumV = vec3::Zero();
        vec3 sumRhoR = vec3::Zero();
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        {
            const std::size_t b = list[k];
            if (b >= nFA)
            {
                continue;
            }
            const vec3 d = separation(allX_[i], allX_[b]);
            const double r2 = d.squaredNorm();
            if (r2 >= rc2)
            {
                continue;
            }
            const double W = K.W(std::sqrt(r2));
            sumW += W;
            sumP += PA[b]*W;
            sumV += v[b]*W;
            sumRhoR += rhoF[b]*W*d;
        }
        if (sumW > 0)
        {
            wP_[w] = (sumP + (g - wa_[w]).dot(sumRhoR))/sumW;
            wvGhost_[w] = 2*wv_[w] - sumV/sumW;
        }
        else
        {
            wP_[w] = eos_.pBackground;
            wvGhost_[w] = wv_[w];
        }
        wRho_[w] = eos_.density(wP_[w]);
    }
    if (sector_)
    {
        updateDummyImages();
    }
}


template<class Kernel>
void Foam::slurry::particleModels::sph::shearRatePass
(
    const Kernel& K,
    const vec3* v,
    const scalar* rho
)
{
    const std::size_t nF = set_.size();
    const std::size_t nFA = nFluidAll();
    const minimumImage separation(context_.domain);
    const double* m = withImages(set_.get<double>("mass").begin(), massAll_);
    double* gammaDot = set_.get<double>("shearRate").begin();
    const bool correct = gradientCorrection_;
    const bool morrisWall = morrisWallVelocity_;
    const int dim = dim_;
    const verletList& list = *list_;
    const double rc2 = K.support()*K.support();

    #pragma omp parallel for schedule(static) if(nF >= parallelThreshold)
    for (std::size_t a = 0; a < nF; ++a)
    {
        Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
        Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
        for (std::size_t k = list.begin(a); k < list.end(a); ++k)
        {
            const std::size_t b = list[k];
            const vec3 d = separation(allX_[a], allX_[b]);
            const double r2 = d.squaredNorm();
            if (r2 >= rc2)
            {
                continue;
            }
            const double F = K.F(std::sqrt(r2));
            const vec3 gradW = F*d;
            double Vb;
            vec3 vb;
            if (b < nFA)
            {
                Vb = m[b]/rho[b];
                vb = v[b];
            }
            else
            {
                const std::size_t w = b - nFA;
                Vb = wMass_[w]/wRho_[w];
                if (morrisWall)
                {
                    const scalar da = std::max
                    (
                        fluidWallDist_[wWall_[w]*nF + a], 0.01*dx_
                    );
                    const scalar beta = std::min(betaMax_, 1 + wDist_[w]/da);
                    const vec3 vWa = poses_[wWall_[w]].velocityAt(allX_[a]);
                    vb = v[a] - beta*(v[a] - vWa) - (vWa - wv_[w]);
                }
                else
                {
                    vb = wvGhost_[w];
                }
            }
            G.noalias() += Vb*(vb - v[a])*gradW.transpose();
            if (correct)
            {
                M.noalias() -= Vb*d*gradW.transpose();
            }
        }
        if (correct)
        {
            if (dim == 2)
            {
                const Eigen::Matrix2d M2 = M.topLeftCorner<2, 2>();
                if (std::abs(M2.determinant()) > 1e-6)
                {
                    G.topLeftCorner<2, 2>() =
                        G.topLeftCorner<2, 2>()*M2.inverse();
                }
            }
            else if (std::abs(M.determinant()) > 1e-6)
            {
                G = G*M.inverse();
            }
        }
        const Eigen::Matrix3d D = 0.5*(G + G.transpose());
        gammaDot[a] = std::sqrt(2*D.cwiseProduct(D).sum());
    }

    rheology_->correct(gammaDot, set_.get<double>("viscosity").begin(), nF);
}


template<class Kernel>
void Foam::slurry::particleModels::sph::forcePass
(
    const Kernel& K,
    const vec3* v,
    const scalar* rho
)
{
    const std::size_t nF = set_.size();
    const std::size_t nFA = nFluidAll();
    const minimumImage separation(context_.domain);
    const vec3 g = context_.gravity + bodyForce_;   // (per unit mass)
    const double* m = withImages(set_.get<double>("mass").begin(), massAll_);
    const double* P = withImages(set_.get<double>("pressure").begin(), pAll_);
    const double* mu = withImages(set_.get<double>("viscosity").begin(), muAll_);
    vec3* acc = set_.get<vec3>("acceleration").begin();
    double* drho = set_.get<double>("densityRate").begin();

    const double eta2 = 0.01*h_*h_;
    const double xi = xi_;
    const bool morris = (viscous_ == viscousForm::morris);
    const bool morrisWall = morrisWallVelocity_;
    const double diffusion = 2*delta_*h_*eos_.c0;
    const label nWalls = walls_.size();
    const verletList& list = *list_;
    const double rc2 = K.support()*K.support();

    // With a coupling the density is the superficial one, eps rho, which
    // varies with the solids and not with the pressure: the pressure term
    // takes the volume form (p_a + p_b)/(rho_a rho_b), whose sum vanishes
    // for a uniform pressure whatever eps (the form p/rho^2 would push the
    // liquid along grad eps by p grad(eps rho)/(eps rho)^2)
    const bool volumeForm = set_.found("fluidFraction");
    const double* epsF =
        volumeForm ? set_.get<double>("fluidFraction").begin() : nullptr;

    std::vector<vec3> centres(nWalls);
    for (label w = 0; w < nWalls; ++w)
    {
        centres[w] = walls_[w].torqueCentre();
    }
    // Loads of each thread, summed in thread order after the sweep (a
    // critical section would add them in arrival order: last bits varying
    // from run to run)
    int maxThreads = 1;
    #ifdef _OPENMP
    maxThreads = omp_get_max_threads();
    #endif
    std::vector<std::vector<wallLoad>> threadLoads
    (
        maxThreads, std::vector<wallLoad>(nWalls)
    );

    #pragma omp parallel if(nF >= parallelThreshold)
    {
        int thread = 0;
        #ifdef _OPENMP
        thread = omp_get_thread_num();
        #endif
        std::vector<wallLoad>& local = threadLoads[thread];

        #pragma omp for schedule(static)
        for (std::size_t a = 0; a < nF; ++a)
        {
            const double rhoA = rho[a];
            const double pA = P[a]/(rhoA*rhoA);
            const double muA = mu[a];
            const vec3& vA = v[a];
            vec3 accA = g;
            double drhoA = 0;

            for (std::size_t k = list.begin(a); k < list.end(a); ++k)
            {
                const std::size_t b = list[k];
                const vec3 d = separation(allX_[a], allX_[b]);
                const double r2 = d.squaredNorm();
                if (r2 >= rc2)
                {
                    continue;
                }
                const double F = K.F(std::sqrt(r2));
                const vec3 gradW = F*d;

                const bool isWall = (b >= nFA);
                const std::size_t w = b - nFA;
                const double mB = isWall ? wMass_[w] : m[b];
                const double rhoB = isWall ? wRho_[w] : rho[b];
                const double pB = (isWall ? wP_[w] : P[b])/(rhoB*rhoB);
                const double muB = isWall ? muA : mu[b];
                const vec3& vCont = isWall ? wv_[w] : v[b];
                vec3 vAB = vA - (isWall ? wvGhost_[w] : v[b]);
                if (isWall && morrisWall)
                {
                    // Linear extrapolation of the velocity relative to the
                    // wall's rigid motion, plus the rigid part itself
                    const scalar da = std::max
                    (
                        fluidWallDist_[wWall_[w]*nF + a], 0.01*dx_
                    );
                    const scalar beta = std::min(betaMax_, 1 + wDist_[w]/da);
                    const vec3 vWa = poses_[wWall_[w]].velocityAt(allX_[a]);
                    vAB = beta*(vA - vWa) + (vWa - wv_[w]);
                }

                drhoA += mB*(vA - vCont).dot(gradW);
                if (diffusion > 0 && !isWall)
                {
                    // (coupled: diffuse the liquid's own density, not the
                    // superficial one, which follows the solids)
                    const double dRho =
                        epsF
                      ? epsF[a]*(rho[b]/epsF[b] - rhoA/epsF[a])
                      : rhoB - rhoA;
                    drhoA -= diffusion*(mB/rhoB)*dRho*F*r2/(r2 + eta2);
                }

                const vec3 aP =
                    volumeForm
                  ? vec3
                    (
                        -mB*(P[a] + (isWall ? wP_[w] : P[b]))
                       /(rhoA*rhoB)*gradW
                    )
                  : vec3(-mB*(pA + pB)*gradW);
                vec3 aV;
                if (morris)
                {
                    aV = (xi*mB*(muA + muB)/(rhoA*rhoB)*F*r2/(r2 + eta2))*vAB;
                }
                else
                {
                    const double muHarm =
                        (muA + muB > 0) ? 4*muA*muB/(muA + muB) : 0;
                    aV =
                        (mB*xi*muHarm/(rhoA*rhoB)*vAB.dot(d)/(r2 + eta2))
                       *gradW;
                }
                accA += aP + aV;

                if (isWall)
                {
                    // Force of the fluid particle on the wall particle
                    wallLoad& L = local[wWall_[w]];
                    const vec3 fP = -m[a]*aP;
                    const vec3 fV = -m[a]*aV;
                    const vec3 arm = allX_[b] - centres[wWall_[w]];
                    L.forcePressure += fP;
                    L.forceViscous += fV;
                    L.torquePressure += arm.cross(fP);
                    L.torqueViscous += arm.cross(fV);
                }
            }

            acc[a] = accA;
            drho[a] = drhoA;
        }

    }

    std::vector<wallLoad> total(nWalls);
    for (const std::vector<wallLoad>& local : threadLoads)
    {
        for (label w = 0; w < nWalls; ++w)
        {
            total[w] += local[w];
        }
    }
    loads_ = total;
}


// ************************************************************************* //
