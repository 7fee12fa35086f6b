/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::domainBox

Description
    The axis-aligned box that holds all particles, with Cartesian
    periodicity per axis and the problem dimension (2 or 3; in 2D the
    z coordinate is zero and ignored).

    Periodic axes wrap positions and give minimum-image separations;
    non-periodic axes are bounded, and a particle beyond them has escaped
    (the solver stops with a message).

    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_domainBox_H
#define slurry_domainBox_H

#include "particleField.H"

#include <array>
#include <cmath>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                          Class domainBox Declaration
\*---------------------------------------------------------------------------*/

class domainBox
{
    // Private data

        vec3 min_;
        vec3 max_;
        vec3 length_;
        std::array<bool, 3> periodic_;
        int dimension_;


public:

    // Constructors

        //- Unit cube, 3D, no periodicity
        domainBox()
        :
            domainBox(vec3::Zero(), vec3::Ones(), {false, false, false}, 3)
        {}

        domainBox
        (
            const vec3& min,
            const vec3& max,
            const std::array<bool, 3>& periodic,
            int dimension
        )
        :
            min_(min),
            max_(max),
            length_(max - min),
            periodic_(periodic),
            dimension_(dimension)
        {
            if (dimension_ == 2)
            {
                periodic_[2] = false;
            }
        }


    // Access

        const vec3& min() const { return min_; }
        const vec3& max() const { return max_; }
        const vec3& length() const { return length_; }
        bool periodic(int axis) const { return periodic_[axis]; }
        int dimension() const { return dimension_; }

        //- Number of axes used (2 or 3)
        int nAxes() const { return dimension_; }


    // Geometry

        //- Minimum-image separation d = a - b
        vec3 separation(const vec3& a, const vec3& b) const
        {
            vec3 d = a - b;
            for (int k = 0; k < dimension_; ++k)
            {
                if (periodic_[k])
                {
                    d[k] -= length_[k]*std::nearbyint(d[k]/length_[k]);
                }
            }
            return d;
        }

        //- Map a position into the box along the periodic axes
        void wrap(vec3& x) const
        {
            for (int k = 0; k < dimension_; ++k)
            {
                if (periodic_[k])
                {
                    const double s = std::floor((x[k] - min_[k])/length_[k]);
                    x[k] -= s*length_[k];
                    // floor() can round a value just below max up to max
                    if (x[k] >= max_[k])
                    {
                        x[k] = min_[k];
                    }
                }
            }
        }

        //- True if x is inside the box (within tol along bounded axes)
        bool contains(const vec3& x, double tol = 0) const
        {
            for (int k = 0; k < dimension_; ++k)
            {
                if (!periodic_[k])
                {
                    if (!(x[k] >= min_[k] - tol && x[k] <= max_[k] + tol))
                    {
                        return false;
                    }
                }
                else if (!std::isfinite(x[k]))
                {
                    return false;
                }
            }
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
