/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "implicitViscousTerm.H"
#include "noSlipVelocity.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Kernel, class Viscous>
void Foam::slurry::implicitViscousTerm<Kernel, Viscous>::accelerations
(
    const vec3* vAll,
    const bool withConstants,
    vec3* acc
) const
{
    const std::size_t nF = fluid_.nFluid;
    #pragma omp parallel for schedule(static) if(nF >= neighbourThreshold)
    for (std::size_t a = 0; a < nF; ++a)
    {
        const std::size_t k0 = list_.begin(a);
        const std::size_t kF = k0 + p_.nFluidPairs[a];
        const std::size_t kW = kF + p_.nWallPairs[a];
        const vec3 vA = vAll[a];
        vec3 accA = vec3::Zero();
        for (std::size_t k = k0; k < kF; ++k)
        {
            accA += p_.s[k]*project(p_.r[k], vA - vAll[p_.b[k]]);
        }
        for (std::size_t k = kF; k < kW; ++k)
        {
            const vec3 vAW =
                withConstants ? vec3(p_.beta[k]*vA + p_.g[k]) : vec3(p_.beta[k]*vA);
            accA += p_.s[k]*project(p_.r[k], vAW);
        }
        acc[a] = accA;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Kernel, class Viscous>
Foam::slurry::implicitViscousTerm<Kernel, Viscous>::implicitViscousTerm
(
    const Kernel& K,
    const verletList& list,
    const minimumImage& separation,
    const sphPairFields& fluid,
    const dummyFields& dummies,
    const sphSectorImages& images,
    const forceFields& fields,
    const forceConstants& c,
    const double dt,
    implicitViscousPairs& storage
)
:
    list_(list),
    fluid_(fluid),
    dummies_(dummies),
    images_(images),
    dt_(dt),
    p_(storage)
{
    const std::size_t nF = fluid.nFluid;
    const std::size_t nFA = fluid.nFluidAll;
    const std::size_t nPairs = nF > 0 ? list.end(nF - 1) : 0;
    p_.nFluidPairs.resize(nF);
    p_.nWallPairs.resize(nF);
    p_.b.resize(nPairs);
    p_.s.resize(nPairs);
    p_.r.resize(nPairs);
    p_.beta.resize(nPairs);
    p_.g.resize(nPairs);

    const dummyFields& W = dummies;
    const double* mu = fields.mu;
    const double* mr = fields.mOverRho;
    const double* muWall = fields.muWall;

    #pragma omp parallel for schedule(static) if(nF >= neighbourThreshold)
    for (std::size_t a = 0; a < nF; ++a)
    {
        const vec3& xA = fluid.x[a];
        const double invRhoA = 1/fluid.rho[a];
        const double muA = mu[a];
        const std::size_t k0 = list.begin(a);
        const std::size_t k1 = list.end(a);

        // The fluid neighbours first (the row is ascending: fluid, then
        // images, then dummies), then the dummies, both within 2h
        std::size_t k = k0;
        std::size_t q = k0;

        // Pair q with neighbour b of viscosity muB, if within the support
        auto addPair = [&](const std::uint32_t b, const double muB) -> bool
        {
            const vec3 d = separation(xA, fluid.x[b]);
            const double r2 = d.squaredNorm();
            if (r2 >= c.rc2)
            {
                return false;
            }
            const double F = K.F(std::sqrt(r2));
            p_.b[q] = b;
            p_.s[q] =
                (Viscous::projected ? F : 1.0)
               *Viscous::coefficient
                (
                    c.xi, muA, muB, mr[b], invRhoA, F, 1.0, r2, c.eta2
                );
            p_.r[q] = d;
            return true;
        };

        for (; k < k1 && list[k] < nFA; ++k)
        {
            const std::uint32_t b = list[k];
            q += addPair(b, mu[b]);
        }
        p_.nFluidPairs[a] = std::uint32_t(q - k0);

        for (; k < k1; ++k)
        {
            const std::uint32_t b = list[k];
            const std::size_t w = b - nFA;
            const double muB = muWall ? muWall[W.wall[w]*nF + a] : muA;
            if (!addPair(b, muB))
            {
                continue;
            }
            if (c.morrisWall)
            {
                // v_ab = beta (v_a - v_wa) + (v_wa - v_w)
                const double beta = morrisBeta
                (
                    W.fluidDistance[W.wall[w]*nF + a], W.depth[w],
                    c.minWallDistance, c.betaMax
                );
                const vec3 vWa = W.poses[W.wall[w]].velocityAt(xA);
                p_.beta[q] = beta;
                p_.g[q] = (1 - beta)*vWa - W.v[w];
            }
            else
            {
                p_.beta[q] = 1;
                p_.g[q] = -W.vGhost[w];
            }
            ++q;
        }
        p_.nWallPairs[a] = std::uint32_t(q - k0) - p_.nFluidPairs[a];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Kernel, class Viscous>
void Foam::slurry::implicitViscousTerm<Kernel, Viscous>::apply
(
    const double* x,
    double* y
) const
{
    const std::size_t nF = fluid_.nFluid;
    const vec3* X = reinterpret_cast<const vec3*>(x);
    vec3* Y = reinterpret_cast<vec3*>(y);
    const vec3* XAll = images_.withImages(X, nF, p_.xAll);
    accelerations(XAll, false, Y);
    const double* m = fluid_.m;
    #pragma omp parallel for schedule(static) if(nF >= parallelThreshold)
    for (std::size_t a = 0; a < nF; ++a)
    {
        Y[a] = m[a]*(X[a] - dt_*Y[a]);
    }
}


template<class Kernel, class Viscous>
void Foam::slurry::implicitViscousTerm<Kernel, Viscous>::diagonal
(
    double* d
) const
{
    const std::size_t nF = fluid_.nFluid;
    const double* m = fluid_.m;
    #pragma omp parallel for schedule(static) if(nF >= neighbourThreshold)
    for (std::size_t a = 0; a < nF; ++a)
    {
        // d a_a/d v_a: the sum of the pairs' diagonals (an image of a
        // itself, across a narrow sector, is a neighbour like another)
        const std::size_t k0 = list_.begin(a);
        const std::size_t kF = k0 + p_.nFluidPairs[a];
        const std::size_t kW = kF + p_.nWallPairs[a];
        vec3 dA = vec3::Zero();
        for (std::size_t k = k0; k < kW; ++k)
        {
            const double w = k < kF ? p_.s[k] : p_.s[k]*p_.beta[k];
            dA += Viscous::projected ? vec3(w*p_.r[k].cwiseProduct(p_.r[k])) : vec3(w, w, w);
        }
        for (int i = 0; i < 3; ++i)
        {
            d[3*a + i] = m[a]*(1 - dt_*dA[i]);
        }
    }
}


template<class Kernel, class Viscous>
void Foam::slurry::implicitViscousTerm<Kernel, Viscous>::rightHandSide
(
    const vec3* vStar,
    vec3* b
) const
{
    const std::size_t nF = fluid_.nFluid;
    const double* m = fluid_.m;
    acceleration(vStar, b);
    for (std::size_t a = 0; a < nF; ++a)
    {
        b[a] *= dt_*m[a];
    }
}


template<class Kernel, class Viscous>
void Foam::slurry::implicitViscousTerm<Kernel, Viscous>::acceleration
(
    const vec3* v,
    vec3* acc
) const
{
    accelerations(images_.withImages(v, fluid_.nFluid, p_.xAll), true, acc);
}


template<class Kernel, class Viscous>
void Foam::slurry::implicitViscousTerm<Kernel, Viscous>::addWallLoads
(
    const vec3* v,
    const forceFields& fields,
    std::vector<wallLoad>& loads
) const
{
    // In particle order, one thread: the same sums whatever the threads
    const std::size_t nF = fluid_.nFluid;
    const std::size_t nFA = fluid_.nFluidAll;
    for (std::size_t a = 0; a < nF; ++a)
    {
        const std::size_t kF = list_.begin(a) + p_.nFluidPairs[a];
        const std::size_t kW = kF + p_.nWallPairs[a];
        for (std::size_t k = kF; k < kW; ++k)
        {
            const std::uint32_t b = p_.b[k];
            const int wi = dummies_.wall[b - nFA];
            wallLoad& L = loads[wi];
            const vec3 fV =
                -fluid_.m[a]*p_.s[k]*project(p_.r[k], p_.beta[k]*v[a] + p_.g[k]);
            const vec3 arm = fluid_.x[b] - fields.centres[wi];
            L.forceViscous += fV;
            L.torqueViscous += arm.cross(fV);
            if (fields.suspensionShare)
            {
                const vec3 fS = fields.suspensionShare[a]*fV;
                L.forceSuspension += fS;
                L.torqueSuspension += arm.cross(fS);
            }
        }
    }
}


// ************************************************************************* //
