/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphDemSolver.H"
#include "vectorString.H"
#include "domainInput.H"
#include "inputChecks.H"
#include "cellLinkedList.H"

#include <sstream>

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

double Foam::slurry::sphDemSolver::secondsSince(const clock::time_point t0)
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}


std::string Foam::slurry::sphDemSolver::str(const vec3& v)
{
    return vectorString(v, 10);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::sphDemSolver::sortParticles()
{
    for (label s = 0; s < nSets(); ++s)
    {
        const scalar rc = models_[s].cutoff();
        if (rc <= 0)
        {
            continue;
        }
        particleSet& set = *sets_[s];
        cellLinkedList cells(domain_, rc);
        cells.build(set.position(), set.size());
        set.permute(cells.order());
    }
}


void Foam::slurry::sphDemSolver::readControls()
{
    input::checkEntries
    (
        properties_,
        {
            "dimension", "domain", "gravity", "sortInterval",
            "lastGoodInterval", "particleSets"
        }
    );
    const vector g =
        input::readVector(properties_, "gravity", "gravity [m/s^2]");
    context_.gravity = vec3(g.x(), g.y(), g.z());
    if (domain_.dimension() == 2 && g.z() != 0)
    {
        FatalIOErrorInFunction(properties_)
            << "Entry 'gravity' in dictionary " << properties_.name()
            << " has a z component in a 2D case" << nl << exit(FatalIOError);
    }
    if (properties_.found("sortInterval"))
    {
        sortInterval_ = input::readLabelAtLeast
        (
            properties_, "sortInterval", 0, "sort interval [steps]"
        );
    }
    if (properties_.found("lastGoodInterval"))
    {
        lastGoodInterval_ = input::readLabelAtLeast
        (
            properties_, "lastGoodInterval", 1,
            "steps between copies of the last good state"
        );
    }
    if (adjustTimeStep_)
    {
        maxDeltaT_ = input::readPositive
        (
            runTime_.controlDict(), "maxDeltaT", "largest time step [s]"
        );
        if
        (
            runTime_.controlDict().getOrDefault<word>("writeControl", "")
         == "adjustableRunTime"
        )
        {
            adjustableWriteInterval_ = input::readPositive
            (
                runTime_.controlDict(), "writeInterval", "write interval [s]"
            );
        }
    }
}


void Foam::slurry::sphDemSolver::readCoupling()
{
    if (sphDemCoupling::present(runTime_))
    {
        coupling_.reset
        (
            new sphDemCoupling(runTime_, domain_, sets_, context_.sector)
        );
        context_.coupling.fluid = &coupling_->fluid();
        context_.coupling.solids = &coupling_->solids();
        context_.coupling.depth = coupling_->depth();
        context_.coupling.twoWay = coupling_->twoWay();
        context_.coupling.suspensionStress = coupling_->suspensionStress();
    }
    for (label s = 0; s < nSets(); ++s)
    {
        if (coupling_ && sets_[s].get() == &coupling_->solids())
        {
            solidsIndex_ = s;
            stepOrder_.insert(stepOrder_.begin(), s);
        }
        else
        {
            stepOrder_.push_back(s);
        }
    }
}


void Foam::slurry::sphDemSolver::writeSetUp() const
{
    Info<< nl << "slurryFoam set-up (" << properties_.name() << ")" << nl
        << "Domain: " << domain_.dimension() << "D, min "
        << str(domain_.min()).c_str() << ", max "
        << str(domain_.max()).c_str() << ", periodic ("
        << (domain_.periodic(0) ? "x " : "") << (domain_.periodic(1) ? "y " : "")
        << (domain_.periodic(2) ? "z" : "") << ")" << nl
        << "Gravity: " << str(context_.gravity).c_str() << nl
        << "Sort interval: " << sortInterval_ << " steps" << nl
        << "Last good state kept every " << lastGoodInterval_ << " step(s)"
        << nl;
    for (label s = 0; s < nSets(); ++s)
    {
        Info<< "Particle set " << sets_[s]->name().c_str() << ": "
            << sets_[s]->size() << " particles" << nl;
        models_[s].writeInfo(Info);
    }
    if (coupling_)
    {
        coupling_->writeInfo(Info);
    }
    else if (nSets() > 1)
    {
        Info<< "Coupling: none (no constant/couplingProperties): the sets"
            << " are uncoupled, each moves on its own" << nl;
    }
}


void Foam::slurry::sphDemSolver::keepLastGood()
{
    for (label s = 0; s < nSets(); ++s)
    {
        lastGood_[s] = *sets_[s];
    }
    std::size_t k = sets_.size();
    for (particleModel& m : models_)
    {
        for (const particleSet* s : m.stateSets())
        {
            if (k < lastGood_.size())
            {
                lastGood_[k] = *s;
            }
            else
            {
                lastGood_.push_back(*s);
            }
            ++k;
        }
    }
    lastGoodState_ = currentState();
}


void Foam::slurry::sphDemSolver::setDeltaT()
{
    if (adjustTimeStep_)
    {
        runTime_.setDeltaT(adjustedDeltaT(), false);
    }
    else if (!firstStepChecked_)
    {
        // A fixed step within the limits at the start may exceed them
        // once the first step's fields (viscosity, the coupling's drag)
        // are known
        firstStepChecked_ = true;
        const scalar limit = stableDeltaT();
        const scalar dt = runTime_.deltaTValue();
        if (dt > limit && !(dt > startLimit_))
        {
            WarningInFunction
                << "deltaT " << dt << " in system/controlDict exceeds the"
                << " stability limit " << limit << " of the models at the"
                << " first step: the run may go unstable.  Use a smaller"
                << " deltaT or 'adjustTimeStep yes;'" << nl << endl;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::sphDemSolver::sphDemSolver(Time& runTime)
:
    runTime_(runTime),
    properties_
    (
        IOobject
        (
            "sphDemProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    domain_(readDomain(properties_)),
    context_
    {
        runTime_, domain_, vec3::Zero(), readSector(properties_),
        couplingRoles()
    },
    sortInterval_(50),
    lastGoodInterval_(1),
    adjustTimeStep_
    (
        runTime.controlDict().getOrDefault<Switch>("adjustTimeStep", false)
    ),
    maxDeltaT_(GREAT),
    startLimit_(VGREAT),
    firstStepChecked_(false),
    adjustableWriteInterval_(0),
    system_(context_, models_),
    solidsIndex_(-1),
    stepsTaken_(0),
    checkSeconds_(0),
    sortSeconds_(0),
    writeSeconds_(0),
    backupSeconds_(0),
    warmStartVelocity_(0)
{
    readControls();
    readSets();
    for (const auto& set : sets_)
    {
        system_.addSet(*set);
    }
    readCoupling();
    loadState();
    checkRunControls();
    checkInitialState();
    // The function objects of system/controlDict (the viscometer's speed
    // schedule, ...) see the loaded state
    runTime_.functionObjects().start();

    // The solids first: a coupling needs their radii for the fluid
    // fraction that the liquid starts with
    for (const label s : stepOrder_)
    {
        models_[s].start();
        if (coupling_ && s == solidsIndex_)
        {
            coupling_->start(runTime_.timeIndex() == 0);
        }
    }
    checkStartedModels();

    lastGood_.reserve(sets_.size());
    for (const auto& s : sets_)
    {
        lastGood_.push_back(*s);
        writers_.append
        (
            new vtkParticleWriter
            (
                runTime_.path(), s->name(), runTime_.timeIndex()
            )
        );
    }

    writeSetUp();
    Info<< "Start: t = " << runTime_.value() << ", step "
        << runTime_.timeIndex() << " from " << startFile_ << nl;
    checkTimeStep();
    startLimit_ = stableDeltaT();
    Info<< endl;

    writeWalls();
    for (label s = 0; s < nSets(); ++s)
    {
        writers_[s].write(*sets_[s], runTime_.value(), runTime_.timeIndex());
    }

    wallStart_ = clock::now();
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::slurry::sphDemSolver::~sphDemSolver()
{
    runTime_.functionObjects().end();
    runTime_.functionObjects().clear();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::sphDemSolver::evolve()
{
    clock::time_point t0 = clock::now();
    if (stepsTaken_ % lastGoodInterval_ == 0)
    {
        keepLastGood();
    }
    backupSeconds_ += secondsSince(t0);

    warmStart();

    // With a coupling: the fluid forces on the solids from the state at
    // the start of the step (before the step is chosen, which may depend
    // on them), the solids' step, their reaction on the liquid, then the
    // liquid's step
    if (coupling_)
    {
        coupling_->beforeStep();
    }

    setDeltaT();

    const scalar tOld = runTime_.value();
    ++runTime_;
    const scalar dt = runTime_.deltaTValue();
    for (const label s : stepOrder_)
    {
        t0 = clock::now();
        models_[s].evolve(tOld, dt);
        modelSeconds_[s] += secondsSince(t0);
        if (coupling_ && s == solidsIndex_)
        {
            coupling_->afterSolids();
        }
    }

    t0 = clock::now();
    const std::string failure = findInstability();
    checkSeconds_ += secondsSince(t0);
    if (!failure.empty())
    {
        failUnstable(failure);
    }

    ++stepsTaken_;

    // Function objects may end the run here (setEndTime): then this
    // state is written below
    runTime_.functionObjects().execute();
    if (runTime_.writeTime())
    {
        stageFunctionObjectState(runTime_.timeName());
    }

    if (sortInterval_ > 0 && runTime_.timeIndex() % sortInterval_ == 0)
    {
        t0 = clock::now();
        sortParticles();
        sortSeconds_ += secondsSince(t0);
    }

    // Write at write times, and always at the end so that nothing
    // computed is lost
    const bool atEnd =
        runTime_.value()
     >= runTime_.endTime().value() - 0.5*runTime_.deltaTValue();
    if (runTime_.writeTime() || atEnd)
    {
        write();
    }
}


void Foam::slurry::sphDemSolver::write()
{
    const clock::time_point t0 = clock::now();

    std::vector<const particleSet*> sets;
    for (const auto& s : sets_)
    {
        sets.push_back(s.get());
    }
    for (particleModel& m : models_)
    {
        for (const particleSet* s : m.stateSets())
        {
            sets.push_back(s);
        }
    }
    writeTimeDirectory(runTime_.timeName(), sets, currentState());
    for (label s = 0; s < nSets(); ++s)
    {
        writers_[s].write(*sets_[s], runTime_.value(), runTime_.timeIndex());
    }

    writeSeconds_ += secondsSince(t0);

    Info<< "Time = " << runTime_.timeName() << "  step "
        << runTime_.timeIndex() << "  deltaT " << runTime_.deltaTValue()
        << "  written" << nl;
}

// ************************************************************************* //
