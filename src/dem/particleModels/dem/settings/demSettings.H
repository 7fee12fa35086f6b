/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::demSettings

Description
    The settings of the dem particle model read from constant/demProperties
    (besides the contact law, materials and interactions of materialTable
    and the walls of demWall), checked as they are read: the DEM steps per
    solver step, the time-step limit's factors, the neighbour-list skin,
    the memory reordering, the overlap that stops the run, the interval of
    the post-processing and the defaults of the set (its dictionary named
    after the set).  Every entry and its default is listed in dem.H.

SourceFiles
    demSettings.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_demSettings_H
#define slurry_granular_demSettings_H

#include "materialTable.H"

namespace Foam
{
namespace slurry
{
namespace granular
{

/*---------------------------------------------------------------------------*\
                         Class demSettings Declaration
\*---------------------------------------------------------------------------*/

class demSettings
{
    // Private member functions

        //- subSteps N | auto (0: auto)
        void readSubSteps(const dictionary& d);

        //- The timeStep sub-dictionary
        void readTimeStep(const dictionary& d);

        //- skin, reorderInterval, reorderOrder, maxOverlap, wallLoads
        void readSearchAndOutput(const dictionary& d);

        //- The set's sub-dictionary (material, radius), and the default
        //  material without one
        void readSetDefaults
        (
            const dictionary& d,
            const word& setName,
            const materialTable& table
        );


public:

    // Public data

        //- DEM steps per solver step (0: auto)
        label subSteps;

        //- Largest DEM step as a fraction of the Rayleigh step
        scalar rayleighFraction;

        //- Fewest DEM steps per Hertz contact
        scalar stepsPerContact;

        //- Impact speed of the contact time [m/s] (<= 0: the default)
        scalar impactVelocity;

        //- Verlet-list skin [m] (<= 0: the default)
        scalar skin;

        //- DEM steps between reorderings (0: never)
        label reorderInterval;

        //- Reorder along a Hilbert curve (else in row-major cell order)
        bool reorderHilbert;

        //- Overlap/radius that stops the run
        scalar maxOverlap;

        //- Solver steps between the post-processing lines
        label loadInterval;

        //- Material and radius of the particles without one (radius 0:
        //  none)
        label defaultMaterial;
        scalar defaultRadius;


    // Constructors

        //- Read from demProperties for the set setName, the materials
        //  looked up in table
        demSettings
        (
            const dictionary& d,
            const word& setName,
            const materialTable& table
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
