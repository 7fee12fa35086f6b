/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    sphDemFoam

Group
    grpSlurrySolvers

Description
    Particle solver of slurryFoam: the sets of constant/sphDemProperties
    (SPH liquid, DEM solids, ...) each moved by its run-time selected model,
    from the state in <startTime>/particles.h5 to endTime, with HDF5
    checkpoints and VTK files (VTK/<set>.vtp.series) at every write time.

Usage
    \b sphDemFoam [OPTIONS]

    Options:
      - \par -case \<dir\>
        Case directory (default: the current one)

      - \par -checkInput
        Read and check every input, load the start state, print the
        set-up and stop before the first step.

      - \par -listModels
        List the keywords of every run-time selectable model family.

      - \par -endTime \<time\>
        Stop at this time instead of the endTime of system/controlDict
        (writing the state there), e.g. to run a case in stages.

    Restart: set 'startFrom latestTime;' in system/controlDict and run
    again; the run continues from the latest checkpoint bit for bit.

    Floating-point traps (FOAM_SIGFPE) are switched off: a NaN or an
    escaped particle is caught by the stability check after each step,
    which writes the last good state and reports where and why.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "sigFpe.H"
#include "sphDemSolver.H"
#include "wall.H"
#include "rheologyModel.H"
#include "dragModel.H"
#include "relativeViscosityModel.H"
#include "functionObject.H"
#include "duplicateEntries.H"
#include "incompleteTimes.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Coupled SPH-DEM particle solver for mineral slurries (slurryFoam)."
        " Reads constant/sphDemProperties and the state in"
        " <startTime>/particles.h5 (see fillParticles)."
    );
    argList::noParallel();
    argList::addBoolOption
    (
        "checkInput",
        "Read and check all input, print the set-up, stop before stepping"
    );

    argList::addBoolOption
    (
        "listModels",
        "List the keywords of every run-time selectable model family and exit"
    );
    argList::addOption
    (
        "endTime",
        "time",
        "Stop at this time (and write) instead of controlDict's endTime"
    );

    // -listModels needs no case
    for (int i = 1; i < argc; ++i)
    {
        if (std::string(argv[i]) == "-listModels")
        {
            Info<< "particleModel (model in constant/sphDemProperties): "
                << flatOutput(slurry::particleModel::dictionaryConstructorTablePtr_->sortedToc()) << nl
                << "wall (type in the walls of constant/sphProperties): "
                << flatOutput(slurry::wall::dictionaryConstructorTablePtr_->sortedToc()) << nl
                << "rheologyModel (constant/rheologyProperties): "
                << flatOutput(slurry::rheologyModel::dictionaryConstructorTablePtr_->sortedToc()) << nl
                << "dragModel (constant/couplingProperties): "
                << flatOutput(slurry::dragModel::dictionaryConstructorTablePtr_->sortedToc()) << nl
                << "relativeViscosity (suspensionStress in constant/couplingProperties): none "
                << flatOutput(slurry::relativeViscosityModel::dictionaryConstructorTablePtr_->sortedToc()) << nl
                << "functionObject (functions in system/controlDict): "
                << flatOutput(functionObject::dictionaryConstructorTablePtr_->sortedToc()) << nl
                << "kernel (constant/sphProperties): wendlandC2 wendlandC4 cubicSpline" << nl
                << "viscousTerm (constant/sphProperties): monaghanCleary morris" << nl;
            return 0;
        }
    }

    #include "setRootCase.H"

    // A keyword given twice in a dictionary of the case is an error
    slurry::input::refuseDuplicateEntriesInCase(args.path());

    // A restart from the latest time starts from the newest complete one
    slurry::incompleteTimes::setAside(args.path());

    // A NaN must reach the stability check, which writes the last good
    // state and says where the run failed, rather than trap mid-sweep
    sigFpe::unset(false);

    #include "createTime.H"

    scalar endTime = 0;
    if (args.readIfPresent("endTime", endTime))
    {
        if (!(endTime > runTime.startTime().value()))
        {
            FatalErrorInFunction
                << "Option -endTime " << endTime << " is not after the start"
                << " time " << runTime.startTime().value() << nl
                << exit(FatalError);
        }
        runTime.setEndTime(endTime);
        Info<< "End time set to " << endTime << " by -endTime" << nl;
    }

    slurry::sphDemSolver solver(runTime);

    // A viscometer case turns its bob through the viscometer function
    // object: without it (a misspelt type, a non-dictionary entry, which
    // OpenFOAM only warns about) the bob would never turn
    if (isFile(runTime.constantPath()/"viscometerProperties"))
    {
        const functionObjectList& functions = runTime.functionObjects();
        bool scheduled = false;
        forAll(functions, i)
        {
            scheduled = scheduled || functions[i].type() == "viscometer";
        }
        if (!scheduled)
        {
            FatalIOErrorInFunction(runTime.controlDict())
                << "constant/viscometerProperties describes a viscometer, but"
                << " the 'functions' of " << runTime.controlDict().name()
                << " hold no function object of type viscometer: add"
                << nl << "    functions { viscometer { type viscometer;"
                << " libs (\"libslurryFunctionObjects.so\"); } }" << nl
                << exit(FatalIOError);
        }
    }

    if (args.found("checkInput"))
    {
        Info<< "Input checked: no errors" << nl << "End" << nl << endl;
        return 0;
    }

    Info<< "Starting time loop" << nl << endl;

    while (solver.run())
    {
        solver.evolve();
    }

    solver.writeSummary();

    Info<< "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
