/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The contacts of a sphere with a triMesh, one per touched feature (see
    demTriMesh.H): the features the candidate triangles reach, less those
    seen through a touched face or edge and all but the deepest of the
    contacts with nearly the same normal.

\*---------------------------------------------------------------------------*/

#include "demTriMesh.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::granular::triMesh::touchedFeatures
(
    const vec3& x,
    const double R,
    const std::int32_t* tris,
    const std::size_t nTris,
    std::vector<surfaceContact>& out
) const
{
    const std::size_t first = out.size();
    const double R2 = R*R;

    // Every touched feature once (the first triangle that reaches it)
    for (std::size_t k = 0; k < nTris; ++k)
    {
        const std::int32_t f = tris[k];
        const face& t = faces_[f];
        const vec3& a = points_[t[0]];
        const triClosest cl =
            closestPointOnTriangle(x, a, points_[t[1]], points_[t[2]]);

        surfaceContact m;
        if (cl.feature == triFeature::face)
        {
            // Through the plane of the face: the same arithmetic as an
            // analytic plane
            const vec3& n = normals_[f];
            const double sd = (x - a).dot(n);
            m.distance = std::fabs(sd);
            if (!(m.distance < R))
            {
                continue;
            }
            m.normal = (sd >= 0) ? n : vec3(-n);
            m.point = x - sd*n;
            m.feature = faceKey(f);
        }
        else
        {
            const vec3 d = x - cl.point;
            const double d2 = d.squaredNorm();
            if (!(d2 < R2))
            {
                continue;
            }
            m.distance = std::sqrt(d2);
            m.normal =
                m.distance > 0
              ? vec3(d/m.distance)
              : normals_[f];
            m.point = cl.point;
            m.feature = featureKey(f, cl.feature);

            // Inside a flat region an edge or vertex is the plane itself
            // only right under the sphere (normal = the face's)
            const bool active =
                isEdge(cl.feature)
              ? edgeActive_[std::size_t(m.feature - faceKey(faces_.size()))]
              : pointActive_
                [
                    std::size_t
                    (
                        m.feature - faceKey(faces_.size())
                      - std::int64_t(edges_.size())
                    )
                ];
            if (!active && m.normal.cross(normals_[f]).norm() > 1e-8)
            {
                continue;
            }
        }

        if (!hasKey(out, first, out.size(), m.feature))
        {
            out.push_back(m);
        }
    }
}


void Foam::slurry::granular::triMesh::markCovered
(
    std::vector<surfaceContact>& out,
    const std::size_t first,
    const std::size_t last
) const
{
    // Mark edges and vertices seen through a touched face or edge (an
    // edge marked here has a touched face, which also covers its
    // vertices, so the marks do not change the outcome of later tests)
    const std::int64_t nF = std::int64_t(faces_.size());
    const std::int64_t nE = std::int64_t(edges_.size());
    for (std::size_t k = first; k < last; ++k)
    {
        const std::int64_t key = out[k].feature;
        bool covered = false;
        if (key >= nF && key < nF + nE)
        {
            const std::size_t e = std::size_t(key - nF);
            for
            (
                std::size_t j = edgeFacesStart_[e];
                !covered && j < edgeFacesStart_[e + 1];
                ++j
            )
            {
                covered = hasKey(out, first, last, faceKey(edgeFaces_[j]));
            }
        }
        else if (key >= nF + nE)
        {
            const std::size_t p = std::size_t(key - nF - nE);
            for
            (
                std::size_t j = pointFacesStart_[p];
                !covered && j < pointFacesStart_[p + 1];
                ++j
            )
            {
                covered = hasKey(out, first, last, faceKey(pointFaces_[j]));
            }
            for
            (
                std::size_t j = pointEdgesStart_[p];
                !covered && j < pointEdgesStart_[p + 1];
                ++j
            )
            {
                covered = hasKey(out, first, last, edgeKey(pointEdges_[j]));
            }
        }
        if (covered)
        {
            out[k].feature = -1;
        }
    }
}


void Foam::slurry::granular::triMesh::markAlike
(
    std::vector<surfaceContact>& out,
    const std::size_t first,
    const std::size_t last
)
{
    for (std::size_t k = first; k < last; ++k)
    {
        if (out[k].feature < 0)
        {
            continue;
        }
        for (std::size_t j = first; j < last; ++j)
        {
            if
            (
                j == k || out[j].feature < 0
             || out[j].normal.dot(out[k].normal) < mergeCosine
            )
            {
                continue;
            }
            const bool deeper =
                out[j].distance < out[k].distance
             || (
                    out[j].distance == out[k].distance
                 && out[j].feature < out[k].feature
                );
            if (deeper)
            {
                out[k].feature = -1;
                break;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::granular::triMesh::sphereContacts
(
    const vec3& x,
    const double R,
    const std::int32_t* tris,
    const std::size_t nTris,
    std::vector<surfaceContact>& out
) const
{
    const std::size_t first = out.size();
    touchedFeatures(x, R, tris, nTris, out);

    const std::size_t last = out.size();
    if (last - first < 2)
    {
        return;
    }
    markCovered(out, first, last);
    markAlike(out, first, last);

    std::size_t keep = first;
    for (std::size_t k = first; k < last; ++k)
    {
        if (out[k].feature >= 0)
        {
            out[keep++] = out[k];
        }
    }
    out.resize(keep);

    std::sort
    (
        out.begin() + first, out.end(),
        [](const surfaceContact& a, const surfaceContact& b)
        {
            return a.feature < b.feature;
        }
    );
}


// ************************************************************************* //
