/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Helpers of the SPH unit tests:

      - kernelCase<Kernel, Dim>: a kernel struct of sphKernels.H with its
        dimension and name, for typed tests over all kernels and dimensions
      - lattice(dim, dx, n): a regular block of lattice points
      - viscousSum(...): the two viscous operators of sph.H evaluated by a
        brute-force loop over all particles (the reference against which
        the lattice calibration and the model's own sweep are checked)
      - report(name, value): print a measured figure and record it as a
        property of the running test

    Everything here is written from the equations in sph.H, not from
    sphSweeps.C, so that a test compares the implementation with an
    independent evaluation.

\*---------------------------------------------------------------------------*/

#ifndef sphTestTools_H
#define sphTestTools_H

#include <gtest/gtest.h>
#include "sphKernels.H"

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace sphTest
{

using vec3 = Eigen::Vector3d;
using mat3 = Eigen::Matrix3d;
namespace kernels = Foam::slurry::kernels;


//- A kernel template of sphKernels.H in a given dimension
template<template<int> class Kernel, int Dim>
struct kernelCase
{
    using type = Kernel<Dim>;
    static constexpr int dim = Dim;
};


//- Print "name = value" and record it as a property of the running test
inline void report(const std::string& name, const double value)
{
    std::ostringstream os;
    os << std::setprecision(4) << value;
    std::cout << "    [sph] " << name << " = " << os.str() << std::endl;
    ::testing::Test::RecordProperty(name, os.str());
}


//- Lattice points i dx, i = -n..n per axis (z = 0 in 2D)
inline std::vector<vec3> lattice(const int dim, const double dx, const int n)
{
    std::vector<vec3> x;
    const int nz = (dim == 3) ? n : 0;
    for (int k = -nz; k <= nz; ++k)
    {
        for (int j = -n; j <= n; ++j)
        {
            for (int i = -n; i <= n; ++i)
            {
                x.push_back(vec3(i*dx, j*dx, k*dx));
            }
        }
    }
    return x;
}


//- The two viscous forms of sph.H
enum class viscousForm { monaghanCleary, morris };

inline const char* name(const viscousForm f)
{
    return f == viscousForm::morris ? "morris" : "monaghanCleary";
}


//- Viscous acceleration of particle a (sph.H), uniform mu and rho, for
//  particles of mass m = rho V at x with velocities v; separation(a, b)
//  gives x_a - x_b (minimum image where periodic).  xi is the prefactor
//  of the sum: d + 2 (monaghanCleary) or 1 (morris) in the continuum
//  limit, or a lattice-calibrated value (viscousCalibration lattice).
template<class Kernel>
vec3 viscousSum
(
    const Kernel& K,
    const viscousForm form,
    const double xi,
    const double mu,
    const double rho,
    const double V,
    const std::vector<vec3>& x,
    const std::vector<vec3>& v,
    const std::size_t a,
    const std::function<vec3(const vec3&, const vec3&)>& separation
)
{
    const double eta2 = 0.01*K.h*K.h;
    const double m = rho*V;
    const double rc = K.support();
    vec3 acc = vec3::Zero();
    for (std::size_t b = 0; b < x.size(); ++b)
    {
        if (b == a)
        {
            continue;
        }
        const vec3 rab = separation(x[a], x[b]);
        const double r = rab.norm();
        if (r >= rc)
        {
            continue;
        }
        const vec3 gradW = K.F(r)*rab;            // grad_a W_ab
        const vec3 vab = v[a] - v[b];
        if (form == viscousForm::morris)
        {
            // xi m_b (mu_a + mu_b)/(rho_a rho_b) r.gradW/(r^2 + eta^2) v_ab
            acc += xi*m*(2*mu)/(rho*rho)*rab.dot(gradW)/(r*r + eta2)*vab;
        }
        else
        {
            // m_b xi 4 mu_a mu_b/(rho_a rho_b (mu_a + mu_b))
            //     v_ab.r_ab/(r^2 + eta^2) gradW
            const double muHarm = 4*mu*mu/(mu + mu);
            acc += m*xi*muHarm/(rho*rho)*vab.dot(rab)/(r*r + eta2)*gradW;
        }
    }
    return acc;
}


//- Plain difference x_a - x_b (no periodicity)
inline vec3 plainSeparation(const vec3& a, const vec3& b)
{
    return a - b;
}


//- The prefactor of a viscous form in the continuum limit: xi = d + 2 for
//  monaghanCleary, 1 for morris (sph.H)
inline double continuumPrefactor(const viscousForm form, const int dim)
{
    return form == viscousForm::morris ? 1 : dim + 2;
}


//- Response of both viscous sums of sph.H, relative to nu lap v, for an
//  isotropic particle arrangement (continuum): below 1 by the eta^2 term,
//  c = int F r^(d+3)/(r^2 + eta^2) dr / int F r^(d+1) dr (composite
//  Simpson on [0, h] and [h, 2h])
template<class Kernel>
double etaResponse(const Kernel& K, const int dim)
{
    const double eta2 = 0.01*K.h*K.h;
    const int n = 4000;
    double num = 0, den = 0;
    for (int piece = 0; piece < 2; ++piece)
    {
        const double dr = K.h/n;
        for (int i = 0; i <= n; ++i)
        {
            const double r = (piece + double(i)/n)*K.h;
            const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            const double f = w*dr/3*K.F(r)*std::pow(r, dim + 1);
            den += f;
            num += f*r*r/(r*r + eta2);
        }
    }
    return num/den;
}


//- Response of a viscous sum with the given prefactor to the shear flow
//  v = e (s.x)^2 along e = (cos t, sin t, 0), s = (-sin t, cos t, 0), at a
//  site of an infinite square/cubic lattice of spacing dx: the component
//  along e of the sum relative to the exact nu lap v = 2 nu e (1: exact)
template<class Kernel>
double shearResponse
(
    const Kernel& K,
    const int dim,
    const double dx,
    const viscousForm form,
    const double prefactor,
    const double degrees = 0
)
{
    const double t = degrees*kernels::pi/180;
    const vec3 e(std::cos(t), std::sin(t), 0);
    const vec3 s(-std::sin(t), std::cos(t), 0);
    const int n = int(std::ceil(K.support()/dx)) + 1;
    const std::vector<vec3> x = lattice(dim, dx, n);
    std::vector<vec3> v(x.size());
    std::size_t origin = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        const double q = s.dot(x[i]);
        v[i] = q*q*e;
        if (x[i].norm() == 0)
        {
            origin = i;
        }
    }
    const vec3 a =
        viscousSum(K, form, prefactor, 1.0, 1.0, std::pow(dx, dim), x, v,
            origin, plainSeparation);
    return a.dot(e)/2;
}


//- The response to the shear flow v = (y^2, 0, 0) along an axis
template<class Kernel>
double axisShearResponse
(
    const Kernel& K,
    const int dim,
    const double dx,
    const viscousForm form,
    const double prefactor
)
{
    return shearResponse(K, dim, dx, form, prefactor, 0);
}

} // End namespace sphTest

#endif

// ************************************************************************* //
