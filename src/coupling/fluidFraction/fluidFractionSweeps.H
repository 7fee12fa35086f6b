/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Kernel building blocks of the unresolved coupling between SPH fluid
    particles (index a) and DEM particles (index i), free of OpenFOAM,
    templated on the kernel (any struct of sphKernels.H, built with the
    coupling smoothing length h_c, independent of the SPH h; support 2 h_c)
    and on the neighbour search:

      - fluid fraction at the fluid particles,
        \f[
            \varepsilon_a = \max\Big(1 - \sum_i V_i W(r_{ai}, h_c),\
                            \varepsilon_{min}\Big)
        \f]
        (V_i the DEM particle volume; in 2D the kernel is 2D-normalised
        and V_i is the particle's volume per unit depth [m^2], e.g.
        pi d^2/4 for discs, or (pi d^3/6)/L_z for spheres in a slab of
        depth L_z: the caller's choice);
      - the kernel's fill at the fluid particles, sum_b V_b W(r_ab, h_c),
        less than 1 where the support reaches past a wall;
      - normalised weights, the same for interpolating fluid quantities to
        a DEM particle (Shepard) and for spreading its reaction back,
        \f[
            w_{ai} = \frac{W(r_{ai}, h_c)}{\sum_b W(r_{bi}, h_c)},
            \qquad \sum_a w_{ai} = 1,
            \qquad \mathbf{f}_a = -\sum_i w_{ai} \mathbf{F}_i
        \f]
        so that the spread forces sum to minus the particle forces (to
        round-off: sum_a f_a = -sum_i F_i).

    Every sweep gathers into the particle it writes (no scattered writes,
    no atomics; OpenMP over the written particles).  The spreading is done
    in two gathers: spreadNormalisationSweep over DEM particles (1/sum_b
    W_bi), then spreadReactionSweep over fluid particles.

    Neighbour searches are callables (usable concurrently from threads):
        forSolid(a, visit)   calls visit(i, r) for every DEM particle i
                             with r = |x_a - x_i| < 2 h_c;
        forFluid(i, visit)   calls visit(a, r) for every fluid particle a
                             with r = |x_i - x_a| < 2 h_c.
    For exact momentum conservation both must see the same pairs with the
    same r (same cut-off, same periodic image).  A DEM particle with no
    fluid particle within 2 h_c has no weights: its reaction is not
    spread (the sweeps count such 'orphans'; the caller must not let it
    happen silently).

SourceFiles
    fluidFractionSweeps.H (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_fluidFractionSweeps_H
#define slurry_fluidFractionSweeps_H

#include "particleField.H"

#include <algorithm>
#include <cstddef>

namespace Foam
{
namespace slurry
{

// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- Zero of a field type (double or vec3)
template<class Type> inline Type zeroValue();

template<> inline double zeroValue<double>()
{
    return 0;
}

template<> inline vec3 zeroValue<vec3>()
{
    return vec3::Zero();
}


//- The fluid fraction 1 - solidFraction, bounded below by epsMin
inline double boundedFluidFraction
(
    const double solidFraction,
    const double epsMin
)
{
    return std::max(1 - solidFraction, epsMin);
}


//- eps[a] for a < nFluid (see Description); returns the number of fluid
//  particles bounded by epsMin
template<class Kernel, class ForSolidNeighbours>
inline std::size_t fluidFractionSweep
(
    const Kernel& W,
    const double epsMin,
    const std::size_t nFluid,
    const double* Vsolid,
    const ForSolidNeighbours& forSolid,
    double* eps
)
{
    std::size_t nBounded = 0;

    #pragma omp parallel for schedule(static) reduction(+:nBounded) \
        if (nFluid > neighbourThreshold)
    for (std::size_t a = 0; a < nFluid; ++a)
    {
        double solid = 0;
        forSolid
        (
            a,
            [&](const std::size_t i, const double r)
            {
                solid += Vsolid[i]*W.W(r);
            }
        );
        const double e = 1 - solid;
        if (e < epsMin)
        {
            ++nBounded;
        }
        eps[a] = std::max(e, epsMin);
    }

    return nBounded;
}


//- The kernel's fill at the fluid particles, S[a] = sum_b V_b W(r_ab, h_c)
//  over the fluid particles b within the support (a itself included),
//  V_b = m_b/rho_b the volume a fluid particle stands for (liquid and
//  solids): 1 in the bulk, about 1/2 at a plane wall, whose far side holds
//  no liquid and no solids.  The solids' fraction of the occupied part of
//  the support is then (1 - eps_a)/S_a.
template<class Kernel, class ForFluidNeighbours>
inline void kernelFillSweep
(
    const Kernel& W,
    const std::size_t nFluid,
    const double* Vfluid,
    const ForFluidNeighbours& forFluid,
    double* S
)
{
    #pragma omp parallel for schedule(static) if (nFluid > neighbourThreshold)
    for (std::size_t a = 0; a < nFluid; ++a)
    {
        double sum = 0;
        forFluid
        (
            a,
            [&](const std::size_t b, const double r)
            {
                sum += Vfluid[b]*W.W(r);
            }
        );
        S[a] = sum;
    }
}


//- Normalised weights of one DEM particle over n fluid neighbours at
//  distances r: w[k] = W(r[k])/sum_k W(r[k]), sum w = 1.  If every W is 0
//  (all at the edge of the support) the nearest gets weight 1.  Returns
//  false (w untouched) if n = 0: nothing to spread to.
template<class Kernel>
inline bool spreadWeights
(
    const Kernel& W,
    const double* r,
    const std::size_t n,
    double* w
)
{
    if (n == 0)
    {
        return false;
    }

    double sum = 0;
    std::size_t nearest = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        w[k] = W.W(r[k]);
        sum += w[k];
        if (r[k] < r[nearest])
        {
            nearest = k;
        }
    }

    if (sum > 0)
    {
        const double inv = 1/sum;
        for (std::size_t k = 0; k < n; ++k)
        {
            w[k] *= inv;
        }
    }
    else
    {
        for (std::size_t k = 0; k < n; ++k)
        {
            w[k] = 0;
        }
        w[nearest] = 1;
    }
    return true;
}


//- invNorm[i] = 1/sum_a W(r_ai) over the fluid neighbours of DEM particle
//  i (0 if it has none) for i < nSolid; returns the number of DEM
//  particles with no fluid neighbour (orphans)
template<class Kernel, class ForFluidNeighbours>
inline std::size_t spreadNormalisationSweep
(
    const Kernel& W,
    const std::size_t nSolid,
    const ForFluidNeighbours& forFluid,
    double* invNorm
)
{
    std::size_t nOrphans = 0;

    #pragma omp parallel for schedule(static) reduction(+:nOrphans) \
        if (nSolid > neighbourThreshold)
    for (std::size_t i = 0; i < nSolid; ++i)
    {
        double sum = 0;
        forFluid
        (
            i,
            [&](const std::size_t, const double r)
            {
                sum += W.W(r);
            }
        );
        if (sum > 0)
        {
            invNorm[i] = 1/sum;
        }
        else
        {
            invNorm[i] = 0;
            ++nOrphans;
        }
    }

    return nOrphans;
}


//- fFluid[a] = -sum_i W(r_ai) invNorm[i] Fsolid[i] over the DEM
//  neighbours of fluid particle a, for a < nFluid (overwrites fFluid)
template<class Kernel, class ForSolidNeighbours>
inline void spreadReactionSweep
(
    const Kernel& W,
    const std::size_t nFluid,
    const double* invNorm,
    const vec3* Fsolid,
    const ForSolidNeighbours& forSolid,
    vec3* fFluid
)
{
    #pragma omp parallel for schedule(static) if (nFluid > neighbourThreshold)
    for (std::size_t a = 0; a < nFluid; ++a)
    {
        vec3 f = vec3::Zero();
        forSolid
        (
            a,
            [&](const std::size_t i, const double r)
            {
                f -= (W.W(r)*invNorm[i])*Fsolid[i];
            }
        );
        fFluid[a] = f;
    }
}


//- Shepard interpolation of a fluid field to the DEM particles with the
//  same normalised weights: value[i] = invNorm[i] sum_a W(r_ai) field[a]
//  (Type double or vec3; value[i] = 0 for an orphan)
template<class Kernel, class ForFluidNeighbours, class Type>
inline void shepardInterpolationSweep
(
    const Kernel& W,
    const std::size_t nSolid,
    const double* invNorm,
    const Type* field,
    const ForFluidNeighbours& forFluid,
    Type* value
)
{
    #pragma omp parallel for schedule(static) if (nSolid > neighbourThreshold)
    for (std::size_t i = 0; i < nSolid; ++i)
    {
        Type sum = zeroValue<Type>();
        forFluid
        (
            i,
            [&](const std::size_t a, const double r)
            {
                sum += W.W(r)*field[a];
            }
        );
        value[i] = invNorm[i]*sum;
    }
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
