/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::granular

Description
    Closest point of a triangle to a point, with the feature of the
    triangle on which it lies (the interior, one of the three edges or one
    of the three vertices): the geometric kernel of the contact of a sphere
    with a triangulated wall (triMesh).  Free of OpenFOAM.

    The Voronoi-region test of Ericson (2005, section 5.1.5): barycentric
    parameters from dot products, no square root, no division except on
    the edge and face regions.  The region is decided with closed
    inequalities in the order vertex, edge, face, so that a point exactly
    on the boundary of two regions gets the lower-dimensional feature.

    Features are numbered as in triFeature: the face, the vertices a, b, c
    and the edges ab, bc, ca.

    References:
    \verbatim
        Ericson, C. (2005). Real-Time Collision Detection. Morgan
        Kaufmann, San Francisco, section 5.1.5.
    \endverbatim

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_demTriangle_H
#define slurry_granular_demTriangle_H

#include "contactLaw.H"

namespace Foam
{
namespace slurry
{
namespace granular
{

//- Feature of a triangle (a, b, c) nearest to a point
enum class triFeature : int
{
    face = 0,
    vertexA = 1, vertexB = 2, vertexC = 3,
    edgeAB = 4, edgeBC = 5, edgeCA = 6
};


//- The closest point and its feature
struct triClosest
{
    vec3 point;
    triFeature feature;
};


//- Whether a feature is an edge (edgeAB, edgeBC, edgeCA)
inline bool isEdge(const triFeature f)
{
    return int(f) >= int(triFeature::edgeAB);
}


//- Whether a feature is a vertex (vertexA, vertexB, vertexC)
inline bool isVertex(const triFeature f)
{
    return int(f) >= 1 && int(f) <= 3;
}


//- Closest point of the triangle (a, b, c) to p (Ericson 5.1.5)
inline triClosest closestPointOnTriangle
(
    const vec3& p,
    const vec3& a,
    const vec3& b,
    const vec3& c
)
{
    const vec3 ab = b - a;
    const vec3 ac = c - a;

    const vec3 ap = p - a;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
    {
        return {a, triFeature::vertexA};
    }

    const vec3 bp = p - b;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
    {
        return {b, triFeature::vertexB};
    }

    const double vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        const double v = d1/(d1 - d3);
        return {a + v*ab, triFeature::edgeAB};
    }

    const vec3 cp = p - c;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
    {
        return {c, triFeature::vertexC};
    }

    const double vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        const double w = d2/(d2 - d6);
        return {a + w*ac, triFeature::edgeCA};
    }

    const double va = d3*d6 - d5*d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    {
        const double w = (d4 - d3)/((d4 - d3) + (d5 - d6));
        return {b + w*(c - b), triFeature::edgeBC};
    }

    const double denom = 1/(va + vb + vc);
    const double v = vb*denom;
    const double w = vc*denom;
    return {a + v*ab + w*ac, triFeature::face};
}


//- Squared distance from p to the triangle (a, b, c)
inline double squaredDistanceToTriangle
(
    const vec3& p,
    const vec3& a,
    const vec3& b,
    const vec3& c
)
{
    return (p - closestPointOnTriangle(p, a, b, c).point).squaredNorm();
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
