/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sectorPeriodicity

Description
    Rotational periodicity about a coordinate axis: the particles live in
    the sector 0 <= theta < angle (theta measured about the axis from the
    next coordinate axis, x for a z axis), which repeats 360/angle times
    (a whole number) round the axis.  A particle that leaves the sector
    through one seam comes back through the other, its position and its
    vectors turned by the sector angle; near the seams the neighbour
    search sees images: copies of the particles turned by +-angle (or
    multiples), whose velocities turn with them.
    \verbatim
        rotationalPeriodicity
        {
            axis    (0 0 1);        // a coordinate axis
            origin  (0 0 0);        // a point on the axis [m]
            angle   30;             // [deg], 360/angle a whole number
        }
    \endverbatim
    With the axis along a periodic axis of the domain (slab of a sector),
    the two periodicities combine.

    The hot functions (wrap, images) are free of OpenFOAM.

SourceFiles
    sectorPeriodicity.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_sectorPeriodicity_H
#define slurry_sectorPeriodicity_H

#include "particleField.H"
#include "dictionary.H"

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                      Class sectorPeriodicity Declaration
\*---------------------------------------------------------------------------*/

class sectorPeriodicity
{
public:

    typedef Eigen::Matrix3d mat3;


private:

    // Private data

        vec3 origin_;
        int axis_, e1_, e2_;

        //- Sector angle [rad] and the number of sectors round the axis
        scalar angle_;
        label sectors_;

        //- Turns by k*angle, k = -(sectors - 1) ... sectors - 1
        std::vector<mat3> turns_;


    // Private member functions

        //- Angle of x about the axis, in [0, 2 pi)
        scalar theta(const vec3& x) const;


public:

    //- Read from the dictionary (errors name the entry)
    explicit sectorPeriodicity(const dictionary& dict);

    //- From the data (for tests); angle in degrees
    sectorPeriodicity(const vec3& origin, int axis, scalar angleDeg);


    // Access

        scalar angle() const { return angle_; }
        label sectors() const { return sectors_; }
        int axis() const { return axis_; }
        const vec3& origin() const { return origin_; }

        //- The turn by k sector angles (|k| < sectors)
        const mat3& turn(int k) const { return turns_[k + sectors_ - 1]; }


    // Geometry

        //- Bring x into the sector; returns k such that x was turned by
        //  k sector angles (0: it was inside)
        int wrap(vec3& x) const;

        //- Turn a vector by k sector angles
        vec3 turned(const vec3& v, int k) const
        {
            return k == 0 ? v : vec3(turn(k)*v);
        }

        //- Images of the points x[0..n) (inside the sector) that lie
        //  within 'cutoff' of the sector: source index and turn k of each
        //  (appended)
        void images
        (
            const vec3* x,
            std::size_t n,
            scalar cutoff,
            std::vector<std::uint32_t>& source,
            std::vector<int>& turn
        ) const;

        //- Is the point inside the sector (0 <= theta < angle)?
        bool inside(const vec3& x) const { return theta(x) < angle_; }

        //- Distance of x from the sector (0 inside)
        scalar distanceToSector(const vec3& x) const;

        //- The load of the whole ring from that of the sector (about a
        //  centre on the axis): the sum of the sector's turned copies
        //  keeps the components along the axis, times the number of
        //  sectors; the others cancel
        void wholeRingLoad(vec3& force, vec3& torque) const;


    // Output

        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
