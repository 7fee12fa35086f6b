/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The hot loops of the DEM model, plain loops over raw arrays with the
    inline contact kernels:
      - the pair sweep: the pairs surely apart filtered out without a
        branch, then one evaluation per pair that may touch, a SIMD pack's
        width of touching pairs at a time (contactKernelBatch.H);
      - the particle sweep: wall contacts (contactKernel.H) and the second
        half kick.

    On one thread the pair sweep adds each pair's force to both partners
    at once (rows in ascending i, each row in ascending j); on several it
    stores the force per pair and every particle gathers its own sum in
    the same order (first the pairs in which it is the second partner,
    ascending, then its own row).  Every particle thus adds the same
    numbers in the same order either way: the results do not depend on
    the thread count, bit for bit.  Pairs that are apart add exact zeros,
    so they do not depend on the list's build times either.

\*---------------------------------------------------------------------------*/

#include "dem.H"
#include "contactKernelBatch.H"
#include "threadBlocks.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::slurry::vec3;
namespace granular = Foam::slurry::granular;

//- The arrays of the pair sweep
struct pairArrays
{
    const std::uint32_t* I;
    const std::uint32_t* J;
    vec3* S;
    vec3* M;
    const granular::pairStatic* ps;
    std::uint8_t* touch;
    const vec3* x;
    const vec3* v;
    const vec3* w;
    const double* R;
    const double* m;
    granular::bodyLoad* sum;
    granular::contactLaw law;
    const granular::pairConstants* consts;
    const granular::periodicImage* image;
    bool periodic;

    //- Forces added to both partners at once (else stored per pair)
    bool scatter;
    vec3* PF;
    vec3* PTI;
    vec3* PTJ;
};


//- Of the pairs [c0, c1) those that touch (the others forgotten): their
//  indices, separations and squared distances; their number returned
inline std::size_t touchingPairs
(
    const pairArrays& a,
    const std::size_t c0,
    const std::size_t c1,
    const double reach,
    std::size_t* touching,
    vec3* sep,
    double* sep2
)
{
    // The pairs that may touch, picked without a branch per pair: about
    // half the listed pairs are surely apart, in an order no branch
    // predictor learns (in the cell or Hilbert order of a bed a
    // mispredicted skip cost about 10 % of the sweep)
    constexpr std::size_t chunk = 128;
    std::size_t near[chunk];
    std::size_t nNear = 0;
    for (std::size_t k = c0; k < c1; ++k)
    {
        near[nNear] = k;
        nNear += !(a.ps[k].gap > reach);
    }

    std::size_t nt2 = 0;
    for (std::size_t q = 0; q < nNear; ++q)
    {
        const std::size_t k = near[q];
        const std::uint32_t i = a.I[k];
        const std::uint32_t j = a.J[k];
        vec3 d = a.x[i] - a.x[j];
        if (a.periodic)
        {
            a.image->fold(d);
        }
        const double r2 = d.squaredNorm();
        const double Rsum = a.R[i] + a.R[j];

        if (!(r2 < Rsum*Rsum))
        {
            // Apart: no force, and the history is forgotten
            if (a.touch[k])
            {
                a.touch[k] = 0;
                a.S[k].setZero();
                a.M[k].setZero();
                if (!a.scatter)
                {
                    a.PF[k].setZero();
                    a.PTI[k].setZero();
                    a.PTJ[k].setZero();
                }
            }
            continue;
        }
        a.touch[k] = 1;
        touching[nt2] = k;
        sep[nt2] = d;
        sep2[nt2] = r2;
        ++nt2;
    }
    return nt2;
}


//- The touching pairs through the kernel a pack's width at a time (the
//  spare lanes of the last batch copies of its last contact), their
//  results added or stored in pair order
inline void evaluatePairs
(
    const pairArrays& a,
    const std::size_t nt2,
    const std::size_t* touching,
    const vec3* sep,
    const double* sep2,
    const double dt,
    double& maxOverlap
)
{
    typedef granular::lanes::widest pack;
    constexpr int width = pack::size;

    for (std::size_t q = 0; q < nt2; q += width)
    {
        const int count = int(std::min<std::size_t>(width, nt2 - q));
        granular::kernelLane lane[width];
        const granular::kernelLane* batch[width];
        for (int l = 0; l < count; ++l)
        {
            const std::size_t k = touching[q + l];
            const std::uint32_t i = a.I[k];
            const std::uint32_t j = a.J[k];
            granular::kernelLane& L = lane[l];
            L.d = &sep[q + l];
            L.r2 = sep2[q + l];
            L.Ri = a.R[i];
            L.Rj = a.R[j];
            L.mI = a.m[i];
            L.mJ = a.m[j];
            L.vI = &a.v[i];
            L.wI = &a.w[i];
            L.vJ = &a.v[j];
            L.wJ = &a.w[j];
            L.c = &a.consts[a.ps[k].coeffs];
            L.s = &a.S[k];
            L.M = &a.M[k];
        }
        for (int l = 0; l < width; ++l)
        {
            batch[l] = &lane[std::min(l, count - 1)];
        }

        vec3 f[width], tI[width], tJ[width];
        double ov[width];
        granular::contactKernelBatch<pack>(a.law, batch, dt, f, tI, tJ, ov);

        for (int l = 0; l < count; ++l)
        {
            const std::size_t k = touching[q + l];
            maxOverlap = std::max(maxOverlap, ov[l]);
            if (a.scatter)
            {
                granular::bodyLoad& si = a.sum[a.I[k]];
                granular::bodyLoad& sj = a.sum[a.J[k]];
                si.F += f[l];
                si.T += tI[l];
                sj.F -= f[l];
                sj.T += tJ[l];
            }
            else
            {
                a.PF[k] = f[l];
                a.PTI[k] = tI[l];
                a.PTJ[k] = tJ[l];
            }
        }
    }
}

} // End anonymous namespace


//- The arrays of the particle sweep
struct Foam::slurry::particleModels::dem::particleArrays
{
    const vec3* x;
    vec3* v;
    vec3* w;
    const double* R;
    const std::int64_t* mat;
    const double* m;
    const vec3* PF;
    const vec3* PTI;
    const vec3* PTJ;
    granular::contactLaw law;
    const granular::pairConstants* consts;
    label nMat;
    std::size_t nImages;
};


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

int Foam::slurry::particleModels::dem::nThreads() const
{
    return threadBlocks::threadsFor(set_.size(), neighbourThreshold);
}


void Foam::slurry::particleModels::dem::pairSweep(const scalar dt)
{
    const std::size_t np = pairs_.size();
    pairArrays a;
    a.I = pairs_.first();
    a.J = pairs_.second();
    a.S = pairs_.tangentialOverlap();
    a.M = pairs_.rollingTorque();
    a.ps = pairStatic_.data();
    a.touch = pairTouch_.data();
    a.x = set_.position();
    a.v = set_.velocity();
    a.w = set_.get<vec3>("angularVelocity").begin();
    a.R = set_.get<double>("radius").begin();
    a.m = mass_.data();
    a.sum = sums_.data();
    if (images_)
    {
        // The particles followed by their images across the seams
        images_->place(a.x);
        images_->turnedCopy(a.v, imageV_);
        images_->turnedCopy(a.w, imageW_);
        a.x = images_->x();
        a.v = imageV_.data();
        a.w = imageW_.data();
        a.R = imageR_.data();
    }
    a.law = table_.law();
    a.consts = constants_.data();
    a.image = &image_;
    a.periodic = periodic_;

    const int nt = nThreads();
    const threadBlocks blocks(np, nt);
    // (images: their reactions are turned back when gathered)
    a.scatter = (nt == 1) && !images_;
    if (!a.scatter)
    {
        pairForce_.resize(np, vec3::Zero());
        pairTorqueI_.resize(np, vec3::Zero());
        pairTorqueJ_.resize(np, vec3::Zero());
    }
    a.PF = pairForce_.data();
    a.PTI = pairTorqueI_.data();
    a.PTJ = pairTorqueJ_.data();

    // Pairs whose gap at the build exceeds twice the largest displacement
    // since are still apart: skipped (no force, no history) without
    // looking at their positions
    const double reach = 2*maxDisplacement_*(1 + 1e-12) + 1e-12*Rmax_;

    std::size_t nTouch = 0;
    double maxOverlap = 0;

    #pragma omp parallel num_threads(nt) reduction(+:nTouch) reduction(max:maxOverlap)
    {
        const int t = threadBlocks::thread();
        const std::size_t lo = blocks.begin(t);
        const std::size_t hi = blocks.end(t);

        // In chunks: first the pairs that touch, then those through the
        // kernel
        constexpr std::size_t chunk = 128;
        std::size_t touching[chunk];
        vec3 sep[chunk];
        double sep2[chunk];

        for (std::size_t c0 = lo; c0 < hi; c0 += chunk)
        {
            const std::size_t c1 = std::min(hi, c0 + chunk);
            const std::size_t nt2 =
                touchingPairs(a, c0, c1, reach, touching, sep, sep2);
            nTouch += nt2;
            evaluatePairs(a, nt2, touching, sep, sep2, dt, maxOverlap);
        }
    }

    nPairContacts_ = nTouch;
    maxPairOverlap_ = maxOverlap;
}


void Foam::slurry::particleModels::dem::gatherPairs
(
    const particleArrays& a,
    const std::size_t p,
    vec3& Fp,
    vec3& Tp
) const
{
    // Pairs in ascending partner order: p second, then p first
    for (std::size_t q = pairs_.secondBegin(p); q < pairs_.secondEnd(p); ++q)
    {
        const std::size_t k = pairs_.secondPair(q);
        Fp -= a.PF[k];
        Tp += a.PTJ[k];
    }
    for (std::size_t k = pairs_.rowBegin(p); k < pairs_.rowEnd(p); ++k)
    {
        Fp += a.PF[k];
        Tp += a.PTI[k];
    }
    if (!a.nImages)
    {
        return;
    }

    // Then the reactions on p's images, turned back to p
    const std::size_t n = set_.size();
    for (std::size_t g = images_->begin(p); g < images_->end(p); ++g)
    {
        const std::size_t gi = n + g;
        if (pairs_.secondBegin(gi) == pairs_.secondEnd(gi))
        {
            continue;
        }
        const Eigen::Matrix3d& back = images_->turn(-images_->turnOf(g));
        vec3 Fg = vec3::Zero(), Tg = vec3::Zero();
        for
        (
            std::size_t q = pairs_.secondBegin(gi);
            q < pairs_.secondEnd(gi);
            ++q
        )
        {
            const std::size_t k = pairs_.secondPair(q);
            Fg -= a.PF[k];
            Tg += a.PTJ[k];
        }
        Fp += back*Fg;
        Tp += back*Tg;
    }
}


void Foam::slurry::particleModels::dem::findWallContacts
(
    const vec3& xp,
    const double Rp,
    const std::size_t p,
    std::vector<granular::wallContactRecord>& buf,
    std::vector<std::int32_t>& tris,
    std::vector<surfaceContact>& found
) const
{
    std::size_t c = candStart_[p];
    const std::size_t ce = candStart_[p + 1];
    while (c < ce)
    {
        const std::int32_t wi = cands_[c].wall;
        const granular::demWall& W = *walls_[wi];
        const vec3 x0 = toReference(wi, xp);
        found.clear();
        if (!W.isSurface())
        {
            surfaceContact mc[3];
            const int nc = W.contacts(x0, Rp, mc);
            for (int q = 0; q < nc; ++q)
            {
                found.push_back(mc[q]);
            }
            ++c;
        }
        else
        {
            tris.clear();
            while (c < ce && cands_[c].wall == wi)
            {
                tris.push_back(cands_[c++].triangle);
            }
            W.mesh().sphereContacts(x0, Rp, tris.data(), tris.size(), found);
        }

        const bool moving = W.moving();
        const wallMotion::pose& pose = pose_[wi];
        for (const surfaceContact& mc : found)
        {
            granular::wallContactRecord r;
            r.particle = std::uint32_t(p);
            r.wall = wi;
            r.feature = mc.feature;
            r.overlap = Rp - mc.distance;
            if (moving)
            {
                r.normal = pose.rotation*mc.normal;
                r.point = pose.position(mc.point, W.motion().origin());
            }
            else
            {
                r.normal = mc.normal;
                r.point = mc.point;
            }
            buf.push_back(r);
        }
    }
}


void Foam::slurry::particleModels::dem::wallForces
(
    const particleArrays& a,
    const std::size_t p,
    std::vector<granular::wallContactRecord>& buf,
    const std::size_t r0,
    const scalar dt,
    vec3& Fp,
    vec3& Tp
) const
{
    const double Rp = a.R[p];
    for (std::size_t k = r0; k < buf.size(); ++k)
    {
        granular::wallContactRecord& r = buf[k];
        const granular::demWall& W = *walls_[r.wall];
        const wallMotion::pose& pose = pose_[r.wall];
        const bool moving = W.moving();
        const vec3 vWall =
            moving ? pose.velocityAt(r.point) : vec3(vec3::Zero());
        const vec3 wWall =
            moving ? pose.omega : vec3(vec3::Zero());

        vec3 f, tI, tJ;
        granular::contactKernel
        (
            a.law, a.consts[a.mat[p]*a.nMat + W.material()], Rp, a.m[p],
            r.normal, r.overlap,
            Rp - r.overlap, a.v[p], a.w[p],
            0, vWall, wWall,
            dt, r.tangentialOverlap, r.rollingTorque,
            f, tI, tJ
        );

        Fp += f;
        Tp += tI;

        const vec3 centre =
            moving
          ? pose.position(W.torqueCentre0(), W.motion().origin())
          : W.torqueCentre0();
        r.force = -f;
        r.torque = (r.point - centre).cross(r.force) + tJ;
    }
}


void Foam::slurry::particleModels::dem::particleSweep
(
    const scalar dt,
    const bool kick
)
{
    const std::size_t n = set_.size();
    particleArrays a;
    a.x = set_.position();
    a.v = set_.velocity();
    a.w = set_.get<vec3>("angularVelocity").begin();
    a.R = set_.get<double>("radius").begin();
    a.mat = set_.get<std::int64_t>("material").begin();
    a.m = mass_.data();
    a.PF = pairForce_.data();
    a.PTI = pairTorqueI_.data();
    a.PTJ = pairTorqueJ_.data();
    a.law = table_.law();
    a.consts = constants_.data();
    a.nMat = table_.size();
    a.nImages = images_ ? images_->nImages() : 0;

    vec3* F = set_.get<vec3>("force").begin();
    vec3* T = set_.get<vec3>("torque").begin();
    vec3* v = a.v;
    vec3* w = a.w;
    const double* im = invMass_.data();
    const double* iI = invInertia_.data();
    const double hh = 0.5*dt;
    const bool withWalls = !walls_.empty();
    const bool inheriting = wallContacts_.indexed();
    const int nt = nThreads();
    const threadBlocks blocks(n, nt);
    const bool gather = (nt > 1) || bool(images_);

    wallBuffers_.resize(nt);

    #pragma omp parallel num_threads(nt)
    {
        const int t = threadBlocks::thread();
        const std::size_t lo = blocks.begin(t);
        const std::size_t hi = blocks.end(t);

        std::vector<granular::wallContactRecord>& buf = wallBuffers_[t];
        buf.clear();
        std::vector<std::int32_t> tris;
        std::vector<surfaceContact> found;

        for (std::size_t p = lo; p < hi; ++p)
        {
            vec3 Fp = sums_[p].F;
            vec3 Tp = sums_[p].T;

            if (gather)
            {
                gatherPairs(a, p, Fp, Tp);
            }

            // Walls near p
            if (withWalls && candStart_[p] < candStart_[p + 1])
            {
                const std::size_t r0 = buf.size();
                findWallContacts(a.x[p], a.R[p], p, buf, tris, found);
                const std::size_t nr = buf.size() - r0;
                if (nr && inheriting)
                {
                    wallContacts_.inherit(p, buf.data() + r0, nr);
                }
                wallForces(a, p, buf, r0, dt, Fp, Tp);
            }

            F[p] = Fp;
            T[p] = Tp;
            if (kick)
            {
                v[p] += (hh*im[p])*Fp;
                w[p] += (hh*iI[p])*Tp;
            }
        }
    }
}


// ************************************************************************* //
