/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the sph model's Verlet list (neighbourSkin):
  runs with a skin, whose list is kept over many steps, are bit-identical
  to runs without (a build at every evaluation), so results do not depend
  on when the list was built:

    - a fully periodic box of power-law liquid with random velocities
      (particles cross the periodic sides), and a permutation of the
      particles mid-run as the solver's sorting makes
    - a 30 degree sector of a Couette annulus (rotational periodicity)
      with a turning bob: fluid particles and the bob's dummies wrap
      across the seams, the images change; the wall loads too
\*---------------------------------------------------------------------------*/

#include "sphCaseTools.H"

#include <algorithm>
#include <random>

using namespace sphTest;

namespace
{

const double dx = 1e-4;
const double pi = 3.14159265358979323846;


struct runResult
{
    std::vector<vec3> x, v;
    std::vector<double> rho;
    std::vector<Foam::slurry::particleModels::sph::wallLoad> loads;
    std::size_t builds = 0;
    int steps = 0;
};


//- Advance a started case by 'steps' stable steps, permuting the
//  particles (by 'order', if given) after step 'permuteAt'
runResult advance
(
    modelCase& c,
    const int steps,
    const int permuteAt = -1,
    const std::vector<std::size_t>& order = std::vector<std::size_t>()
)
{
    double t = 0;
    for (int s = 0; s < steps; ++s)
    {
        const double dt = c.model().maxDeltaT();
        c.model().evolve(t, dt);
        t += dt;
        if (s == permuteAt)
        {
            c.set().permute(order);
        }
    }
    runResult r;
    const std::size_t n = c.set().size();
    r.x.assign(c.set().position(), c.set().position() + n);
    r.v.assign(c.set().velocity(), c.set().velocity() + n);
    const double* rho = c.set().get<double>("density").begin();
    r.rho.assign(rho, rho + n);
    r.loads = c.model().wallLoads();
    r.builds = c.model().neighbours().nBuilds();
    r.steps = steps;
    return r;
}


void expectIdentical(const runResult& a, const runResult& b, const std::string& tag)
{
    ASSERT_EQ(a.x.size(), b.x.size()) << tag;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.x.size(); ++i)
    {
        if (a.x[i] != b.x[i] || a.v[i] != b.v[i] || a.rho[i] != b.rho[i])
        {
            ++differ;
        }
    }
    EXPECT_EQ(differ, 0u) << tag << ": particles not bit-identical";
    ASSERT_EQ(a.loads.size(), b.loads.size()) << tag;
    for (std::size_t w = 0; w < a.loads.size(); ++w)
    {
        EXPECT_TRUE
        (
            a.loads[w].forcePressure == b.loads[w].forcePressure
         && a.loads[w].forceViscous == b.loads[w].forceViscous
         && a.loads[w].torquePressure == b.loads[w].torquePressure
         && a.loads[w].torqueViscous == b.loads[w].torqueViscous
        )   << tag << ": loads on wall " << w << " differ";
    }
}


std::string skinEntry(const double skin)
{
    return "neighbourSkin " + std::to_string(skin) + ";\n";
}


//- Periodic box of power-law liquid, jittered lattice, random velocities
runResult periodicBox(const double skin, const bool permute)
{
    const int n = 24;
    caseSetup s;
    s.dim = 2;
    s.max = vec3(n*dx, n*dx, 0);
    s.periodic = "x y";
    s.rheologyProperties =
        "rheologyModel powerLaw;\n"
        "powerLawCoeffs { K 0.01; n 0.6; gammaDotMin 1; }\n";
    s.sphProperties =
        "kernel wendlandC2;\nparticleSpacing 1e-4;\nhByDx 1.3;\n"
        "referenceDensity 1000;\nspeedOfSound 1;\n"
        "viscousTerm morris;\ndensityDiffusion 0.1;\n"
      + skinEntry(skin);

    std::mt19937_64 gen(42);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<vec3> x = fillBox(s.min, s.max, dx), v(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        x[i] += vec3(0.1*dx*u(gen), 0.1*dx*u(gen), 0);
        v[i] = vec3(0.05*u(gen), 0.05*u(gen), 0);
    }
    std::vector<std::size_t> order(x.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        order[i] = i;
    }
    std::shuffle(order.begin(), order.end(), gen);

    modelCase c("sphVerletBox" + std::to_string(skin), s, x, v);
    c.start();
    return advance(c, 150, permute ? 60 : -1, order);
}


//- 30 degree sector of an annulus, particles in rings, the bob turning
runResult sectorAnnulus(const double skin)
{
    const double angle = pi/6;
    const double Ri = 20*dx, Ro = 30*dx, m = 6*dx;
    caseSetup s;
    s.dim = 2;
    s.min = vec3(-Ro - m, -Ro - m, 0);
    s.max = vec3(Ro + m, Ro + m, 0);
    s.periodic = "";
    s.mu = 0.02;
    std::ostringstream walls;
    walls.precision(17);
    walls
        << "rotationalPeriodicity { axis (0 0 1); angle 30; }\n"
        << "walls\n{\n"
        << "    bob { type cylinder; centre (0 0 0); axis (0 0 1); radius "
        << Ri << "; fluidSide outside;\n"
        << "        motion { origin (0 0 0); axis (0 0 1);"
        << " omega table ((0 0) (0.002 50) (1 50)); } }\n"
        << "    cup { type cylinder; centre (0 0 0); axis (0 0 1); radius "
        << Ro << "; fluidSide inside; }\n}\n";
    s.sphProperties =
        "kernel wendlandC2;\nparticleSpacing 1e-4;\nhByDx 1.3;\n"
        "referenceDensity 1000;\nreferenceVelocity 0.1;\n"
        "viscousTerm monaghanCleary;\n"
      + skinEntry(skin) + walls.str();

    // Rings, jittered, with random velocities: particles come to the
    // seams from any distance (on the rings they keep dx/2 from them)
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<vec3> x, v;
    std::vector<double> V;
    for (int j = 0; j < 10; ++j)
    {
        const double r = Ri + (j + 0.5)*dx;
        const int nt = int(std::round(angle*r/dx));
        for (int i = 0; i < nt; ++i)
        {
            const double th = (i + 0.5 + 0.3*u(gen))*angle/nt;
            x.push_back(vec3(r*std::cos(th), r*std::sin(th), 0));
            v.push_back(vec3(0.02*u(gen), 0.02*u(gen), 0));
            V.push_back(dx*angle*r/nt);
        }
    }

    modelCase c("sphVerletSector" + std::to_string(skin), s, x, v);
    c.setVolumes(V);
    c.start();
    return advance(c, 300);
}

} // End anonymous namespace


TEST(sphVerletList, periodicBoxIndependentOfSkin)
{
    const runResult r0 = periodicBox(0, false);
    for (const double skin : {0.3, 1.0})
    {
        const runResult r = periodicBox(skin, false);
        expectIdentical(r0, r, "skin " + std::to_string(skin));
        // (the list was kept over several steps)
        EXPECT_LT(r.builds, std::size_t(r.steps/3)) << "skin " << skin;
        report
        (
            "periodic box, skin " + std::to_string(skin)
          + " h: list builds per step", double(r.builds)/r.steps
        );
    }
}


TEST(sphVerletList, permutationBuildsAgain)
{
    const runResult r0 = periodicBox(0, true);
    const runResult r = periodicBox(0.3, true);
    expectIdentical(r0, r, "permuted mid-run");
}


TEST(sphVerletList, sectorWithTurningBobIndependentOfSkin)
{
    // (a skin of 2h: the particles near the seams travel farther than
    // their distance to the seam between builds, so a missing image
    // would show)
    const runResult r0 = sectorAnnulus(0);
    for (const double skin : {0.5, 2.0})
    {
        const runResult r = sectorAnnulus(skin);
        expectIdentical(r0, r, "sector, skin " + std::to_string(skin));
        EXPECT_LT(r.builds, std::size_t(r.steps)) << "the list was never kept";
        report
        (
            "sector, skin " + std::to_string(skin)
          + " h: list builds per step", double(r.builds)/r.steps
        );
        // (the bob's loads are there: the test sees the walls)
        EXPECT_GT(std::abs(r.loads[0].torqueViscous[2]), 0);
    }
}


// ************************************************************************* //
