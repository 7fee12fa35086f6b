/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    'speedOfSound perSpeed' of the viscometer's schedule: the run's
    flowScale for each speed (flowScale.H), from which the SPH liquid sets
    its speed of sound (sphSoundSpeed.C) and, with 'warmStart yes', the
    solver scales the motion to a new speed (sphDemSolverWarmStart.C).

\*---------------------------------------------------------------------------*/

#include "viscometerControl.H"
#include "flowScale.H"
#include "inputChecks.H"
#include "Time.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::viscometerControl::readSoundSpeed()
{
    const word mode =
        dict_.found("speedOfSound")
      ? input::readChoice(dict_, "speedOfSound", {"fixed", "perSpeed"})
      : word("fixed");
    if (mode == "perSpeed")
    {
        mach_ = input::readInRangeOrDefault
        (
            dict_, "mach", 1e-3, 0.3, 0.1,
            "Mach number of the bob's speed against the speed of sound"
        );
    }
    for (const char* key : {"mach", "warmStart"})
    {
        if (mode != "perSpeed" && dict_.found(key))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry '" << key << "' in dictionary " << dict_.name()
                << " is for 'speedOfSound perSpeed;' (the speed of sound is"
                << " fixed)" << nl << exit(FatalIOError);
        }
    }
    warmStart_ = dict_.getOrDefault<Switch>("warmStart", false);
}


void Foam::slurry::viscometerControl::setFlowScale(const scalar t) const
{
    if (mach_ <= 0 || finished())
    {
        return;
    }
    // The speed ramped to, during the ramp the larger of it and the last
    scalar omega = radPerSecond(rpm_[stage_]);
    if (stage_ > 0 && t < stageStart_ + rampTime_)
    {
        omega = max(omega, radPerSecond(rpm_[stage_ - 1]));
    }
    flowScale::value s;
    s.velocity = omega*innerRadius_;
    s.length = outerRadius_ - innerRadius_;
    s.mach = mach_;
    s.rescale = warmStart_;
    flowScale::set(runTime_, s);
}


// ************************************************************************* //
