/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sphSectorImages

Description
    Images of the SPH fluid and dummy particles near the seams of a
    rotational periodicity (optional), chosen again at every build of the
    neighbour list.  The search sees
    [fluid | fluid images | dummies | dummy images]; each image has a
    source (fluid index, then dummy index) and a turn, and carries its
    source's data turned by that many sector angles.

SourceFiles
    sphSectorImages.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphSectorImages_H
#define slurry_sphSectorImages_H

#include "sectorPeriodicity.H"

#include <cstdint>
#include <memory>
#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                       Class sphSectorImages Declaration
\*---------------------------------------------------------------------------*/

class sphSectorImages
{
    // Private data

        //- Null: no periodicity, no images
        std::shared_ptr<const sectorPeriodicity> sector_;

        //- Source (fluid index, then dummy index) and turn of each image
        std::vector<std::uint32_t> source_;
        std::vector<int> turn_;
        std::size_t nFluid_;


public:

    // Constructors

        explicit sphSectorImages
        (
            const std::shared_ptr<const sectorPeriodicity>& sector
        );


    // Member functions

        const sectorPeriodicity* sector() const { return sector_.get(); }

        //- Images of fluid particles, of dummies
        std::size_t nFluid() const { return nFluid_; }
        std::size_t nDummy() const { return source_.size() - nFluid_; }

        //- Choose the images within rc of the sector of the nF fluid
        //  points x and of the nW dummies wx (none without periodicity)
        void choose
        (
            const vec3* x,
            const std::size_t nF,
            const vec3* wx,
            const std::size_t nW,
            const scalar rc
        );

        //- Source and turn of dummy image g
        std::size_t dummySource(const std::size_t g) const
        {
            return source_[nFluid_ + g];
        }
        int dummyTurn(const std::size_t g) const
        {
            return turn_[nFluid_ + g];
        }

        //- The point x turned k sector angles about the axis
        vec3 turnedPoint(const vec3& x, const int k) const
        {
            return sector_->origin() + sector_->turned(x - sector_->origin(), k);
        }

        //- Positions of the fluid images from the fluid positions x
        void fluidImagePositions(const vec3* x, vec3* images) const;

        //- A fluid field of nF values with the values of the images
        //  appended (the field itself without images)
        const scalar* withImages
        (
            const scalar* f,
            const std::size_t nF,
            std::vector<scalar>& all
        ) const;

        //- Velocities with the images' turned velocities appended
        const vec3* withImages
        (
            const vec3* v,
            const std::size_t nF,
            std::vector<vec3>& all
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
