/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::couplingImages

Description
    The images of one particle set across the seams of a rotationally
    periodic sector (sectorPeriodicity) for the coupling's searches: the
    set's positions x[0, n) followed by those of its images within the
    coupling kernel's support of the sector, of every turn (image g is
    particle source(g) turned by turn(g) sector angles), and the index of
    the particle each entry stands for.  A liquid particle sees the
    solids and their images, a solid the liquid and its images: the same
    pairs at the same distances from both sides (the image of a solid by
    k near a liquid particle is, turned back by k, the liquid's image by
    -k near the solid), so the spread reaction conserves the momentum
    about the axis.

    Without a sector: no images, the entries are the set's own.

SourceFiles
    couplingImages.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_couplingImages_H
#define slurry_couplingImages_H

#include "sectorPeriodicity.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                       Class couplingImages Declaration
\*---------------------------------------------------------------------------*/

class couplingImages
{
    // Private data

        const sectorPeriodicity* sector_;

        std::vector<std::uint32_t> source_;
        std::vector<int> turn_;

        //- [particles | images]: positions and the particle of each
        std::vector<vec3> x_;
        std::vector<std::uint32_t> index_;

        std::size_t n_;


public:

    // Constructors

        //- With a sector (null: none)
        explicit couplingImages(const sectorPeriodicity* sector = nullptr);


    // Access

        bool active() const { return sector_ != nullptr; }

        //- Particles and images
        std::size_t size() const { return n_ + source_.size(); }

        //- Positions of the particles and images (of the last choose())
        const vec3* x() const { return x_.data(); }

        //- The particle entry k stands for
        const std::uint32_t* index() const { return index_.data(); }

        //- A vector of the particle of entry k, turned with it
        vec3 turned(const vec3& v, std::size_t k) const
        {
            return k < n_ ? v : sector_->turned(v, turn_[k - n_]);
        }

        //- Values per entry of a vector field of the particles, turned
        void turnedCopy(const vec3* v, std::vector<vec3>& all) const;

        //- Values per entry of a scalar field of the particles
        void copy(const double* s, std::vector<double>& all) const;


    // Edit

        //- The particles x[0, n) and their images within cutoff of the
        //  sector
        void choose(const vec3* x, std::size_t n, double cutoff);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
