/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The lubrication forces of the DEM model ('lubrication' in constant/
    demProperties, lubricationSettings.H): in every DEM step, after the
    first half kick and before the drift, the pairs of the Verlet list and
    the wall candidates within the outer cut-off get their near-field
    resistance (lubricationResistance.H), and the velocities the implicit
    step of lubricationSystem.H over the DEM step (so the particles drift
    with the velocities the films leave them: a sphere settling onto a
    wall through its film sinks at m g/X exactly).  The list's skin then covers the cut-off: it is
    rebuilt when a particle may have closed the skin less the reach of
    the forces (lubricationReach()).

    The films' viscosity: the coupled liquid's rheology at each film's
    shear rate, the slip of its surfaces over its regularised gap at the
    step's start, or the settings' constant for an uncoupled set.

    The forces on the walls are summed per wall over the solver step (the
    film's drag of the wall): their mean is part of loadOnWall and
    reported apart by loadPartOnWall.

\*---------------------------------------------------------------------------*/

#include "dem.H"
#include "lubricationSystem.H"
#include "inputChecks.H"

#include <chrono>
#include <sstream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::startLubrication()
{
    lubrication_.settings.reset();
    lubrication_.setName = set_.name();
    if (input::optionalSubDict(demDict_, "lubrication"))
    {
        lubrication_.settings.reset
        (
            new granular::lubricationSettings
            (
                demDict_.subDict("lubrication"), coupled()
            )
        );
        if (coupled())
        {
            // (the liquid's rheology, as the sph model reads it)
            const IOdictionary rheologyDict
            (
                IOobject
                (
                    "rheologyProperties",
                    context_.runTime.constant(),
                    context_.runTime,
                    IOobject::MUST_READ,
                    IOobject::NO_WRITE,
                    false
                )
            );
            lubrication_.settings->rheology.reset
            (
                rheologyModel::New(rheologyDict).ptr()
            );
        }
    }
}


void Foam::slurry::particleModels::dem::lubricate(const scalar h)
{
    using namespace granular;
    const std::size_t n = set_.size();
    if (!lubrication_.active() || n == 0)
    {
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    if (lubrication_.wallLoads.size() != walls_.size())
    {
        lubrication_.beginStep(walls_.size());
    }
    const lubricationSettings& settings = *lubrication_.settings;
    const lubricationCutoffs& cut = settings.cutoffs;
    const double* R = set_.get<double>("radius").begin();
    const vec3* x = set_.position();
    const vec3* v = set_.velocity();
    const vec3* w = set_.get<vec3>("angularVelocity").begin();

    // The pairs of the list within the outer cut-off
    std::vector<lubricationPair> pairs;
    const std::uint32_t* I = pairs_.first();
    const std::uint32_t* J = pairs_.second();
    const vec3* xAll = x;
    if (images_)
    {
        images_->place(x);
        xAll = images_->x();
    }
    for (std::size_t k = 0; k < pairs_.size(); ++k)
    {
        lubricationPair p;
        p.i = I[k];
        p.turn = -1;
        p.j = J[k];
        if (p.j >= n)
        {
            const std::size_t g = p.j - n;
            p.turn = images_->turnOf(g) + images_->sector().sectors() - 1;
            p.j = images_->source(g);
        }
        vec3 d = x[p.i] - xAll[J[k]];
        if (periodic_)
        {
            image_.fold(d);
        }
        const double r = d.norm();
        const double gap = r - R[p.i] - R[p.j];
        const double Rmin = std::min(R[p.i], R[p.j]);
        if (!(gap < cut.outer*Rmin) || !(r > 0))
        {
            continue;
        }
        // (the levers reach the middle of the gap: they add up to r, so
        // the pair keeps its angular momentum)
        p.ai = R[p.i] + 0.5*gap;
        p.aj = R[p.j] + 0.5*gap;
        p.n = d/r;
        vec3 vj = v[p.j], wj = w[p.j];
        if (p.turn >= 0)
        {
            vj = images_->turns()[p.turn]*vj;
            wj = images_->turns()[p.turn]*wj;
        }
        const vec3 slip = v[p.i] - vj + p.n.cross(p.ai*w[p.i] + p.aj*wj);
        const double hEff = std::max(gap, 0.0) + cut.inner*Rmin;
        p.c = pairLubrication
        (
            settings.filmViscosity(slip.norm()/hEff), R[p.i], R[p.j], gap, cut
        );
        pairs.push_back(p);
    }

    // The walls within the outer cut-off of every particle: its contacts
    // as a sphere that much larger
    std::vector<lubricationWallLink> links;
    std::vector<wallContactRecord> found;
    std::vector<std::int32_t> tris;
    std::vector<surfaceContact> scratch;
    for (std::size_t p = 0; p < n; ++p)
    {
        const double reach = R[p]*(1 + cut.outer);
        found.clear();
        findWallContacts(x[p], reach, p, found, tris, scratch);
        for (const wallContactRecord& r : found)
        {
            lubricationWallLink l;
            l.i = std::uint32_t(p);
            l.wall = r.wall;
            l.a = reach - r.overlap;
            const double gap = l.a - R[p];
            if (!(gap < cut.outer*R[p]))
            {
                continue;
            }
            const demWall& W = *walls_[r.wall];
            l.n = r.normal;
            l.point = r.point;
            l.uWall =
                W.moving()
              ? pose_[r.wall].velocityAt(r.point) : vec3(vec3::Zero());
            const vec3 slip = v[p] + l.a*l.n.cross(w[p]) - l.uWall;
            const double hEff = std::max(gap, 0.0) + cut.inner*R[p];
            l.c = wallLubrication
            (
                settings.filmViscosity(slip.norm()/hEff), R[p], gap, cut
            );
            links.push_back(l);
        }
    }

    // The implicit step
    static const std::vector<lubMat> noTurns;
    const conjugateGradientSolver cg
    (
        settings.tolerance, settings.maxIterations
    );
    lubricationSystem& system = lubrication_.system;
    const lubricationSystem::result r = system.solve
    (
        n, h, mass_.data(), invInertia_.data(), pairs, links,
        images_ ? images_->turns() : noTurns, cg,
        set_.velocity(), set_.get<vec3>("angularVelocity").begin()
    );
    lubrication_.pairs = r.pairs;
    lubrication_.wallLinks = r.wallLinks;
    lubrication_.iterations = r.solve.iterations;
    ++lubrication_.samples;
    ++lubrication_.solves;
    lubrication_.totalIterations += std::uint64_t(r.solve.iterations);
    lubrication_.totalPairs += r.pairs;
    if (!r.solve.converged && lubrication_.failure.empty())
    {
        std::ostringstream os;
        os  << "the implicit lubrication step did not converge: residual "
            << r.solve.residual << " (tolerance " << settings.tolerance
            << ") after " << r.solve.iterations << " iterations ("
            << r.pairs << " pairs, " << r.wallLinks << " wall links; "
            << demDict_.name() << ", lubrication: raise maxIterations or"
            << " hInner, or reduce deltaT)";
        lubrication_.failure = os.str();
    }

    // The films' forces on the walls
    for (const lubricationWallLink& l : links)
    {
        const demWall& W = *walls_[l.wall];
        const wallMotion::pose& pose = pose_[l.wall];
        const vec3 centre =
            W.moving()
          ? pose.position(W.torqueCentre0(), W.motion().origin())
          : W.torqueCentre0();
        const vec3 f = system.wallForce(l, v, w);
        lubrication_.wallLoads[l.wall].force += f;
        lubrication_.wallLoads[l.wall].torque += (l.point - centre).cross(f);
    }
    lubrication_.seconds += std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}


// ************************************************************************* //
