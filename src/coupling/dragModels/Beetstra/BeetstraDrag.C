/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "BeetstraDrag.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeFormulaDragModel
(
    Beetstra,
    "Beetstra, van der Hoef & Kuipers 2007"
)


// ************************************************************************* //
