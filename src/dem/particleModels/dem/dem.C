/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dem.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"

#include <cmath>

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


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::makePairConstants()
{
    const label nMat = table_.size();
    constants_.resize(nMat*nMat);
    for (label a = 0; a < nMat; ++a)
    {
        for (label b = 0; b < nMat; ++b)
        {
            constants_[a*nMat + b] =
                granular::makePairConstants(table_.pair(a, b));
        }
    }
}


void Foam::slurry::particleModels::dem::addFields()
{
    // (NaN: not in the start state, the set's default radius applies)
    set_.add<double>("radius", outputAndRestart, std::nan(""));
    set_.add<std::int64_t>("material", outputAndRestart, -1);
    set_.add<vec3>("angularVelocity", outputAndRestart, vec3::Zero());
    set_.add<vec3>("force", restart, vec3::Zero());
    set_.add<vec3>("torque", restart, vec3::Zero());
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
    settings_(demDict_, word(set.name()), table_),
    dim_(context.domain.dimension()),
    periodic_
    (
        context.domain.periodic(0) || context.domain.periodic(1)
     || context.domain.periodic(2)
    ),
    image_(context.domain),
    sector_(context.sector),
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

    makePairConstants();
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

    addFields();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleModels::dem::start()
{
    time_ = context_.runTime.value();
    startLubrication();
    initialiseParticles();
    if (sector_)
    {
        wrapIntoSector();
    }
    estimateTimeStep();
    placeWalls(time_);

    // A coupling's fields on the set: the coupling keeps particle indices
    // over the DEM step, so only the solver sorts the set (between steps)
    reorderSelf_ = (settings_.reorderInterval > 0 && !coupled());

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

    checkStepLimit();
}

Foam::scalar Foam::slurry::particleModels::dem::maxDeltaT() const
{
    if (settings_.subSteps > 0)
    {
        return settings_.subSteps*stepLimit_;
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
    beginCoupledStep();
    if (sector_)
    {
        stepTurn_.assign(set_.size(), 0);
    }

    const label n = subStepsFor(dt);
    lastSubSteps_ = n;
    dragWeight_ = 0.5/n;
    if (coupled())
    {
        auto& meanDrag = set_.get(fields::dragForce);
        std::fill(meanDrag.begin(), meanDrag.begin() + set_.size(), vec3::Zero());
    }
    stepLoad_.assign(walls_.size(), wallLoad());
    stepSamples_ = 0;
    lubrication_.beginStep(walls_.size());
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

    if (context_.runTime.timeIndex() % settings_.loadInterval == 0)
    {
        writePostProcessing(t + dt);
    }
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
            if (w < lubrication_.wallLoads.size())
            {
                // (the films' drag, the mean of the DEM steps)
                force += lubrication_.meanForce(w);
                torque += lubrication_.meanTorque(w);
            }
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


bool Foam::slurry::particleModels::dem::loadPartOnWall
(
    const word& wallName,
    word& part,
    vec3& force,
    vec3& torque
) const
{
    if (!lubrication_.active())
    {
        return false;
    }
    for (std::size_t w = 0; w < walls_.size(); ++w)
    {
        if (walls_[w]->name() == wallName)
        {
            part = "lubrication";
            force = vec3::Zero();
            torque = vec3::Zero();
            if (w < lubrication_.wallLoads.size())
            {
                force = lubrication_.meanForce(w);
                torque = lubrication_.meanTorque(w);
            }
            if (sector_)
            {
                sector_->wholeRingLoad(force, torque);
            }
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
