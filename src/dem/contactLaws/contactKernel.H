/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::granular

Description
    The contact law of contactLaw.H (pairForce) in the form the DEM sweeps
    call once per contact and step: the same physics, with the constants of
    a material pair folded once (pairConstants) and fewer square roots and
    divisions per contact:
      - one square root gives both damping coefficients,
        \f$ \gamma_{n,t} = 2\sqrt{5/6}\,|\beta|\sqrt{S_{n,t} m^*} =
        c_{n,t}\sqrt{a\,m^*} \f$ with \f$ a = \sqrt{R^*\delta_n} \f$,
        \f$ c_n = 2\sqrt{5/6}|\beta|\sqrt{2Y^*} \f$,
        \f$ c_t = 2\sqrt{5/6}|\beta|\sqrt{8G^*} \f$;
      - the Coulomb and rolling limits are tested on squared magnitudes,
        so a square root is taken only when a limit is reached.
      - the history's rotation into the tangent plane keeps its magnitude
        with a series instead of a square root (magnitudeFactor).
    The results equal pairForce's to rounding (testContactKernel checks it
    for every combination of the parts); pairForce stays the reference and
    the kernel of the two-body validation tests.

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_contactKernel_H
#define slurry_granular_contactKernel_H

#include "contactLaw.H"

namespace Foam
{
namespace slurry
{
namespace granular
{

//- The constants of a material pair as the kernel uses them
struct pairConstants
{
    double kn = 0;              //!< 4/3 Y*: F_n = kn a delta
    double kt = 0;              //!< 8 G*: k_t = kt a
    double dampN = 0;           //!< 2 sqrt(5/6) |beta| sqrt(2 Y*)
    double dampT = 0;           //!< 2 sqrt(5/6) |beta| sqrt(8 G*)
    double friction = 0;        //!< mu_s
    double rollingFriction = 0; //!< mu_r
};


//- The factor sqrt(|v|^2/|p|^2) that restores the magnitude of v after
//  its normal part vn was removed (p = v - vn n): sqrt(1 + t) with
//  t = vn^2/|p|^2.  The normal turns little in one step, so t is tiny: for
//  t < 1e-17 the factor is 1 to rounding, for t < 1e-4 a five-term series
//  is exact to rounding; only larger tilts take the square root
inline double magnitudeFactor(const double vn2, const double p2)
{
    if (vn2 <= 1e-17*p2)
    {
        return 1;
    }
    const double t = vn2/p2;
    if (t < 1e-4)
    {
        return 1 + t*(0.5 + t*(-0.125 + t*(0.0625 + t*(-0.0390625))));
    }
    return std::sqrt(1 + t);
}


//- a.b summed in the order x, y, z, whatever Eigen's build: Eigen sums
//  (x + y) + z when vectorised and x + (y + z) when not, which would make
//  the kernel's bits depend on the build (and differ from the SIMD kernel
//  of contactKernelBatch.H, which sums in this order)
inline double dot3(const vec3& a, const vec3& b)
{
    return (a[0]*b[0] + a[1]*b[1]) + a[2]*b[2];
}


//- Fold the coefficients of a pair
inline pairConstants makePairConstants(const pairCoeffs& c)
{
    pairConstants k;
    k.kn = (4.0/3.0)*c.Ystar;
    k.kt = 8*c.Gstar;
    k.dampN = dampingPrefactor*std::fabs(c.beta)*std::sqrt(2*c.Ystar);
    k.dampT = dampingPrefactor*std::fabs(c.beta)*std::sqrt(8*c.Gstar);
    k.friction = c.friction;
    k.rollingFriction = c.rollingFriction;
    return k;
}


//- Force inlining of the kernel into the sweeps (one call per contact and
//  step: too large for the compiler's own inlining limits)
#if defined(__GNUC__)
    #define SLURRY_DEM_INLINE inline __attribute__((always_inline))
#else
    #define SLURRY_DEM_INLINE inline
#endif


//- Force on i and torques on i and j of a contact in touch (overlap > 0)
//  with unit normal n (from j to i), contact point at leverI from i's
//  centre along -n and leverJ from j's along +n; updates the history
//  (s: tangential overlap, M: EPSD rolling torque) as pairForce does.
//  dt = 0 evaluates without advancing the history
SLURRY_DEM_INLINE void contactKernel
(
    const contactLaw& law,
    const pairConstants& c,
    const double Rstar,
    const double mstar,
    const vec3& n,
    const double overlap,
    const double leverI,
    const vec3& vI,
    const vec3& wI,
    const double leverJ,
    const vec3& vJ,
    const vec3& wJ,
    const double dt,
    vec3& s,
    vec3& M,
    vec3& force,
    vec3& torqueI,
    vec3& torqueJ
)
{
    const vec3 vRel = (vI - leverI*wI.cross(n)) - (vJ + leverJ*wJ.cross(n));
    const double vn = dot3(vRel, n);
    const vec3 vt = vRel - vn*n;

    const double a = std::sqrt(Rstar*overlap);
    double Fn = c.kn*a*overlap;

    const bool damped = (law.damping == dampingModel::viscoelastic);
    double gammaT = 0;
    if (damped)
    {
        const double sam = std::sqrt(a*mstar);
        Fn -= (c.dampN*sam)*vn;
        gammaT = c.dampT*sam;
    }
    if (!law.allowAttraction && Fn < 0)
    {
        Fn = 0;
    }
    const double FnAbs = std::fabs(Fn);
    const double kt = c.kt*a;

    vec3 Ft = vec3::Zero();
    if (law.tangential == tangentialModel::mindlin)
    {
        // Rotate into the current tangent plane, keeping the magnitude
        const double sn = dot3(s, n);
        if (sn != 0)
        {
            const vec3 p = s - sn*n;
            const double p2 = dot3(p, p);
            s = p2 > 0 ? vec3(p*magnitudeFactor(sn*sn, p2)) : vec3(vec3::Zero());
        }
        s += vt*dt;

        const double FtMax = c.friction*FnAbs;
        const double FtMax2 = FtMax*FtMax;
        const vec3 Fs = -kt*s;
        const double Fs2 = dot3(Fs, Fs);
        if (Fs2 > FtMax2)
        {
            // Gross sliding: the stored overlap truncated to the limit
            const double ratio = FtMax/std::sqrt(Fs2);
            s *= ratio;
            Ft = Fs*ratio;
        }
        else
        {
            Ft = Fs;
            if (damped)
            {
                Ft -= gammaT*vt;
            }
            const double Ft2 = dot3(Ft, Ft);
            if (Ft2 > FtMax2)
            {
                Ft *= FtMax/std::sqrt(Ft2);
            }
        }
    }
    else
    {
        s.setZero();
    }

    vec3 Mr = vec3::Zero();
    if (law.rolling != rollingModel::none)
    {
        const vec3 w = wI - wJ;
        const vec3 wr = w - dot3(w, n)*n;
        const double MrMax = c.rollingFriction*Rstar*FnAbs;

        if (law.rolling == rollingModel::epsd)
        {
            const double Mn = dot3(M, n);
            if (Mn != 0)
            {
                const vec3 p = M - Mn*n;
                const double p2 = dot3(p, p);
                M = p2 > 0 ? vec3(p*magnitudeFactor(Mn*Mn, p2)) : vec3(vec3::Zero());
            }
            M -= (kt*Rstar*Rstar*dt)*wr;
            const double Mm2 = dot3(M, M);
            if (Mm2 > MrMax*MrMax)
            {
                M *= MrMax/std::sqrt(Mm2);
            }
            Mr = M;
        }
        else
        {
            const double wm2 = dot3(wr, wr);
            if (wm2 > 0)
            {
                Mr = (-MrMax/std::sqrt(wm2))*wr;
            }
        }
    }

    force = Fn*n + Ft;
    const vec3 nxFt = n.cross(Ft);
    torqueI = Mr - leverI*nxFt;
    torqueJ = -Mr - leverJ*nxFt;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
