/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::triMesh

Description
    A triangulated wall for DEM contacts (read from STL/OBJ by the
    triSurface wall of demWall; built here from plain arrays, free of
    OpenFOAM): its topology (edges, and the faces and edges of every
    vertex), a static uniform search grid in the wall's reference frame,
    and the contacts of a sphere with it.

    Contacts of a sphere with a surface of several triangles (sphereContacts)
    are counted once per touched feature, never once per triangle:
      - each candidate triangle gives its closest point and the feature on
        which it lies (face interior, edge or vertex; demTriangle.H);
      - a feature reached through several triangles (an edge shared by two
        faces, a vertex shared by a fan) is kept once;
      - an edge contact is dropped when a face of that edge has a face
        contact, and a vertex contact when a face or an edge of that vertex
        has a contact: the sphere then touches the surface through that
        face or edge, and the lower-dimensional feature is the same contact
        seen from a neighbouring triangle.
      - an edge between two coplanar faces, or a vertex whose faces are all
        coplanar (and not on an open edge), lies inside a flat region: it
        is no contact of its own (the plane's nearest point is elsewhere,
        in the face under the sphere) unless the contact normal is the
        plane's (the sphere sits right above the edge or vertex);
      - contacts whose normals differ by less than mergeAngle (10 degrees)
        are one contact, the deepest (a sphere in the shallow valley
        between two facets of a tessellated drum presses on both facets:
        counting both would double the force).
    So a sphere on a flat triangulated plane has exactly one contact
    wherever it sits (face, edge or vertex), with the plane's normal and
    distance; a sphere on a convex ridge one contact (the edge), and a
    sphere in a concave corner one contact per face it presses on.
    Contacts are two-sided: the normal points from the closest point to the
    sphere's centre.

    Every contact carries the key of its feature (face f: f; edge e:
    nFaces + e; vertex v: nFaces + nEdges + v), by which the DEM model keeps
    its tangential history; a contact that moves to a neighbouring feature
    inherits the history (see wallContactList.H).

    Search grid: cells of width h >= margin over the bounding box grown by
    the margin; a triangle is listed in every cell whose centre is within
    margin + h sqrt(3)/2 of it, so the cell of a point lists every triangle
    within the margin of the point.  The margin is the largest sphere
    radius plus the neighbour skin, so one cell lookup finds all candidates.

SourceFiles
    demTriMesh.C
    demTriMeshContacts.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_demTriMesh_H
#define slurry_granular_demTriMesh_H

#include "demTriangle.H"
#include "surfaceContact.H"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace Foam
{
namespace slurry
{
namespace granular
{

/*---------------------------------------------------------------------------*\
                           Class triMesh Declaration
\*---------------------------------------------------------------------------*/

class triMesh
{
public:

    using face = std::array<std::int32_t, 3>;
    using edge = std::array<std::int32_t, 2>;

    //- Sine of the largest angle between faces of one flat region
    static constexpr double flatTolerance = 1e-6;

    //- Cosine of the angle below which two contacts are one (10 degrees)
    static constexpr double mergeCosine = 0.984807753012208;


private:

    // Private data

        std::vector<vec3> points_;
        std::vector<face> faces_;
        std::vector<vec3> normals_;

        //- Edges of each face: (a b), (b c), (c a)
        std::vector<face> faceEdges_;
        std::vector<edge> edges_;

        //- Compressed rows: faces of each edge, faces and edges of each
        //  point
        std::vector<std::size_t> edgeFacesStart_;
        std::vector<std::int32_t> edgeFaces_;
        std::vector<std::size_t> pointFacesStart_;
        std::vector<std::int32_t> pointFaces_;
        std::vector<std::size_t> pointEdgesStart_;
        std::vector<std::int32_t> pointEdges_;

        //- Edges and points not inside a flat region
        std::vector<char> edgeActive_;
        std::vector<char> pointActive_;

        vec3 boundsMin_;
        vec3 boundsMax_;


        // Search grid

            double margin_;
            vec3 gridMin_;
            double h_;
            std::array<std::int64_t, 3> nCells_;
            std::vector<std::size_t> cellStart_;
            std::vector<std::int32_t> cellFaces_;


    // Private member functions

        //- The (cell, face) pairs of the search grid: every face within
        //  reach of a cell's centre
        void cellsOfFaces
        (
            const double reach,
            std::vector<std::pair<std::int64_t, std::int32_t>>& cellFace
        ) const;

        //- Append to out the contacts of the sphere (x, R) with the
        //  triangles tris[0, nTris), each touched feature once (the
        //  first triangle that reaches it)
        void touchedFeatures
        (
            const vec3& x,
            const double R,
            const std::int32_t* tris,
            const std::size_t nTris,
            std::vector<surfaceContact>& out
        ) const;

        //- Mark (feature -1) the edges and vertices of out[first, last)
        //  seen through a touched face or edge
        void markCovered
        (
            std::vector<surfaceContact>& out,
            const std::size_t first,
            const std::size_t last
        ) const;

        //- Mark (feature -1) all but the deepest of the contacts of
        //  out[first, last) with nearly the same normal (ties: the lower
        //  key)
        static void markAlike
        (
            std::vector<surfaceContact>& out,
            const std::size_t first,
            const std::size_t last
        );

        void makeTopology();

        //- Whether key is among the contacts [first, last) of out
        static bool hasKey
        (
            const std::vector<surfaceContact>& out,
            std::size_t first,
            std::size_t last,
            std::int64_t key
        );


public:

    // Constructors

        //- From points and triangles (indices into points).  Throws
        //  std::invalid_argument for an index out of range or a triangle
        //  of zero area (the message names the triangle)
        triMesh(std::vector<vec3> points, std::vector<face> faces);


    // Access

        std::size_t nPoints() const { return points_.size(); }
        std::size_t nFaces() const { return faces_.size(); }
        std::size_t nEdges() const { return edges_.size(); }

        const std::vector<vec3>& points() const { return points_; }
        const std::vector<face>& faces() const { return faces_; }
        const std::vector<edge>& edges() const { return edges_; }
        const vec3& normal(std::size_t f) const { return normals_[f]; }
        const face& faceEdges(std::size_t f) const { return faceEdges_[f]; }

        const vec3& boundsMin() const { return boundsMin_; }
        const vec3& boundsMax() const { return boundsMax_; }

        //- Number of edges with one face (an open boundary) and with more
        //  than two (non-manifold)
        std::size_t nOpenEdges() const;
        std::size_t nNonManifoldEdges() const;

        //- Whether an edge or a point can be a contact of its own (not
        //  inside a flat region)
        bool edgeActive(std::size_t e) const { return edgeActive_[e]; }
        bool pointActive(std::size_t p) const { return pointActive_[p]; }


        // Feature keys

            std::int64_t faceKey(std::size_t f) const
            {
                return std::int64_t(f);
            }
            std::int64_t edgeKey(std::size_t e) const
            {
                return std::int64_t(faces_.size() + e);
            }
            std::int64_t pointKey(std::size_t p) const
            {
                return std::int64_t(faces_.size() + edges_.size() + p);
            }

            //- Key of a feature of face f
            std::int64_t featureKey(std::size_t f, triFeature feature) const;


    // Search

        //- Build the search grid for queries up to the margin (distance
        //  from a point to a triangle), with at most about maxCells cells
        void buildGrid(double margin, std::size_t maxCells = 2000000);

        double margin() const { return margin_; }

        //- Append to out, in ascending order, the triangles within r of x
        //  (r <= margin)
        void near
        (
            const vec3& x,
            double r,
            std::vector<std::int32_t>& out
        ) const;


    // Contacts

        //- Append to out the contacts of the sphere (x, R) with the
        //  triangles tris[0, nTris) (ascending, unique), one per touched
        //  feature, ordered by feature key
        void sphereContacts
        (
            const vec3& x,
            double R,
            const std::int32_t* tris,
            std::size_t nTris,
            std::vector<surfaceContact>& out
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
