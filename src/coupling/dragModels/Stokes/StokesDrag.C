/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "StokesDrag.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeFormulaDragModel
(
    Stokes,
    "3 pi mu d, no eps correction"
)


// ************************************************************************* //
