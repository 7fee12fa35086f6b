/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::fillDomain

Description
    What the fill regions need of the case's domain: the dimension (2D:
    z of positions and velocities is zero), the periodicity along z and
    the rotational periodicity, read from constant/sphDemProperties as
    the solver reads it (dimension 3 and no periodicity without it).

SourceFiles
    fillDomain.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_fillDomain_H
#define slurry_fillDomain_H

#include "sectorPeriodicity.H"
#include "scalar.H"
#include "label.H"

#include <memory>

namespace Foam
{

class Time;

namespace slurry
{

/*---------------------------------------------------------------------------*\
                         Class fillDomain Declaration
\*---------------------------------------------------------------------------*/

class fillDomain
{
public:

    // Public data

        label dimension = 3;
        bool periodicZ = false;
        scalar zMin = 0;
        scalar zMax = 0;

        //- Rotational periodicity (null: none)
        std::shared_ptr<const sectorPeriodicity> sector;


    // Constructors

        //- A 3D domain without periodicity
        fillDomain() = default;

        //- Read constant/sphDemProperties of the case, if present
        explicit fillDomain(const Time& runTime);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
