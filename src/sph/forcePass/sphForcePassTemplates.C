/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphForcePass.H"
#include "fluidSums.H"
#include "noSlipVelocity.H"

#ifdef _OPENMP
    #include <omp.h>
#endif

// * * * * * * * * * * * * * * * * Row scratch * * * * * * * * * * * * * * * //

template<class Kernel, class Viscous>
void Foam::slurry::sphForcePass<Kernel, Viscous>::rowScratch::reserve
(
    const std::size_t rowLength
)
{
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
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Kernel, class Viscous>
void Foam::slurry::sphForcePass<Kernel, Viscous>::splitRow
(
    const std::size_t a,
    rowScratch& s,
    std::size_t& nFluid,
    std::size_t& nNear
) const
{
    // The neighbours within the support, picked without a branch (about a
    // third of a row is skin, in an order no branch predictor learns): the
    // fluid ones (first in the ascending row) apart from the dummies
    const verletList& list = list_;
    const std::size_t nFA = fluid_.nFluidAll;
    const double rc2 = c_.rc2;
    const vec3& xA = fluid_.x[a];
    const std::size_t k0 = list.begin(a);
    const std::size_t rowLength = list.end(a) - k0;
    s.reserve(rowLength);

    // The separations of the whole row, vectorised (gathers of the
    // neighbours' positions), then the compaction
    {
        const double Lp0 = separation_.period(0);
        const double iLp0 = separation_.inversePeriod(0);
        const double Lp1 = separation_.period(1);
        const double iLp1 = separation_.inversePeriod(1);
        const double Lp2 = separation_.period(2);
        const double iLp2 = separation_.inversePeriod(2);
        const double* __restrict X = fluid_.x[0].data();
        double* __restrict tx = s.tDx.data();
        double* __restrict ty = s.tDy.data();
        double* __restrict tz = s.tDz.data();
        double* __restrict tr = s.tR2.data();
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
    nFluid = 0;
    nNear = 0;
    for (std::size_t k = 0; k < rowLength; ++k)
    {
        const std::uint32_t b = list[k0 + k];
        const double r2 = s.tR2[k];
        const bool within = (r2 < rc2);
        if (b < nFA)
        {
            s.fB[nFluid] = b;
            s.fDx[nFluid] = s.tDx[k];
            s.fDy[nFluid] = s.tDy[k];
            s.fDz[nFluid] = s.tDz[k];
            s.fR2[nFluid] = r2;
            nFluid += within;
        }
        else
        {
            s.nearB[nNear] = b;
            s.nearD[nNear] = vec3(s.tDx[k], s.tDy[k], s.tDz[k]);
            s.nearR2[nNear] = r2;
            nNear += within;
        }
    }
}


template<class Kernel, class Viscous>
inline Foam::slurry::vec3
Foam::slurry::sphForcePass<Kernel, Viscous>::dummyRelativeVelocity
(
    const std::size_t a,
    const std::size_t w,
    const vec3& vA
) const
{
    const dummyFields& W = dummies_;
    if (!c_.morrisWall)
    {
        return vA - W.vGhost[w];
    }
    // Linear extrapolation of the velocity relative to the wall's rigid
    // motion, plus the rigid part itself
    const scalar beta = morrisBeta
    (
        W.fluidDistance[W.wall[w]*fluid_.nFluid + a], W.depth[w],
        c_.minWallDistance, c_.betaMax
    );
    const vec3 vWa = W.poses[W.wall[w]].velocityAt(fluid_.x[a]);
    return beta*(vA - vWa) + (vWa - W.v[w]);
}


template<class Kernel, class Viscous>
inline void Foam::slurry::sphForcePass<Kernel, Viscous>::addWallLoad
(
    const std::size_t a,
    const std::size_t b,
    const vec3& aP,
    const vec3& aV,
    std::vector<wallLoad>& loads
) const
{
    // Force of the fluid particle on the wall particle
    const int wi = dummies_.wall[b - fluid_.nFluidAll];
    wallLoad& L = loads[wi];
    const double mA = fluid_.m[a];
    const vec3 fP = -mA*aP;
    const vec3 fV = -mA*aV;
    const vec3 arm = fluid_.x[b] - fields_.centres[wi];
    L.forcePressure += fP;
    L.forceViscous += fV;
    L.torquePressure += arm.cross(fP);
    L.torqueViscous += arm.cross(fV);
    if (fields_.suspensionShare)
    {
        const vec3 fS = fields_.suspensionShare[a]*fV;
        L.forceSuspension += fS;
        L.torqueSuspension += arm.cross(fS);
    }
}


template<class Kernel, class Viscous>
void Foam::slurry::sphForcePass<Kernel, Viscous>::nearSums
(
    const std::size_t a,
    const pairParticle& A,
    const rowScratch& s,
    const std::size_t nNear,
    vec3& accA,
    double& drhoA,
    std::vector<wallLoad>& loads
) const
{
    const std::size_t nF = fluid_.nFluid;
    const std::size_t nFA = fluid_.nFluidAll;
    const double* m = fluid_.m;
    const double* rho = fluid_.rho;
    const vec3* v = fluid_.v;
    const double* P = fields_.P;
    const double* mu = fields_.mu;
    const double* pr2 = fields_.pOverRho2;
    const double* mr = fields_.mOverRho;
    const double* epsF = fields_.eps;
    const double* muWall = fields_.muWall;
    const dummyFields& W = dummies_;
    const double eta2 = c_.eta2;
    const double diffusion = c_.diffusion;
    const vec3& vA = A.v;
    const double rhoA = A.rho;

    for (std::size_t q = 0; q < nNear; ++q)
    {
        const std::size_t b = s.nearB[q];
        const vec3& d = s.nearD[q];
        const double r2 = s.nearR2[q];
        const double F = K_.F(std::sqrt(r2));
        const vec3 gradW = F*d;

        const bool isWall = (b >= nFA);
        const std::size_t w = b - nFA;
        const double mB = isWall ? W.mass[w] : m[b];
        const double rhoB = isWall ? W.rho[w] : rho[b];
        const double mBrB = mr[b];      // m_b/rho_b
        const double muB =
            isWall ? (muWall ? muWall[W.wall[w]*nF + a] : A.mu) : mu[b];
        const vec3& vCont = isWall ? W.v[w] : v[b];
        const vec3 vAB =
            isWall ? dummyRelativeVelocity(a, w, vA) : vec3(vA - v[b]);

        drhoA += mB*(vA - vCont).dot(gradW);
        if (diffusion > 0 && !isWall)
        {
            // (coupled: diffuse the liquid's own density, not the
            // superficial one, which follows the solids)
            const double dRho =
                epsF
              ? epsF[a]*(rho[b]/epsF[b] - rhoA/epsF[a])
              : rhoB - rhoA;
            drhoA -= densityDiffusionTerm(diffusion, mBrB, dRho, F, r2, eta2);
        }

        const vec3 aP =
            c_.volumeForm
          ? vec3
            (
                volumePressureCoefficient
                (
                    mBrB, P[a], isWall ? W.p[w] : P[b], A.invRho
                )*gradW
            )
          : vec3(pressureCoefficient(mB, A.pOverRho2, pr2[b])*gradW);
        const vec3 aV = Viscous::acceleration
        (
            Viscous::coefficient
            (
                c_.xi, A.mu, muB, mBrB, A.invRho, F, vAB.dot(d), r2, eta2
            ),
            gradW,
            vAB
        );
        accA += aP + aV;

        if (isWall)
        {
            addWallLoad(a, b, aP, aV, loads);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Kernel, class Viscous>
Foam::slurry::sphForcePass<Kernel, Viscous>::sphForcePass
(
    const Kernel& K,
    const verletList& list,
    const minimumImage& separation,
    const sphPairFields& fluid,
    const dummyFields& dummies,
    const forceFields& fields,
    const forceConstants& c
)
:
    K_(K),
    list_(list),
    separation_(separation),
    fluid_(fluid),
    dummies_(dummies),
    fields_(fields),
    c_(c)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Kernel, class Viscous>
void Foam::slurry::sphForcePass<Kernel, Viscous>::particle
(
    const std::size_t a,
    rowScratch& s,
    vec3* acc,
    double* drho,
    std::vector<wallLoad>& loads
) const
{
    const double rhoA = fluid_.rho[a];
    const pairParticle A
    {
        fluid_.v[a], rhoA, 1/rhoA, fields_.pOverRho2[a], fields_.mu[a]
    };
    vec3 accA = c_.g;
    double drhoA = 0;

    std::size_t nFluid = 0, nNear = 0;
    splitRow(a, s, nFluid, nNear);

    if (!c_.volumeForm && !fields_.eps)
    {
        // Fluid neighbours, vectorised across the neighbours
        const fluidRow row
        {
            nFluid, s.fB.data(), s.fDx.data(), s.fDy.data(), s.fDz.data(),
            s.fR2.data()
        };
        fluidSums<Kernel, Viscous>
        (
            K_, row, A, fluid_.m, fluid_.rho, fluid_.v, fields_, c_,
            accA, drhoA
        );
    }
    else
    {
        // (coupled: the scalar loop takes the fluid too)
        for (std::size_t q = 0; q < nFluid; ++q)
        {
            s.nearB[nNear] = s.fB[q];
            s.nearD[nNear] = vec3(s.fDx[q], s.fDy[q], s.fDz[q]);
            s.nearR2[nNear] = s.fR2[q];
            ++nNear;
        }
    }

    nearSums(a, A, s, nNear, accA, drhoA, loads);

    acc[a] = accA;
    drho[a] = drhoA;
}


template<class Kernel, class Viscous>
void Foam::slurry::sphForcePass<Kernel, Viscous>::evaluate
(
    vec3* acc,
    double* drho,
    const label nWalls,
    std::vector<wallLoad>& loads
) const
{
    const std::size_t nF = fluid_.nFluid;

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

    #pragma omp parallel if(nF >= neighbourThreshold)
    {
        int thread = 0;
        #ifdef _OPENMP
        thread = omp_get_thread_num();
        #endif
        std::vector<wallLoad>& local = threadLoads[thread];
        rowScratch s;

        #pragma omp for schedule(static)
        for (std::size_t a = 0; a < nF; ++a)
        {
            particle(a, s, acc, drho, local);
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
    loads = total;
}


// ************************************************************************* //
