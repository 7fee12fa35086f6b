/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    'shearRateCorrection cubicFit' (sph.H): the shear rate of a cubic
    channel profile u(y) = U eta (1 - eta)(1 + eta), eta = y/H, with
    no-slip walls at y = 0 and H, is exact (to round-off) on every
    particle, next to the walls too; the SPH sum (none) is not.

\*---------------------------------------------------------------------------*/

#include "sphCaseTools.H"

#include <algorithm>

using namespace sphTest;

namespace
{

//- Largest |gammaDot - |u'(y)|| over U/H of the hexagonal channel
double worstShearRate(const std::string& correction)
{
    const double dx = 1e-4, rho0 = 1000, U = 1e-3;
    const int nx = 12, ny = 23, margin = 6;
    const double H = 20*dx;
    const double dy = H/ny;

    caseSetup s;
    s.dim = 2;
    s.min = vec3(0, -margin*dx, 0);
    s.max = vec3(nx*dx, H + margin*dx, 0);
    s.periodic = "x";
    s.rheologyProperties =
        "rheologyModel powerLaw;\n"
        "powerLawCoeffs { K 1e-3; n 0.5; gammaDotMin 1e-12; }\n";
    std::ostringstream os;
    os.precision(17);
    os  << "kernel wendlandC2;\nparticleSpacing " << dx
        << ";\nhByDx 1.3;\nreferenceDensity " << rho0
        << ";\nspeedOfSound 1;\nviscousTerm monaghanCleary;\n"
        << "shearRateCorrection " << correction << ";\n"
        << "walls\n{\n"
        << "    floor { type plane; point (0 0 0); normal (0 1 0); }\n"
        << "    ceiling { type plane; point (0 " << H
        << " 0); normal (0 -1 0); }\n}\n";
    s.sphProperties = os.str();

    std::vector<vec3> x, v;
    for (int j = 0; j < ny; ++j)
    {
        for (int i = 0; i < nx; ++i)
        {
            const vec3 p((i + 0.25 + 0.5*(j % 2))*dx, (j + 0.5)*dy, 0);
            const double eta = p[1]/H;
            x.push_back(p);
            v.push_back(vec3(U*eta*(1 - eta)*(1 + eta), 0, 0));
        }
    }
    modelCase c("sphShearRateFit" + correction, s, x, v);
    c.setVolumes(std::vector<double>(x.size(), dx*dy));
    c.start();
    const double* gd = c.set().get<double>("shearRate").begin();
    double worst = 0;
    for (std::size_t a = 0; a < x.size(); ++a)
    {
        const double eta = x[a][1]/H;
        const double exact = std::abs(U/H*(1 - 3*eta*eta));
        worst = std::max(worst, std::abs(gd[a] - exact)/(U/H));
    }
    return worst;
}

} // End anonymous namespace


TEST(sphShearRate, cubicFitExactForCubicChannelProfile_2D)
{
    EXPECT_LT(worstShearRate("cubicFit"), 1e-8);
}


TEST(sphShearRate, sphSumIsNotExactNextToWalls_2D)
{
    EXPECT_GT(worstShearRate("none"), 1e-2);
}

// ************************************************************************* //
