/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "DiFeliceDrag.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeFormulaDragModel
(
    DiFelice,
    "Dallavalle Cd, Di Felice chi(Re)"
)


// ************************************************************************* //
