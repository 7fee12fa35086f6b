/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "lubricationSettings.H"
#include "inputChecks.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::granular::lubricationSettings::lubricationSettings
(
    const dictionary& d,
    const bool coupled
)
:
    viscosity(std::nan(""))
{
    input::checkEntries
    (
        d, {"hInner", "hOuter", "viscosity", "tolerance", "maxIterations"}
    );
    cutoffs.outer = input::readInRangeOrDefault
    (
        d, "hOuter", 1e-6, 1, cutoffs.outer,
        "outer cut-off of the lubrication forces: gap over the smaller radius"
    );
    cutoffs.inner = input::readInRangeOrDefault
    (
        d, "hInner", 1e-9, cutoffs.outer, cutoffs.inner,
        "inner cut-off of the lubrication forces: gap over the smaller radius"
    );
    if (coupled && d.found("viscosity", keyType::LITERAL))
    {
        FatalIOErrorInFunction(d)
            << "Entry 'viscosity' in dictionary " << d.name() << ": the set"
            << " is coupled to a liquid, whose viscosity the lubrication"
            << " takes; remove the entry" << nl << exit(FatalIOError);
    }
    if (!coupled && !d.found("viscosity", keyType::LITERAL))
    {
        FatalIOErrorInFunction(d)
            << "Missing entry 'viscosity' in dictionary " << d.name() << ":"
            << " the set is coupled to no liquid, so the lubrication needs"
            << " the viscosity of the liquid round the spheres [Pa s]" << nl
            << exit(FatalIOError);
    }
    if (!coupled)
    {
        viscosity = input::readPositive
        (
            d, "viscosity", "viscosity of the liquid round the spheres [Pa s]"
        );
    }
    tolerance = input::readInRangeOrDefault
    (
        d, "tolerance", 1e-14, 0.1, tolerance,
        "relative tolerance of the implicit lubrication solve"
    );
    if (d.found("maxIterations", keyType::LITERAL))
    {
        maxIterations = int
        (
            input::readLabelAtLeast
            (
                d, "maxIterations", 1,
                "iterations of the implicit lubrication solve"
            )
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::granular::lubricationSettings::writeInfo(Ostream& os) const
{
    os  << "    lubrication         squeeze and shear, hInner "
        << cutoffs.inner << ", hOuter " << cutoffs.outer
        << " (of the smaller radius), viscosity ";
    if (rheology)
    {
        os  << "the coupled liquid's at the films' shear rate";
    }
    else
    {
        os  << viscosity << " Pa s";
    }
    os  << ", implicit (tolerance " << tolerance << ", at most "
        << maxIterations << " iterations)" << nl;
}


// ************************************************************************* //
