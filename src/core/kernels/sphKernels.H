/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    SPH smoothing kernels with support radius 2h, for 2D and 3D, as inline
    structs used as template parameters of the particle sweeps (no virtual
    call per pair).  Each gives, for r = |x_a - x_b| and q = r/h,
        W(r)    the kernel,
        F(r)    W'(r)/r, so that grad_a W_ab = (x_a - x_b) F(r).

    wendlandC2   W = a (1 - q/2)^4 (2q + 1)
                 a = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D
    wendlandC4   W = a (1 - q/2)^6 (35 q^2/12 + 3q + 1)
                 a = 9/(4 pi h^2) in 2D, 495/(256 pi h^3) in 3D
    cubicSpline  W = s (1 - 3/2 q^2 + 3/4 q^3),  q < 1
                 W = s (2 - q)^3/4,              1 <= q < 2
                 s = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D

    References:
        Wendland, H. (1995). Adv. Comput. Math. 4, 389-396.
        Dehnen, W., Aly, H. (2012). MNRAS 425, 1068-1082 (normalisations).
        Monaghan, J.J. (2005). Rep. Prog. Phys. 68, 1703 (cubic spline).

    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphKernels_H
#define slurry_sphKernels_H

#include <cmath>
#include <string>
#include <vector>

namespace Foam
{
namespace slurry
{
namespace kernels
{

constexpr double pi = 3.14159265358979323846;

//- Kernel names, in the order of kernelType
inline const std::vector<std::string>& names()
{
    static const std::vector<std::string> n
        {"wendlandC2", "wendlandC4", "cubicSpline"};
    return n;
}

enum class kernelType { wendlandC2, wendlandC4, cubicSpline };


template<int Dim>
struct wendlandC2
{
    double h, invH, alpha;

    explicit wendlandC2(double hh)
    :
        h(hh),
        invH(1/hh),
        alpha(Dim == 2 ? 7/(4*pi*hh*hh) : 21/(16*pi*hh*hh*hh))
    {}

    double support() const { return 2*h; }

    double W(double r) const
    {
        const double q = r*invH;
        if (q >= 2) return 0;
        const double t = 1 - 0.5*q;
        const double t2 = t*t;
        return alpha*t2*t2*(2*q + 1);
    }

    double F(double r) const
    {
        const double q = r*invH;
        if (q >= 2) return 0;
        const double t = 1 - 0.5*q;
        return -5*alpha*t*t*t*invH*invH;
    }
};


template<int Dim>
struct wendlandC4
{
    double h, invH, alpha;

    explicit wendlandC4(double hh)
    :
        h(hh),
        invH(1/hh),
        alpha(Dim == 2 ? 9/(4*pi*hh*hh) : 495/(256*pi*hh*hh*hh))
    {}

    double support() const { return 2*h; }

    double W(double r) const
    {
        const double q = r*invH;
        if (q >= 2) return 0;
        const double t = 1 - 0.5*q;
        const double t2 = t*t;
        return alpha*t2*t2*t2*(35.0/12.0*q*q + 3*q + 1);
    }

    double F(double r) const
    {
        const double q = r*invH;
        if (q >= 2) return 0;
        const double t = 1 - 0.5*q;
        const double t2 = t*t;
        return -14.0/3.0*alpha*t2*t2*t*(1 + 2.5*q)*invH*invH;
    }
};


template<int Dim>
struct cubicSpline
{
    double h, invH, sigma;

    explicit cubicSpline(double hh)
    :
        h(hh),
        invH(1/hh),
        sigma(Dim == 2 ? 10/(7*pi*hh*hh) : 1/(pi*hh*hh*hh))
    {}

    double support() const { return 2*h; }

    double W(double r) const
    {
        const double q = r*invH;
        if (q >= 2) return 0;
        if (q < 1) return sigma*(1 - 1.5*q*q + 0.75*q*q*q);
        const double t = 2 - q;
        return 0.25*sigma*t*t*t;
    }

    double F(double r) const
    {
        const double q = r*invH;
        if (q >= 2) return 0;
        if (q < 1) return sigma*(-3 + 2.25*q)*invH*invH;
        const double t = 2 - q;
        return -0.75*sigma*t*t/q*invH*invH;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace kernels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
