/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::fillRegion

Description
    Abstract base of the regions that fillParticles fills with particles
    (a sub-dictionary of a particle set's 'regions' in system/fillDict),
    selected at run time by the region's 'type' and, for an annulus, its
    'arrangement':

        box             a regular lattice of a box (boxRegion)
        annulus         rings about the z axis, in 3D layers along it
                        (annulusLattice; arrangement lattice, the default)
        randomAnnulus   centres at random in an annulus, a least distance
                        apart (randomAnnulus; type annulus, arrangement
                        random)

    A region appends its points and the volume each stands for; each
    leaf checks its own entries (an unknown one stops with the valid
    ones listed).

Usage
    In a particle set of system/fillDict:
    \verbatim
        regions
        {
            gap
            {
                type        annulus;    // box, annulus
                arrangement lattice;    // annulus: lattice (default), random
                ...
            }
        }
    \endverbatim

SourceFiles
    fillRegion.C
    fillRegionNew.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_fillRegion_H
#define slurry_fillRegion_H

#include "fillDomain.H"
#include "particleField.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                         Class fillRegion Declaration
\*---------------------------------------------------------------------------*/

class fillRegion
{
protected:

    // Protected data

        //- The region's sub-dictionary
        const dictionary& dict_;

        //- The case's domain
        const fillDomain& domain_;


public:

    //- Runtime type information
    TypeName("fillRegion");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            fillRegion,
            dictionary,
            (const dictionary& dict, const fillDomain& domain),
            (dict, domain)
        );


    // Constructors

        //- Construct from the region's sub-dictionary and the domain
        fillRegion(const dictionary& dict, const fillDomain& domain);

        fillRegion(const fillRegion&) = delete;
        void operator=(const fillRegion&) = delete;


    // Selectors

        //- The region of the dictionary's 'type' (and 'arrangement')
        static autoPtr<fillRegion> New
        (
            const dictionary& dict,
            const fillDomain& domain
        );


    //- Destructor
    virtual ~fillRegion() = default;


    // Member functions

        //- Append the region's points and the volume of each
        virtual void fill
        (
            std::vector<vec3>& points,
            std::vector<scalar>& volumes
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
