/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscousCalibration.H"
#include "particleField.H"
#include "label.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::label;
using Foam::scalar;
using Foam::slurry::vec3;

template<template<int> class Kernel, int Dim>
scalar etaResponse(const scalar h)
{
    // The radial moment with and without the eta^2 term (Simpson's rule)
    const Kernel<Dim> K(h);
    const scalar eta2 = 0.01*h*h;
    const label n = 4000;
    const scalar dr = 2*h/n;
    scalar num = 0, den = 0;
    for (label k = 0; k <= n; ++k)
    {
        const scalar r = k*dr;
        const scalar w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        const scalar Fr = K.F(r)*std::pow(r, Dim + 1);
        den += w*Fr;
        num += w*Fr*r*r/(r*r + eta2);
    }
    return num/den;
}


template<template<int> class Kernel, int Dim>
std::pair<scalar, scalar> latticeShearResponse(const scalar h, const scalar dx)
{
    // Particle a at the origin of a full lattice, velocity v = (y^2, 0, 0):
    // the exact Laplacian is (2, 0, 0)
    const Kernel<Dim> K(h);
    const scalar eta2 = 0.01*h*h;
    const scalar V = std::pow(dx, Dim);
    const label n = label(std::ceil(2*h/dx)) + 1;
    const label nz = (Dim == 3) ? n : 0;
    scalar cleary = 0, morris = 0;
    for (label i = -n; i <= n; ++i)
    {
        for (label j = -n; j <= n; ++j)
        {
            for (label k = -nz; k <= nz; ++k)
            {
                const vec3 xb(i*dx, j*dx, k*dx);
                const scalar r2 = xb.squaredNorm();
                if (r2 == 0 || r2 >= 4*h*h)
                {
                    continue;
                }
                const vec3 d = -xb;                      // x_a - x_b
                const scalar F = K.F(std::sqrt(r2));
                const vec3 vab(-xb[1]*xb[1], 0, 0);      // v_a - v_b
                cleary += 2*V*vab.dot(d)/(r2 + eta2)*F*d[0];
                morris += 2*V*F*r2/(r2 + eta2)*vab[0];
            }
        }
    }
    return {cleary/2, morris/2};
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::slurry::viscousCalibration::etaResponse
(
    const kernels::kernelType k,
    const int dim,
    const scalar h
)
{
    switch (k)
    {
        case kernels::kernelType::wendlandC4:
            return dim == 2
              ? ::etaResponse<kernels::wendlandC4, 2>(h)
              : ::etaResponse<kernels::wendlandC4, 3>(h);
        case kernels::kernelType::cubicSpline:
            return dim == 2
              ? ::etaResponse<kernels::cubicSpline, 2>(h)
              : ::etaResponse<kernels::cubicSpline, 3>(h);
        default:
            return dim == 2
              ? ::etaResponse<kernels::wendlandC2, 2>(h)
              : ::etaResponse<kernels::wendlandC2, 3>(h);
    }
}


std::pair<Foam::scalar, Foam::scalar>
Foam::slurry::viscousCalibration::latticeShearResponse
(
    const kernels::kernelType k,
    const int dim,
    const scalar h,
    const scalar dx
)
{
    switch (k)
    {
        case kernels::kernelType::wendlandC4:
            return dim == 2
              ? ::latticeShearResponse<kernels::wendlandC4, 2>(h, dx)
              : ::latticeShearResponse<kernels::wendlandC4, 3>(h, dx);
        case kernels::kernelType::cubicSpline:
            return dim == 2
              ? ::latticeShearResponse<kernels::cubicSpline, 2>(h, dx)
              : ::latticeShearResponse<kernels::cubicSpline, 3>(h, dx);
        default:
            return dim == 2
              ? ::latticeShearResponse<kernels::wendlandC2, 2>(h, dx)
              : ::latticeShearResponse<kernels::wendlandC2, 3>(h, dx);
    }
}


// ************************************************************************* //
