/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sectorImages

Description
    The images of a set of points across the seams of a rotationally
    periodic sector (sectorPeriodicity), for a neighbour search that sees
    through the seams: the points x[0, n) (inside the sector) followed by
    their images within a cut-off of the sector, image g being point
    source(g) turned by turnOf(g) sector angles about the axis.  The
    images of a point are consecutive, in the order of their sources
    (begin(p), end(p)); entry k of [points | images] stands for point
    index()[k].

    A choice (choose()) keeps the images of every turn, or those of
    positive turn only (a contact of i with the image of j turned by t is
    that of j with the image of i turned by -t; a pair list that keeps
    one view of each asks for these).  The positions are placed at the
    choice and again from moved points by place(); the values of any
    field follow the same entries: vectors turned with their points
    (turnedCopy, turnImages), scalars copied (copy, copyImages), either
    into a vector of [points | images] or in place behind the points'
    own values in an array of size().

    Without a sector (null): no images, the entries are the points.

Usage
    \verbatim
        sectorImages images(sector.get());      // all turns
        images.choose(x, n, cutoff);            // at a neighbour-list build
        search.build(images.x(), images.size());
        images.turnedCopy(velocity, velocityAll);
        ...
        images.place(x);                        // the points moved
    \endverbatim

SourceFiles
    sectorImages.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_sectorImages_H
#define slurry_sectorImages_H

#include "sectorPeriodicity.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class sectorImages Declaration
\*---------------------------------------------------------------------------*/

class sectorImages
{
public:

    //- The images a choice keeps
    enum class turnSelection
    {
        all,            //!< every turn
        positive        //!< positive turns only (one view of a pair)
    };

    typedef sectorPeriodicity::mat3 mat3;


private:

    // Private data

        //- The sector (null: none)
        const sectorPeriodicity* sector_;

        turnSelection selection_;

        //- The turns by k sector angles, at k + sectors - 1
        std::vector<mat3> turns_;

        //- Number of points of the last choice
        std::size_t n_;

        //- Source and turn of each image
        std::vector<std::uint32_t> source_;
        std::vector<int> turn_;

        //- Images of point p: [start_[p], start_[p + 1])
        std::vector<std::size_t> start_;

        //- [points | images]: positions and the point of each entry
        std::vector<vec3> x_;
        std::vector<std::uint32_t> index_;


public:

    // Constructors

        //- With a sector (null: none)
        explicit sectorImages
        (
            const sectorPeriodicity* sector = nullptr,
            const turnSelection selection = turnSelection::all
        );


    // Access

        bool active() const { return sector_ != nullptr; }
        const sectorPeriodicity& sector() const { return *sector_; }

        //- The turns by k sector angles, at k + sectors - 1 (|k| < sectors)
        const std::vector<mat3>& turns() const { return turns_; }
        const mat3& turn(const int k) const
        {
            return turns_[std::size_t(k + sector_->sectors() - 1)];
        }

        //- Number of points (of the last choice)
        std::size_t nPoints() const { return n_; }

        //- Number of images
        std::size_t nImages() const { return source_.size(); }

        //- Points and images
        std::size_t size() const { return n_ + source_.size(); }

        //- Source and turn of image g
        std::uint32_t source(const std::size_t g) const { return source_[g]; }
        int turnOf(const std::size_t g) const { return turn_[g]; }
        const std::uint32_t* sources() const { return source_.data(); }
        const int* turnsOf() const { return turn_.data(); }

        //- The images of point p: [begin(p), end(p))
        std::size_t begin(const std::size_t p) const { return start_[p]; }
        std::size_t end(const std::size_t p) const { return start_[p + 1]; }

        //- Positions of the points and images (as placed last)
        const vec3* x() const { return x_.data(); }

        //- The point entry k stands for
        const std::uint32_t* index() const { return index_.data(); }

        //- A vector of the point of entry k, turned with it
        vec3 turned(const vec3& v, const std::size_t k) const
        {
            return k < n_ ? v : sector_->turned(v, turn_[k - n_]);
        }


    // Edit

        //- The points x[0, n) and their images within cutoff of the
        //  sector, placed
        void choose(const vec3* x, std::size_t n, double cutoff);

        //- The points x[0, n) moved: place them and their images again
        void place(const vec3* x);


    // Fields of the entries

        //- Values per entry of a vector field of the points, turned
        void turnedCopy(const vec3* v, std::vector<vec3>& all) const;

        //- Values per entry of a field of the points
        template<class Type>
        void copy(const Type* s, std::vector<Type>& all) const
        {
            all.resize(size());
            std::copy(s, s + n_, all.begin());
            copyImages(all.data());
        }

        //- Behind the points' positions all[0, n): the images' positions
        void placeImages(vec3* all) const;

        //- Behind the points' vectors all[0, n): the images' ones, turned
        void turnImages(vec3* all) const;

        //- Behind the points' values all[0, n): the images' ones
        template<class Type>
        void copyImages(Type* all) const
        {
            for (std::size_t g = 0; g < source_.size(); ++g)
            {
                all[n_ + g] = all[source_[g]];
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
