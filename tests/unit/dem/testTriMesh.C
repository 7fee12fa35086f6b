/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the triangulated DEM wall (demTriMesh.H): the
  closest-point features of a triangle, one contact per touched feature
  (flat tessellations, convex ridges and vertices, concave corners), the
  search grid, and bad surfaces
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "demTriMesh.H"

#include <random>

using namespace demTest;

namespace
{

//- A square [-L, L]^2 at z = 0 as a fan of 8 triangles about the centre
//  (centre point, 4 corners, 4 edge midpoints)
triMesh fanSquare(const double L)
{
    std::vector<vec3> p =
    {
        vec3(0, 0, 0),
        vec3(-L, -L, 0), vec3(0, -L, 0), vec3(L, -L, 0), vec3(L, 0, 0),
        vec3(L, L, 0), vec3(0, L, 0), vec3(-L, L, 0), vec3(-L, 0, 0)
    };
    std::vector<triMesh::face> f;
    for (int k = 0; k < 8; ++k)
    {
        f.push_back({0, 1 + k, 1 + (k + 1) % 8});
    }
    return triMesh(p, f);
}


//- The inside of the unit cube [0, 1]^3 as 12 triangles
triMesh cube()
{
    std::vector<vec3> p;
    for (int k = 0; k < 8; ++k)
    {
        p.push_back(vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
    }
    const int quads[6][4] =
    {
        {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
        {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}
    };
    std::vector<triMesh::face> f;
    for (const auto& q : quads)
    {
        f.push_back({q[0], q[1], q[2]});
        f.push_back({q[0], q[2], q[3]});
    }
    return triMesh(p, f);
}


std::vector<surfaceContact> contacts(triMesh& m, const vec3& x, const double R)
{
    std::vector<std::int32_t> tris;
    m.near(x, R, tris);
    std::vector<surfaceContact> out;
    m.sphereContacts(x, R, tris.data(), tris.size(), out);
    return out;
}

} // End anonymous namespace


TEST(demTriangle, closestPointFeatures)
{
    const vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    struct probe { vec3 p; triFeature f; vec3 cp; };
    const probe probes[] =
    {
        {vec3(0.2, 0.2, 0.5), triFeature::face, vec3(0.2, 0.2, 0)},
        {vec3(-1, -1, 0.3), triFeature::vertexA, a},
        {vec3(2, -0.5, -0.3), triFeature::vertexB, b},
        {vec3(-0.2, 3, 0), triFeature::vertexC, c},
        {vec3(0.5, -1, 0.2), triFeature::edgeAB, vec3(0.5, 0, 0)},
        {vec3(1, 1, 0.1), triFeature::edgeBC, vec3(0.5, 0.5, 0)},
        {vec3(-1, 0.5, 0), triFeature::edgeCA, vec3(0, 0.5, 0)},
    };
    for (const probe& q : probes)
    {
        const triClosest r = closestPointOnTriangle(q.p, a, b, c);
        EXPECT_EQ(int(r.feature), int(q.f));
        EXPECT_LT((r.point - q.cp).norm(), 1e-15);
    }
}


TEST(demTriMesh, topologyOfAClosedCube)
{
    const triMesh m = cube();
    EXPECT_EQ(m.nFaces(), 12u);
    EXPECT_EQ(m.nPoints(), 8u);
    EXPECT_EQ(m.nEdges(), 18u);
    EXPECT_EQ(m.nOpenEdges(), 0u);
    EXPECT_EQ(m.nNonManifoldEdges(), 0u);
}


TEST(demTriMesh, flatTessellationGivesOneContactAnywhere)
{
    // A sphere on the fan-triangulated square must see one contact, with
    // the plane's normal and distance, wherever it sits: inside a face, on
    // an edge (shared by two faces), on the centre vertex (8 faces) or on
    // an edge midpoint vertex
    triMesh m = fanSquare(1.0);
    const double R = 0.1;
    m.buildGrid(R + 0.02);

    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-0.8, 0.8);
    std::vector<vec3> spots =
    {
        vec3(0, 0, 0.09),           // centre vertex
        vec3(0.3, 0.3, 0.09),       // on a diagonal edge
        vec3(0.5, 0, 0.095),        // on an axis edge
        vec3(0, 1, 0.09)            // boundary vertex (edge midpoint)
    };
    for (int k = 0; k < 200; ++k)
    {
        spots.push_back(vec3(u(gen), u(gen), 0.05 + 0.04*u(gen)));
    }

    double worstNormal = 0, worstDistance = 0;
    for (const vec3& x : spots)
    {
        const std::vector<surfaceContact> c = contacts(m, x, R);
        ASSERT_EQ(c.size(), 1u) << "at " << x.transpose();
        worstNormal = std::max(worstNormal, (c[0].normal - vec3::UnitZ()).norm());
        worstDistance = std::max(worstDistance, std::fabs(c[0].distance - x[2]));
    }
    report("flatFan_normalError", worstNormal);
    report("flatFan_distanceError", worstDistance);
    EXPECT_LT(worstNormal, 1e-12);
    EXPECT_LT(worstDistance, 1e-15);

    // Face contacts use the analytic-plane arithmetic: exact
    const std::vector<surfaceContact> c = contacts(m, vec3(0.31, 0.1, 0.07), R);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].distance, 0.07);
    EXPECT_EQ(c[0].normal, vec3::UnitZ());
}


TEST(demTriMesh, convexRidgeAndVertexGiveOneContact)
{
    // A roof: two faces meeting at the ridge x = 0, z = 0.1, sloping down
    std::vector<vec3> p =
    {
        vec3(-1, -1, 0), vec3(0, -1, 0.1), vec3(0, 1, 0.1), vec3(-1, 1, 0),
        vec3(1, -1, 0), vec3(1, 1, 0)
    };
    std::vector<triMesh::face> f =
    {
        {0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}
    };
    triMesh m(p, f);
    const double R = 0.05;
    m.buildGrid(R + 0.01);

    // Above the ridge: one edge contact, normal straight up
    std::vector<surfaceContact> c = contacts(m, vec3(0, 0.3, 0.14), R);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].distance, 0.04, 1e-15);
    EXPECT_LT((c[0].normal - vec3::UnitZ()).norm(), 1e-14);
    EXPECT_EQ(c[0].feature, m.edgeKey(m.faceEdges(0)[1]));

    // Above the ridge's end vertex, beyond the surface: one vertex contact
    c = contacts(m, vec3(0, -1.02, 0.13), R);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].feature, m.pointKey(1));
}


TEST(demTriMesh, concaveCornerGivesOneContactPerFace)
{
    // A sphere in a corner of a closed box presses on the three faces of
    // the corner: three face contacts, whatever the triangulation
    triMesh m = cube();
    const double R = 0.1;
    m.buildGrid(R + 0.02);

    std::vector<surfaceContact> c = contacts(m, vec3(0.09, 0.08, 0.07), R);
    ASSERT_EQ(c.size(), 3u);
    double sum = 0;
    for (const surfaceContact& k : c)
    {
        EXPECT_LT(k.feature, std::int64_t(m.nFaces())) << "not a face";
        sum += k.distance;
    }
    EXPECT_NEAR(sum, 0.09 + 0.08 + 0.07, 1e-15);

    // On the diagonal of a face (an edge of two of its triangles): one
    c = contacts(m, vec3(0.5, 0.5, 0.05), R);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].distance, 0.05, 1e-15);
    EXPECT_LT((c[0].normal - vec3::UnitZ()).norm(), 1e-14);

    // In the middle of the box: none
    EXPECT_TRUE(contacts(m, vec3(0.5, 0.5, 0.5), R).empty());
}


TEST(demTriMesh, shallowValleyOfATessellatedDrumIsOneContact)
{
    // Two facets meeting at a 4-degree valley along x = 0: a sphere right
    // above the valley presses on both; they are one contact, the deeper
    const double a = 2*demPi/180;
    std::vector<vec3> p =
    {
        vec3(-1, -1, std::tan(a)), vec3(0, -1, 0), vec3(0, 1, 0),
        vec3(-1, 1, std::tan(a)), vec3(1, -1, std::tan(a)), vec3(1, 1, std::tan(a))
    };
    std::vector<triMesh::face> f = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
    triMesh m(p, f);
    const double R = 0.1;
    m.buildGrid(R + 0.01);
    EXPECT_TRUE(m.edgeActive(m.faceEdges(0)[1]));     // the valley: not flat

    const std::vector<surfaceContact> c = contacts(m, vec3(0.001, 0, 0.095), R);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_LT(c[0].feature, std::int64_t(m.nFaces()));
}


TEST(demTriMesh, gridFindsEveryTriangleWithinTheMargin)
{
    triMesh m = cube();
    const double margin = 0.07;
    m.buildGrid(margin, 200);       // coarse: few, large cells
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-0.2, 1.2);
    int missed = 0, checked = 0;
    for (int k = 0; k < 5000; ++k)
    {
        const vec3 x(u(gen), u(gen), u(gen));
        std::vector<std::int32_t> found;
        m.near(x, margin, found);
        for (std::size_t f = 0; f < m.nFaces(); ++f)
        {
            const triMesh::face& t = m.faces()[f];
            const double d2 = squaredDistanceToTriangle
            (
                x, m.points()[t[0]], m.points()[t[1]], m.points()[t[2]]
            );
            if (d2 < margin*margin)
            {
                ++checked;
                missed +=
                    std::find(found.begin(), found.end(), std::int32_t(f))
                 == found.end();
            }
        }
    }
    EXPECT_GT(checked, 1000);
    EXPECT_EQ(missed, 0);
}


TEST(demTriMesh, badSurfacesAreRejectedWithTheTriangle)
{
    std::vector<vec3> p = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(2, 0, 0)};
    try
    {
        triMesh m(p, {{0, 1, 2}});
        ADD_FAILURE() << "a degenerate triangle was accepted";
    }
    catch (const std::invalid_argument& e)
    {
        EXPECT_NE(std::string(e.what()).find("triangle 0"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("zero area"), std::string::npos);
    }
    EXPECT_THROW(triMesh(p, {{0, 1, 5}}), std::invalid_argument);
}


// ************************************************************************* //
