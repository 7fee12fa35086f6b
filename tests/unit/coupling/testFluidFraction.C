/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the coupling kernel: fluid fraction of a
  uniform lattice of DEM particles, the lower bound, normalised spreading
  weights and exact momentum balance of the spread reaction
\*---------------------------------------------------------------------------*/

#include "couplingTestTools.H"
#include "couplingKernel.H"
#include "fluidFractionSweeps.H"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace Foam::slurry;

namespace
{

//- DEM particles on a cubic (square in 2D) lattice of spacing s filling
//  [-L, L]^dim
std::vector<vec3> lattice(const int dim, const double s, const double L)
{
    std::vector<vec3> x;
    const int m = int(std::floor(L/s));
    for (int i = -m; i <= m; ++i)
    {
        for (int j = -m; j <= m; ++j)
        {
            for (int k = (dim == 3 ? -m : 0); k <= (dim == 3 ? m : 0); ++k)
            {
                x.push_back(vec3(i*s, j*s, k*s));
            }
        }
    }
    return x;
}


//- Brute-force neighbour search between two point sets: calls visit(j, r)
//  for every y[j] with r = |p - y[j]| < cutoff
struct bruteForce
{
    const std::vector<vec3>& from;
    const std::vector<vec3>& to;
    double cutoff;

    template<class Visit>
    void operator()(const std::size_t a, Visit&& visit) const
    {
        for (std::size_t j = 0; j < to.size(); ++j)
        {
            const double r = (from[a] - to[j]).norm();
            if (r < cutoff)
            {
                visit(j, r);
            }
        }
    }
};


//- Largest |eps - (1 - phi)| over random points of the central cell
template<class Kernel>
double latticeError
(
    const Kernel& W,
    const int dim,
    const double s,
    const double phi,
    const double epsMin,
    const int nProbes = 200
)
{
    const std::vector<vec3> xs = lattice(dim, s, W.support() + 3*s);
    const double V = phi*std::pow(s, dim);
    const std::vector<double> Vs(xs.size(), V);

    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u(-0.5*s, 0.5*s);
    std::vector<vec3> xf(nProbes);
    for (vec3& p : xf)
    {
        p = vec3(u(gen), u(gen), dim == 3 ? u(gen) : 0.0);
    }

    std::vector<double> eps(xf.size());
    fluidFractionSweep
    (
        W, epsMin, xf.size(), Vs.data(), bruteForce{xf, xs, W.support()},
        eps.data()
    );

    double err = 0;
    for (const double e : eps)
    {
        err = std::max(err, std::abs(e - (1 - phi)));
    }
    return err;
}

} // End anonymous namespace


TEST(fluidFraction, uniformLattice3D)
{
    // eps = 1 - phi in the bulk; the error is the lattice summation
    // error of the kernel (not a partition of unity exactly), relative to
    // phi, and falls quickly with h_c/s.  Tolerances: the measured worst
    // case (8.3e-3, 2.7e-3, 4.7e-4) with a margin
    std::printf("  3D, max |eps - (1 - phi)|/phi over random points:\n");
    const struct { double hByS, tol; } levels[] =
        {{1.0, 0.05}, {1.3, 1e-2}, {1.5, 4e-3}, {2.0, 1e-3}};
    for (const auto& level : levels)
    {
        const double hByS = level.hByS;
        const couplingKernel k(kernels::kernelType::wendlandC2, 3, hByS, 0.01);
        double worst = 0;
        for (const double phi : {0.1, 0.3, 0.5})
        {
            const double err = k.withKernel
            (
                [&](const auto& W) { return latticeError(W, 3, 1.0, phi, 0.01); }
            );
            worst = std::max(worst, err/phi);
        }
        std::printf("    wendlandC2 h_c/s = %.1f: %.2e\n", hByS, worst);
        EXPECT_LT(worst, level.tol) << "h_c/s = " << hByS;
    }

    // The other kernels of sphKernels.H at h_c/s = 1.5
    for
    (
        const auto kt :
        {kernels::kernelType::wendlandC4, kernels::kernelType::cubicSpline}
    )
    {
        const couplingKernel k(kt, 3, 1.5, 0.01);
        const double err = k.withKernel
        (
            [&](const auto& W) { return latticeError(W, 3, 1.0, 0.3, 0.01); }
        );
        std::printf("    %s h_c/s = 1.5: %.2e\n", k.kernelName().c_str(), err/0.3);
        EXPECT_LT(err/0.3, 1e-2) << k.kernelName();
    }
}


TEST(fluidFraction, uniformLattice2D)
{
    // Measured worst case 1.0e-2, 5.0e-3, 1.2e-3 for h_c/s = 1.3, 1.5, 2
    std::printf("  2D, max |eps - (1 - phi)|/phi over random points:\n");
    const struct { double hByS, tol; } levels[] =
        {{1.0, 0.06}, {1.3, 1.5e-2}, {1.5, 7e-3}, {2.0, 2e-3}};
    for (const auto& level : levels)
    {
        const double hByS = level.hByS;
        const couplingKernel k(kernels::kernelType::wendlandC2, 2, hByS, 0.01);
        double worst = 0;
        for (const double phi : {0.1, 0.3, 0.5})
        {
            const double err = k.withKernel
            (
                [&](const auto& W) { return latticeError(W, 2, 1.0, phi, 0.01); }
            );
            worst = std::max(worst, err/phi);
        }
        std::printf("    wendlandC2 h_c/s = %.1f: %.2e\n", hByS, worst);
        EXPECT_LT(worst, level.tol) << "h_c/s = " << hByS;
    }
}


TEST(fluidFraction, boundedBelowByEpsMin)
{
    // phi = 0.8 (more than packing, e.g. overlapping kernels near a wall)
    const kernels::wendlandC2<3> W(1.5);
    const std::vector<vec3> xs = lattice(3, 1.0, W.support() + 3);
    const std::vector<double> Vs(xs.size(), 0.8);
    const std::vector<vec3> xf = {vec3::Zero(), vec3(0.3, 0.1, -0.2)};
    std::vector<double> eps(xf.size());
    const std::size_t nBounded = fluidFractionSweep
    (
        W, 0.3, xf.size(), Vs.data(), bruteForce{xf, xs, W.support()},
        eps.data()
    );
    EXPECT_EQ(nBounded, 2u);
    EXPECT_EQ(eps[0], 0.3);
    EXPECT_EQ(eps[1], 0.3);
    EXPECT_EQ(boundedFluidFraction(0.2, 0.3), 0.8);
    EXPECT_EQ(boundedFluidFraction(0.9, 0.3), 0.3);

    // No DEM particle near: eps = 1 exactly
    const std::vector<vec3> far = {vec3(100, 0, 0)};
    fluidFractionSweep
    (
        W, 0.3, far.size(), Vs.data(), bruteForce{far, xs, W.support()},
        eps.data()
    );
    EXPECT_EQ(eps[0], 1.0);
}


TEST(fluidFraction, spreadWeightsSumToOne)
{
    const kernels::wendlandC2<3> W(1e-3);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0, W.support());
    for (int trial = 0; trial < 100; ++trial)
    {
        const std::size_t n = 1 + trial % 40;
        std::vector<double> r(n), w(n);
        for (double& x : r)
        {
            x = u(gen);
        }
        ASSERT_TRUE(spreadWeights(W, r.data(), n, w.data()));
        double sum = 0;
        for (const double x : w)
        {
            EXPECT_GE(x, 0);
            sum += x;
        }
        EXPECT_NEAR(sum, 1, 1e-15*n);
    }

    // All at the edge of the support: the nearest takes it all
    std::vector<double> r = {2e-3, 2.5e-3, 2.1e-3}, w(3);
    ASSERT_TRUE(spreadWeights(W, r.data(), 3, w.data()));
    EXPECT_EQ(w[0], 1.0);
    EXPECT_EQ(w[1] + w[2], 0.0);

    // Nothing to spread to
    EXPECT_FALSE(spreadWeights(W, r.data(), 0, w.data()));
}


TEST(fluidFraction, spreadReactionConservesMomentum)
{
    // Random DEM and fluid particles in a box, random forces: the forces
    // spread to the fluid sum to minus the particle forces.  More fluid
    // particles than parallelThreshold: the OpenMP path.
    const double h = 0.08;
    const kernels::wendlandC2<3> W(h);
    std::mt19937 gen(2024);
    std::uniform_real_distribution<double> u(0, 1), f(-1, 1);

    std::vector<vec3> xs(400), xf(parallelThreshold + 1000);
    for (vec3& x : xs)
    {
        x = vec3(u(gen), u(gen), u(gen));
    }
    for (vec3& x : xf)
    {
        x = vec3(u(gen), u(gen), u(gen));
    }
    // One DEM particle outside every fluid particle's reach: an orphan
    xs.push_back(vec3(5, 5, 5));

    std::vector<vec3> Fs(xs.size());
    for (vec3& F : Fs)
    {
        F = vec3(f(gen), f(gen), f(gen));
    }

    std::vector<double> invNorm(xs.size());
    const std::size_t nOrphans = spreadNormalisationSweep
    (
        W, xs.size(), bruteForce{xs, xf, W.support()}, invNorm.data()
    );
    EXPECT_EQ(nOrphans, 1u);
    EXPECT_EQ(invNorm.back(), 0.0);

    std::vector<vec3> ff(xf.size());
    spreadReactionSweep
    (
        W, xf.size(), invNorm.data(), Fs.data(),
        bruteForce{xf, xs, W.support()}, ff.data()
    );

    vec3 sumFluid = vec3::Zero(), sumSolid = vec3::Zero();
    double scale = 0;
    for (const vec3& F : ff)
    {
        sumFluid += F;
    }
    for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    {
        sumSolid += Fs[i];
        scale += Fs[i].norm();
    }
    const double imbalance = (sumFluid + sumSolid).norm()/scale;
    std::printf("  |sum f_a + sum F_i|/sum |F_i| = %.2e (%zu fluid, %zu DEM)\n",
        imbalance, xf.size(), xs.size() - 1);
    EXPECT_LT(imbalance, 1e-13);

    // Shepard interpolation with the same weights is exact for a constant
    std::vector<double> ones(xf.size(), 2.5), value(xs.size());
    shepardInterpolationSweep
    (
        W, xs.size(), invNorm.data(), ones.data(),
        bruteForce{xs, xf, W.support()}, value.data()
    );
    for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    {
        EXPECT_NEAR(value[i], 2.5, 1e-14);
    }
    EXPECT_EQ(value.back(), 0.0);

    std::vector<vec3> uf(xf.size(), vec3(1, -2, 3)), ui(xs.size());
    shepardInterpolationSweep
    (
        W, xs.size(), invNorm.data(), uf.data(),
        bruteForce{xs, xf, W.support()}, ui.data()
    );
    EXPECT_NEAR((ui[0] - vec3(1, -2, 3)).norm(), 0, 1e-14);
}


TEST(fluidFraction, kernelDispatch)
{
    const double h = 2e-3;
    for (const int dim : {2, 3})
    {
        const couplingKernel k(kernels::kernelType::wendlandC2, dim, h);
        EXPECT_EQ(k.support(), 2*h);
        EXPECT_EQ(k.epsMin(), couplingKernel::defaultEpsMin);
        const double W0 = k.withKernel([](const auto& W) { return W.W(0); });
        const double alpha =
            dim == 2 ? 7/(4*kernels::pi*h*h) : 21/(16*kernels::pi*h*h*h);
        EXPECT_REL(W0, alpha, 1e-15);
    }
}


// The kernel's fill by the fluid particles' volumes: 1 in the bulk, about
// 1/2 at a plane wall with liquid and solids on one side only, and the solids
// fraction over the fill, (1 - eps)/S, the same at the wall as in the bulk
// where (1 - eps) alone halves it
TEST(fluidFraction, kernelFillCorrectsTheWall)
{
    const double s = 1.0, phi = 0.3;
    const couplingKernel k(kernels::kernelType::wendlandC2, 3, 2.0, 0.01);
    k.withKernel
    (
        [&](const auto& W)
        {
            const double L = W.support() + 3*s;
            // Fluid and solids on lattices in the half-space y >= 0 (the
            // solids' lattice shifted by half a spacing along the wall)
            std::vector<vec3> xf, xs;
            for (const vec3& p : lattice(3, s, L))
            {
                if (p.y() >= 0)
                {
                    xf.push_back(p);
                    xs.push_back(p + vec3(0.5, 0, 0.5)*s);
                }
            }
            const std::vector<double> Vf(xf.size(), s*s*s);
            const std::vector<double> Vs(xs.size(), phi*s*s*s);
            std::vector<double> S(xf.size()), eps(xf.size());
            kernelFillSweep
            (
                W, xf.size(), Vf.data(), bruteForce{xf, xf, W.support()},
                S.data()
            );
            fluidFractionSweep
            (
                W, 0.01, xf.size(), Vs.data(),
                bruteForce{xf, xs, W.support()}, eps.data()
            );
            // The probes: the fluid point at the origin (on the wall) and
            // one a support away from it (the bulk)
            std::size_t wall = 0, bulk = 0;
            for (std::size_t a = 0; a < xf.size(); ++a)
            {
                if ((xf[a] - vec3::Zero()).norm() < 1e-9)
                {
                    wall = a;
                }
                if ((xf[a] - vec3(0, W.support() + s, 0)).norm() < 1e-9)
                {
                    bulk = a;
                }
            }
            std::printf
            (
                "  fill: bulk %.4f, wall %.4f; phi bulk %.4f, wall"
                " (1 - eps) %.4f, (1 - eps)/S %.4f\n",
                S[bulk], S[wall], 1 - eps[bulk], 1 - eps[wall],
                (1 - eps[wall])/S[wall]
            );
            EXPECT_NEAR(S[bulk], 1, 1e-2);
            // (the first layer is half a spacing from the wall, y = -s/2:
            // a little more than half the support is filled)
            EXPECT_GT(S[wall], 0.5);
            EXPECT_LT(S[wall], 0.8);
            EXPECT_NEAR(1 - eps[bulk], phi, 0.01*phi);
            EXPECT_LT(1 - eps[wall], 0.7*phi);
            EXPECT_NEAR((1 - eps[wall])/S[wall], phi, 0.1*phi);
            return 0;
        }
    );
}


// ************************************************************************* //
