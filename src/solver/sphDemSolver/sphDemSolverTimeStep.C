/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphDemSolver.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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

// ************************************************************************* //
