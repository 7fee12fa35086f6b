/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::dem

Description
    The contact kernel of contactKernel.H for two contacts at once, one per
    lane of a two-double SIMD register (SSE2, in every x86-64): the same
    formulas, with the branches of the Coulomb and rolling limits and of
    the history's rotation turned into selections, so that the two lanes
    never diverge.  A contact run is latency-bound (square roots and
    divisions in a chain); two independent chains per instruction halve
    the time per contact.

    Each lane computes exactly the same sequence of IEEE operations,
    whatever the other lane holds: a contact gets the same result in
    either lane or alone (the other lane a copy), so the sweeps stay
    independent of how contacts are batched, of the thread count and of
    the list's build times.  The results equal pairForce's to rounding
    (testContactKernel).

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_dem_contactKernel2_H
#define slurry_dem_contactKernel2_H

#include "contactKernel.H"

#include <emmintrin.h>

namespace Foam
{
namespace slurry
{
namespace dem
{

//- One sphere-sphere contact of a two-contact kernel call: the normal,
//  the overlap and the levers follow from the separation, as in the pair
//  sweep: n = d/|d|, overlap R_i + R_j - |d|, levers R - overlap/2
//  (pointers into the sweep's arrays: no copies of the bodies' state)
struct kernelLane
{
    const vec3* d;              //!< x_i - x_j (nearest image)
    double r2;                  //!< |d|^2, below (R_i + R_j)^2
    double Ri;
    double Rj;
    double mI;                  //!< masses (R* and m* follow)
    double mJ;
    const vec3* vI;
    const vec3* wI;
    const vec3* vJ;
    const vec3* wJ;
    const pairConstants* c;
    vec3* s;                    //!< tangential overlap (updated)
    vec3* M;                    //!< EPSD rolling torque (updated)
};


namespace lanes
{

//- Two doubles in an SSE2 register
struct d2
{
    __m128d v;

    d2() = default;
    explicit d2(const __m128d x) : v(x) {}
    d2(const double a, const double b) : v(_mm_set_pd(b, a)) {}
    static d2 all(const double a) { return d2(_mm_set1_pd(a)); }
    double lane0() const { return _mm_cvtsd_f64(v); }
    double lane1() const { return _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)); }
};

inline d2 operator+(d2 a, d2 b) { return d2(_mm_add_pd(a.v, b.v)); }
inline d2 operator-(d2 a, d2 b) { return d2(_mm_sub_pd(a.v, b.v)); }
inline d2 operator*(d2 a, d2 b) { return d2(_mm_mul_pd(a.v, b.v)); }
inline d2 operator/(d2 a, d2 b) { return d2(_mm_div_pd(a.v, b.v)); }
inline d2 operator-(d2 a) { return d2(_mm_xor_pd(a.v, _mm_set1_pd(-0.0))); }
inline d2 sqrt(d2 a) { return d2(_mm_sqrt_pd(a.v)); }
inline d2 abs(d2 a) { return d2(_mm_andnot_pd(_mm_set1_pd(-0.0), a.v)); }

//- Lane masks (all bits set where true)
inline d2 gt(d2 a, d2 b) { return d2(_mm_cmpgt_pd(a.v, b.v)); }
inline d2 lt(d2 a, d2 b) { return d2(_mm_cmplt_pd(a.v, b.v)); }
inline d2 le(d2 a, d2 b) { return d2(_mm_cmple_pd(a.v, b.v)); }
inline d2 ne(d2 a, d2 b) { return d2(_mm_cmpneq_pd(a.v, b.v)); }
inline d2 operator|(d2 a, d2 b) { return d2(_mm_or_pd(a.v, b.v)); }

//- Whether a mask is set in some lane, in every lane
inline bool any(d2 m) { return _mm_movemask_pd(m.v) != 0; }
inline bool all(d2 m) { return _mm_movemask_pd(m.v) == 3; }

//- m ? a : b, lane by lane
inline d2 select(d2 m, d2 a, d2 b)
{
    return d2(_mm_or_pd(_mm_and_pd(m.v, a.v), _mm_andnot_pd(m.v, b.v)));
}

//- Two 3-vectors, component-wise in lanes
struct v2
{
    d2 x, y, z;
};

inline v2 pack(const vec3& a, const vec3& b)
{
    return {d2(a[0], b[0]), d2(a[1], b[1]), d2(a[2], b[2])};
}

inline void unpack(const v2& v, vec3& a, vec3& b)
{
    const __m128d xy0 = _mm_unpacklo_pd(v.x.v, v.y.v);
    const __m128d xy1 = _mm_unpackhi_pd(v.x.v, v.y.v);
    _mm_storeu_pd(a.data(), xy0);
    a[2] = v.z.lane0();
    _mm_storeu_pd(b.data(), xy1);
    b[2] = v.z.lane1();
}

inline v2 operator+(const v2& a, const v2& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline v2 operator-(const v2& a, const v2& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline v2 operator-(const v2& a) { return {-a.x, -a.y, -a.z}; }
inline v2 operator*(const d2 s, const v2& a) { return {s*a.x, s*a.y, s*a.z}; }
inline v2 operator*(const v2& a, const d2 s) { return {a.x*s, a.y*s, a.z*s}; }
inline d2 dot(const v2& a, const v2& b) { return a.x*b.x + a.y*b.y + a.z*b.z; }
inline d2 norm2(const v2& a) { return a.x*a.x + a.y*a.y + a.z*a.z; }
inline v2 cross(const v2& a, const v2& b)
{
    return {a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - a.y*b.x};
}
inline v2 select(const d2 m, const v2& a, const v2& b)
{
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

//- magnitudeFactor of both lanes (the lanes with p2 = 0 are not used)
//  (the division and the square root only when some lane needs them)
inline d2 magnitudeFactor2(const d2 vn2, const d2 p2)
{
    const d2 one = d2::all(1);
    const d2 flat = le(vn2, d2::all(1e-17)*p2);
    if (all(flat))
    {
        return one;
    }
    const d2 p2s = select(gt(p2, d2::all(0)), p2, one);
    const d2 t = vn2/p2s;
    const d2 small = lt(t, d2::all(1e-4));
    d2 f =
        one
      + t*(d2::all(0.5) + t*(d2::all(-0.125) + t*(d2::all(0.0625) + t*d2::all(-0.0390625))));
    if (!all(small | flat))
    {
        f = select(small, f, sqrt(one + t));
    }
    return select(flat, one, f);
}

} // End namespace lanes


//- contactKernel for the two contacts a and b (b may be a copy of a);
//  also gives their overlaps
SLURRY_DEM_INLINE void contactKernel2
(
    const contactLaw& law,
    const kernelLane& a,
    const kernelLane& b,
    const double dt,
    vec3 force[2],
    vec3 torqueI[2],
    vec3 torqueJ[2],
    double overlapOut[2]
)
{
    using namespace lanes;
    const d2 zero = d2::all(0);
    const d2 one = d2::all(1);
    const v2 zero3{zero, zero, zero};

    // Contact geometry
    const d2 Ri(a.Ri, b.Ri);
    const d2 Rj(a.Rj, b.Rj);
    const d2 dist = sqrt(d2(a.r2, b.r2));
    const d2 inv = one/select(gt(dist, zero), dist, one);
    const v2 dd = pack(*a.d, *b.d);
    const v2 n = select
    (
        gt(dist, zero), dd*inv, v2{zero, zero, one}
    );
    const d2 overlap = (Ri + Rj) - dist;
    overlapOut[0] = overlap.lane0();
    overlapOut[1] = overlap.lane1();
    const d2 half = d2::all(0.5)*overlap;
    const d2 leverI = Ri - half;
    const d2 leverJ = Rj - half;
    const d2 Rstar = (Ri*Rj)/(Ri + Rj);
    const d2 mI(a.mI, b.mI);
    const d2 mJ(a.mJ, b.mJ);
    const d2 mstar = (mI*mJ)/(mI + mJ);
    const d2 kn(a.c->kn, b.c->kn);
    const d2 ktc(a.c->kt, b.c->kt);

    const v2 wI = pack(*a.wI, *b.wI);
    const v2 wJ = pack(*a.wJ, *b.wJ);
    const v2 vRel =
        (pack(*a.vI, *b.vI) - leverI*cross(wI, n))
      - (pack(*a.vJ, *b.vJ) + leverJ*cross(wJ, n));
    const d2 vn = dot(vRel, n);
    const v2 vt = vRel - vn*n;

    const d2 ac = sqrt(Rstar*overlap);
    d2 Fn = kn*ac*overlap;

    const bool damped = (law.damping == dampingModel::viscoelastic);
    d2 gammaT = zero;
    if (damped)
    {
        const d2 sam = sqrt(ac*mstar);
        Fn = Fn - (d2(a.c->dampN, b.c->dampN)*sam)*vn;
        gammaT = d2(a.c->dampT, b.c->dampT)*sam;
    }
    if (!law.allowAttraction)
    {
        Fn = select(lt(Fn, zero), zero, Fn);
    }
    const d2 FnAbs = abs(Fn);
    const d2 kt = ktc*ac;
    const d2 dt2 = d2::all(dt);

    v2 Ft = zero3;
    if (law.tangential == tangentialModel::mindlin)
    {
        v2 s = pack(*a.s, *b.s);
        const d2 sn = dot(s, n);
        const v2 p = s - sn*n;
        const d2 p2 = norm2(p);
        const v2 rotated = p*magnitudeFactor2(sn*sn, p2);
        // sn = 0: s as it is; p2 = 0: s along n, nothing kept
        s = select(ne(sn, zero), select(gt(p2, zero), rotated, zero3), s);
        s = s + vt*dt2;

        const d2 FtMax = d2(a.c->friction, b.c->friction)*FnAbs;
        const d2 FtMax2 = FtMax*FtMax;
        const v2 Fs = -(kt*s);
        const d2 Fs2 = norm2(Fs);
        const d2 sliding = gt(Fs2, FtMax2);

        // Sticking: the damped spring, capped at the limit
        v2 FtStick = Fs;
        if (damped)
        {
            FtStick = FtStick - gammaT*vt;
        }
        const d2 Ft2 = norm2(FtStick);
        const d2 capped = gt(Ft2, FtMax2);
        if (any(capped))
        {
            const d2 cap = FtMax/sqrt(select(capped, Ft2, one));
            FtStick = select(capped, FtStick*cap, FtStick);
        }
        Ft = FtStick;

        // Gross sliding: the stored overlap truncated to the limit
        if (any(sliding))
        {
            const d2 ratio = FtMax/sqrt(select(sliding, Fs2, one));
            Ft = select(sliding, Fs*ratio, FtStick);
            s = select(sliding, s*ratio, s);
        }
        unpack(s, *a.s, *b.s);
    }
    else
    {
        a.s->setZero();
        b.s->setZero();
    }

    v2 Mr = zero3;
    if (law.rolling != rollingModel::none)
    {
        const v2 w = wI - wJ;
        const v2 wr = w - dot(w, n)*n;
        const d2 MrMax =
            d2(a.c->rollingFriction, b.c->rollingFriction)*Rstar*FnAbs;

        if (law.rolling == rollingModel::epsd)
        {
            v2 M = pack(*a.M, *b.M);
            const d2 Mn = dot(M, n);
            const v2 p = M - Mn*n;
            const d2 p2 = norm2(p);
            const v2 rotated = p*magnitudeFactor2(Mn*Mn, p2);
            M = select(ne(Mn, zero), select(gt(p2, zero), rotated, zero3), M);
            M = M - (kt*Rstar*Rstar*dt2)*wr;
            const d2 Mm2 = norm2(M);
            const d2 full = gt(Mm2, MrMax*MrMax);
            if (any(full))
            {
                const d2 cap = MrMax/sqrt(select(full, Mm2, one));
                M = select(full, M*cap, M);
            }
            Mr = M;
            unpack(M, *a.M, *b.M);
        }
        else
        {
            const d2 wm2 = norm2(wr);
            const d2 turning = gt(wm2, zero);
            const d2 scale = -MrMax/sqrt(select(turning, wm2, one));
            Mr = select(turning, scale*wr, zero3);
        }
    }

    const v2 f = Fn*n + Ft;
    const v2 nxFt = cross(n, Ft);
    unpack(f, force[0], force[1]);
    unpack(Mr - leverI*nxFt, torqueI[0], torqueI[1]);
    unpack(-Mr - leverJ*nxFt, torqueJ[0], torqueJ[1]);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dem
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
