/*---------------------------------------------------------------------------*\
  slurryFoam: the lubrication forces (lubricationResistance.H,
  lubricationSystem.H) against their analytical two-sphere and
  sphere-wall limits, and the implicit step against the exact backward
  Euler step of a pair
\*---------------------------------------------------------------------------*/

#include "lubricationSystem.H"
#include "lubricationSettings.H"
#include "IStringStream.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace Foam::slurry;
using namespace Foam::slurry::granular;

namespace
{

const double mu = 0.004;
const double a = 5e-5;
const double pi = M_PI;
const lubricationCutoffs wide{1e-9, 1.0};

const conjugateGradientSolver cg(1e-12, 500);

double sphereMass(const double R, const double rho = 1000)
{
    return 4.0/3.0*pi*R*R*R*rho;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * The resistance * * * * * * * * * * * * * * //

TEST(lubricationResistance, equalSpheresSqueezeIsReynolds)
{
    // Leading term 3 pi mu a^2/(2h), the log term (9/40) 6 pi mu a ln(a/h)
    // (Jeffrey & Onishi 1984, Kim & Karrila 1991 table 9.1)
    for (const double h : {1e-4*a, 1e-3*a, 1e-2*a})
    {
        const lubricationCoefficients c = pairLubrication(mu, a, a, h, wide);
        const double xi = h/a + wide.inner;
        const double exact =
            1.5*pi*mu*a/xi + 9.0/40.0*6*pi*mu*a*std::log(1/xi);
        EXPECT_NEAR(c.squeeze/exact, 1, 1e-12) << "h/a " << h/a;
        EXPECT_NEAR(c.shear/(pi*mu*a*std::log(1/xi)), 1, 1e-12);
        // The Reynolds film alone, to within its log correction
        EXPECT_NEAR(c.squeeze/(1.5*pi*mu*a*a/h), 1, 2.0*h/a*std::log(a/h));
    }
}

TEST(lubricationResistance, symmetricInTheTwoSpheres)
{
    const double h = 0.01*a;
    const lubricationCoefficients c12 = pairLubrication(mu, a, 3*a, h, wide);
    const lubricationCoefficients c21 = pairLubrication(mu, 3*a, a, h, wide);
    EXPECT_NEAR(c12.squeeze/c21.squeeze, 1, 1e-13);
    EXPECT_NEAR(c12.shear/c21.shear, 1, 1e-13);
    // The 1/h term is 6 pi mu (a1 a2/(a1 + a2))^2/h
    const double aStar = a*3*a/(4*a);
    const lubricationCoefficients c = pairLubrication(mu, a, 3*a, 1e-5*a, wide);
    EXPECT_NEAR(c.squeeze/(6*pi*mu*aStar*aStar/(1e-5*a)), 1, 1e-3);
}

TEST(lubricationResistance, largeSphereBecomesTheWall)
{
    // a2 -> infinity: 6 pi mu a^2/h (squeeze) and (8/15) 6 pi mu a ln(a/h)
    // (shear), the wall's (Brenner 1961; Goldman, Cox & Brenner 1967)
    const double h = 1e-3*a;
    const lubricationCoefficients w = wallLubrication(mu, a, h, wide);
    EXPECT_NEAR(w.squeeze/(6*pi*mu*a*(a/h + std::log(a/h)/5)), 1, 1e-5);
    EXPECT_NEAR(w.shear/(6*pi*mu*a*8.0/15.0*std::log(a/h)), 1, 1e-5);
    const lubricationCoefficients p = pairLubrication(mu, a, 1e6*a, h, wide);
    // (the pair's xi is 2h/(a1 + a2): its log terms differ by ln((1 + b)/2))
    EXPECT_NEAR(p.squeeze/w.squeeze, 1, 1e-4);
}

TEST(lubricationResistance, cutOffsAndOverlap)
{
    const lubricationCutoffs cut{1e-3, 0.2};
    // Beyond the outer cut-off: nothing
    EXPECT_EQ(pairLubrication(mu, a, a, 0.2001*a, cut).squeeze, 0);
    EXPECT_EQ(wallLubrication(mu, a, 0.2001*a, cut).shear, 0);
    EXPECT_GT(pairLubrication(mu, a, a, 0.1999*a, cut).squeeze, 0);
    // Overlapping: the resistance at the inner cut-off, finite
    const lubricationCoefficients touch = pairLubrication(mu, a, a, 0, cut);
    const lubricationCoefficients over = pairLubrication(mu, a, a, -0.01*a, cut);
    EXPECT_EQ(touch.squeeze, over.squeeze);
    EXPECT_NEAR(touch.squeeze/(1.5*pi*mu*a/1e-3), 1, 0.01);
}

TEST(lubricationSettings, readsAndRefuses)
{
    const Foam::dictionary d(Foam::IStringStream("hOuter 0.1; viscosity 2e-3;")());
    const lubricationSettings s(d, false);
    EXPECT_EQ(s.cutoffs.outer, 0.1);
    EXPECT_EQ(s.viscosity, 2e-3);
    EXPECT_NEAR(s.reach(a), 0.1*a, 1e-18);

    Foam::FatalIOError.throwExceptions();
    const Foam::dictionary noMu(Foam::IStringStream("hOuter 0.1;")());
    EXPECT_THROW(lubricationSettings(noMu, false), Foam::IOerror);
    EXPECT_THROW(lubricationSettings(d, true), Foam::IOerror);
    const Foam::dictionary wide(Foam::IStringStream("hOuter 2; viscosity 1;")());
    EXPECT_THROW(lubricationSettings(wide, false), Foam::IOerror);
    const Foam::dictionary typo(Foam::IStringStream("hOutr 0.1; viscosity 1;")());
    EXPECT_THROW(lubricationSettings(typo, false), Foam::IOerror);
    Foam::FatalIOError.dontThrowExceptions();
}


// * * * * * * * * * * * * * * * The implicit step * * * * * * * * * * * * * //

TEST(lubricationSystem, squeezeIsTheBackwardEulerStepOfThePair)
{
    // Two spheres approaching along x: the relative velocity of one
    // backward-Euler step is u/(1 + dt X (1/m1 + 1/m2)), the momentum kept
    const double m1 = sphereMass(a), m2 = sphereMass(2*a);
    // (a third sphere, without a film, stays out of the solve)
    const double mass[3] = {m1, m2, m1};
    const double invInertia[3] = {1/(0.4*m1*a*a), 1/(0.4*m2*4*a*a), 1/(0.4*m1*a*a)};
    lubricationPair p;
    p.i = 0;
    p.j = 1;
    p.turn = -1;
    p.n = lubVec(-1, 0, 0);         // from j (at +x) to i
    p.ai = a;
    p.aj = 2*a;
    p.c = pairLubrication(mu, a, 2*a, 1e-3*a, wide);
    const std::vector<lubricationPair> pairs{p};
    const std::vector<lubricationWallLink> walls;
    const std::vector<lubMat> turns;

    for (const double dt : {1e-7, 1e-5, 1e-3})
    {
        lubVec v[3] = {lubVec(0.01, 0, 0), lubVec(-0.02, 0, 0), lubVec(0.3, 0.2, 0.1)};
        lubVec w[3] = {lubVec::Zero(), lubVec::Zero(), lubVec(1, 2, 3)};
        const lubVec P0 = m1*v[0] + m2*v[1];
        lubricationSystem sys;
        const auto r = sys.solve(3, dt, mass, invInertia, pairs, walls, turns, cg, v, w);
        ASSERT_TRUE(r.solve.converged);
        const double u0 = 0.03;
        const double exact = u0/(1 + dt*p.c.squeeze*(1/m1 + 1/m2));
        EXPECT_NEAR((v[0][0] - v[1][0])/exact, 1, 1e-9) << "dt " << dt;
        EXPECT_NEAR((m1*v[0] + m2*v[1] - P0).norm()/(m1*0.01), 0, 1e-9);
        EXPECT_EQ(w[0].norm(), 0);
        EXPECT_EQ(v[2], lubVec(0.3, 0.2, 0.1));
        EXPECT_EQ(w[2], lubVec(1, 2, 3));
    }
}

TEST(lubricationSystem, shearDissipatesAndKeepsAngularMomentum)
{
    // Equal spheres side by side along y, sliding along x and spinning:
    // the contact-point slip decays, momentum and angular momentum (about
    // the origin, with the spins) are kept, the kinetic energy falls
    const double m = sphereMass(a);
    const double I = 0.4*m*a*a;
    const double mass[2] = {m, m}, invInertia[2] = {1/I, 1/I};
    const double h = 1e-3*a;
    const lubVec x0(0, 0, 0), x1(0, 2*a + h, 0);
    lubricationPair p;
    p.i = 0;
    p.j = 1;
    p.turn = -1;
    p.n = (x0 - x1).normalized();
    p.ai = p.aj = a + 0.5*h;
    p.c = pairLubrication(mu, a, a, h, wide);
    const std::vector<lubricationPair> pairs{p};
    const std::vector<lubricationWallLink> walls;
    const std::vector<lubMat> turns;

    lubVec v[2] = {lubVec(0.01, 0, 0.002), lubVec(-0.01, 0.001, 0)};
    lubVec w[2] = {lubVec(0, 0, 30), lubVec(10, 0, -5)};
    const auto L = [&](const lubVec* V, const lubVec* W)
    {
        return lubVec(m*x0.cross(V[0]) + m*x1.cross(V[1]) + I*(W[0] + W[1]));
    };
    const auto E = [&](const lubVec* V, const lubVec* W)
    {
        return 0.5*m*(V[0].squaredNorm() + V[1].squaredNorm())
             + 0.5*I*(W[0].squaredNorm() + W[1].squaredNorm());
    };
    const lubVec L0 = L(v, w);
    const double E0 = E(v, w);
    const lubVec slip0 =
        v[0] - v[1] + p.n.cross(p.ai*w[0] + p.aj*w[1]);
    lubricationSystem sys;
    ASSERT_TRUE(sys.solve(2, 1e-4, mass, invInertia, pairs, walls, turns, cg, v, w).solve.converged);
    const lubVec slip = v[0] - v[1] + p.n.cross(p.ai*w[0] + p.aj*w[1]);
    EXPECT_LT(slip.norm(), 0.5*slip0.norm());
    EXPECT_NEAR((m*(v[0] + v[1])).norm(), m*lubVec(0, 0.001, 0.002).norm(), 1e-9*m);
    EXPECT_NEAR((L(v, w) - L0).norm()/L0.norm(), 0, 1e-9);
    EXPECT_LT(E(v, w), E0);
}

TEST(lubricationSystem, wallFilmDragsTheWall)
{
    // A sphere approaching a plane wall that slides along x at U: the
    // normal velocity of one step is v/(1 + dt X/m), the wall's force is
    // the film's resistance of the sphere's velocities after the step
    const double m = sphereMass(a);
    const double mass[1] = {m}, invInertia[1] = {1/(0.4*m*a*a)};
    lubricationWallLink l;
    l.i = 0;
    l.wall = 0;
    l.n = lubVec(0, 0, 1);
    l.point = lubVec(0, 0, 0);
    l.uWall = lubVec(0.05, 0, 0);
    l.a = a;
    l.c = wallLubrication(mu, a, 1e-2*a, wide);
    const std::vector<lubricationPair> pairs;
    const std::vector<lubricationWallLink> walls{l};
    const std::vector<lubMat> turns;
    const double dt = 1e-5;
    lubVec v[1] = {lubVec(0, 0, -0.01)};
    lubVec w[1] = {lubVec::Zero()};
    lubricationSystem sys;
    ASSERT_TRUE(sys.solve(1, dt, mass, invInertia, pairs, walls, turns, cg, v, w).solve.converged);
    EXPECT_NEAR(v[0][2]/(-0.01/(1 + dt*l.c.squeeze/m)), 1, 1e-9);
    // Dragged along by the wall, the sphere both slides and rolls
    EXPECT_GT(v[0][0], 0);
    EXPECT_LT(w[0][1], 0);  // (rolling on the wall: w_y < 0 for +x slip)
    // The wall's force is what the sphere gained, over dt
    const lubVec F = sys.wallForce(l, v, w);
    EXPECT_NEAR((F + m*(v[0] - lubVec(0, 0, -0.01))/dt).norm()/F.norm(), 0, 1e-8);
}

TEST(lubricationSystem, imageAcrossASeamIsThePairTurned)
{
    // Sphere 1 seen through a turn Q by sphere 0: the same as a pair with
    // sphere 1 placed and moving where its image is
    const double m = sphereMass(a);
    const double mass[2] = {m, m}, invInertia[2] = {1/(0.4*m*a*a), 1/(0.4*m*a*a)};
    const double th = 0.3;
    lubMat Q;
    Q << std::cos(th), -std::sin(th), 0,
         std::sin(th), std::cos(th), 0,
         0, 0, 1;
    const lubVec n(0.6, 0.8, 0);
    lubricationPair p;
    p.i = 0;
    p.j = 1;
    p.n = n;
    p.ai = p.aj = a;
    p.c = pairLubrication(mu, a, a, 0.005*a, wide);
    const std::vector<lubricationWallLink> walls;
    const lubVec v0(0.01, -0.02, 0.003), w0(1, 2, 3);
    const lubVec v1(-0.004, 0.01, 0.02), w1(-3, 0.5, 4);

    // Through the image
    p.turn = 0;
    const std::vector<lubMat> turns{Q};
    lubVec vA[2] = {v0, v1}, wA[2] = {w0, w1};
    lubricationSystem sys;
    ASSERT_TRUE(sys.solve(2, 1e-4, mass, invInertia, {p}, walls, turns, cg, vA, wA).solve.converged);

    // Directly, sphere 1 turned
    p.turn = -1;
    lubVec vB[2] = {v0, Q*v1}, wB[2] = {w0, Q*w1};
    ASSERT_TRUE(sys.solve(2, 1e-4, mass, invInertia, {p}, walls, {}, cg, vB, wB).solve.converged);

    // (to the solver's tolerance)
    EXPECT_NEAR((vA[0] - vB[0]).norm(), 0, 1e-8*vB[0].norm());
    EXPECT_NEAR((wA[0] - wB[0]).norm(), 0, 1e-8*wB[0].norm());
    EXPECT_NEAR((Q*vA[1] - vB[1]).norm(), 0, 1e-8*vB[1].norm());
    EXPECT_NEAR((Q*wA[1] - wB[1]).norm(), 0, 1e-8*wB[1].norm());
    // and the pair's change is no round-off
    EXPECT_GT((vB[0] - v0).norm(), 1e-3*v0.norm());
}


// ************************************************************************* //


TEST(lubricationSettings, coupledFilmsTakeTheLiquidsRheologyAtTheirRate)
{
    // A coupled set: no 'viscosity'; its films take the liquid's
    // rheology at their own shear rate (a power law: K gammaDot^(n - 1))
    const Foam::dictionary d(Foam::IStringStream("hOuter 0.2;")());
    lubricationSettings s(d, true);
    const Foam::dictionary r
    (
        Foam::IStringStream
        (
            "rheologyModel powerLaw; powerLawCoeffs { K 1.49; n 0.3; gammaDotMin 1e-3; }"
        )()
    );
    s.rheology.reset(Foam::slurry::rheologyModel::New(r).ptr());
    for (const double g : {1.0, 100.0, 1e4})
    {
        EXPECT_NEAR(s.filmViscosity(g)/(1.49*std::pow(g, -0.7)), 1, 1e-12);
    }
}
