/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dem.H"
#include "spatialOrder.H"
#include "threadBlocks.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "OSspecific.H"
#include "FlatOutput.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace particleModels
{
    defineTypeNameAndDebug(dem, 0);
    addToRunTimeSelectionTable(particleModel, dem, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

std::string str(const Foam::slurry::vec3& v)
{
    std::ostringstream os;
    os.precision(8);
    os << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
    return os.str();
}


//- Largest number of cells of the neighbour search (each cell stores a
//  27-cell stencil, 864 bytes)
constexpr double maxSearchCells = 50000;

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::readSettings()
{
    const dictionary& d = demDict_;
    wordList valid(demLib::materialTable::entryNames);
    for
    (
        const word w :
        {
            "subSteps", "timeStep", "skin", "reorderInterval", "reorderOrder",
            "maxOverlap", "wallLoads", "walls"
        }
    )
    {
        valid.append(w);
    }
    valid.append(word(set_.name()));
    input::checkEntries(d, valid);

    // subSteps N | auto
    subSteps_ = 0;
    if (const entry* e = d.findEntry("subSteps", keyType::LITERAL))
    {
        ITstream& is = e->stream();
        const token t(is);
        if (t.isWord())
        {
            if (t.wordToken() != "auto")
            {
                FatalIOErrorInFunction(d)
                    << "Entry 'subSteps' in dictionary " << d.name()
                    << " is '" << t.wordToken() << "': expected a number"
                    << " of DEM steps per solver step (>= 1) or 'auto'"
                    << nl << exit(FatalIOError);
            }
        }
        else
        {
            subSteps_ = input::readLabelAtLeast
            (
                d, "subSteps", 1, "number of DEM steps per solver step"
            );
        }
    }

    rayleighFraction_ = 0.3;
    stepsPerContact_ = 20;
    impactVelocityInput_ = -1;
    if (d.found("timeStep", keyType::LITERAL))
    {
        const dictionary& ts = input::subDict(d, "timeStep");
        input::checkEntries
        (
            ts, {"rayleighFraction", "stepsPerContact", "impactVelocity"}
        );
        rayleighFraction_ = input::readInRangeOrDefault
        (
            ts, "rayleighFraction", 1e-6, 10, rayleighFraction_,
            "largest DEM step as a fraction of the Rayleigh step"
        );
        stepsPerContact_ = input::readInRangeOrDefault
        (
            ts, "stepsPerContact", 1, 1e9, stepsPerContact_,
            "number of DEM steps per Hertz contact"
        );
        if (ts.found("impactVelocity", keyType::LITERAL))
        {
            impactVelocityInput_ = input::readPositive
            (
                ts, "impactVelocity", "impact velocity [m/s]"
            );
        }
    }

    skinInput_ = -1;
    if (d.found("skin", keyType::LITERAL))
    {
        skinInput_ = input::readPositive(d, "skin", "neighbour-list skin [m]");
    }
    reorderInterval_ = 0;
    if (d.found("reorderInterval", keyType::LITERAL))
    {
        reorderInterval_ = input::readLabelAtLeast
        (
            d, "reorderInterval", 0,
            "number of DEM steps between reorderings of the particles"
        );
    }
    reorderHilbert_ = false;
    if (d.found("reorderOrder", keyType::LITERAL))
    {
        reorderHilbert_ =
            input::readChoice(d, "reorderOrder", {"cell", "hilbert"})
         == "hilbert";
    }
    maxOverlap_ = input::readInRangeOrDefault
    (
        d, "maxOverlap", 1e-6, 1, 0.1, "largest overlap/radius ratio"
    );

    loadInterval_ = 1;
    if (d.found("wallLoads", keyType::LITERAL))
    {
        const dictionary& wl = input::subDict(d, "wallLoads");
        input::checkEntries(wl, {"writeInterval"});
        loadInterval_ = input::readLabelAtLeast
        (
            wl, "writeInterval", 1, "post-processing write interval [steps]"
        );
    }

    // Defaults of the set
    defaultRadius_ = 0;
    defaultMaterial_ = -1;
    word materialName;
    if (d.found(set_.name(), keyType::LITERAL))
    {
        const dictionary& sd = input::subDict(d, set_.name());
        input::checkEntries(sd, {"material", "radius"});
        if (sd.found("radius", keyType::LITERAL))
        {
            defaultRadius_ =
                input::readPositive(sd, "radius", "particle radius [m]");
        }
        if (sd.found("material", keyType::LITERAL))
        {
            materialName = sd.get<word>("material", keyType::LITERAL);
            forAll(table_.names(), i)
            {
                if (table_.names()[i] == materialName)
                {
                    defaultMaterial_ = i;
                }
            }
            if (defaultMaterial_ < 0)
            {
                FatalIOErrorInFunction(sd)
                    << "Entry 'material' in dictionary " << sd.name()
                    << " names the unknown material '" << materialName
                    << "'" << nl << "Valid materials (the 'materials'"
                    << " dictionary) are: " << flatOutput(table_.names())
                    << nl << exit(FatalIOError);
            }
            if (!table_.hasDensity(defaultMaterial_))
            {
                FatalIOErrorInFunction(sd)
                    << "Entry 'material' in dictionary " << sd.name()
                    << " names material '" << materialName << "', which"
                    << " has no density: it can only be a wall material"
                    << nl << exit(FatalIOError);
            }
        }
    }
    if (defaultMaterial_ < 0)
    {
        for (label i = 0; i < table_.size(); ++i)
        {
            if (table_.hasDensity(i))
            {
                defaultMaterial_ = i;
                break;
            }
        }
        if (defaultMaterial_ < 0)
        {
            FatalIOErrorInFunction(d)
                << "No material of dictionary " << d.name()
                << "/materials has a density: the particles need one"
                << nl << exit(FatalIOError);
        }
    }
}


void Foam::slurry::particleModels::dem::makeWalls()
{
    if (!demDict_.found("walls", keyType::LITERAL))
    {
        return;
    }
    const dictionary& wd = input::subDict(demDict_, "walls");
    for (const entry& e : wd)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(wd)
                << "Entry '" << e.keyword() << "' in " << wd.name()
                << " must be a wall sub-dictionary" << nl
                << exit(FatalIOError);
        }
        walls_.emplace_back
        (
            new demLib::demWall
            (
                e.keyword(), e.dict(), context_.domain, table_,
                context_.runTime
            )
        );
    }
}


void Foam::slurry::particleModels::dem::initialiseParticles()
{
    const std::size_t n = set_.size();
    double* R = set_.get<double>("radius").begin();
    std::int64_t* mat = set_.get<std::int64_t>("material").begin();
    vec3* w = set_.get<vec3>("angularVelocity").begin();
    const std::int64_t* id = set_.id();

    for (std::size_t i = 0; i < n; ++i)
    {
        if (R[i] == 0 && defaultRadius_ > 0)
        {
            R[i] = defaultRadius_;
        }
        if (!(R[i] > 0) || !std::isfinite(R[i]))
        {
            FatalErrorInFunction
                << "Particle " << id[i] << " of set '" << set_.name().c_str()
                << "' has radius " << R[i] << ": "
                << (R[i] == 0 ? "no radius is given" : "must be > 0")
                << "." << nl << "Give the radius in the start state"
                << " (system/fillDict: scalarFields { radius ...; }) or as"
                << " 'radius' in the dictionary '" << set_.name().c_str()
                << "' of " << demDict_.dictionary::name() << nl << exit(FatalError);
        }
        if (mat[i] < 0)
        {
            mat[i] = defaultMaterial_;
        }
        if (mat[i] >= table_.size() || !table_.hasDensity(label(mat[i])))
        {
            FatalErrorInFunction
                << "Particle " << id[i] << " of set '" << set_.name().c_str()
                << "' has material " << mat[i] << ", which is "
                << (mat[i] >= table_.size() ? "not" : "not a particle")
                << " material of " << demDict_.dictionary::name()
                << " (materials with a density, numbered from 0 in the"
                << " order " << flatOutput(table_.names()) << ")" << nl
                << exit(FatalError);
        }
        if (dim_ == 2)
        {
            w[i][0] = 0;
            w[i][1] = 0;
        }
    }

    Rmin_ = VGREAT;
    Rmax_ = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        Rmin_ = min(Rmin_, R[i]);
        Rmax_ = max(Rmax_, R[i]);
    }
    if (n == 0)
    {
        Rmin_ = Rmax_ = max(defaultRadius_, SMALL);
    }

    skin_ = skinInput_ > 0 ? skinInput_ : 0.2*Rmax_;

    // Cells at least 2 Rmax + skin wide, enlarged in a large, sparse
    // domain so that the stencils stay small
    const domainBox& box = context_.domain;
    cellSize_ = 2*Rmax_ + skin_;
    double volume = 1;
    double periodicLimit = VGREAT;
    for (int a = 0; a < dim_; ++a)
    {
        volume *= box.length()[a];
        if (box.periodic(a))
        {
            periodicLimit = min(periodicLimit, 0.5*box.length()[a]);
        }
    }
    const double cells = volume/std::pow(cellSize_, dim_);
    if (cells > maxSearchCells)
    {
        cellSize_ = max
        (
            cellSize_,
            min(periodicLimit, std::pow(volume/maxSearchCells, 1.0/dim_))
        );
    }
    if (cellSize_ > periodicLimit*(1 + 1e-12))
    {
        FatalErrorInFunction
            << "Particle set '" << set_.name().c_str() << "': the neighbour"
            << " search needs 2 max(radius) + skin = " << cellSize_
            << " m, more than half of a periodic length of the domain"
            << " (" << 2*periodicLimit << " m): enlarge the domain" << nl
            << exit(FatalError);
    }

    // Walls: levers for the displacement bound, search grids
    lever_.assign(walls_.size(), 0);
    for (label wi = 0; wi < label(walls_.size()); ++wi)
    {
        const demLib::demWall& W = *walls_[wi];
        const vec3 o = W.motion().origin();
        double lever = 0;
        for (int c = 0; c < 8; ++c)
        {
            vec3 corner;
            for (int a = 0; a < 3; ++a)
            {
                corner[a] = (c >> a) & 1 ? box.max()[a] : box.min()[a];
            }
            lever = max(lever, (corner - o).norm());
        }
        lever_[wi] = lever;
        if (W.isSurface())
        {
            walls_[wi]->mesh().buildGrid(Rmax_ + skin_);
        }
    }
}


void Foam::slurry::particleModels::dem::estimateTimeStep()
{
    const std::size_t n = set_.size();
    const double* R = set_.get<double>("radius").begin();
    const std::int64_t* mat = set_.get<std::int64_t>("material").begin();
    const vec3* v = set_.velocity();
    const label nMat = table_.size();

    // Smallest radius of each particle material present
    std::vector<double> Rm(nMat, VGREAT);
    double vMax = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        Rm[mat[i]] = min(Rm[mat[i]], R[i]);
        vMax = max(vMax, v[i].norm());
    }

    if (impactVelocityInput_ > 0)
    {
        impactVelocity_ = impactVelocityInput_;
    }
    else
    {
        // Free fall over the domain's height along gravity, the particles'
        // and the walls' speeds
        const vec3& g = context_.gravity;
        const double gMag = g.norm();
        double H = 0;
        if (gMag > 0)
        {
            H = context_.domain.length().cwiseProduct(g/gMag).cwiseAbs().sum();
        }
        impactVelocity_ = max(vMax, std::sqrt(2*gMag*H));
        const scalar t0 = context_.runTime.value();
        for (label wi = 0; wi < label(walls_.size()); ++wi)
        {
            if (walls_[wi]->moving())
            {
                const wallMotion::pose p = walls_[wi]->motion().at(t0);
                impactVelocity_ = max
                (
                    impactVelocity_,
                    p.velocity.norm() + p.omega.norm()*lever_[wi]
                );
            }
        }
    }

    rayleighStep_ = VGREAT;
    contactTime_ = VGREAT;
    for (label a = 0; a < nMat; ++a)
    {
        if (Rm[a] == VGREAT)
        {
            continue;
        }
        if (std::isfinite(table_.material(a).youngsModulus))
        {
            const scalar dtR = table_.rayleighTimeStep(a, Rm[a]);
            if (dtR < rayleighStep_)
            {
                rayleighStep_ = dtR;
                rayleighMaterial_ = table_.names()[a];
            }
        }
        if (!(impactVelocity_ > 0))
        {
            continue;
        }
        const double ma =
            4.0/3.0*demLib::demPi*std::pow(Rm[a], 3)
           *table_.material(a).density;

        // Against every particle material present and every wall
        auto consider = [&](const label b, double Rb, double mb)
        {
            const scalar tc = table_.contactTime
            (
                a, Rm[a], ma, b, Rb, mb, impactVelocity_
            );
            if (tc < contactTime_)
            {
                contactTime_ = tc;
                contactPair_ =
                    "(" + table_.names()[a] + " "
                  + table_.names()[b] + ")";
            }
        };
        for (label b = 0; b < nMat; ++b)
        {
            if (Rm[b] < VGREAT)
            {
                consider
                (
                    b, Rm[b],
                    4.0/3.0*demLib::demPi*std::pow(Rm[b], 3)
                   *table_.material(b).density
                );
            }
        }
        for (const auto& W : walls_)
        {
            consider(W->material(), demLib::rigid, demLib::rigid);
        }
    }

    if (!stepLimitRestored_)
    {
        stepLimit_ = min
        (
            rayleighFraction_*rayleighStep_,
            contactTime_/stepsPerContact_
        );
        if (!(stepLimit_ < VGREAT))
        {
            stepLimit_ = VGREAT;
        }
    }
}


void Foam::slurry::particleModels::dem::placeWalls(const scalar t)
{
    for (label w = 0; w < label(walls_.size()); ++w)
    {
        if (walls_[w]->moving())
        {
            pose_[w] = walls_[w]->motion().at(t);
        }
    }
}


void Foam::slurry::particleModels::dem::buildWallCandidates()
{
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    const double* R = set_.get<double>("radius").begin();

    candStart_.assign(n + 1, 0);
    cands_.clear();
    if (walls_.empty())
    {
        return;
    }

    const threadBlocks blocks(n, threadBlocks::threadsFor(n, neighbourThreshold));
    const int nThreads = blocks.nThreads();
    std::vector<std::vector<wallCandidate>> buffers(nThreads);

    #pragma omp parallel num_threads(nThreads)
    {
        const int t = threadBlocks::thread();
        const std::size_t lo = blocks.begin(t);
        const std::size_t hi = blocks.end(t);
        std::vector<wallCandidate>& buf = buffers[t];
        std::vector<std::int32_t> tris;

        for (std::size_t i = lo; i < hi; ++i)
        {
            const std::size_t before = buf.size();
            const double reach = R[i] + skin_;
            for (label w = 0; w < label(walls_.size()); ++w)
            {
                const demLib::demWall& W = *walls_[w];
                const vec3 x0 = toReference(w, x[i]);
                if (!W.isSurface())
                {
                    if (W.distance(x0) < reach)
                    {
                        buf.push_back({std::int32_t(w), -1});
                    }
                }
                else
                {
                    tris.clear();
                    W.mesh().near(x0, reach, tris);
                    for (const std::int32_t f : tris)
                    {
                        buf.push_back({std::int32_t(w), f});
                    }
                }
            }
            candStart_[i + 1] = buf.size() - before;
        }
    }

    for (std::size_t i = 0; i < n; ++i)
    {
        candStart_[i + 1] += candStart_[i];
    }
    cands_.reserve(candStart_[n]);
    for (const auto& b : buffers)
    {
        cands_.insert(cands_.end(), b.begin(), b.end());
    }
}


void Foam::slurry::particleModels::dem::reorder()
{
    // The search cells in their row-major order (the solver's sorting), or
    // along a Hilbert curve through them
    const std::size_t n = set_.size();
    std::vector<std::size_t> order;
    if (reorderHilbert_)
    {
        order = spatialOrder(context_.domain, cellSize_).order
        (
            set_.position(), n
        );
    }
    else
    {
        cells_->build(set_.position(), n);
        order = cells_->order();
    }
    if (spatialOrder::isIdentity(order))
    {
        return;
    }

    // Every field of the set moves (ids included); the contact lists
    // find their histories again by id
    set_.permute(order);
    rebuild(true);
}


void Foam::slurry::particleModels::dem::rebuild(const bool reindexed)
{
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    const double* R = set_.get<double>("radius").begin();
    const std::int64_t* mat = set_.get<std::int64_t>("material").begin();
    const std::int64_t* id = set_.id();

    if (!cells_)
    {
        try
        {
            cells_.reset(new cellLinkedList(context_.domain, cellSize_));
        }
        catch (const std::exception& err)
        {
            FatalErrorInFunction
                << "Neighbour search of set '" << set_.name().c_str()
                << "' with cells of " << cellSize_ << " m: " << err.what()
                << nl << exit(FatalError);
        }
    }

    const double* Rall = R;
    const vec3* xAll = x;
    if (images_)
    {
        // The images within the search's reach of the sector
        images_->choose(x, n, 2*Rmax_ + skin_);
        images_->copy(R, imageR_);
        xAll = images_->x();
        Rall = imageR_.data();
        pairs_.build
        (
            *cells_, xAll, Rall, id, n, skin_,
            demLib::pairContactList::imageSet(*images_)
        );
    }
    else
    {
        pairs_.build(*cells_, x, R, id, n, skin_);
    }
    if (reindexed || !wallContacts_.indexed())
    {
        wallContacts_.index(id, n, walls_.size());
    }
    buildWallCandidates();

    xBuild_.assign(x, x + n);
    maxDisplacement_ = 0;
    poseBuild_ = pose_;

    // (the masses of the images too, for the pair sweep)
    const std::size_t nImages = images_ ? images_->nImages() : 0;
    mass_.resize(n + nImages);
    invMass_.resize(n);
    invInertia_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double rho = table_.material(label(mat[i])).density;
        const double m = 4.0/3.0*demLib::demPi*R[i]*R[i]*R[i]*rho;
        mass_[i] = m;
        invMass_[i] = 1/m;
        invInertia_[i] = 1/(0.4*m*R[i]*R[i]);
    }
    if (images_)
    {
        images_->copyImages(mass_.data());
    }

    const std::size_t np = pairs_.size();
    const std::uint32_t* I = pairs_.first();
    const std::uint32_t* J = pairs_.second();
    const std::size_t nMat = std::size_t(table_.size());
    vec3* S = pairs_.tangentialOverlap();
    vec3* M = pairs_.rollingTorque();
    pairStatic_.resize(np);
    for (std::size_t k = 0; k < np; ++k)
    {
        const std::uint32_t i = I[k];
        const std::uint32_t j = J[k];
        const std::uint32_t js = j < n ? j : images_->source(j - n);
        pairStatic_[k].coeffs =
            std::uint32_t(std::size_t(mat[i])*nMat + std::size_t(mat[js]));
        vec3 d = xAll[i] - xAll[j];
        image_.fold(d);
        const double Rsum = Rall[i] + Rall[j];
        const double gap = d.norm() - Rsum;
        float g = float(gap);
        if (double(g) > gap)
        {
            g = std::nextafter(g, -HUGE_VALF);
        }
        pairStatic_[k].gap = g;

        // A pair apart now (the sweep's test) has no history: the next
        // sweep, at these positions, would reset it; so a pair that the
        // sweep skips while it is surely apart has none either
        if (!(d.squaredNorm() < Rsum*Rsum))
        {
            S[k].setZero();
            M[k].setZero();
        }
    }
    pairTouch_.assign(np, 1);
    pairForce_.clear();
    pairTorqueI_.clear();
    pairTorqueJ_.clear();
}


void Foam::slurry::particleModels::dem::resetForces()
{
    const std::size_t n = set_.size();
    const vec3 g = context_.gravity;
    const fluidLoad fl = fluidLoads();
    sums_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        sums_[i].F = mass_[i]*g;
        sums_[i].T.setZero();
        if (fl.beta)
        {
            // (the fluid force of the last step, which the next kick uses)
            sums_[i].F += fl.last[i];
        }
        else if (fl.held)
        {
            sums_[i].F += fl.held[i];
        }
    }
}


Foam::slurry::particleModels::dem::fluidLoad
Foam::slurry::particleModels::dem::fluidLoads()
{
    fluidLoad fl;
    if (set_.found("fluidForce"))
    {
        fl.held = set_.get<vec3>("fluidForce").begin();
    }
    if
    (
        set_.found("dragCoefficient")
     && set_.found("fluidVelocity")
     && set_.found("dragForce")
     && set_.found("fluidForceLast")
    )
    {
        fl.beta = set_.get<double>("dragCoefficient").begin();
        fl.fluidVelocity = set_.get<vec3>("fluidVelocity").begin();
        fl.meanDrag = set_.get<vec3>("dragForce").begin();
        fl.last = set_.get<vec3>("fluidForceLast").begin();
        if (loading_.size() == set_.size() && !loading_.empty())
        {
            fl.loading = loading_.data();
            fl.startVelocity = startVelocity_.data();
        }
    }
    return fl;
}


void Foam::slurry::particleModels::dem::computeForces
(
    const scalar dt,
    const bool kick
)
{
    pairSweep(dt);
    particleSweep(dt, kick);

    const std::size_t n = set_.size();
    wallContacts_.assign(wallBuffers_, set_.id(), n);

    // Loads on the walls and the deepest wall contact (serial: the same
    // sums for any thread count)
    const double* R = set_.get<double>("radius").begin();
    maxWallOverlap_ = 0;
    maxWallRatio_ = 0;
    for (const auto& buf : wallBuffers_)
    {
        for (const demLib::wallContactRecord& r : buf)
        {
            maxWallOverlap_ = max(maxWallOverlap_, r.overlap);
            maxWallRatio_ = max(maxWallRatio_, r.overlap/R[r.particle]);
            if (dt > 0)
            {
                wallLoad& l = loadSum_[r.wall];
                l.force += r.force;
                l.torque += r.torque;
                l.nContacts += 1;
                wallLoad& ls = stepLoad_[r.wall];
                ls.force += r.force;
                ls.torque += r.torque;
                ls.nContacts += 1;
            }
        }
    }
    if (dt > 0)
    {
        ++loadSamples_;
        ++stepSamples_;
    }
}


void Foam::slurry::particleModels::dem::step(const scalar t1, const scalar h)
{
    // At fixed step indices (the state of a restart holds the count): the
    // positions and forces are those of the last evaluation, the force
    // sums of this step are not begun yet
    if (reorderSelf_ && nDemSteps_ % std::uint64_t(reorderInterval_) == 0)
    {
        reorder();
    }

    const std::size_t n = set_.size();
    vec3* x = set_.position();
    vec3* v = set_.velocity();
    vec3* w = set_.get<vec3>("angularVelocity").begin();
    const vec3* F = set_.get<vec3>("force").begin();
    const vec3* T = set_.get<vec3>("torque").begin();
    const domainBox& box = context_.domain;
    const periodicImage& image = image_;
    const bool periodic = periodic_;
    const double hh = 0.5*h;
    const vec3 g = context_.gravity;
    const double* m = mass_.data();
    const double* im = invMass_.data();
    const double* iI = invInertia_.data();
    const vec3* xb = xBuild_.data();
    sums_.resize(n);
    bodyLoad* sum = sums_.data();

    // Fluid forces of a coupling, held over the step (absent: none)
    const fluidLoad fl = fluidLoads();

    // Rotational periodicity: the particles that drift through a seam
    const sectorPeriodicity* sector = sector_.get();
    std::vector<vec3*> turning;
    if (sector)
    {
        wrapped_.assign(n, 0);
        turning = turningFields();
    }
    int* wrapped = wrapped_.data();
    bool anyWrapped = false;

    // First half kick and drift; the force sums start again from gravity
    // and the fluid forces
    double maxDisp2 = 0;
    #pragma omp parallel for schedule(static) reduction(max:maxDisp2) reduction(||:anyWrapped) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        v[i] += (hh*im[i])*F[i];
        w[i] += (hh*iI[i])*T[i];
        sum[i].F = m[i]*g;
        sum[i].T.setZero();
        if (fl.beta)
        {
            // Fluid force: the held part and the drag with the half-step
            // velocity.  Each DEM force acts half a step in the kick at
            // the end of its step and half in the kick at the start of
            // the next, so the impulse of the solver step is the sum of
            // the half-step kicks of the previous and the new force; its
            // mean ('dragForce') is what the fluid gets back, exactly
            // (the liquid round the particle gives up what it gains)
            vec3 f = fl.beta[i]*(fl.fluidVelocity[i] - v[i]);
            if (fl.loading)
            {
                f -= (fl.beta[i]*fl.loading[i])*(v[i] - fl.startVelocity[i]);
            }
            if (fl.held)
            {
                f += fl.held[i];
            }
            sum[i].F += f;
            fl.meanDrag[i] += dragWeight_*(fl.last[i] + f);
            fl.last[i] = f;
        }
        else if (fl.held)
        {
            sum[i].F += fl.held[i];
        }
        x[i] += h*v[i];
        if (sector)
        {
            const int k = sector->wrap(x[i]);
            if (k != 0)
            {
                wrapped[i] = k;
                turnParticle(i, k, turning);
                anyWrapped = true;
            }
        }
        vec3 d = x[i] - xb[i];
        if (periodic)
        {
            if (image.wrap(x[i]))
            {
                box.wrap(x[i]);
            }
            d = x[i] - xb[i];
            image.fold(d);
        }
        maxDisp2 = std::max(maxDisp2, d.squaredNorm());
    }

    time_ = t1;
    placeWalls(t1);

    // Rebuild when a pair may have closed the skin, or a wall and a
    // particle together
    // (the largest displacement since the build never shrinks: a pair the
    // sweep has begun to evaluate stays evaluated until the next build)
    const double dMax = std::sqrt(maxDisp2);
    maxDisplacement_ = max(maxDisplacement_, dMax);
    bool rebuildNow = 2*dMax > skin_;
    if (anyWrapped)
    {
        // (the images and the pairs across the seams change)
        turnHistories();
        rebuildNow = true;
    }
    for (label wi = 0; wi < label(walls_.size()); ++wi)
    {
        double dWall = 0;
        if (walls_[wi]->moving())
        {
            dWall = walls_[wi]->displacement
            (
                pose_[wi], poseBuild_[wi], lever_[wi]
            );
        }
        rebuildNow = rebuildNow || (dMax + dWall > skin_);
    }
    if (rebuildNow)
    {
        rebuild(false);
    }

    computeForces(h, true);
    ++nDemSteps_;
}


void Foam::slurry::particleModels::dem::writePostProcessing(const scalar t)
{
    const Time& runTime = context_.runTime;
    const word startName = runTime.timeName(runTime.startTime().value());
    const std::size_t n = set_.size();

    if (!walls_.empty())
    {
        if (!loadFile_)
        {
            const fileName dir =
                runTime.path()/"postProcessing"
               /word(set_.name() + "WallLoads")/startName;
            mkDir(dir);
            loadFile_.reset(new OFstream(dir/"wallLoads.dat"));
            OFstream& os = *loadFile_;
            os  << "# Force [N] and torque [N m] of the particles of set '"
                << set_.name().c_str() << "' on each wall, mean over the"
                << " DEM steps since the previous line" << nl
                << "# torque about the wall's centre; axial: its component"
                << " along the motion axis; n: number of contacts" << nl
                << "# Time";
            for (const auto& W : walls_)
            {
                for
                (
                    const char* c :
                    {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz", "Taxial", "n"}
                )
                {
                    os  << ' ' << W->name() << ':' << c;
                }
            }
            os  << endl;
            os.precision(10);
        }
        OFstream& os = *loadFile_;
        os  << t;
        const double s = loadSamples_ > 0 ? 1.0/loadSamples_ : 0;
        for (label w = 0; w < label(walls_.size()); ++w)
        {
            const wallLoad& l = loadSum_[w];
            const vec3 axis =
                walls_[w]->moving()
              ? vec3(pose_[w].rotation*walls_[w]->motion().axis())
              : walls_[w]->motion().axis();
            const vec3 F = s*l.force;
            const vec3 T = s*l.torque;
            os  << ' ' << F[0] << ' ' << F[1] << ' ' << F[2]
                << ' ' << T[0] << ' ' << T[1] << ' ' << T[2]
                << ' ' << T.dot(axis) << ' ' << s*l.nContacts;
        }
        os  << endl;
    }
    loadSum_.assign(walls_.size(), wallLoad());
    loadSamples_ = 0;

    if (!contactFile_)
    {
        const fileName dir =
            runTime.path()/"postProcessing"
           /word(set_.name() + "Contacts")/startName;
        mkDir(dir);
        contactFile_.reset(new OFstream(dir/"contacts.dat"));
        OFstream& os = *contactFile_;
        os  << "# Contacts of the particles of set '" << set_.name().c_str()
            << "' at the time of the line" << nl
            << "# nPair, nWall: particle-particle and particle-wall"
            << " contacts; Zpp = 2 nPair/N, Z = (2 nPair + nWall)/N;"
            << " maxOverlap [m], maxOverlapRatio (overlap/radius);"
            << " Ekin, Erot [J]; builds: neighbour-list builds so far;"
            << " subSteps: DEM steps in the last solver step" << nl
            << "# Time nPair nWall Zpp Z maxOverlap maxOverlapRatio Ekin"
            << " Erot builds subSteps" << endl;
        os.precision(10);
    }

    const vec3* v = set_.velocity();
    const vec3* w = set_.get<vec3>("angularVelocity").begin();
    const double* R = set_.get<double>("radius").begin();
    double Ek = 0, Er = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        Ek += 0.5*mass_[i]*v[i].squaredNorm();
        Er += 0.5*0.4*mass_[i]*R[i]*R[i]*w[i].squaredNorm();
    }
    const double N = max(double(n), 1.0);
    OFstream& os = *contactFile_;
    os  << t << ' ' << nPairContacts_ << ' ' << wallContacts_.size()
        << ' ' << 2*nPairContacts_/N
        << ' ' << (2*nPairContacts_ + wallContacts_.size())/N
        << ' ' << max(maxPairOverlap_, maxWallOverlap_)
        << ' ' << max(maxPairOverlap_/Rmin_, maxWallRatio_)
        << ' ' << Ek << ' ' << Er << ' ' << pairs_.nBuilds()
        << ' ' << lastSubSteps_ << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleModels::dem::dem
(
    particleSet& set,
    const dictionary& dict,
    const solverContext& context
)
:
    particleModel(set, dict, context),
    demDict_
    (
        IOobject
        (
            "demProperties",
            context.runTime.constant(),
            context.runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    table_(demDict_),
    dim_(context.domain.dimension()),
    periodic_
    (
        context.domain.periodic(0) || context.domain.periodic(1)
     || context.domain.periodic(2)
    ),
    image_(context.domain),
    sector_(context.sector),
    subSteps_(0),
    skinInput_(-1),
    reorderInterval_(0),
    reorderHilbert_(false),
    maxOverlap_(0.1),
    rayleighFraction_(0.3),
    stepsPerContact_(20),
    impactVelocityInput_(-1),
    loadInterval_(1),
    defaultMaterial_(-1),
    defaultRadius_(0),
    Rmin_(0),
    Rmax_(0),
    skin_(0),
    cellSize_(0),
    reorderSelf_(false),
    rayleighStep_(VGREAT),
    contactTime_(VGREAT),
    impactVelocity_(0),
    stepLimit_(VGREAT),
    stepLimitRestored_(false),
    pairs_(set.name() + ".demContacts"),
    wallContacts_(set.name() + ".demWallContacts"),
    maxDisplacement_(0),
    nPairContacts_(0),
    maxPairOverlap_(0),
    maxWallOverlap_(0),
    maxWallRatio_(0),
    initialised_(false),
    time_(0),
    loadSamples_(0),
    stepSamples_(0),
    dragWeight_(1),
    lastSubSteps_(0),
    nDemSteps_(0)
{
    input::checkEntries(dict, {"model"});

    const label nMat = table_.size();
    constants_.resize(nMat*nMat);
    for (label a = 0; a < nMat; ++a)
    {
        for (label b = 0; b < nMat; ++b)
        {
            constants_[a*nMat + b] = demLib::makePairConstants(table_.pair(a, b));
        }
    }

    readSettings();
    makeWalls();
    if (sector_)
    {
        pairs_.enableTurns();
        images_.reset
        (
            new sectorImages
            (
                sector_.get(), sectorImages::turnSelection::positive
            )
        );
    }

    pose_.resize(walls_.size());
    for (wallMotion::pose& p : pose_)
    {
        p = wallMotion().at(0);
    }
    poseBuild_ = pose_;
    loadSum_.assign(walls_.size(), wallLoad());
    stepLoad_.assign(walls_.size(), wallLoad());

    set_.add<double>("radius", outputAndRestart, 0.0);
    set_.add<std::int64_t>("material", outputAndRestart, -1);
    set_.add<vec3>("angularVelocity", outputAndRestart, vec3::Zero());
    set_.add<vec3>("force", restart, vec3::Zero());
    set_.add<vec3>("torque", restart, vec3::Zero());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::start()
{
    time_ = context_.runTime.value();
    initialiseParticles();
    if (sector_)
    {
        wrapIntoSector();
    }
    estimateTimeStep();
    placeWalls(time_);

    // A coupling's fields on the set: the coupling keeps particle indices
    // over the DEM step, so only the solver sorts the set (between steps)
    const bool coupled =
        set_.found("fluidForce") || set_.found("dragCoefficient")
     || set_.found("fluidVelocity") || set_.found("dragForce");
    reorderSelf_ = (reorderInterval_ > 0 && !coupled);

    // Histories of the checkpoint (restart) or none (fresh start)
    rebuild(true);

    if (!initialised_)
    {
        resetForces();
        computeForces(0, false);
        initialised_ = true;
    }
    else
    {
        // Forces and torques come from the checkpoint (evaluating them
        // again would project the stored histories: not bit-identical)
    }

    // The DEM step against its limit
    const scalar dt = context_.runTime.deltaTValue();
    if (subSteps_ > 0 && dt/subSteps_ > stepLimit_)
    {
        WarningInFunction
            << "DEM step of set '" << set_.name().c_str() << "' deltaT/"
            << "subSteps = " << dt/subSteps_ << " s exceeds the estimated"
            << " limit " << stepLimit_ << " s (" << rayleighFraction_
            << " of the Rayleigh step " << rayleighStep_ << " s, or the"
            << " Hertz contact time " << contactTime_ << " s at "
            << impactVelocity_ << " m/s over " << stepsPerContact_
            << " steps): the run may go unstable or inaccurate."
            << " Raise subSteps (or use 'subSteps auto;') or reduce deltaT"
            << nl << endl;
    }
}


Foam::scalar Foam::slurry::particleModels::dem::maxDeltaT() const
{
    if (subSteps_ > 0)
    {
        return subSteps_*stepLimit_;
    }
    return VGREAT;
}


void Foam::slurry::particleModels::dem::evolve
(
    const scalar t,
    const scalar dt
)
{
    // The solver sorted the set since the last step: index by id again
    if (!pairs_.valid(set_.id(), set_.size()))
    {
        rebuild(true);
    }

    // Coupled: the local mass ratio of solids to liquid and the
    // velocities of the step's start, for the semi-implicit exchange
    const std::size_t np = set_.size();
    loading_.clear();
    startVelocity_.clear();
    if
    (
        set_.found("dragCoefficient")
     && set_.found("fluidDensity")
     && set_.found("fluidFraction")
    )
    {
        const double* rhoF = set_.get<double>("fluidDensity").begin();
        const double* eps = set_.get<double>("fluidFraction").begin();
        const double* R = set_.get<double>("radius").begin();
        loading_.resize(np);
        for (std::size_t i = 0; i < np; ++i)
        {
            const double rhoS = mass_[i]/(4.0/3.0*demLib::demPi*R[i]*R[i]*R[i]);
            loading_[i] =
                (rhoF[i] > 0 && eps[i] > 0 && eps[i] < 1)
              ? (1 - eps[i])*rhoS/(eps[i]*rhoF[i])
              : 0;
        }
        startVelocity_.assign(set_.velocity(), set_.velocity() + np);
    }

    if (sector_)
    {
        stepTurn_.assign(np, 0);
    }

    label n = subSteps_;
    if (n <= 0)
    {
        // The contact limit, and half the drag relaxation time
        // m/(beta (1 + M)) of the fastest-relaxing particle (explicit drag
        // is stable below 2)
        double limit = stepLimit_;
        const fluidLoad fl = fluidLoads();
        if (fl.beta)
        {
            for (std::size_t i = 0; i < np; ++i)
            {
                if (fl.beta[i] > 0)
                {
                    const double M = fl.loading ? fl.loading[i] : 0;
                    limit = std::min
                    (
                        limit, 0.5*mass_[i]/(fl.beta[i]*(1 + M))
                    );
                }
            }
        }
        n = max(label(1), label(std::ceil(dt/limit - 1e-9)));
    }
    lastSubSteps_ = n;
    dragWeight_ = 0.5/n;
    if (set_.found("dragForce"))
    {
        auto& meanDrag = set_.get<vec3>("dragForce");
        std::fill(meanDrag.begin(), meanDrag.begin() + set_.size(), vec3::Zero());
    }
    stepLoad_.assign(walls_.size(), wallLoad());
    stepSamples_ = 0;
    const scalar h = dt/n;
    for (label s = 0; s < n; ++s)
    {
        const scalar t1 = (s == n - 1) ? t + dt : t + (s + 1)*h;
        step(t1, h);
    }
    if (sector_)
    {
        turnDragToStepStart();
    }

    if (context_.runTime.timeIndex() % loadInterval_ == 0)
    {
        writePostProcessing(t + dt);
    }
}


double Foam::slurry::particleModels::dem::deepestContact
(
    std::string& where
) const
{
    const vec3* x = set_.position();
    const double* R = set_.get<double>("radius").begin();
    const std::int64_t* id = set_.id();
    const domainBox& box = context_.domain;
    std::ostringstream os;
    os.precision(6);

    double worst = 0;
    std::size_t kw = 0;
    // (with rotational periodicity, second partners may be images)
    const vec3* xAll = images_ ? images_->x() : x;
    const double* Rall = images_ ? imageR_.data() : R;
    const std::size_t n = set_.size();
    const auto source = [&](const std::uint32_t j)
    {
        return j < n ? j : images_->source(j - n);
    };
    for (std::size_t k = 0; k < pairs_.size(); ++k)
    {
        const std::uint32_t i = pairs_.first()[k];
        const std::uint32_t j = pairs_.second()[k];
        const double d = box.separation(xAll[i], xAll[j]).norm();
        const double ratio = (Rall[i] + Rall[j] - d)/min(Rall[i], Rall[j]);
        if (ratio > worst)
        {
            worst = ratio;
            kw = k;
        }
    }
    if (worst > 0)
    {
        const std::uint32_t i = pairs_.first()[kw];
        const std::uint32_t j = pairs_.second()[kw];
        os  << "particles " << id[i] << " at " << str(x[i]) << " and "
            << id[source(j)] << " at " << str(x[source(j)])
            << (j < n ? "" : " (its image across the seam)")
            << " overlap by " << worst << " of the smaller radius";
    }

    double worstWall = 0;
    for (std::size_t k = 0; k < wallContacts_.size(); ++k)
    {
        const double ratio =
            wallContacts_.overlap(k)/R[wallContacts_.particle(k)];
        if (ratio > worstWall)
        {
            worstWall = ratio;
            kw = k;
        }
    }
    if (worstWall > worst)
    {
        worst = worstWall;
        os.str("");
        const std::uint32_t p = wallContacts_.particle(kw);
        os  << "particle " << id[p] << " at " << str(x[p])
            << " overlaps wall '"
            << walls_[wallContacts_.wall()[kw]]->name() << "' by " << worst
            << " of its radius";
    }
    where = os.str();
    return worst;
}


std::string Foam::slurry::particleModels::dem::check() const
{
    // The sweep's largest overlap over the smallest radius bounds every
    // ratio: only then search
    if (!(max(maxPairOverlap_/Rmin_, maxWallRatio_) > maxOverlap_))
    {
        return std::string();
    }
    std::string where;
    if (!(deepestContact(where) > maxOverlap_))
    {
        return std::string();
    }
    std::ostringstream os;
    os  << where << ", more than maxOverlap " << maxOverlap_ << " of "
        << demDict_.dictionary::name() << " (DEM step "
        << context_.runTime.deltaTValue()/max(lastSubSteps_, label(1))
        << " s; estimated limit " << stepLimit_ << " s: raise subSteps or"
        << " reduce deltaT, or check the stiffness and the set-up)";
    return os.str();
}


std::vector<Foam::slurry::particleSet*>
Foam::slurry::particleModels::dem::stateSets()
{
    return {&pairs_.checkpointState(), &wallContacts_.state()};
}


void Foam::slurry::particleModels::dem::saveState
(
    std::map<std::string, double>& s
) const
{
    s[set_.name() + ".dem.initialised"] = initialised_ ? 1 : 0;
    s[set_.name() + ".dem.stepLimit"] = stepLimit_;
    s[set_.name() + ".dem.steps"] = double(nDemSteps_);
}


void Foam::slurry::particleModels::dem::restoreState
(
    const std::map<std::string, double>& s
)
{
    auto it = s.find(set_.name() + ".dem.initialised");
    initialised_ = (it != s.end() && it->second > 0);
    it = s.find(set_.name() + ".dem.stepLimit");
    if (it != s.end())
    {
        stepLimit_ = it->second;
        stepLimitRestored_ = true;
    }
    it = s.find(set_.name() + ".dem.steps");
    if (it != s.end())
    {
        nDemSteps_ = std::uint64_t(it->second);
    }
}


void Foam::slurry::particleModels::dem::wallSurfaces
(
    std::vector<vec3>& points,
    std::vector<std::vector<label>>& faces,
    std::vector<label>& index
) const
{
    for (label w = 0; w < label(walls_.size()); ++w)
    {
        walls_[w]->surface(points, faces);
        index.resize(faces.size(), label(w));
    }
}


void Foam::slurry::particleModels::dem::writeInfo(Ostream& os) const
{
    os  << "    model               " << typeName
        << " (" << demDict_.dictionary::name() << ")" << nl;
    table_.writeInfo(os);
    os  << "    particles           radius " << Rmin_ << " .. " << Rmax_
        << " m; default material "
        << table_.names()[defaultMaterial_]
        << ", default radius ";
    if (defaultRadius_ > 0)
    {
        os  << defaultRadius_ << " m" << nl;
    }
    else
    {
        os  << "none" << nl;
    }
    os  << "    neighbour search    skin " << skin_ << " m"
        << (skinInput_ > 0 ? "" : " (default 0.1 largest diameter)")
        << ", cells " << cellSize_ << " m; " << pairs_.size()
        << " pairs listed, " << pairs_.nCarried()
        << " contact histories carried at the start" << nl;
    if (images_)
    {
        os  << "    rotational periodicity  sector of "
            << sector_->angle()*180/constant::mathematical::pi << " deg ("
            << sector_->sectors() << " round the axis), "
            << images_->nImages() << " images across the seams" << nl;
    }
    os  << "    memory order        ";
    if (reorderSelf_)
    {
        const std::uint64_t k = std::uint64_t(reorderInterval_);
        os  << (reorderHilbert_ ? "Hilbert" : "row-major")
            << " order of the search cells every "
            << reorderInterval_ << " DEM steps (next at step "
            << std::to_string((nDemSteps_ + k - 1)/k*k).c_str()
            << " of the run, now "
            << std::to_string(nDemSteps_).c_str() << ")" << nl;
    }
    else if (reorderInterval_ > 0)
    {
        os  << "by the solver's sortInterval (the set is coupled)" << nl;
    }
    else
    {
        os  << "by the solver's sortInterval (reorderInterval 0)" << nl;
    }
    os  << "    time step           Rayleigh " << rayleighStep_ << " s"
        << " (material " << rayleighMaterial_ << ", R " << Rmin_ << " m)"
        << ", Hertz contact " << contactTime_ << " s at "
        << impactVelocity_ << " m/s"
        << (impactVelocityInput_ > 0 ? "" : " (default)")
        << " (" << contactPair_.c_str() << ")" << nl
        << "                        limit min(" << rayleighFraction_
        << " Rayleigh, contact/" << stepsPerContact_ << ") = "
        << stepLimit_ << " s" << nl;
    const scalar dt = context_.runTime.deltaTValue();
    if (subSteps_ > 0)
    {
        os  << "    subSteps            " << subSteps_ << ": DEM step "
            << dt/subSteps_ << " s = " << dt/subSteps_/stepLimit_
            << " of the limit" << (dt/subSteps_ > stepLimit_ ? " (TOO LARGE)" : "")
            << nl;
    }
    else
    {
        const label n = max(label(1), label(std::ceil(dt/stepLimit_ - 1e-9)));
        os  << "    subSteps            auto: " << n << " DEM steps of "
            << dt/n << " s per solver step of " << dt << " s" << nl;
    }
    os  << "    maxOverlap          " << maxOverlap_ << nl
        << "    post-processing     every " << loadInterval_ << " steps"
        << nl
        << "    walls               " << walls_.size() << nl;
    for (const auto& W : walls_)
    {
        os  << "      " << W->name() << ": ";
        W->writeInfo(os, table_);
        os  << nl;
    }
}


bool Foam::slurry::particleModels::dem::loadOnWall
(
    const word& wallName,
    vec3& force,
    vec3& torque
) const
{
    for (std::size_t w = 0; w < walls_.size(); ++w)
    {
        if (walls_[w]->name() == wallName)
        {
            const double s = stepSamples_ > 0 ? 1.0/stepSamples_ : 0;
            force = w < stepLoad_.size() ? vec3(s*stepLoad_[w].force) : vec3::Zero();
            torque = w < stepLoad_.size() ? vec3(s*stepLoad_[w].torque) : vec3::Zero();
            if (sector_)
            {
                // (the whole wall)
                sector_->wholeRingLoad(force, torque);
            }
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
