/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demTriMesh.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Compressed rows from (row, value) pairs, values in the order given
void makeRows
(
    const std::size_t nRows,
    const std::vector<std::pair<std::int32_t, std::int32_t>>& entries,
    std::vector<std::size_t>& start,
    std::vector<std::int32_t>& values
)
{
    start.assign(nRows + 1, 0);
    for (const auto& e : entries)
    {
        ++start[e.first + 1];
    }
    for (std::size_t r = 0; r < nRows; ++r)
    {
        start[r + 1] += start[r];
    }
    values.resize(entries.size());
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (const auto& e : entries)
    {
        values[fill[e.first]++] = e.second;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::granular::triMesh::makeTopology()
{
    const std::size_t nF = faces_.size();

    // Edges by their sorted vertex pair, numbered in order of appearance
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> edgeIndex;
    faceEdges_.resize(nF);
    edges_.clear();
    std::vector<std::pair<std::int32_t, std::int32_t>> ef, pf, pe;

    for (std::size_t f = 0; f < nF; ++f)
    {
        const face& t = faces_[f];
        for (int k = 0; k < 3; ++k)
        {
            const std::int32_t p = t[k];
            const std::int32_t q = t[(k + 1) % 3];
            const auto key = std::make_pair(std::min(p, q), std::max(p, q));
            auto it = edgeIndex.find(key);
            std::int32_t e;
            if (it == edgeIndex.end())
            {
                e = std::int32_t(edges_.size());
                edgeIndex.emplace(key, e);
                edges_.push_back({key.first, key.second});
                pe.emplace_back(key.first, e);
                pe.emplace_back(key.second, e);
            }
            else
            {
                e = it->second;
            }
            faceEdges_[f][k] = e;
            ef.emplace_back(e, std::int32_t(f));
            pf.emplace_back(p, std::int32_t(f));
        }
    }

    makeRows(edges_.size(), ef, edgeFacesStart_, edgeFaces_);
    makeRows(points_.size(), pf, pointFacesStart_, pointFaces_);
    makeRows(points_.size(), pe, pointEdgesStart_, pointEdges_);

    // Flat regions: coplanar faces (either orientation)
    auto coplanar = [this](std::int32_t f, std::int32_t g)
    {
        return normals_[f].cross(normals_[g]).norm() < flatTolerance;
    };
    edgeActive_.assign(edges_.size(), 1);
    for (std::size_t e = 0; e < edges_.size(); ++e)
    {
        const std::size_t b = edgeFacesStart_[e];
        if (edgeFacesStart_[e + 1] - b == 2)
        {
            edgeActive_[e] = !coplanar(edgeFaces_[b], edgeFaces_[b + 1]);
        }
    }
    pointActive_.assign(points_.size(), 1);
    for (std::size_t p = 0; p < points_.size(); ++p)
    {
        bool flat = pointFacesStart_[p + 1] > pointFacesStart_[p];
        for
        (
            std::size_t j = pointEdgesStart_[p];
            flat && j < pointEdgesStart_[p + 1];
            ++j
        )
        {
            // An open or non-manifold edge ends the flat region here
            const std::size_t e = std::size_t(pointEdges_[j]);
            flat = (edgeFacesStart_[e + 1] - edgeFacesStart_[e] == 2);
        }
        const std::int32_t f0 =
            flat ? pointFaces_[pointFacesStart_[p]] : 0;
        for
        (
            std::size_t j = pointFacesStart_[p];
            flat && j < pointFacesStart_[p + 1];
            ++j
        )
        {
            flat = coplanar(f0, pointFaces_[j]);
        }
        pointActive_[p] = !flat;
    }
}


bool Foam::slurry::granular::triMesh::hasKey
(
    const std::vector<surfaceContact>& out,
    const std::size_t first,
    const std::size_t last,
    const std::int64_t key
)
{
    for (std::size_t k = first; k < last; ++k)
    {
        if (out[k].feature == key)
        {
            return true;
        }
    }
    return false;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::granular::triMesh::triMesh
(
    std::vector<vec3> points,
    std::vector<face> faces
)
:
    points_(std::move(points)),
    faces_(std::move(faces)),
    boundsMin_(vec3::Zero()),
    boundsMax_(vec3::Zero()),
    margin_(0),
    gridMin_(vec3::Zero()),
    h_(1),
    nCells_{0, 0, 0}
{
    if (faces_.empty())
    {
        throw std::invalid_argument("the surface has no triangles");
    }

    normals_.resize(faces_.size());
    for (std::size_t f = 0; f < faces_.size(); ++f)
    {
        const face& t = faces_[f];
        for (int k = 0; k < 3; ++k)
        {
            if (t[k] < 0 || std::size_t(t[k]) >= points_.size())
            {
                throw std::invalid_argument
                (
                    "triangle " + std::to_string(f) + " refers to point "
                  + std::to_string(t[k]) + " of "
                  + std::to_string(points_.size())
                );
            }
        }
        const vec3 c =
            (points_[t[1]] - points_[t[0]]).cross(points_[t[2]] - points_[t[0]]);
        const double len = c.norm();
        const double scale = std::max
        (
            (points_[t[1]] - points_[t[0]]).squaredNorm(),
            (points_[t[2]] - points_[t[0]]).squaredNorm()
        );
        if (!(len > 1e-14*scale) || t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        {
            throw std::invalid_argument
            (
                "triangle " + std::to_string(f) + " has zero area"
                " (degenerate: remove it from the surface file)"
            );
        }
        normals_[f] = c/len;
    }

    boundsMin_ = points_[0];
    boundsMax_ = points_[0];
    for (const vec3& p : points_)
    {
        boundsMin_ = boundsMin_.cwiseMin(p);
        boundsMax_ = boundsMax_.cwiseMax(p);
    }

    makeTopology();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::size_t Foam::slurry::granular::triMesh::nOpenEdges() const
{
    std::size_t n = 0;
    for (std::size_t e = 0; e < edges_.size(); ++e)
    {
        n += (edgeFacesStart_[e + 1] - edgeFacesStart_[e] == 1);
    }
    return n;
}


std::size_t Foam::slurry::granular::triMesh::nNonManifoldEdges() const
{
    std::size_t n = 0;
    for (std::size_t e = 0; e < edges_.size(); ++e)
    {
        n += (edgeFacesStart_[e + 1] - edgeFacesStart_[e] > 2);
    }
    return n;
}


std::int64_t Foam::slurry::granular::triMesh::featureKey
(
    const std::size_t f,
    const triFeature feature
) const
{
    const face& t = faces_[f];
    switch (feature)
    {
        case triFeature::face: return faceKey(f);
        case triFeature::vertexA: return pointKey(t[0]);
        case triFeature::vertexB: return pointKey(t[1]);
        case triFeature::vertexC: return pointKey(t[2]);
        case triFeature::edgeAB: return edgeKey(faceEdges_[f][0]);
        case triFeature::edgeBC: return edgeKey(faceEdges_[f][1]);
        case triFeature::edgeCA: return edgeKey(faceEdges_[f][2]);
    }
    return faceKey(f);
}


void Foam::slurry::granular::triMesh::cellsOfFaces
(
    const double reach,
    std::vector<std::pair<std::int64_t, std::int32_t>>& cellFace
) const
{
    const double reach2 = reach*reach;

    for (std::size_t f = 0; f < faces_.size(); ++f)
    {
        const face& t = faces_[f];
        const vec3& a = points_[t[0]];
        const vec3& b = points_[t[1]];
        const vec3& c = points_[t[2]];
        const vec3 lo = a.cwiseMin(b).cwiseMin(c) - vec3::Constant(reach);
        const vec3 hi = a.cwiseMax(b).cwiseMax(c) + vec3::Constant(reach);
        std::int64_t i0[3], i1[3];
        for (int k = 0; k < 3; ++k)
        {
            i0[k] = std::max<std::int64_t>
            (
                0, std::int64_t(std::floor((lo[k] - gridMin_[k])/h_))
            );
            i1[k] = std::min<std::int64_t>
            (
                nCells_[k] - 1,
                std::int64_t(std::floor((hi[k] - gridMin_[k])/h_))
            );
        }
        for (std::int64_t z = i0[2]; z <= i1[2]; ++z)
        {
            for (std::int64_t y = i0[1]; y <= i1[1]; ++y)
            {
                for (std::int64_t x = i0[0]; x <= i1[0]; ++x)
                {
                    const vec3 centre =
                        gridMin_ + h_*vec3(x + 0.5, y + 0.5, z + 0.5);
                    if (squaredDistanceToTriangle(centre, a, b, c) <= reach2)
                    {
                        cellFace.emplace_back
                        (
                            x + nCells_[0]*(y + nCells_[1]*z),
                            std::int32_t(f)
                        );
                    }
                }
            }
        }
    }
}


void Foam::slurry::granular::triMesh::buildGrid
(
    const double margin,
    const std::size_t maxCells
)
{
    if (!(margin > 0))
    {
        throw std::invalid_argument("triMesh search margin must be positive");
    }
    margin_ = margin;
    gridMin_ = boundsMin_ - vec3::Constant(margin);
    const vec3 L = (boundsMax_ - boundsMin_) + vec3::Constant(2*margin);

    h_ = margin;
    for (int iter = 0; iter < 64; ++iter)
    {
        double total = 1;
        for (int a = 0; a < 3; ++a)
        {
            total *= std::max(1.0, std::ceil(L[a]/h_));
        }
        if (total <= double(maxCells))
        {
            break;
        }
        h_ *= 1.25;
    }
    for (int a = 0; a < 3; ++a)
    {
        nCells_[a] = std::max<std::int64_t>(1, std::int64_t(std::ceil(L[a]/h_)));
    }

    // The faces within reach of each cell's centre, by cell
    std::vector<std::pair<std::int64_t, std::int32_t>> cellFace;
    cellsOfFaces(margin + 0.5*std::sqrt(3.0)*h_, cellFace);
    // Counting sort by cell (stable: faces ascending within a cell)
    const std::int64_t nTotal = nCells_[0]*nCells_[1]*nCells_[2];
    cellStart_.assign(nTotal + 1, 0);
    for (const auto& cf : cellFace)
    {
        ++cellStart_[cf.first + 1];
    }
    for (std::int64_t c = 0; c < nTotal; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    cellFaces_.resize(cellFace.size());
    std::vector<std::size_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (const auto& cf : cellFace)
    {
        cellFaces_[fill[cf.first]++] = cf.second;
    }
}


void Foam::slurry::granular::triMesh::near
(
    const vec3& x,
    const double r,
    std::vector<std::int32_t>& out
) const
{
    if (cellStart_.empty())
    {
        return;
    }
    std::int64_t ijk[3];
    for (int a = 0; a < 3; ++a)
    {
        const double s = (x[a] - gridMin_[a])/h_;
        if (!(s >= 0) || s >= double(nCells_[a]))
        {
            return;
        }
        ijk[a] = std::int64_t(s);
    }
    const std::int64_t c = ijk[0] + nCells_[0]*(ijk[1] + nCells_[1]*ijk[2]);
    const double r2 = r*r;
    for (std::size_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k)
    {
        const std::int32_t f = cellFaces_[k];
        const face& t = faces_[f];
        if
        (
            squaredDistanceToTriangle
            (
                x, points_[t[0]], points_[t[1]], points_[t[2]]
            ) < r2
        )
        {
            out.push_back(f);
        }
    }
}


// ************************************************************************* //
