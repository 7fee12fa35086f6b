/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demWall.H"
#include "inputChecks.H"
#include "Time.H"
#include "triSurface.H"
#include "FlatOutput.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::slurry::vec3 toVec3(const Foam::vector& v)
{
    return Foam::slurry::vec3(v.x(), v.y(), v.z());
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::granular::demWall::readSurface
(
    const dictionary& dict,
    const Time& runTime
)
{
    shape_ = shapeType::triSurface;
    input::checkEntries(dict, {"type", "file", "scale", "material", "motion"});
    surfaceMotion_.reset(new wallMotion(dict, &runTime));

    file_ = dict.get<fileName>("file", keyType::LITERAL);
    file_.expand();
    if (!file_.isAbsolute())
    {
        file_ = runTime.path()/runTime.constant()/"triSurface"/file_;
    }
    if (dict.found("scale", keyType::LITERAL))
    {
        scale_ = input::readPositive(dict, "scale", "scale factor [-]");
    }
    if (!isFile(file_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'file' in dictionary " << dict.name()
            << ": the surface file " << file_ << " does not exist"
            << " (a relative name is looked up in constant/triSurface)"
            << nl << exit(FatalIOError);
    }

    const triSurface surf(file_);
    std::vector<vec3> pts;
    pts.reserve(surf.points().size());
    for (const point& p : surf.points())
    {
        pts.push_back(scale_*toVec3(p));
    }
    std::vector<triMesh::face> tris;
    tris.reserve(surf.size());
    for (const labelledTri& t : surf)
    {
        tris.push_back({std::int32_t(t[0]), std::int32_t(t[1]), std::int32_t(t[2])});
    }
    try
    {
        mesh_.reset(new triMesh(std::move(pts), std::move(tris)));
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(dict)
            << "Surface " << file_ << " of wall '" << name_ << "': "
            << err.what() << nl << exit(FatalIOError);
    }

    torqueCentre0_ =
        surfaceMotion_->moving()
      ? surfaceMotion_->origin()
      : vec3(0.5*(mesh_->boundsMin() + mesh_->boundsMax()));
}


void Foam::slurry::granular::demWall::makeAnalytic
(
    const dictionary& dict,
    const domainBox& domain
)
{
    // It checks its own entries (the DEM ones removed, particleSide spelt
    // as the library's fluidSide); the copy keeps its place in the case
    // dictionary (a 'drive' is found on that dictionary's registry)
    dictionary geomDict(dict.parent(), dict);
    geomDict.remove("material");
    if (geomDict.found("particleSide", keyType::LITERAL))
    {
        if (geomDict.found("fluidSide", keyType::LITERAL))
        {
            FatalIOErrorInFunction(dict)
                << "Dictionary " << dict.name() << " gives both"
                << " 'particleSide' and 'fluidSide': give one" << nl
                << exit(FatalIOError);
        }
        geomDict.changeKeyword(keyType("particleSide"), keyType("fluidSide"));
    }
    analytic_ = slurry::wall::New(name_, geomDict, domain);
    plane_ = dynamic_cast<const planeWall*>(analytic_.get());
    cylinder_ = dynamic_cast<const cylinderWall*>(analytic_.get());
    shape_ = plane_ ? shapeType::plane : shapeType::cylinder;
    torqueCentre0_ = analytic_->torqueCentre();

    // A rotation about the plane's normal or the cylinder's own axis
    // leaves the wall where it is
    const wallMotion& m = analytic_->motion();
    if (m.moving())
    {
        const vec3& a = m.axis();
        if (plane_)
        {
            rotationInvariant_ =
                std::abs(std::abs(a.dot(plane_->normal())) - 1) < 1e-12;
        }
        else
        {
            const vec3& axis = cylinder_->axis();
            const vec3 d = m.origin() - cylinder_->centre();
            rotationInvariant_ =
                std::abs(std::abs(a.dot(axis)) - 1) < 1e-12
             && (d - d.dot(axis)*axis).norm()
              < 1e-12*max(cylinder_->radius(), SMALL);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::granular::demWall::demWall
(
    const word& name,
    const dictionary& dict,
    const domainBox& domain,
    const materialTable& table,
    const Time& runTime
)
:
    name_(name),
    shape_(shapeType::plane),
    material_(-1),
    plane_(nullptr),
    cylinder_(nullptr),
    scale_(1),
    rotationInvariant_(false),
    torqueCentre0_(vec3::Zero())
{
    const word type = input::readChoice
    (
        dict, "type", {"plane", "cylinder", "triSurface"}
    );

    // Material by name, the message naming the entry
    {
        const word m = dict.get<word>("material", keyType::LITERAL);
        forAll(table.names(), i)
        {
            if (table.names()[i] == m)
            {
                material_ = i;
            }
        }
        if (material_ < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'material' in dictionary " << dict.name()
                << " names the unknown material '" << m << "'" << nl
                << "Valid materials (the 'materials' dictionary) are: "
                << flatOutput(table.names()) << nl << exit(FatalIOError);
        }
    }

    if (type == "triSurface")
    {
        readSurface(dict, runTime);
    }
    else
    {
        makeAnalytic(dict, domain);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::slurry::wallMotion& Foam::slurry::granular::demWall::motion() const
{
    return surfaceMotion_ ? *surfaceMotion_ : analytic_->motion();
}


double Foam::slurry::granular::demWall::displacement
(
    const wallMotion::pose& a,
    const wallMotion::pose& b,
    const double lever
) const
{
    double d = (a.shift - b.shift).norm();
    if (!rotationInvariant_)
    {
        // The spectral norm is at most the Frobenius norm
        d += (a.rotation - b.rotation).norm()*lever;
    }
    return d;
}


void Foam::slurry::granular::demWall::surface
(
    std::vector<vec3>& points,
    std::vector<std::vector<label>>& faces
) const
{
    if (!mesh_)
    {
        analytic_->surface(points, faces);
        return;
    }
    const label start = label(points.size());
    points.insert(points.end(), mesh_->points().begin(), mesh_->points().end());
    for (const triMesh::face& t : mesh_->faces())
    {
        faces.push_back({start + t[0], start + t[1], start + t[2]});
    }
}


void Foam::slurry::granular::demWall::writeInfo
(
    Ostream& os,
    const materialTable& table
) const
{
    os  << "material " << table.names()[material_] << ", ";
    if (mesh_)
    {
        os  << "triSurface " << file_.name() << " (scale " << scale_ << ", "
            << mesh_->nFaces() << " triangles, " << mesh_->nEdges()
            << " edges, " << mesh_->nPoints() << " points, "
            << mesh_->nOpenEdges() << " open and "
            << mesh_->nNonManifoldEdges() << " non-manifold edges;"
            << " bounds (" << mesh_->boundsMin()[0] << ' '
            << mesh_->boundsMin()[1] << ' ' << mesh_->boundsMin()[2]
            << ") (" << mesh_->boundsMax()[0] << ' ' << mesh_->boundsMax()[1]
            << ' ' << mesh_->boundsMax()[2] << ")), ";
        surfaceMotion_->writeInfo(os);
    }
    else
    {
        analytic_->writeInfo(os);
        if (cylinder_)
        {
            os  << " (particles "
                << (cylinder_->fluidInside() ? "inside" : "outside");
            if (cylinder_->closed())
            {
                os  << ", closed at " << cylinder_->a0() << " and "
                    << cylinder_->a1() << " along the axis";
            }
            os  << ")";
        }
    }
}


// ************************************************************************* //
