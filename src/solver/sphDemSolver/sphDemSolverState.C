/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphDemSolver.H"
#include "inputChecks.H"
#include "OSspecific.H"
#include "atomicOutput.H"
#include "IOdictionary.H"
#include "OFstream.H"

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
            // Every state holds these (fillParticles writes them)
            const bool always =
                field == "id" || field == "position" || field == "velocity";
            if (!freshStart || always)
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

    // The stored time must be the directory's (a checkpoint copied into
    // another time directory would silently restart at the wrong time)
    const scalar dirTime = runTime_.value();
    const scalar tolerance =
        max(0.5*state.deltaT, 1e-9*max(mag(dirTime), scalar(1)));
    if (!(mag(state.time - dirTime) <= tolerance))
    {
        FatalErrorInFunction
            << "Checkpoint " << startFile_ << " holds the state at t = "
            << state.time << " (step " << state.timeIndex << "), but lies in"
            << " the time directory " << runTime_.timeName() << nl
            << "Put it in the directory of its own time, or start from a"
            << " time whose checkpoint it is." << nl << exit(FatalError);
    }

    // Exact time and step index (the directory name is rounded)
    runTime_.setTime(state.time, label(state.timeIndex));
    if (adjustTimeStep_ && state.deltaT > 0)
    {
        runTime_.setDeltaT(state.deltaT, false);
    }
    system_.setRestoredState(state.values);
    for (auto& m : models_)
    {
        m.restoreState(state.values);
    }
    const auto w = state.values.find("solver.warmStartVelocity");
    warmStartVelocity_ = (w != state.values.end()) ? w->second : 0;
}


void Foam::slurry::sphDemSolver::failUnstable(const std::string& why)
{
    const word timeName = runTime_.timeName(lastGoodState_.time);
    const fileName dir = runTime_.path()/timeName;

    std::vector<const particleSet*> sets;
    for (const particleSet& s : lastGood_)
    {
        sets.push_back(&s);
    }
    writeTimeDirectory(timeName, sets, lastGoodState_);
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
    system_.saveState(state.values);
    if (warmStartVelocity_ > 0)
    {
        state.values["solver.warmStartVelocity"] = warmStartVelocity_;
    }
    return state;
}


void Foam::slurry::sphDemSolver::stageFunctionObjectState
(
    const word& timeName
) const
{
    // OpenFOAM's function objects write their state (uniform/
    // functionObjects) straight into the time directory at a write time:
    // that directory, without a checkpoint, moves into the temporary one
    // and returns with the rest
    const fileName dir = runTime_.path()/timeName;
    if (isDir(dir) && !isFile(dir/hdf5Checkpoint::fileName_))
    {
        const fileName staging = atomicOutput::temporary(dir);
        rmDir(staging, true);
        atomicOutput::commit(dir, staging);
    }
}


void Foam::slurry::sphDemSolver::writeTimeDirectory
(
    const word& timeName,
    const std::vector<const particleSet*>& sets,
    const hdf5Checkpoint::runState& state
) const
{
    // Written complete under a temporary name, then renamed: a kill or a
    // full disk leaves the previous time directories as they were
    const fileName dir = runTime_.path()/timeName;
    const fileName staging = atomicOutput::temporary(dir);
    stageFunctionObjectState(timeName);
    hdf5Checkpoint::write(staging/hdf5Checkpoint::fileName_, sets, state);

    // OpenFOAM's uniform/time, as Time::writeTimeDict writes it (but
    // into the temporary directory: regIOobject::write would redirect
    // it to the time directory)
    IOdictionary timeDict
    (
        IOobject
        (
            "time",
            timeName,
            "uniform",
            runTime_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    timeDict.add("value", Time::timeName(state.time, 15));
    timeDict.add("name", string(timeName));
    timeDict.add("index", label(state.timeIndex));
    timeDict.add("deltaT", state.deltaT);
    timeDict.add("deltaT0", state.deltaT0);
    mkDir(staging/"uniform");
    {
        OFstream os(staging/"uniform"/"time");
        timeDict.writeHeader(os);
        timeDict.dictionary::write(os, false);
        IOobject::writeEndDivider(os);
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write " << os.name() << " (disk full?)" << nl
                << exit(FatalError);
        }
    }

    atomicOutput::commit(staging, dir);
}

// ************************************************************************* //
