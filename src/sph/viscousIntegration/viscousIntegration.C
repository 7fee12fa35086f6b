/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscousIntegration.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::viscousIntegration::read(const dictionary& d)
{
    implicit =
        d.found("viscousIntegration")
     && input::readChoice
        (
            d, "viscousIntegration", {"explicit", "implicit"}
        ) == "implicit";

    const dictionary* coeffs = d.findDict("implicitCoeffs");
    if (d.found("implicitCoeffs") && !coeffs)
    {
        FatalIOErrorInFunction(d)
            << "Entry 'implicitCoeffs' in " << d.name()
            << " must be a sub-dictionary {tolerance; maxIterations;"
            << " picardIterations;}" << nl << exit(FatalIOError);
    }
    if (!coeffs)
    {
        return;
    }
    if (!implicit)
    {
        FatalIOErrorInFunction(*coeffs)
            << "Sub-dictionary 'implicitCoeffs' in " << d.name()
            << " is for 'viscousIntegration implicit;' (the integration is"
            << " explicit)" << nl << exit(FatalIOError);
    }
    input::checkEntries
    (
        *coeffs, {"tolerance", "maxIterations", "picardIterations"}
    );
    tolerance = input::readInRangeOrDefault
    (
        *coeffs, "tolerance", 1e-14, 0.1, tolerance,
        "relative residual of the viscous solve"
    );
    if (coeffs->found("maxIterations"))
    {
        maxIterations = input::readLabelAtLeast
        (
            *coeffs, "maxIterations", 1,
            "conjugate-gradient iterations per viscous solve"
        );
    }
    if (coeffs->found("picardIterations"))
    {
        picardIterations = input::readLabelAtLeast
        (
            *coeffs, "picardIterations", 1,
            "viscous solves per step (Picard iterations of the viscosity)"
        );
    }
}


// ************************************************************************* //
