/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::minimumImage

Description
    Minimum-image separation a - b of the SPH pair sweeps:
    domainBox::separation to the bit for every pair closer than about half
    a periodic length (all pairs within the support: the same image shift,
    then the same subtraction), cheaper on the pairs of the skin, which
    are only tested.  The division by the length becomes a product and
    std::nearbyint (a library call without SSE4.1) the 2^52 + 2^51
    rounding (round to nearest even, as nearbyint in the default mode, for
    |s| < 2^51); the components stay in registers (a vec3 written per axis
    and read whole stalls on store forwarding).

\*---------------------------------------------------------------------------*/

#ifndef slurry_minimumImage_H
#define slurry_minimumImage_H

#include "domainBox.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class minimumImage Declaration
\*---------------------------------------------------------------------------*/

class minimumImage
{
    double L_[3], invL_[3];
    bool periodic_[3];

    static double roundToNearest(const double s)
    {
        constexpr double shift = 6755399441055744.0;   // 2^52 + 2^51
        return (s + shift) - shift;
    }

public:

    explicit minimumImage(const domainBox& box)
    {
        for (int k = 0; k < 3; ++k)
        {
            L_[k] = box.length()[k];
            invL_[k] = 1/L_[k];
            periodic_[k] = k < box.dimension() && box.periodic(k);
        }
    }

    //- The period of axis k and its inverse, both zero where the axis is
    //  not periodic (d - 0*round(d*0) = d exactly: the branch-free form
    //  of the vector loops gives the same bits)
    double period(const int k) const { return periodic_[k] ? L_[k] : 0; }
    double inversePeriod(const int k) const
    {
        return periodic_[k] ? invL_[k] : 0;
    }

    static double nearest(const double s) { return roundToNearest(s); }

    vec3 operator()(const vec3& a, const vec3& b) const
    {
        double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
        if (periodic_[0]) d0 -= L_[0]*roundToNearest(d0*invL_[0]);
        if (periodic_[1]) d1 -= L_[1]*roundToNearest(d1*invL_[1]);
        if (periodic_[2]) d2 -= L_[2]*roundToNearest(d2*invL_[2]);
        return vec3(d0, d1, d2);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
