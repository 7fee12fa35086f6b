/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The cylinder wall closed by end faces ('extent'): the signed distance
    of a bob of finite length and of a cup with its bottom against the
    closed forms, and their dummy particles: all in the solid within the
    depth asked for, no two at one place, their volumes filling the band
    behind the surface, and without 'extent' the infinite cylinder as
    before.

\*---------------------------------------------------------------------------*/

#include "cylinderWall.H"
#include "slurryTestTools.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"

#include <gtest/gtest.h>
#include <cmath>
#include <set>
#include <tuple>

using namespace Foam;
using namespace Foam::slurry;

namespace
{

autoPtr<wall> makeWall(const std::string& text, const domainBox& box)
{
    IStringStream is(text);
    const dictionary dict(is);
    return wall::New("w", dict, box);
}

const domainBox box
(
    vec3(-0.012, -0.012, -0.006), vec3(0.012, 0.012, 0.012),
    {false, false, false}, 3
);

} // End anonymous namespace


TEST(closedCylinder, signedDistanceIsTheClosedForm)
{
    // Bob: radius 0.005 from z = 0 up, fluid outside
    const autoPtr<wall> bob = makeWall
    (
        "type cylinder; centre (0 0 0); axis (0 0 1); radius 0.005;"
        " fluidSide outside; extent (0 1);",
        box
    );
    EXPECT_NEAR(bob->signedDistance0(vec3(0.007, 0, 0.004)), 0.002, 1e-15);
    EXPECT_NEAR(bob->signedDistance0(vec3(0.001, 0.001, -0.003)), 0.003, 1e-15);
    // Below the rim edge: the distance to the edge
    EXPECT_NEAR
    (
        bob->signedDistance0(vec3(0.008, 0, -0.004)), 0.005, 1e-15
    );
    // Inside: the nearer of the side and the end face, negative
    EXPECT_NEAR(bob->signedDistance0(vec3(0.004, 0, 0.003)), -0.001, 1e-15);
    EXPECT_NEAR(bob->signedDistance0(vec3(0, 0, 0.0005)), -0.0005, 1e-15);

    // Cup: radius 0.01, bottom at z = -0.004, fluid inside
    const autoPtr<wall> cup = makeWall
    (
        "type cylinder; centre (0 0 0); axis (0 0 1); radius 0.01;"
        " fluidSide inside; extent (-0.004 1);",
        box
    );
    EXPECT_NEAR(cup->signedDistance0(vec3(0, 0, 0)), 0.004, 1e-15);
    EXPECT_NEAR(cup->signedDistance0(vec3(0.009, 0, 0.005)), 0.001, 1e-15);
    EXPECT_NEAR(cup->signedDistance0(vec3(0, 0, -0.005)), -0.001, 1e-15);
    EXPECT_NEAR
    (
        cup->signedDistance0(vec3(0.013, 0, -0.008)), -0.005, 1e-15
    );

    // Without extent: the infinite cylinder
    const autoPtr<wall> pipe = makeWall
    (
        "type cylinder; centre (0 0 0); axis (0 0 1); radius 0.01;"
        " fluidSide inside;",
        box
    );
    EXPECT_EQ(pipe->signedDistance0(vec3(0.003, 0.004, -1)), 0.01 - 0.005);
}


TEST(closedCylinder, dummiesFillTheBandBehindTheSurfaceOnce)
{
    const scalar dx = 5e-4, depth = 3*dx;
    const wall::dummyLayout layout = wall::closePacked(dx);
    const scalar pi = constant::mathematical::pi;
    // The lattice's band: whole ring layers (layout spacing) behind the
    // side, whole dx layers behind an end face
    const label nRings =
        label(std::floor((depth - layout.firstDepth)/layout.spacing + 1e-9)) + 1;
    const scalar tSide = nRings*layout.spacing, tEnd = 3*dx;

    for (const bool isCup : {false, true})
    {
        const scalar R = isCup ? 0.01 : 0.005, a0 = isCup ? -0.004 : 0;
        const autoPtr<wall> w = makeWall
        (
            isCup
          ? "type cylinder; centre (0 0 0); axis (0 0 1); radius 0.01;"
            " fluidSide inside; extent (-0.004 1);"
          : "type cylinder; centre (0 0 0); axis (0 0 1); radius 0.005;"
            " fluidSide outside; extent (0 1);",
            box
        );
        std::vector<vec3> x;
        std::vector<scalar> V;
        w->dummyParticles(dx, depth, layout, x, V);
        ASSERT_GT(x.size(), 1000u);

        // All in the solid within depth, no two at one place
        scalar worst = 0;
        std::set<std::tuple<long, long, long>> seen;
        // Volumes of a slice of the side far from the end, of a core of
        // the end face far from the side; dummies round the rim edge
        // (rCore on a boundary between the rings' cells, R - k spacing)
        const scalar dn = layout.spacing;
        const scalar z1 = 0.006, z2 = 0.008;
        const scalar rCore = R - std::ceil((depth + dx)/dn)*dn;
        scalar sideV = 0, endV = 0;
        label nEdge = 0;
        for (std::size_t k = 0; k < x.size(); ++k)
        {
            const scalar d = w->signedDistance0(x[k]);
            EXPECT_LT(d, 0) << "dummy " << k << " on the fluid side";
            worst = std::min(worst, d);
            seen.insert
            (
                std::make_tuple
                (
                    std::lround(x[k][0]/(1e-3*dx)),
                    std::lround(x[k][1]/(1e-3*dx)),
                    std::lround(x[k][2]/(1e-3*dx))
                )
            );
            const scalar r = std::hypot(x[k][0], x[k][1]);
            const scalar z = x[k][2];
            if (z > z1 && z < z2 && std::fabs(r - R) < depth)
            {
                sideV += V[k];
            }
            if (r < rCore && std::fabs(z - a0) < depth)
            {
                endV += V[k];
            }
            nEdge += (isCup && r > R && z < a0);
        }
        EXPECT_GE(worst, -depth*(1 + 1e-9));
        EXPECT_EQ(seen.size(), x.size()) << "dummies at the same place";

        const scalar Rb = isCup ? R + tSide : R - tSide;
        const scalar sideErr =
            sideV/(pi*std::fabs(R*R - Rb*Rb)*(z2 - z1)) - 1;
        // (the innermost ring's cell leaves a hole on the axis)
        const scalar rHole = std::max
        (
            0.0, R - (std::floor((R - 0.25*dx)/dn - 0.5) + 1)*dn
        );
        const scalar endErr =
            endV/(pi*(rCore*rCore - rHole*rHole)*tEnd) - 1;
        std::cout << "    [solver] closedCylinder_" << (isCup ? "cup" : "bob")
            << ": " << x.size() << " dummies, side shell volume error "
            << sideErr << ", end face " << endErr << std::endl;
        EXPECT_LT(std::fabs(sideErr), 1e-9);
        EXPECT_LT(std::fabs(endErr), 0.02);
        if (isCup)
        {
            EXPECT_GT(nEdge, 100) << "the cup's rim edge has no dummies";
        }
    }
}


TEST(closedCylinder, refusesAnExtentThatIsNotAnInterval)
{
    const std::string msg = slurryTest::errorMessage
    (
        []()
        {
            makeWall
            (
                "type cylinder; centre (0 0 0); axis (0 0 1); radius 0.005;"
                " fluidSide outside; extent (1 0);",
                box
            );
        }
    );
    EXPECT_NE(msg.find("Entry 'extent'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("a0 < a1"), std::string::npos) << msg;
}
