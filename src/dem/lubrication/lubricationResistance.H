/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The near-field (lubrication) resistance of two spheres, or of a sphere
    and a plane wall, in a Newtonian liquid of viscosity mu: the leading
    terms of Jeffrey & Onishi (1984, J. Fluid Mech. 139, 261) and Kim &
    Karrila (1991, Microhydrodynamics, ch. 9) for a surface gap h small
    against the radii a1, a2:

      squeeze (along the line of centres):
        X = 6 pi mu a1 [ 2 beta^2/(1 + beta)^3 / xi
                       + beta (1 + 7 beta + beta^2)/(5 (1 + beta)^3) ln(1/xi) ]
      shear (across it, the relative velocity of the surfaces):
        Y = 6 pi mu a1 [ 4 beta (2 + beta + 2 beta^2)/(15 (1 + beta)^3) ln(1/xi) ]

    with beta = a2/a1 and xi = 2h/(a1 + a2); both are symmetric in the two
    spheres (the 1/xi term is 6 pi mu (a1 a2/(a1 + a2))^2/h: 3 pi mu a^2/(2h)
    for equal spheres).  The logarithms take h over the smaller radius
    (equal spheres: xi = h/a; a2 -> infinity: the wall's), so that
    the pair's terms become the wall's as one sphere grows.  The wall
    (a2 -> infinity, xi = h/a):

        X = 6 pi mu a [ 1/xi + (1/5) ln(1/xi) ],   Y = 6 pi mu a (8/15) ln(1/xi)

    Regularised as in Mari, Seto, Morris & Denn (2014, J. Rheol. 58, 1693):
    h + delta in place of h, and delta alone when the surfaces overlap
    (the contact law takes over there); delta the inner cut-off, as the
    outer one a fraction of the smaller radius.  Zero beyond the outer
    cut-off (at most 1, where the log terms would change sign).

    Free of OpenFOAM: the hot loop's inline formulas.

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_lubricationResistance_H
#define slurry_granular_lubricationResistance_H

#include <algorithm>
#include <cmath>

namespace Foam
{
namespace slurry
{
namespace granular
{

//- Squeeze (normal) and shear (tangential) resistance [kg/s]
struct lubricationCoefficients
{
    double squeeze = 0;
    double shear = 0;
};


//- The cut-offs of the regularised resistance, as fractions of the
//  smaller radius (the sphere's for a wall)
struct lubricationCutoffs
{
    double inner = 1e-3;
    double outer = 0.2;
};


//- Two spheres of radii a1, a2 at surface gap h (negative: overlapping)
inline lubricationCoefficients pairLubrication
(
    const double mu,
    const double a1,
    const double a2,
    const double h,
    const lubricationCutoffs& cut
)
{
    lubricationCoefficients c;
    const double l = std::min(a1, a2);
    if (!(h < cut.outer*l))
    {
        return c;
    }
    const double hEff = std::max(h, 0.0) + cut.inner*l;
    const double s = a1 + a2;
    const double s3 = s*s*s;
    const double aStar = a1*a2/s;
    const double k = 6*M_PI*mu;
    const double lnXi = std::log(l/hEff);
    c.squeeze =
        k*(aStar*aStar/hEff + a1*a2*(a1*a1 + 7*a1*a2 + a2*a2)/(5*s3)*lnXi);
    c.shear = k*(4*a1*a2*(2*a1*a1 + a1*a2 + 2*a2*a2)/(15*s3)*lnXi);
    return c;
}


//- A sphere of radius a at surface gap h from a wall (plane on its scale)
inline lubricationCoefficients wallLubrication
(
    const double mu,
    const double a,
    const double h,
    const lubricationCutoffs& cut
)
{
    lubricationCoefficients c;
    const double xi0 = h/a;
    if (!(xi0 < cut.outer))
    {
        return c;
    }
    const double xi = std::max(xi0, 0.0) + cut.inner;
    const double k = 6*M_PI*mu*a;
    const double lnXi = std::log(1/xi);
    c.squeeze = k*(1/xi + lnXi/5);
    c.shear = k*(8.0/15.0*lnXi);
    return c;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
