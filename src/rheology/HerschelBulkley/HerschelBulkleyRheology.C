/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "HerschelBulkleyRheology.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeFormulaRheology(HerschelBulkley)


// ************************************************************************* //
