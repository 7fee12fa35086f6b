/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ErgunWenYuDrag.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeFormulaDragModel
(
    ErgunWenYu,
    "Ergun below epsSwitch, Wen-Yu above"
)


// ************************************************************************* //
