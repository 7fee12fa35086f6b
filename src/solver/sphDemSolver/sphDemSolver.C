/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphDemSolver.H"
#include "domainInput.H"
#include "inputChecks.H"
#include "vtkWallWriter.H"
#include "cellLinkedList.H"
#include "OSspecific.H"

#include <algorithm>
#include <sstream>
#include <unordered_set>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}


std::string str(const Foam::slurry::vec3& v)
{
    std::ostringstream os;
    os.precision(10);
    os << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::sphDemSolver::readSets()
{
    const dictionary& all = input::subDict(properties_, "particleSets");
    if (all.toc().empty())
    {
        FatalIOErrorInFunction(all)
            << "Dictionary " << all.name() << " defines no particle set"
            << nl << exit(FatalIOError);
    }

    for (const entry& e : all)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(all)
                << "Entry '" << e.keyword() << "' in dictionary "
                << all.name() << " must be a sub-dictionary describing a"
                << " particle set" << nl << exit(FatalIOError);
        }
        sets_.emplace_back(new particleSet(e.keyword()));
        models_.append
        (
            particleModel::New(*sets_.back(), e.dict(), context_)
        );
    }
    modelSeconds_.assign(sets_.size(), 0);
}


void Foam::slurry::sphDemSolver::loadState()
{
    startFile_ = runTime_.timePath()/hdf5Checkpoint::fileName_;
    if (!isFile(startFile_))
    {
        FatalErrorInFunction
            << "No particle state for the start time " << runTime_.timeName()
            << ": " << startFile_ << " does not exist." << nl
            << "Create the initial particles with fillParticles "
            << "(system/fillDict), or start from a time that has a "
            << hdf5Checkpoint::fileName_ << nl << exit(FatalError);
    }

    std::vector<particleSet*> sets;
    std::vector<bool> optional;
    for (auto& s : sets_)
    {
        sets.push_back(s.get());
        optional.push_back(false);
    }
    for (particleModel& m : models_)
    {
        for (particleSet* s : m.stateSets())
        {
            sets.push_back(s);
            optional.push_back(true);
        }
    }
    std::vector<hdf5Checkpoint::setReport> reports;
    const hdf5Checkpoint::runState state =
        hdf5Checkpoint::read(startFile_, sets, reports, optional);

    const bool freshStart = (state.timeIndex == 0);
    for (std::size_t s = sets_.size(); s < sets.size(); ++s)
    {
        if (reports[s].absent && !freshStart)
        {
            FatalErrorInFunction
                << "Checkpoint " << startFile_ << " (step "
                << state.timeIndex << ") has no model state '"
                << sets[s]->name().c_str() << "': it was written by another"
                << " set-up" << nl << exit(FatalError);
        }
    }
    for (std::size_t s = 0; s < sets_.size(); ++s)
    {
        for (const std::string& field : reports[s].missing)
        {
            if (!freshStart)
            {
                FatalErrorInFunction
                    << "Checkpoint " << startFile_ << " (step "
                    << state.timeIndex << ") has no field '" << field.c_str()
                    << "' of set '" << sets_[s]->name().c_str()
                    << "', which the model needs: it was written by another"
                    << " set-up" << nl << exit(FatalError);
            }
            Info<< "    " << sets_[s]->name().c_str() << ": field "
                << field.c_str() << " not in " << startFile_.name()
                << ", initialised by the model" << nl;
        }
    }

    // Exact time and step index (the directory name is rounded)
    runTime_.setTime(state.time, label(state.timeIndex));
    if (adjustTimeStep_ && state.deltaT > 0)
    {
        runTime_.setDeltaT(state.deltaT, false);
    }
    if (viscometer_)
    {
        viscometer_->restoreState(state.values);
    }
    for (auto& m : models_)
    {
        m.restoreState(state.values);
    }
}


void Foam::slurry::sphDemSolver::checkInitialState() const
{
    for (const auto& setPtr : sets_)
    {
        const particleSet& set = *setPtr;
        const vec3* x = set.position();
        const vec3* v = set.velocity();
        const std::int64_t* id = set.id();
        std::unordered_set<std::int64_t> seen;
        seen.reserve(set.size());

        for (std::size_t i = 0; i < set.size(); ++i)
        {
            const bool finite = x[i].allFinite() && v[i].allFinite();
            if (!finite || !domain_.contains(x[i]))
            {
                FatalErrorInFunction
                    << "Particle " << id[i] << " of set '"
                    << set.name().c_str() << "' in " << startFile_
                    << " is at " << str(x[i]).c_str() << " with velocity "
                    << str(v[i]).c_str() << ": "
                    << (finite ? "outside the domain" : "not finite")
                    << " min " << str(domain_.min()).c_str()
                    << " max " << str(domain_.max()).c_str()
                    << " of constant/sphDemProperties." << nl
                    << "Fill only inside the domain (system/fillDict) or"
                    << " enlarge the domain." << nl << exit(FatalError);
            }
            if
            (
                domain_.dimension() == 2
             && (x[i][2] != domain_.min()[2] || v[i][2] != 0)
            )
            {
                FatalErrorInFunction
                    << "Particle " << id[i] << " of set '"
                    << set.name().c_str() << "' in " << startFile_
                    << " has position " << str(x[i]).c_str()
                    << " and velocity " << str(v[i]).c_str()
                    << ": in a 2D case z must be " << domain_.min()[2]
                    << " and the z velocity zero" << nl << exit(FatalError);
            }
            if (!seen.insert(id[i]).second)
            {
                FatalErrorInFunction
                    << "Particle id " << id[i] << " appears twice in set '"
                    << set.name().c_str() << "' of " << startFile_ << nl
                    << exit(FatalError);
            }
        }
    }
}


std::string Foam::slurry::sphDemSolver::findInstability() const
{
    for (label s = 0; s < nSets(); ++s)
    {
        const particleSet& set = *sets_[s];
        const vec3* x = set.position();
        const vec3* v = set.velocity();
        const std::size_t n = set.size();

        std::size_t bad = n;
        #pragma omp parallel for reduction(min:bad) schedule(static) if(n >= parallelThreshold)
        for (std::size_t i = 0; i < n; ++i)
        {
            if
            (
                !x[i].allFinite() || !v[i].allFinite()
             || !domain_.contains(x[i])
            )
            {
                bad = std::min(bad, i);
            }
        }
        if (bad < n)
        {
            const bool finite = x[bad].allFinite() && v[bad].allFinite();
            return
                "particle " + std::to_string(set.id()[bad]) + " of set '"
              + set.name() + "' "
              + (finite ? "escaped the domain" : "has a non-finite state")
              + ": position " + str(x[bad]) + ", velocity " + str(v[bad]);
        }

        const std::string own = models_[s].check();
        if (!own.empty())
        {
            return "set '" + set.name() + "': " + own;
        }
    }
    return std::string();
}


void Foam::slurry::sphDemSolver::failUnstable(const std::string& why)
{
    const fileName dir =
        runTime_.path()/runTime_.timeName(lastGoodState_.time);

    std::vector<const particleSet*> sets;
    for (const particleSet& s : lastGood_)
    {
        sets.push_back(&s);
    }
    writeCheckpoint(dir/hdf5Checkpoint::fileName_, sets, lastGoodState_);
    for (label s = 0; s < nSets(); ++s)
    {
        writers_[s].write
        (
            lastGood_[s], lastGoodState_.time, label(lastGoodState_.timeIndex)
        );
    }

    FatalErrorInFunction
        << "The run went unstable in step " << runTime_.timeIndex()
        << " (t = " << runTime_.value() << ", deltaT = "
        << runTime_.deltaTValue() << "): " << why.c_str() << nl
        << "The last good state (t = " << lastGoodState_.time << ", step "
        << lastGoodState_.timeIndex << ") is saved in " << dir << nl
        << "Reduce deltaT (or maxDeltaT) or check the set-up, then restart"
        << " with 'startFrom latestTime'." << nl << exit(FatalError);
    std::abort();
}


Foam::slurry::hdf5Checkpoint::runState
Foam::slurry::sphDemSolver::currentState() const
{
    hdf5Checkpoint::runState state;
    state.time = runTime_.value();
    state.timeIndex = runTime_.timeIndex();
    state.deltaT = runTime_.deltaTValue();
    state.deltaT0 = runTime_.deltaT0Value();
    for (const particleModel& m : models_)
    {
        m.saveState(state.values);
    }
    if (viscometer_)
    {
        viscometer_->saveState(state.values);
    }
    return state;
}


void Foam::slurry::sphDemSolver::writeCheckpoint
(
    const fileName& file,
    const std::vector<const particleSet*>& sets,
    const hdf5Checkpoint::runState& state
) const
{
    hdf5Checkpoint::write(file, sets, state);
}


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


Foam::scalar Foam::slurry::sphDemSolver::stableDeltaT() const
{
    scalar dt = VGREAT;
    for (const particleModel& m : models_)
    {
        dt = min(dt, m.maxDeltaT());
    }
    return dt;
}


Foam::scalar Foam::slurry::sphDemSolver::adjustedDeltaT() const
{
    scalar dt = min(stableDeltaT(), maxDeltaT_);
    const scalar t = runTime_.value();
    scalar next = runTime_.endTime().value();
    if (adjustableWriteInterval_ > 0)
    {
        const scalar w = adjustableWriteInterval_;
        next = min(next, (std::floor(t/w + 1e-6) + 1)*w);
    }
    const scalar remaining = next - t;
    if (remaining > 0)
    {
        const scalar nSteps = std::ceil(remaining/dt - 1e-9);
        dt = remaining/max(nSteps, scalar(1));
    }
    return dt;
}


void Foam::slurry::sphDemSolver::checkTimeStep() const
{
    const scalar limit = stableDeltaT();
    if (adjustTimeStep_)
    {
        Info<< "Time step: adjustable, currently "
            << min(limit, maxDeltaT_) << " s (maxDeltaT " << maxDeltaT_
            << ")" << nl;
    }
    else
    {
        Info<< "Time step: fixed deltaT " << runTime_.deltaTValue()
            << " s; stability limit of the models " << limit << " s" << nl;
        if (runTime_.deltaTValue() > limit)
        {
            WarningInFunction
                << "deltaT " << runTime_.deltaTValue()
                << " in system/controlDict exceeds the stability limit "
                << limit << " of the models: the run may go unstable."
                << " Use a smaller deltaT or 'adjustTimeStep yes;'" << nl
                << endl;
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
    context_{runTime_, domain_, vec3::Zero(), readSector(properties_)},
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
    stepsTaken_(0),
    checkSeconds_(0),
    sortSeconds_(0),
    writeSeconds_(0),
    backupSeconds_(0),
    solidsIndex_(-1)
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
            runTime.controlDict(), "maxDeltaT", "largest time step [s]"
        );
        if
        (
            runTime.controlDict().getOrDefault<word>("writeControl", "")
         == "adjustableRunTime"
        )
        {
            adjustableWriteInterval_ = input::readPositive
            (
                runTime.controlDict(), "writeInterval", "write interval [s]"
            );
        }
    }

    if (viscometerControl::present(runTime_))
    {
        viscometer_.reset(new viscometerControl(runTime_, domain_));
    }
    readSets();
    for (const auto& set : sets_)
    {
        setPointers_.push_back(set.get());
    }
    if (sphDemCoupling::present(runTime_))
    {
        coupling_.reset
        (
            new sphDemCoupling(runTime_, domain_, sets_, context_.sector)
        );
        if (viscometer_)
        {
            viscometer_->setSolids(&coupling_->solids(), coupling_->depth());
        }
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
    loadState();
    checkInitialState();
    if (viscometer_)
    {
        viscometer_->start(runTime_.value(), runTime_.timeIndex() == 0);
    }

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

    lastGood_.reserve(sets_.size());
    for (const auto& s : sets_)
    {
        lastGood_.push_back(*s);
        writers_.append
        (
            new vtkParticleWriter(runTime_.path(), s->name(), runTime_.value())
        );
    }

    Info<< nl << "slurryFoam set-up (" << properties_.name() << ")" << nl
        << "Domain: " << domain_.dimension() << "D, min "
        << str(domain_.min()).c_str() << ", max "
        << str(domain_.max()).c_str() << ", periodic ("
        << (domain_.periodic(0) ? "x " : "") << (domain_.periodic(1) ? "y " : "")
        << (domain_.periodic(2) ? "z" : "") << ")" << nl
        << "Gravity: " << g << nl
        << "Sort interval: " << sortInterval_ << " steps" << nl
        << "Last good state kept every " << lastGoodInterval_ << " step(s)"
        << nl;
    for (label s = 0; s < nSets(); ++s)
    {
        Info<< "Particle set " << sets_[s]->name().c_str() << ": "
            << sets_[s]->size() << " particles" << nl;
        models_[s].writeInfo(Info);
    }
    if (viscometer_)
    {
        viscometer_->writeInfo(Info);
    }
    if (coupling_)
    {
        coupling_->writeInfo(Info);
    }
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::sphDemSolver::evolve()
{
    clock::time_point t0 = clock::now();
    if (stepsTaken_ % lastGoodInterval_ == 0)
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
    backupSeconds_ += secondsSince(t0);

    // With a coupling: the fluid forces on the solids from the state at
    // the start of the step (before the step is chosen, which may depend
    // on them), the solids' step, their reaction on the liquid, then the
    // liquid's step
    if (coupling_)
    {
        coupling_->beforeStep();
    }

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

    if (viscometer_)
    {
        viscometer_->update(runTime_.value(), dt, models_, setPointers_);
        if (viscometer_->finished())
        {
            // The schedule is done: write this state and end the run
            runTime_.setEndTime(runTime_.value());
        }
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
    writeCheckpoint
    (
        runTime_.timePath()/hdf5Checkpoint::fileName_,
        sets,
        currentState()
    );
    for (label s = 0; s < nSets(); ++s)
    {
        writers_[s].write(*sets_[s], runTime_.value(), runTime_.timeIndex());
    }
    runTime_.write();

    writeSeconds_ += secondsSince(t0);

    Info<< "Time = " << runTime_.timeName() << "  step "
        << runTime_.timeIndex() << "  deltaT " << runTime_.deltaTValue()
        << "  written" << nl;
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
