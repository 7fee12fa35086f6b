/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The momentum and continuity sums of one fluid particle over its fluid
    neighbours within the support (not coupled: the density is the
    liquid's own), in a loop the compiler vectorises across neighbours
    (lanes of the machine's SIMD width; the sums' order depends on the
    list of neighbours within the support only, not on the skin or on
    when the list was built).  The pair physics is that of the viscous
    term Viscous (viscousTerms/) and of densityDiffusion.

\*---------------------------------------------------------------------------*/

#ifndef slurry_fluidSums_H
#define slurry_fluidSums_H

#include "sphForceFields.H"
#include "densityDiffusion.H"

namespace Foam
{
namespace slurry
{

template<class Kernel, class Viscous>
inline void fluidSums
(
    const Kernel& K,
    const fluidRow& row,
    const pairParticle& A,
    const double* __restrict m,
    const double* __restrict rho,
    const vec3* v,
    const forceFields& fields,
    const forceConstants& c,
    vec3& acc,
    double& drhoOut
)
{
    static_assert
    (
        sizeof(vec3) == 3*sizeof(double),
        "vec3 is three packed doubles"
    );
    const std::size_t n = row.n;
    const std::uint32_t* __restrict B = row.b;
    const double* __restrict Dx = row.dx;
    const double* __restrict Dy = row.dy;
    const double* __restrict Dz = row.dz;
    const double* __restrict R2 = row.r2;
    const double* __restrict pr2 = fields.pOverRho2;
    const double* __restrict mr = fields.mOverRho;
    const double* __restrict mu = fields.mu;
    const double* __restrict V = v[0].data();
    const double vAx = A.v[0], vAy = A.v[1], vAz = A.v[2];
    const double rhoA = A.rho, invRhoA = A.invRho;
    const double pA = A.pOverRho2, muA = A.mu;
    const double xi = c.xi, eta2 = c.eta2, diffusion = c.diffusion;
    double ax = 0, ay = 0, az = 0, dr = 0;

    #pragma omp simd reduction(+:ax, ay, az, dr)
    for (std::size_t q = 0; q < n; ++q)
    {
        const std::size_t b = B[q];
        const double r2 = R2[q];
        const double F = K.F(std::sqrt(r2));
        const double gx = F*Dx[q], gy = F*Dy[q], gz = F*Dz[q];
        const double vx = vAx - V[3*b];
        const double vy = vAy - V[3*b + 1];
        const double vz = vAz - V[3*b + 2];
        const double mB = m[b];
        dr += mB*(vx*gx + vy*gy + vz*gz);
        const double sP = pressureCoefficient(mB, pA, pr2[b]);
        const double sV = Viscous::coefficient
        (
            xi, muA, mu[b], mr[b], invRhoA, F,
            vx*Dx[q] + vy*Dy[q] + vz*Dz[q], r2, eta2
        );
        Viscous::accumulate(sP, sV, gx, gy, gz, vx, vy, vz, ax, ay, az);
    }

    if (diffusion > 0)
    {
        #pragma omp simd reduction(+:dr)
        for (std::size_t q = 0; q < n; ++q)
        {
            const std::size_t b = B[q];
            const double r2 = R2[q];
            const double F = K.F(std::sqrt(r2));
            dr -= densityDiffusionTerm
            (
                diffusion, mr[b], rho[b] - rhoA, F, r2, eta2
            );
        }
    }

    acc += vec3(ax, ay, az);
    drhoOut += dr;
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
