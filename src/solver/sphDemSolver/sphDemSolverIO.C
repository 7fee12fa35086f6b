/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphDemSolver.H"
#include "vtkWallWriter.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::sphDemSolver::writeWalls() const
{
    // The bounded faces of the domain box; in 2D the bounding lines,
    // extruded a little in z so that they show as surfaces
    const vec3& lo = domain_.min();
    const vec3& hi = domain_.max();
    const label dim = domain_.dimension();
    const scalar zw = 0.05*std::max(hi[0] - lo[0], hi[1] - lo[1]);
    const scalar z0 = (dim == 3 ? lo[2] : -zw);
    const scalar z1 = (dim == 3 ? hi[2] : zw);

    DynamicList<point> points;
    DynamicList<face> faces;
    DynamicList<label> index;

    for (label a = 0; a < dim; ++a)
    {
        if (domain_.periodic(a))
        {
            continue;
        }
        const label b = (a + 1) % 3;
        const label c = (a + 2) % 3;
        for (label side = 0; side < 2; ++side)
        {
            const scalar xa = side ? hi[a] : lo[a];
            scalar bl = lo[b], bh = hi[b], cl = lo[c], ch = hi[c];
            if (b == 2) { bl = z0; bh = z1; }
            if (c == 2) { cl = z0; ch = z1; }

            const label start = points.size();
            for (const auto& bc : {std::pair<scalar, scalar>(bl, cl),
                                   std::pair<scalar, scalar>(bh, cl),
                                   std::pair<scalar, scalar>(bh, ch),
                                   std::pair<scalar, scalar>(bl, ch)})
            {
                point p;
                p[a] = xa;
                p[b] = bc.first;
                p[c] = bc.second;
                points.append(p);
            }
            faces.append(face(labelList({start, start+1, start+2, start+3})));
            index.append(2*a + side);
        }
    }

    // Walls of the models
    label nextIndex = 6;
    for (const particleModel& m : models_)
    {
        std::vector<vec3> pts;
        std::vector<std::vector<label>> polys;
        std::vector<label> idx;
        m.wallSurfaces(pts, polys, idx);
        const label offset = points.size();
        for (const vec3& p : pts)
        {
            points.append(point(p[0], p[1], p[2]));
        }
        label maxIdx = -1;
        for (std::size_t f = 0; f < polys.size(); ++f)
        {
            labelList verts(polys[f].size());
            forAll(verts, k)
            {
                verts[k] = polys[f][k] + offset;
            }
            faces.append(face(verts));
            index.append(nextIndex + idx[f]);
            maxIdx = max(maxIdx, idx[f]);
        }
        nextIndex += maxIdx + 1;
    }

    if (faces.size())
    {
        vtkWallWriter::write
        (
            runTime_.path()/"VTK"/"walls.vtp",
            pointField(points),
            faceList(faces),
            labelList(index),
            runTime_.value()
        );
    }
}


void Foam::slurry::sphDemSolver::writeSummary() const
{
    const double wall = secondsSince(wallStart_);
    std::size_t nParticles = 0;
    for (const auto& s : sets_)
    {
        nParticles += s->size();
    }

    auto line = [wall](const std::string& what, double sec)
    {
        Info<< "    " << what.c_str() << ": " << sec << " s ("
            << (wall > 0 ? 100*sec/wall : 0) << " %)" << nl;
    };

    Info<< nl << "Run summary: " << stepsTaken_ << " steps, "
        << nParticles << " particles, " << wall << " s wall" << nl;
    for (label s = 0; s < nSets(); ++s)
    {
        line
        (
            "model " + sets_[s]->name() + " ("
          + std::string(models_[s].type()) + ")",
            modelSeconds_[s]
        );
    }
    if (coupling_)
    {
        line("coupling", coupling_->seconds());
    }
    line("stability checks", checkSeconds_);
    line("last-good backup", backupSeconds_);
    line("sorting", sortSeconds_);
    line("output", writeSeconds_);
    if (wall > 0 && stepsTaken_ > 0)
    {
        Info<< "    particle-steps per second: "
            << double(nParticles)*stepsTaken_/wall << nl;
    }
    Info<< endl;
}

// ************************************************************************* //
