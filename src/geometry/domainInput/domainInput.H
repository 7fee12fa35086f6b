/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The domain of a case from constant/sphDemProperties: 'dimension' and
    'domain {min max periodic rotationalPeriodicity}', read for the solver
    and for the utilities that must agree with it (fillParticles); errors
    name the entry and what was expected.

SourceFiles
    domainInput.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_domainInput_H
#define slurry_domainInput_H

#include "dictionary.H"
#include "domainBox.H"
#include "sectorPeriodicity.H"

#include <memory>

namespace Foam
{
namespace slurry
{

//- The box, its periodic axes and the dimension
domainBox readDomain(const dictionary& dict);

//- The domain's rotational periodicity (null: none)
std::shared_ptr<const sectorPeriodicity> readSector(const dictionary& dict);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
