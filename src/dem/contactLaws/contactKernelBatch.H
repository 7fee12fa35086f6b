/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::granular

Description
    The contact kernel of contactKernel.H for a batch of contacts at once,
    one per lane of a SIMD pack (simdLanes.H: two lanes with SSE2, four
    with AVX): the same formulas, with the branches of the Coulomb and
    rolling limits and of the history's rotation turned into selections,
    so that the lanes never diverge.  A contact is latency-bound (square
    roots and divisions in a chain); D::size independent chains per
    instruction divide the time per contact.

    Each lane computes exactly the same sequence of IEEE operations,
    whatever the other lanes hold: a contact gets the same result in any
    lane, in a pack of any width, or alone (the other lanes copies), so the
    sweeps stay independent of how contacts are batched, of the thread
    count, of the build's pack width and of the list's build times.  The
    results equal contactKernel's bit for bit and pairForce's to rounding
    (testContactKernel).

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_contactKernelBatch_H
#define slurry_granular_contactKernelBatch_H

#include "contactKernel.H"

#include "simdLanes.H"

namespace Foam
{
namespace slurry
{
namespace granular
{

//- One sphere-sphere contact of a batched kernel call: the normal,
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

//- magnitudeFactor lane by lane (the lanes with p2 = 0 are not used)
//  (the division and the square root only when some lane needs them)
template<class D>
inline D magnitudeFactor(const D vn2, const D p2)
{
    const D one = D::all(1);
    const auto flat = le(vn2, D::all(1e-17)*p2);
    if (all(flat))
    {
        return one;
    }
    const D p2s = select(gt(p2, D::all(0)), p2, one);
    const D t = vn2/p2s;
    const auto small = lt(t, D::all(1e-4));
    D f =
        one
      + t*(D::all(0.5) + t*(D::all(-0.125) + t*(D::all(0.0625) + t*D::all(-0.0390625))));
    if (!all(small | flat))
    {
        f = select(small, f, sqrt(one + t));
    }
    return select(flat, one, f);
}


//- A history vector turned into the tangent plane of n, its magnitude
//  kept (as contactKernel: unchanged when already in the plane, zero when
//  along n)
template<class D>
inline vec<D> intoTangentPlane(const vec<D>& v, const vec<D>& n)
{
    const D zero = D::all(0);
    const vec<D> zero3{zero, zero, zero};
    const D vn = dot(v, n);
    const vec<D> p = v - vn*n;
    const D p2 = norm2(p);
    const vec<D> rotated = p*magnitudeFactor(vn*vn, p2);
    return select(ne(vn, zero), select(gt(p2, zero), rotated, zero3), v);
}

} // End namespace lanes


//- contactKernel for the D::size contacts *lane[0..D::size) (some may be
//  copies of others); also gives their overlaps.  Outputs are per lane.
template<class D>
SLURRY_DEM_INLINE void contactKernelBatch
(
    const contactLaw& law,
    const kernelLane* const lane[],
    const double dt,
    vec3 force[],
    vec3 torqueI[],
    vec3 torqueJ[],
    double overlapOut[]
)
{
    using namespace lanes;
    typedef vec<D> V;
    const D zero = D::all(0);
    const D one = D::all(1);
    const V zero3{zero, zero, zero};

    // The packs of a member of the lanes, of their constants, of their
    // vectors; and a vector pack back into the lanes' vectors
    const auto field = [&](const auto m)
    {
        return gather<D>([&](const int l) { return lane[l]->*m; });
    };
    const auto constant = [&](const auto m)
    {
        return gather<D>([&](const int l) { return lane[l]->c->*m; });
    };
    const auto field3 = [&](const auto m)
    {
        return gather3<D>([&](const int l) { return lane[l]->*m; });
    };
    const auto store3 = [&](const V& v, const auto m)
    {
        scatter3<D>(v, [&](const int l) { return lane[l]->*m; });
    };

    // Contact geometry
    const D Ri = field(&kernelLane::Ri);
    const D Rj = field(&kernelLane::Rj);
    const D dist = sqrt(field(&kernelLane::r2));
    const D inv = one/select(gt(dist, zero), dist, one);
    const V dd = field3(&kernelLane::d);
    const V n = select(gt(dist, zero), dd*inv, V{zero, zero, one});
    const D overlap = (Ri + Rj) - dist;
    overlap.store(overlapOut);
    const D half = D::all(0.5)*overlap;
    const D leverI = Ri - half;
    const D leverJ = Rj - half;
    const D Rstar = (Ri*Rj)/(Ri + Rj);
    const D mI = field(&kernelLane::mI);
    const D mJ = field(&kernelLane::mJ);
    const D mstar = (mI*mJ)/(mI + mJ);
    const D kn = constant(&pairConstants::kn);
    const D ktc = constant(&pairConstants::kt);

    const V wI = field3(&kernelLane::wI);
    const V wJ = field3(&kernelLane::wJ);
    const V vRel =
        (field3(&kernelLane::vI) - leverI*cross(wI, n))
      - (field3(&kernelLane::vJ) + leverJ*cross(wJ, n));
    const D vn = dot(vRel, n);
    const V vt = vRel - vn*n;

    const D ac = sqrt(Rstar*overlap);
    D Fn = kn*ac*overlap;

    const bool damped = (law.damping == dampingModel::viscoelastic);
    D gammaT = zero;
    if (damped)
    {
        const D sam = sqrt(ac*mstar);
        Fn = Fn - (constant(&pairConstants::dampN)*sam)*vn;
        gammaT = constant(&pairConstants::dampT)*sam;
    }
    if (!law.allowAttraction)
    {
        Fn = select(lt(Fn, zero), zero, Fn);
    }
    const D FnAbs = abs(Fn);
    const D kt = ktc*ac;
    const D dtD = D::all(dt);

    V Ft = zero3;
    if (law.tangential == tangentialModel::mindlin)
    {
        V s = lanes::intoTangentPlane(field3(&kernelLane::s), n);
        s = s + vt*dtD;

        const D FtMax = constant(&pairConstants::friction)*FnAbs;
        const D FtMax2 = FtMax*FtMax;
        const V Fs = -(kt*s);
        const D Fs2 = norm2(Fs);
        const auto sliding = gt(Fs2, FtMax2);

        // Sticking: the damped spring, capped at the limit
        V FtStick = Fs;
        if (damped)
        {
            FtStick = FtStick - gammaT*vt;
        }
        const D Ft2 = norm2(FtStick);
        const auto capped = gt(Ft2, FtMax2);
        if (any(capped))
        {
            const D cap = FtMax/sqrt(select(capped, Ft2, one));
            FtStick = select(capped, FtStick*cap, FtStick);
        }
        Ft = FtStick;

        // Gross sliding: the stored overlap truncated to the limit
        if (any(sliding))
        {
            const D ratio = FtMax/sqrt(select(sliding, Fs2, one));
            Ft = select(sliding, Fs*ratio, FtStick);
            s = select(sliding, s*ratio, s);
        }
        store3(s, &kernelLane::s);
    }
    else
    {
        for (int l = 0; l < D::size; ++l)
        {
            lane[l]->s->setZero();
        }
    }

    V Mr = zero3;
    if (law.rolling != rollingModel::none)
    {
        const V w = wI - wJ;
        const V wr = w - dot(w, n)*n;
        const D MrMax = constant(&pairConstants::rollingFriction)*Rstar*FnAbs;

        if (law.rolling == rollingModel::epsd)
        {
            V M = lanes::intoTangentPlane(field3(&kernelLane::M), n);
            M = M - (kt*Rstar*Rstar*dtD)*wr;
            const D Mm2 = norm2(M);
            const auto full = gt(Mm2, MrMax*MrMax);
            if (any(full))
            {
                const D cap = MrMax/sqrt(select(full, Mm2, one));
                M = select(full, M*cap, M);
            }
            Mr = M;
            store3(M, &kernelLane::M);
        }
        else
        {
            const D wm2 = norm2(wr);
            const auto turning = gt(wm2, zero);
            const D scale = -MrMax/sqrt(select(turning, wm2, one));
            Mr = select(turning, scale*wr, zero3);
        }
    }

    const V f = Fn*n + Ft;
    const V nxFt = cross(n, Ft);
    scatter3<D>(f, [&](const int l) { return &force[l]; });
    scatter3<D>(Mr - leverI*nxFt, [&](const int l) { return &torqueI[l]; });
    scatter3<D>(-Mr - leverJ*nxFt, [&](const int l) { return &torqueJ[l]; });
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
