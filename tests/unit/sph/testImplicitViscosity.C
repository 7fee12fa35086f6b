/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of 'viscousIntegration implicit' (sphViscousSolve.C,
  implicitViscousTerm, conjugateGradientSolver), in-process on a fully
  periodic box of liquid in a shear wave at uniform density (no walls, no
  gravity: the explicit acceleration is the viscous sum alone):

    - on the lattice a wave is an eigenvector of the discrete viscous
      operator, a_E = lambda v, with lambda measured from the explicit
      model for each of three waves; one implicit step of 100 explicit
      viscous limits on their sum must then be backward Euler of that
      same operator, each wave times 1/(1 - dt lambda), to the solver's
      tolerance (both viscous terms, 2D and 3D), with the
      momentum of the box unchanged; the step's viscous acceleration is
      (v1 - v0)/dt;
    - a solve that cannot reach its tolerance in the iterations allowed
      makes check() report the step and the residual.
\*---------------------------------------------------------------------------*/

#include "sphCaseTools.H"

using namespace sphTest;

namespace
{

const double dx = 1e-4;
const double rho0 = 1000;
const double mu = 1e-3;

//- Wave amplitude: small enough that the drift of one step (U dt) leaves
//  the lattice, and so the operator, unchanged to round-off
const double U = 1e-12;


struct waveCase
{
    caseSetup setup;
    std::vector<vec3> x, v;
    double V;
};


//- A shear wave of m periods across the box: component c of the velocity
//  varying along axis q (q != c: divergence-free)
struct mode
{
    int c;
    int q;
    int m;
};


waveCase shearWave
(
    const int dim,
    const int n,
    const viscousForm form,
    const std::string& extra,
    const std::vector<mode>& modes = {{0, 1, 1}}
)
{
    waveCase w;
    caseSetup& s = w.setup;
    s.dim = dim;
    const double L = n*dx;
    s.max = vec3(L, L, dim == 3 ? L : 0);
    s.periodic = (dim == 3) ? "x y z" : "x y";
    s.mu = mu;
    std::ostringstream os;
    os  << "kernel wendlandC2;\nparticleSpacing " << dx
        << ";\nhByDx 1.3;\nreferenceDensity " << rho0
        << ";\nspeedOfSound 1;\nviscousTerm " << name(form) << ";\n" << extra;
    s.sphProperties = os.str();
    w.x = fillBox(s.min, s.max, dx);
    w.v.resize(w.x.size());
    for (std::size_t i = 0; i < w.x.size(); ++i)
    {
        w.v[i] = vec3::Zero();
        for (const mode& md : modes)
        {
            const double k = 2*kernels::pi*md.m/L;
            w.v[i][md.c] += U*std::sin(k*w.x[i][md.q]);
        }
    }
    w.V = std::pow(dx, dim);
    return w;
}


//- The explicit viscous time-step limit of sph.C
double explicitLimit(const int dim, const viscousForm form)
{
    (void)dim;
    const double h = 1.3*dx;
    const double modeFactor = form == viscousForm::morris ? 1 : 3;
    return 0.125*rho0*h*h/(modeFactor*mu);
}


//- The explicit operator's eigenvalue for one wave (a_E = lambda v on the
//  lattice, checked)
double eigenvalue
(
    const int dim,
    const int n,
    const viscousForm form,
    const mode& md,
    waveCase& wave
)
{
    wave = shearWave(dim, n, form, "", {md});
    modelCase c("sphImplicitExplicit", wave.setup, wave.x, wave.v);
    c.setVolumes(std::vector<double>(wave.x.size(), wave.V));
    c.start();
    const vec3* aE = c.acceleration();
    double num = 0, den = 0;
    for (std::size_t i = 0; i < wave.x.size(); ++i)
    {
        num += aE[i].dot(wave.v[i]);
        den += wave.v[i].squaredNorm();
    }
    const double lambda = num/den;
    double notEigen = 0;
    for (std::size_t i = 0; i < wave.x.size(); ++i)
    {
        notEigen = std::max(notEigen, (aE[i] - lambda*wave.v[i]).norm());
    }
    EXPECT_LT(lambda, 0);
    EXPECT_LT(notEigen, 1e-9*std::abs(lambda)*U) << "not an eigenvector";
    return lambda;
}


void implicitStepIsBackwardEuler(const int dim, const int n, const viscousForm form)
{
    const std::string tag =
        std::string(name(form)) + " " + std::to_string(dim) + "D";

    // Three waves, each decaying by its own 1/(1 - dt lambda)
    const std::vector<mode> modes = {{0, 1, 1}, {0, 1, 3}, {1, 0, 2}};
    const double dt = 100*explicitLimit(dim, form);
    std::vector<vec3> exact;
    for (const mode& md : modes)
    {
        waveCase wave;
        const double lambda = eigenvalue(dim, n, form, md, wave);
        report
        (
            tag + ": dt lambda of the wave (" + std::to_string(md.m)
          + " periods)", dt*lambda
        );
        exact.resize(wave.x.size(), vec3::Zero());
        for (std::size_t i = 0; i < wave.x.size(); ++i)
        {
            exact[i] += wave.v[i]/(1 - dt*lambda);
        }
    }

    // One implicit step of 100 explicit limits on their sum
    std::ostringstream coeffs;
    coeffs
        << "viscousIntegration implicit;\nimplicitCoeffs { tolerance 1e-12;"
        << " maxIterations 2000; }\n";
    const waveCase w = shearWave(dim, n, form, coeffs.str(), modes);
    modelCase ci("sphImplicitStep", w.setup, w.x, w.v);
    ci.setVolumes(std::vector<double>(w.x.size(), w.V));
    ci.start();
    ci.model().evolve(0, dt);
    EXPECT_EQ(ci.model().check(), "") << tag;

    const vec3* v1 = ci.set().velocity();
    const vec3* aV = ci.set().get<vec3>("viscousAcceleration").begin();
    double err = 0, errAccel = 0, scale = 0;
    vec3 momentum = vec3::Zero();
    for (std::size_t i = 0; i < w.x.size(); ++i)
    {
        err = std::max(err, (v1[i] - exact[i]).norm());
        errAccel = std::max(errAccel, (dt*aV[i] - (v1[i] - w.v[i])).norm());
        scale = std::max(scale, (exact[i] - w.v[i]).norm());
        momentum += v1[i] - w.v[i];
    }
    report(tag + ": max |v1 - backward Euler| over the step's change", err/scale);
    EXPECT_LT(err/scale, 1e-9) << tag;
    EXPECT_LT(errAccel/scale, 1e-9) << tag << ": viscous acceleration";
    EXPECT_LT(momentum.norm()/(w.x.size()*scale), 1e-10) << tag << ": momentum";
}

} // End anonymous namespace


TEST(sphImplicitViscosity, stepIsBackwardEulerOfTheExplicitOperatorMorris_2D)
{
    implicitStepIsBackwardEuler(2, 16, viscousForm::morris);
}


TEST(sphImplicitViscosity, stepIsBackwardEulerOfTheExplicitOperatorMonaghanCleary_2D)
{
    implicitStepIsBackwardEuler(2, 16, viscousForm::monaghanCleary);
}


TEST(sphImplicitViscosity, stepIsBackwardEulerOfTheExplicitOperatorMorris_3D)
{
    implicitStepIsBackwardEuler(3, 8, viscousForm::morris);
}


TEST(sphImplicitViscosity, stepIsBackwardEulerOfTheExplicitOperatorMonaghanCleary_3D)
{
    implicitStepIsBackwardEuler(3, 8, viscousForm::monaghanCleary);
}


TEST(sphImplicitViscosity, unconvergedSolveStopsTheRun)
{
    // One iteration cannot reach 1e-12 on a wave of dt lambda ~ -10
    const waveCase w = shearWave
    (
        2, 16, viscousForm::morris,
        "viscousIntegration implicit;\n"
        "implicitCoeffs { tolerance 1e-12; maxIterations 1; }\n"
    );
    std::vector<vec3> v = w.v;
    // (a random-looking field: many modes, so CG needs many iterations)
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        v[i][0] += U*std::sin(37.0*i)*std::cos(11.0*i*i);
    }
    modelCase c("sphImplicitUnconverged", w.setup, w.x, v);
    c.setVolumes(std::vector<double>(w.x.size(), w.V));
    c.start();
    c.model().evolve(0, 100*explicitLimit(2, viscousForm::morris));
    const std::string failure = c.model().check();
    EXPECT_NE(failure.find("implicit viscosity did not converge at step"), std::string::npos)
        << failure;
    EXPECT_NE(failure.find("residual"), std::string::npos) << failure;
    EXPECT_NE(failure.find("maxIterations 1"), std::string::npos) << failure;
}


// ************************************************************************* //
