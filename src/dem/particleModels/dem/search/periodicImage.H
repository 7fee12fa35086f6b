/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::periodicImage

Description
    Periodic images for small separations, for the DEM sweeps: a
    displacement whose components are less than one box length (positions
    in the box) folded to the nearest image by one comparison per axis,
    instead of domainBox's rounding division (which any separation
    allows), and a position moved by less than a box length brought back
    into the box.

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_periodicImage_H
#define slurry_granular_periodicImage_H

#include "domainBox.H"

namespace Foam
{
namespace slurry
{
namespace granular
{

/*---------------------------------------------------------------------------*\
                        Class periodicImage Declaration
\*---------------------------------------------------------------------------*/

class periodicImage
{
    // Private data

        bool any_ = false;
        bool axis_[3] = {false, false, false};
        double L_[3] = {0, 0, 0};
        double half_[3] = {0, 0, 0};
        double lo_[3] = {0, 0, 0};
        double hi_[3] = {0, 0, 0};


public:

    // Constructors

        explicit periodicImage(const domainBox& box)
        {
            for (int a = 0; a < box.dimension(); ++a)
            {
                axis_[a] = box.periodic(a);
                any_ = any_ || axis_[a];
                L_[a] = box.length()[a];
                half_[a] = 0.5*L_[a];
                lo_[a] = box.min()[a];
                hi_[a] = box.max()[a];
            }
        }


    // Member functions

        //- Whether any axis is periodic
        bool any() const { return any_; }

        //- The nearest image of d (|d_a| < L_a)
        void fold(vec3& d) const
        {
            for (int a = 0; a < 3; ++a)
            {
                if (axis_[a])
                {
                    if (d[a] > half_[a]) d[a] -= L_[a];
                    else if (d[a] < -half_[a]) d[a] += L_[a];
                }
            }
        }

        //- Back into the box after a move of less than a box length;
        //  true if that was not enough (the caller wraps in full)
        bool wrap(vec3& x) const
        {
            bool outside = false;
            for (int a = 0; a < 3; ++a)
            {
                if (axis_[a])
                {
                    if (x[a] >= hi_[a]) x[a] -= L_[a];
                    else if (x[a] < lo_[a]) x[a] += L_[a];
                    outside = outside || !(x[a] >= lo_[a] && x[a] < hi_[a]);
                }
            }
            return outside;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
