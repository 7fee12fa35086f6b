/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sphNeighbourSearch

Description
    Neighbour search of the SPH liquid over its fluid particles and the
    dummies of its walls: a Verlet list (Verlet 1967) of the pairs closer
    than 2h + skin on the positions
    [fluid | fluid images | dummies | dummy images], kept while no fluid
    or dummy particle has moved more than skin/2 since its build, and
    built again after a permutation of the particles (the solver's
    sorting), a wrap into the sector (invalidate) and on a restart.  At a
    build the sector images are chosen to 2h + skin from the sector.

SourceFiles
    sphNeighbourSearch.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphNeighbourSearch_H
#define slurry_sphNeighbourSearch_H

#include "verletList.H"
#include "dummyWalls.H"
#include "sphSectorImages.H"
#include "dictionary.H"

#include <cstdint>
#include <memory>
#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                      Class sphNeighbourSearch Declaration
\*---------------------------------------------------------------------------*/

class sphNeighbourSearch
{
    // Private data

        const domainBox& domain_;

        //- Smoothing length [m]
        const scalar h_;

        //- The dictionary the errors name (constant/sphProperties)
        const dictionary& dict_;

        dummyWalls& dummies_;
        sphSectorImages& images_;

        std::unique_ptr<verletList> list_;

        //- Positions of [fluid | fluid images | dummies | dummy images]
        std::vector<vec3> allX_;

        //- Particle ids at the build (a permutation forces a build)
        std::vector<std::int64_t> listIds_;

        //- Build at the next search: a change the displacements do not
        //  show (a particle or dummy wrapped into the sector, whose images
        //  change; new dummies; a restart)
        bool rebuild_;

        //- Evaluations and time spent in the search (builds and checks)
        label nSearches_;
        double searchSeconds_;


    // Private member functions

        //- Choose the images (to 2h + skin from the sector) and build the
        //  list on their positions
        void build(const vec3* x, const std::int64_t* id, const std::size_t nF);

        //- Stop if an image within 2h of the sector lies outside the
        //  domain
        void checkImages(const std::size_t nF) const;

        //- Positions and prescribed motion of the images from their
        //  sources, and allX_, for the images of the last build
        void placeImages(const vec3* x, const std::size_t nF);


public:

    // Constructors

        //- A list for support 2h and skin skinByH h on domain, over the
        //  fluid and the dummies and images given
        sphNeighbourSearch
        (
            const domainBox& domain,
            const scalar h,
            const scalar skinByH,
            const dictionary& dict,
            dummyWalls& dummies,
            sphSectorImages& images
        );


    // Member functions

        //- Build at the next search
        void invalidate() { rebuild_ = true; }

        //- The list for the nF fluid positions x with ids id: kept if it
        //  holds, built again (with the images) otherwise
        void search(const vec3* x, const std::int64_t* id, const std::size_t nF);

        const verletList& list() const { return *list_; }

        //- Positions of [fluid | fluid images | dummies | dummy images]
        const vec3* positions() const { return allX_.data(); }

        label nSearches() const { return nSearches_; }
        double searchSeconds() const { return searchSeconds_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
