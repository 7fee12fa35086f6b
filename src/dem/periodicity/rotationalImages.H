/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::dem::rotationalImages

Description
    The images of a DEM set across the seams of a rotationally periodic
    sector (sectorPeriodicity), for the pair search and the pair sweep:
    the particles x[0, n) followed by their images, image g being
    particle source(g) turned by turn(g) sector angles about the axis,
    its velocity and angular velocity turned with it.

    Only images of positive turn are kept (turns taken in (-S/2, S/2] for
    S sectors): a contact of particle i with the image of j turned by t
    is the contact of j with the image of i turned by -t, and the pair
    list keeps one view of each (pairContactList).  The images of a
    particle are consecutive (begin(p), end(p)).

    Chosen at a build (choose(): within the pair search's cut-off of the
    sector), placed again from their sources at every sweep (place()).

SourceFiles
    rotationalImages.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_dem_rotationalImages_H
#define slurry_dem_rotationalImages_H

#include "sectorPeriodicity.H"
#include "demPairContacts.H"

namespace Foam
{
namespace slurry
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                      Class rotationalImages Declaration
\*---------------------------------------------------------------------------*/

class rotationalImages
{
    // Private data

        const sectorPeriodicity& sector_;

        //- The turn by k sector angles at k + sectors - 1
        std::vector<Eigen::Matrix3d> turns_;

        //- Source and turn of each image
        std::vector<std::uint32_t> source_;
        std::vector<int> turn_;

        //- Images of particle p: [start_[p], start_[p + 1])
        std::vector<std::size_t> start_;

        //- [particles | images]
        std::vector<vec3> x_;
        std::vector<vec3> v_;
        std::vector<vec3> w_;
        std::vector<double> R_;

        std::size_t n_;


public:

    // Constructors

        explicit rotationalImages(const sectorPeriodicity& sector);


    // Access

        const sectorPeriodicity& sector() const { return sector_; }

        //- Turns by k sector angles, at k + sectors - 1 (|k| < sectors)
        const std::vector<Eigen::Matrix3d>& turns() const { return turns_; }
        const Eigen::Matrix3d& turn(const int k) const
        {
            return turns_[std::size_t(k + sector_.sectors() - 1)];
        }

        //- Number of images
        std::size_t size() const { return source_.size(); }

        std::uint32_t source(std::size_t g) const { return source_[g]; }
        int turnOf(std::size_t g) const { return turn_[g]; }

        std::size_t begin(std::size_t p) const { return start_[p]; }
        std::size_t end(std::size_t p) const { return start_[p + 1]; }

        //- The images for a pair list build
        pairContactList::imageSet imageSet() const;

        //- [particles | images] as placed last
        const vec3* x() const { return x_.data(); }
        const vec3* v() const { return v_.data(); }
        const vec3* w() const { return w_.data(); }
        const double* R() const { return R_.data(); }


    // Edit

        //- The images of positive turn of the particles x[0, n) (inside
        //  the sector) within cutoff of the sector
        void choose(const vec3* x, const double* R, std::size_t n, double cutoff);

        //- Copy the particles and place their images (of the last
        //  choice) from them
        void place(const vec3* x, const vec3* v, const vec3* w);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dem
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
