/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the DEM sweeps' contact kernel (contactKernel.H)
  against the reference pairForce (contactLaw.H): the same forces, torques
  and histories to rounding, for every combination of the model parts,
  over sequences of steps that cross the Coulomb and rolling limits
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "contactKernelBatch.H"

#include <random>

using namespace demTest;

namespace
{

double relDiff(const vec3& a, const vec3& b, const double scale)
{
    return (a - b).norm()/scale;
}

} // End anonymous namespace


TEST(demContactKernel, equalsPairForceForEveryCombinationOfParts)
{
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u(-1, 1);

    const pairCoeffs c = coeffs(1e7, 0.3, 2e11, 0.3, 0.3, 0.5, 0.1);
    const pairConstants k = makePairConstants(c);
    const double R = 2e-4;
    const double Rstar = 1e-4;
    const double mstar = 4.7e-8;
    const double dt = 2e-6;

    double worst = 0;
    int nSliding = 0, nCapped = 0, nSteps = 0;

    for (const tangentialModel t : {tangentialModel::none, tangentialModel::mindlin})
    for (const dampingModel d : {dampingModel::none, dampingModel::viscoelastic})
    for (const rollingModel r :
        {rollingModel::none, rollingModel::epsd, rollingModel::constantTorque})
    for (const bool attraction : {false, true})
    {
        const contactLaw l = law(t, d, r, attraction);
        for (int trial = 0; trial < 20; ++trial)
        {
            contactHistory h;
            vec3 s = vec3::Zero(), M = vec3::Zero();
            vec3 n = vec3(u(gen), u(gen), u(gen)).normalized();

            for (int step = 0; step < 200; ++step)
            {
                // A slowly turning normal, a varying overlap and velocities
                // large enough to reach the limits now and then
                n = (n + 0.02*vec3(u(gen), u(gen), u(gen))).normalized();
                const double overlap = 1e-6*(1.1 + u(gen));
                const vec3 vI = 0.05*vec3(u(gen), u(gen), u(gen));
                const vec3 vJ = 0.05*vec3(u(gen), u(gen), u(gen));
                const vec3 wI = 200.0*vec3(u(gen), u(gen), u(gen));
                const vec3 wJ = 200.0*vec3(u(gen), u(gen), u(gen));
                const double lever = R - 0.5*overlap;

                const contactKinematics kin = makeKinematics
                (
                    n, overlap, lever, vI, wI, lever, vJ, wJ
                );
                const contactForce ref =
                    pairForce(l, c, Rstar, mstar, kin, dt, h);

                vec3 f, tI, tJ;
                contactKernel
                (
                    l, k, Rstar, mstar, n, overlap,
                    lever, vI, wI, lever, vJ, wJ, dt, s, M, f, tI, tJ
                );

                const double F = std::max(ref.force.norm(), 1e-30);
                const double Tq = std::max
                (
                    std::max(ref.torqueI.norm(), ref.torqueJ.norm()), 1e-30
                );
                const double S =
                    std::max(h.tangentialOverlap.norm(), 1e-30);
                const double Mq = std::max(h.rollingTorque.norm(), 1e-30);
                worst = std::max
                ({
                    worst,
                    relDiff(f, ref.force, F),
                    relDiff(tI, ref.torqueI, Tq),
                    relDiff(tJ, ref.torqueJ, Tq),
                    relDiff(s, h.tangentialOverlap, S),
                    (r == rollingModel::epsd)
                  ? relDiff(M, h.rollingTorque, Mq) : 0.0
                });
                nSliding += ref.sliding;
                nCapped +=
                    r == rollingModel::epsd
                 && h.rollingTorque.norm()
                  > 0.999*c.rollingFriction*Rstar*std::fabs(ref.normalForce);
                ++nSteps;

                // Keep the two histories on the same path
                s = h.tangentialOverlap;
                M = h.rollingTorque;
            }
        }
    }

    report("kernelVsPairForce_maxRelDiff", worst);
    report("kernelVsPairForce_slidingFraction", double(nSliding)/nSteps);
    EXPECT_LT(worst, 1e-11);
    EXPECT_GT(nSliding, 100) << "the Coulomb limit was not exercised";
    EXPECT_GT(nCapped, 100) << "the rolling limit was not exercised";
}


//- Sphere-sphere contacts through contactKernelBatch<D>, D::size at a
//  time in order, in reverse order and each alone (the other lanes
//  copies), compared bit for bit with contactKernel; returns the number of
//  differing results and adds the contacts compared to n
template<class D>
std::size_t batchKernelDifferences(std::size_t& n)
{
    constexpr int N = 8;               // contacts per trial: whole batches
    static_assert(N % D::size == 0, "a trial is whole batches");
    std::mt19937 gen(99);
    std::uniform_real_distribution<double> u(-1, 1);
    const pairCoeffs c = coeffs(1e7, 0.3, 1e7, 0.3, 0.3, 0.5, 0.1);
    const pairConstants k = makePairConstants(c);
    const double Ri = 2e-4, Rj = 1.5e-4, dt = 2e-6;
    const double mI = 6e-8, mJ = 2.5e-8;
    const double Rstar = (Ri*Rj)/(Ri + Rj), mstar = (mI*mJ)/(mI + mJ);

    std::size_t differ = 0;
    for (const tangentialModel t : {tangentialModel::none, tangentialModel::mindlin})
    for (const dampingModel d : {dampingModel::none, dampingModel::viscoelastic})
    for (const rollingModel r :
        {rollingModel::none, rollingModel::epsd, rollingModel::constantTorque})
    for (const bool attraction : {false, true})
    {
        const contactLaw l = law(t, d, r, attraction);
        for (int trial = 0; trial < 75; ++trial)
        {
            vec3 sep[N], v[2*N], w[2*N], s[N], M[N];
            double r2[N];
            for (int q = 0; q < N; ++q)
            {
                const double dist = (Ri + Rj)*(1 - 0.01*(1.05 + u(gen)));
                sep[q] = dist*vec3(u(gen), u(gen), u(gen)).normalized();
                r2[q] = sep[q].squaredNorm();
                const vec3 nq = sep[q]/std::sqrt(r2[q]);
                s[q] = 1e-6*vec3(u(gen), u(gen), u(gen));
                M[q] = 1e-9*vec3(u(gen), u(gen), u(gen));
                if ((trial + q) % 3 == 0)
                {
                    s[q] -= 0.999*s[q].dot(nq)*nq;   // nearly in the plane
                }
                if ((trial + q) % 5 == 0)
                {
                    s[q].setZero();
                }
            }
            for (int q = 0; q < 2*N; ++q)
            {
                v[q] = 0.3*vec3(u(gen), u(gen), u(gen));
                w[q] = 500.0*vec3(u(gen), u(gen), u(gen));
            }

            // The scalar kernel, contact by contact
            vec3 fs[N], tIs[N], tJs[N], ss[N], Ms[N];
            for (int q = 0; q < N; ++q)
            {
                ss[q] = s[q];
                Ms[q] = M[q];
                const double dist = std::sqrt(r2[q]);
                const vec3 nq = sep[q]*(1/dist);
                const double ov = (Ri + Rj) - dist;
                contactKernel
                (
                    l, k, Rstar, mstar, nq, ov,
                    Ri - 0.5*ov, v[2*q], w[2*q], Rj - 0.5*ov, v[2*q + 1], w[2*q + 1],
                    dt, ss[q], Ms[q], fs[q], tIs[q], tJs[q]
                );
            }

            // In order, reversed, and alone
            for (int variant = 0; variant < 3; ++variant)
            {
                vec3 sl[N], Ml[N];
                kernelLane lane[N];
                for (int q = 0; q < N; ++q)
                {
                    sl[q] = s[q];
                    Ml[q] = M[q];
                    lane[q] = kernelLane
                    {
                        &sep[q], r2[q], Ri, Rj, mI, mJ,
                        &v[2*q], &w[2*q], &v[2*q + 1], &w[2*q + 1],
                        &k, &sl[q], &Ml[q]
                    };
                }
                // order[p]: the contact in position p
                int order[N];
                for (int p = 0; p < N; ++p)
                {
                    order[p] = (variant == 1) ? N - 1 - p : p;
                }
                vec3 f[N], tI[N], tJ[N];
                const int nBatches = (variant == 2) ? N : N/D::size;
                for (int b = 0; b < nBatches; ++b)
                {
                    const kernelLane* batch[D::size];
                    for (int p = 0; p < D::size; ++p)
                    {
                        batch[p] =
                            (variant == 2)
                          ? &lane[b] : &lane[order[b*D::size + p]];
                    }
                    vec3 fb[D::size], tIb[D::size], tJb[D::size];
                    double ov[D::size];
                    contactKernelBatch<D>(l, batch, dt, fb, tIb, tJb, ov);
                    const int nOut = (variant == 2) ? 1 : D::size;
                    for (int p = 0; p < nOut; ++p)
                    {
                        const int q = (variant == 2) ? b : order[b*D::size + p];
                        f[q] = fb[p];
                        tI[q] = tIb[p];
                        tJ[q] = tJb[p];
                    }
                }
                for (int q = 0; q < N; ++q)
                {
                    differ +=
                        (f[q] != fs[q]) + (tI[q] != tIs[q]) + (tJ[q] != tJs[q])
                      + (sl[q] != ss[q])
                      + (r == rollingModel::epsd && Ml[q] != Ms[q]);
                    ++n;
                }
            }
        }
    }
    return differ;
}


TEST(demContactKernel, batchKernelEqualsScalarKernelBitForBit)
{
    // The sweeps' results cannot depend on the batching or on the build's
    // pack width: every pack the build has gives contactKernel's bits
    std::size_t n = 0;
    EXPECT_EQ(batchKernelDifferences<lanes::d2>(n), 0u);
    #ifdef __AVX__
    EXPECT_EQ(batchKernelDifferences<lanes::d4>(n), 0u);
    #endif
    report("batchKernel_packWidth", double(lanes::widest::size));
    report("batchKernel_contactsCompared", double(n));
}


TEST(demContactKernel, magnitudeFactorIsExactToRounding)
{
    double worst = 0;
    for (double t = 1e-20; t < 1; t *= 1.7)
    {
        const double exact = std::sqrt(1 + t);
        worst = std::max(worst, std::fabs(magnitudeFactor(t, 1) - exact)/exact);
    }
    report("magnitudeFactor_maxRelErr", worst);
    EXPECT_LT(worst, 4e-16);
}


// ************************************************************************* //
