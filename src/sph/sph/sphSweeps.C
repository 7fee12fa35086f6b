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

    //- The period of axis k and its inverse, both zero where the axis is
    //  not periodic (d - 0*round(d*0) = d exactly: the branch-free form
    //  of the vector loops gives the same bits)
    double period(const int k) const { return periodic_[k] ? L_[k] : 0; }
    double inversePeriod(const int k) const
    {
        return periodic_[k] ? invL_[k] : 0;
    }

    static double nearest(const double s) { return roundToNearest(s); }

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


//- Size of the polynomial basis of the least-squares velocity fits
//  (shearRatePass): the monomials of degree 1 to order in dim dimensions
//  (2D: 5 quadratic, 9 cubic; 3D: 9, 19)
constexpr int maxMonomials = 19;

inline int nMonomials(const int dim, const int order)
{
    return dim == 2 ? (order == 2 ? 5 : 9) : (order == 2 ? 9 : 19);
}

//- The monomials of s (= r/h) of degree 1 to order, the linear ones first
inline void monomials
(
    const Foam::slurry::vec3& s,
    const int dim,
    const int order,
    Eigen::Matrix<double, maxMonomials, 1>& q
)
{
    int k = 0;
    for (int i = 0; i < dim; ++i)
    {
        q[k++] = s[i];
    }
    for (int i = 0; i < dim; ++i)
    {
        for (int j = i; j < dim; ++j)
        {
            q[k++] = s[i]*s[j];
        }
    }
    if (order == 3)
    {
        for (int i = 0; i < dim; ++i)
        {
            for (int j = i; j < dim; ++j)
            {
                for (int l = j; l < dim; ++l)
                {
                    q[k++] = s[i]*s[j]*s[l];
                }
            }
        }
    }
}

//- Derivatives dq_k/ds_l of the monomials (rows k as in monomials())
inline void monomialDerivatives
(
    const Foam::slurry::vec3& s,
    const int dim,
    const int order,
    Eigen::Matrix<double, maxMonomials, 3>& dq
)
{
    dq.setZero();
    int k = 0;
    for (int i = 0; i < dim; ++i)
    {
        dq(k++, i) = 1;
    }
    for (int i = 0; i < dim; ++i)
    {
        for (int j = i; j < dim; ++j)
        {
            dq(k, i) += s[j];
            dq(k, j) += s[i];
            ++k;
        }
    }
    if (order == 3)
    {
        for (int i = 0; i < dim; ++i)
        {
            for (int j = i; j < dim; ++j)
            {
                for (int l = j; l < dim; ++l)
                {
                    dq(k, i) += s[j]*s[l];
                    dq(k, j) += s[i]*s[l];
                    dq(k, l) += s[i]*s[j];
                    ++k;
                }
            }
        }
    }
}

//- Gradient of a velocity field from the normal equations of its
//  least-squares polynomial fit: A = sum w q q^T (lower triangle),
//  B = sum w q (v_b - v_a)^T over the neighbours, q the N monomials of
//  r/h (the linear ones first); the rows of the solution for the linear
//  monomials, over h, are the gradient; coeffs holds the whole solution.
//  False (G untouched) where A is singular or badly conditioned
template<int N>
bool fitGradient
(
    const Eigen::Matrix<double, maxMonomials, maxMonomials>& A,
    const Eigen::Matrix<double, maxMonomials, 3>& B,
    const int dim,
    const double invH,
    Eigen::Matrix3d& G,
    Eigen::Matrix<double, maxMonomials, 3>& coeffs
)
{
    const Eigen::Matrix<double, N, N> AN = A.topLeftCorner<N, N>();
    const Eigen::LLT<Eigen::Matrix<double, N, N>, Eigen::Lower> llt(AN);
    if (llt.info() != Eigen::Success || !(llt.rcond() > 1e-10))
    {
        return false;
    }
    const Eigen::Matrix<double, N, 3> X = llt.solve(B.topRows<N>());
    coeffs.setZero();
    coeffs.topRows<N>() = X;
    G.setZero();
    for (int j = 0; j < dim; ++j)
    {
        for (int i = 0; i < 3; ++i)
        {
            G(i, j) = X(j, i)*invH;      // dv_i/dx_j
        }
    }
    return true;
}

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
    #pragma omp parallel for schedule(static) if(nF >= neighbourThreshold)
    for (std::size_t i = 0; i < nF; ++i)
    {
        P[i] = eos_.pressure(eps ? rhoF[i]/eps[i] : rhoF[i]);
    }
    const double* PA = withImages(P, pAll_);

    #pragma omp parallel for schedule(static) if(nW >= neighbourThreshold)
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
    const bool correct = (shearRateForm_ == shearRateForm::kernelGradient);
    const int fitOrder =
        shearRateForm_ == shearRateForm::quadraticFit ? 2
      : shearRateForm_ == shearRateForm::cubicFit ? 3
      : 0;
    const bool fit = (fitOrder > 0);
    const int nq = fit ? nMonomials(dim_, fitOrder) : 0;

    // The fits' shear rate midway to each wall, per wall and fluid
    // particle (the particle's own where it sees no dummy of that wall)
    const label nWalls = walls_.size();
    if (fit)
    {
        wallShearRate_.resize(nWalls*nF);
        wallViscosity_.resize(nWalls*nF);
    }
    else
    {
        wallShearRate_.clear();
        wallViscosity_.clear();
    }
    constexpr int maxWallsSeen = 4;
    const bool morrisWall = morrisWallVelocity_;
    const int dim = dim_;
    const verletList& list = *list_;
    const double rc2 = K.support()*K.support();
    const double invH = 1/h_;

    #pragma omp parallel for schedule(static) if(nF >= neighbourThreshold)
    for (std::size_t a = 0; a < nF; ++a)
    {
        Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
        Eigen::Matrix3d M = Eigen::Matrix3d::Zero();

        // quadraticFit, cubicFit: normal equations of the fit
        Eigen::Matrix<double, maxMonomials, maxMonomials> A;
        Eigen::Matrix<double, maxMonomials, 3> B;
        Eigen::Matrix<double, maxMonomials, 1> q;
        if (fit)
        {
            A.setZero();
            B.setZero();
            q.setZero();
        }
        // The walls whose dummies a sees, with the weighted sum of the
        // points (over h, from a) where the segments to them cross it
        int wallSeen[maxWallsSeen];
        double wallWeight[maxWallsSeen];
        vec3 wallPoint[maxWallsSeen];
        int nWallsSeen = 0;

        for (std::size_t k = list.begin(a); k < list.end(a); ++k)
        {
            const std::size_t b = list[k];
            const vec3 d = separation(allX_[a], allX_[b]);
            const double r2 = d.squaredNorm();
            if (r2 >= rc2)
            {
                continue;
            }
            const double r = std::sqrt(r2);
            if (fit)
            {
                // Sample: a fluid neighbour, or the wall where the segment
                // to a dummy crosses it (no-slip: the wall's velocity)
                double Vb;
                vec3 s, dv;
                if (b < nFA)
                {
                    Vb = m[b]/rho[b];
                    s = -d;
                    dv = v[b] - v[a];
                }
                else
                {
                    const std::size_t w = b - nFA;
                    Vb = wMass_[w]/wRho_[w];
                    const scalar da = std::max
                    (
                        fluidWallDist_[wWall_[w]*nF + a], 0.01*dx_
                    );
                    s = -(da/(da + wDist_[w]))*d;
                    dv =
                        poses_[wWall_[w]].velocityAt(allX_[a] + s) - v[a];
                }
                s *= invH;
                const double wt = Vb*K.W(r);
                if (b >= nFA)
                {
                    const int wi = wWall_[b - nFA];
                    int j = 0;
                    while (j < nWallsSeen && wallSeen[j] != wi)
                    {
                        ++j;
                    }
                    if (j == nWallsSeen && j < maxWallsSeen)
                    {
                        wallSeen[j] = wi;
                        wallWeight[j] = 0;
                        wallPoint[j] = vec3::Zero();
                        ++nWallsSeen;
                    }
                    if (j < nWallsSeen)
                    {
                        wallWeight[j] += wt;
                        wallPoint[j] += wt*s;
                    }
                }
                monomials(s, dim, fitOrder, q);
                A.topLeftCorner(nq, nq).template selfadjointView<Eigen::Lower>()
                    .rankUpdate(q.head(nq), wt);
                B.topRows(nq).noalias() += wt*q.head(nq)*dv.transpose();
            }
            const double F = K.F(r);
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
        if (fit)
        {
            // (the SPH gradient G stays where the fit is singular)
            Eigen::Matrix3d Gfit;
            Eigen::Matrix<double, maxMonomials, 3> X;
            const bool ok =
                nq == 5 ? fitGradient<5>(A, B, dim, invH, Gfit, X)
              : nq == 9 ? fitGradient<9>(A, B, dim, invH, Gfit, X)
              : fitGradient<19>(A, B, dim, invH, Gfit, X);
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
                Eigen::Matrix<double, maxMonomials, 3> dq;
                for (int j = 0; j < nWallsSeen; ++j)
                {
                    monomialDerivatives
                    (
                        wallPoint[j]/(2*wallWeight[j]), dim, fitOrder, dq
                    );
                    // Gw(i, l) = dv_i/dx_l = sum_k X(k, i) dq(k, l)/h
                    const Eigen::Matrix3d Gw = invH*X.transpose()*dq;
                    const Eigen::Matrix3d Dw = 0.5*(Gw + Gw.transpose());
                    wallShearRate_[wallSeen[j]*nF + a] =
                        std::sqrt(2*Dw.cwiseProduct(Dw).sum());
                }
            }
        }
        else if (correct)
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
    if (fit)
    {
        rheology_->correct
        (
            wallShearRate_.data(), wallViscosity_.data(), nWalls*nF
        );
    }
}


namespace
{

//- The momentum and continuity sums of one fluid particle over its fluid
//  neighbours within the support (not coupled: the density is the
//  liquid's own), in a loop the compiler vectorises across neighbours
template<class Kernel>
inline void fluidSums
(
    const Kernel& K,
    const std::size_t n,
    const std::uint32_t* __restrict B,
    const double* __restrict Dx,
    const double* __restrict Dy,
    const double* __restrict Dz,
    const double* __restrict R2,
    const Foam::slurry::vec3& vA,
    const double rhoA,
    const double pA,
    const double muA,
    const double invRhoA,
    const double* __restrict m,
    const double* __restrict rho,
    const double* __restrict pr2,
    const double* __restrict mr,
    const double* __restrict mu,
    const Foam::slurry::vec3* v,
    const bool morris,
    const double xi,
    const double eta2,
    const double diffusion,
    Foam::slurry::vec3& acc,
    double& drhoOut
)
{
    static_assert
    (
        sizeof(Foam::slurry::vec3) == 3*sizeof(double),
        "vec3 is three packed doubles"
    );
    const double* __restrict V = v[0].data();
    const double vAx = vA[0], vAy = vA[1], vAz = vA[2];
    double ax = 0, ay = 0, az = 0, dr = 0;

    if (!morris)
    {
        #pragma omp simd reduction(+:ax, ay, az, dr)
        for (std::size_t q = 0; q < n; ++q)
        {
            const std::size_t b = B[q];
            const double r2 = R2[q];
            const double F = K.F(std::sqrt(r2));
            const double gx = F*Dx[q], gy = F*Dy[q], gz = F*Dz[q];
            const double vx = vAx - V[3*b];
            const double vy = vAy - V[3*b + 1];
            const double vz = vAz - V[3*b + 2];
            const double mB = m[b];
            const double muB = mu[b];
            dr += mB*(vx*gx + vy*gy + vz*gz);
            const double muSum = muA + muB;
            const double muHarm =
                muSum > 0 ? 4*muA*muB/muSum : 0;
            const double s =
                -mB*(pA + pr2[b])
              + xi*muHarm*mr[b]*invRhoA
               *(vx*Dx[q] + vy*Dy[q] + vz*Dz[q])/(r2 + eta2);
            ax += s*gx;
            ay += s*gy;
            az += s*gz;
        }
    }
    else
    {
        #pragma omp simd reduction(+:ax, ay, az, dr)
        for (std::size_t q = 0; q < n; ++q)
        {
            const std::size_t b = B[q];
            const double r2 = R2[q];
            const double F = K.F(std::sqrt(r2));
            const double gx = F*Dx[q], gy = F*Dy[q], gz = F*Dz[q];
            const double vx = vAx - V[3*b];
            const double vy = vAy - V[3*b + 1];
            const double vz = vAz - V[3*b + 2];
            const double mB = m[b];
            dr += mB*(vx*gx + vy*gy + vz*gz);
            const double sP = -mB*(pA + pr2[b]);
            const double sV =
                xi*(muA + mu[b])*mr[b]*invRhoA*F*r2/(r2 + eta2);
            ax += sP*gx + sV*vx;
            ay += sP*gy + sV*vy;
            az += sP*gz + sV*vz;
        }
    }

    if (diffusion > 0)
    {
        #pragma omp simd reduction(+:dr)
        for (std::size_t q = 0; q < n; ++q)
        {
            const std::size_t b = B[q];
            const double r2 = R2[q];
            const double F = K.F(std::sqrt(r2));
            dr -= diffusion*mr[b]*(rho[b] - rhoA)*F*r2/(r2 + eta2);
        }
    }

    acc += Foam::slurry::vec3(ax, ay, az);
    drhoOut += dr;
}

} // End anonymous namespace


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
    // quadraticFit, cubicFit: a dummy carries the viscosity of the wall
    // shear rate of the fit (else that of the fluid particle)
    const double* muWall =
        wallViscosity_.size() == std::size_t(nWalls)*nF
      ? wallViscosity_.data()
      : nullptr;
    const verletList& list = *list_;
    const double rc2 = K.support()*K.support();
    const double Lp0 = separation.period(0), iLp0 = separation.inversePeriod(0);
    const double Lp1 = separation.period(1), iLp1 = separation.inversePeriod(1);
    const double Lp2 = separation.period(2), iLp2 = separation.inversePeriod(2);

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

    // Per particle once, not per pair: p/rho^2 and m/rho (fluid with its
    // images, then the dummies), so that a pair costs two divisions
    // (the harmonic mean and 1/(r^2 + eta^2)) instead of four
    const std::size_t nW = wP_.size();
    pOverRho2_.resize(nFA + nW);
    mOverRho_.resize(nFA + nW);
    double* pr2 = pOverRho2_.data();
    double* mr = mOverRho_.data();
    #pragma omp parallel for schedule(static) if(nFA >= neighbourThreshold)
    for (std::size_t b = 0; b < nFA; ++b)
    {
        pr2[b] = P[b]/(rho[b]*rho[b]);
        mr[b] = m[b]/rho[b];
    }
    for (std::size_t w = 0; w < nW; ++w)
    {
        pr2[nFA + w] = wP_[w]/(wRho_[w]*wRho_[w]);
        mr[nFA + w] = wMass_[w]/wRho_[w];
    }

    #pragma omp parallel if(nF >= neighbourThreshold)
    {
        int thread = 0;
        #ifdef _OPENMP
        thread = omp_get_thread_num();
        #endif
        std::vector<wallLoad>& local = threadLoads[thread];

        // The neighbours of a within the support: fluid (with images) as
        // structure of arrays for the vector loop, dummies apart
        std::vector<std::uint32_t> fB;
        std::vector<double> fDx, fDy, fDz, fR2;
        std::vector<std::uint32_t> nearB;
        std::vector<vec3> nearD;
        std::vector<double> nearR2;
        std::vector<double> tDx, tDy, tDz, tR2;

        #pragma omp for schedule(static)
        for (std::size_t a = 0; a < nF; ++a)
        {
            const double rhoA = rho[a];
            const double invRhoA = 1/rhoA;
            const double pA = pr2[a];
            const double muA = mu[a];
            const vec3& vA = v[a];
            vec3 accA = g;
            double drhoA = 0;

            // First the neighbours within the support, picked without a
            // branch (about a third of a row is skin, in an order no
            // branch predictor learns): the fluid ones (first in the
            // ascending row) apart from the dummies
            const vec3& xA = allX_[a];
            const std::size_t k0 = list.begin(a);
            const std::size_t rowLength = list.end(a) - k0;
            if (fB.size() < rowLength)
            {
                fB.resize(rowLength);
                fDx.resize(rowLength);
                fDy.resize(rowLength);
                fDz.resize(rowLength);
                fR2.resize(rowLength);
                nearB.resize(rowLength);
                nearD.resize(rowLength);
                nearR2.resize(rowLength);
                tDx.resize(rowLength);
                tDy.resize(rowLength);
                tDz.resize(rowLength);
                tR2.resize(rowLength);
            }
            // The separations of the whole row, vectorised (gathers of
            // the neighbours' positions), then the compaction
            {
                const double* __restrict X = allX_[0].data();
                double* __restrict tx = tDx.data();
                double* __restrict ty = tDy.data();
                double* __restrict tz = tDz.data();
                double* __restrict tr = tR2.data();
                const double xa = xA[0], ya = xA[1], za = xA[2];
                #pragma omp simd
                for (std::size_t k = 0; k < rowLength; ++k)
                {
                    const std::size_t b = list[k0 + k];
                    double d0 = xa - X[3*b];
                    double d1 = ya - X[3*b + 1];
                    double d2 = za - X[3*b + 2];
                    d0 -= Lp0*minimumImage::nearest(d0*iLp0);
                    d1 -= Lp1*minimumImage::nearest(d1*iLp1);
                    d2 -= Lp2*minimumImage::nearest(d2*iLp2);
                    tx[k] = d0;
                    ty[k] = d1;
                    tz[k] = d2;
                    tr[k] = d0*d0 + d1*d1 + d2*d2;
                }
            }
            std::size_t nFluid = 0;
            std::size_t nNear = 0;
            for (std::size_t k = 0; k < rowLength; ++k)
            {
                const std::uint32_t b = list[k0 + k];
                const double r2 = tR2[k];
                const bool within = (r2 < rc2);
                if (b < nFA)
                {
                    fB[nFluid] = b;
                    fDx[nFluid] = tDx[k];
                    fDy[nFluid] = tDy[k];
                    fDz[nFluid] = tDz[k];
                    fR2[nFluid] = r2;
                    nFluid += within;
                }
                else
                {
                    nearB[nNear] = b;
                    nearD[nNear] = vec3(tDx[k], tDy[k], tDz[k]);
                    nearR2[nNear] = r2;
                    nNear += within;
                }
            }

            if (!volumeForm && !epsF)
            {
                // Fluid neighbours, vectorised across the neighbours
                // (lanes of the machine's SIMD width; the sums' order
                // depends on the list of neighbours within the support
                // only, not on the skin or on when the list was built)
                fluidSums
                (
                    K, nFluid, fB.data(), fDx.data(), fDy.data(), fDz.data(),
                    fR2.data(), vA, rhoA, pA, muA, invRhoA, m, rho, pr2, mr,
                    mu, v, morris, xi, eta2, diffusion, accA, drhoA
                );
            }
            else
            {
                // (coupled: the generic loop below takes the fluid too)
                for (std::size_t q = 0; q < nFluid; ++q)
                {
                    nearB[nNear] = fB[q];
                    nearD[nNear] = vec3(fDx[q], fDy[q], fDz[q]);
                    nearR2[nNear] = fR2[q];
                    ++nNear;
                }
            }

            {
                for (std::size_t q = 0; q < nNear; ++q)
                {
                    const std::size_t b = nearB[q];
                    const vec3& d = nearD[q];
                    const double r2 = nearR2[q];
                    const double F = K.F(std::sqrt(r2));
                    const vec3 gradW = F*d;

                    const bool isWall = (b >= nFA);
                    const std::size_t w = b - nFA;
                    const double mB = isWall ? wMass_[w] : m[b];
                    const double rhoB = isWall ? wRho_[w] : rho[b];
                    const double pB = pr2[b];
                    const double mBrB = mr[b];      // m_b/rho_b
                    const double muB =
                        isWall
                      ? (muWall ? muWall[wWall_[w]*nF + a] : muA)
                      : mu[b];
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
                        drhoA -= diffusion*mBrB*dRho*F*r2/(r2 + eta2);
                    }

                    const vec3 aP =
                        volumeForm
                      ? vec3
                        (
                            -mBrB*(P[a] + (isWall ? wP_[w] : P[b]))
                           *invRhoA*gradW
                        )
                      : vec3(-mB*(pA + pB)*gradW);
                    vec3 aV;
                    if (morris)
                    {
                        aV = (xi*(muA + muB)*mBrB*invRhoA*F*r2/(r2 + eta2))*vAB;
                    }
                    else
                    {
                        const double muHarm =
                            (muA + muB > 0) ? 4*muA*muB/(muA + muB) : 0;
                        aV =
                            (xi*muHarm*mBrB*invRhoA*vAB.dot(d)/(r2 + eta2))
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
