/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The warm start of a new driving speed (flowScale 'rescale', the
    viscometer's 'warmStart yes'): at the first step after the run's
    flowScale velocity changes, the motion of every set is scaled by the
    ratio of the new velocity to the last (particleModel::scaleMotion), so
    that a flow whose profile is proportional to the driving speed (a
    power-law liquid's Couette flow) starts steady, and a slurry starts
    near its steady state.  The first velocity of a run (from rest) scales
    nothing.  The velocity last scaled to is in the checkpoint.

\*---------------------------------------------------------------------------*/

#include "sphDemSolver.H"
#include "flowScale.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::sphDemSolver::warmStart()
{
    const flowScale::value s = flowScale::of(runTime_);
    if (!s.isSet() || !s.rescale || s.velocity == warmStartVelocity_)
    {
        return;
    }
    if (warmStartVelocity_ > 0)
    {
        const scalar f = s.velocity/warmStartVelocity_;
        for (particleModel& m : models_)
        {
            m.scaleMotion(f);
        }
        Info<< "Warm start at t = " << runTime_.value() << ": the motion of"
            << " every set scaled by " << f << " (driving velocity "
            << warmStartVelocity_ << " -> " << s.velocity << " m/s)" << endl;
    }
    warmStartVelocity_ = s.velocity;
}


// ************************************************************************* //
