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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

int Foam::slurry::particleModels::dem::nThreads() const
{
    return threadBlocks::threadsFor(set_.size(), neighbourThreshold);
}


void Foam::slurry::particleModels::dem::pairSweep(const scalar dt)
{
    const std::size_t np = pairs_.size();
    const std::uint32_t* I = pairs_.first();
    const std::uint32_t* J = pairs_.second();
    vec3* S = pairs_.tangentialOverlap();
    vec3* M = pairs_.rollingTorque();
    const pairStatic* ps = pairStatic_.data();
    std::uint8_t* touch = pairTouch_.data();

    const vec3* x = set_.position();
    const vec3* v = set_.velocity();
    const vec3* w = set_.get<vec3>("angularVelocity").begin();
    const double* R = set_.get<double>("radius").begin();
    const double* m = mass_.data();
    bodyLoad* sum = sums_.data();
    if (images_)
    {
        // The particles followed by their images across the seams
        images_->place(x);
        images_->turnedCopy(v, imageV_);
        images_->turnedCopy(w, imageW_);
        x = images_->x();
        v = imageV_.data();
        w = imageW_.data();
        R = imageR_.data();
    }

    const demLib::contactLaw law = table_.law();
    const demLib::pairConstants* consts = constants_.data();
    const periodicImage& image = image_;
    const bool periodic = periodic_;
    const int nt = nThreads();
    const threadBlocks blocks(np, nt);
    // (images: their reactions are turned back when gathered)
    const bool scatter = (nt == 1) && !images_;
    typedef demLib::lanes::widest pack;
    constexpr int width = pack::size;

    if (!scatter)
    {
        pairForce_.resize(np, vec3::Zero());
        pairTorqueI_.resize(np, vec3::Zero());
        pairTorqueJ_.resize(np, vec3::Zero());
    }
    vec3* PF = pairForce_.data();
    vec3* PTI = pairTorqueI_.data();
    vec3* PTJ = pairTorqueJ_.data();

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

        // In chunks: first the pairs that touch (the others forgotten),
        // then those through the kernel a pack's width at a time (the
        // spare lanes of the last batch copies of its last contact), their
        // results added or stored in pair order
        constexpr std::size_t chunk = 128;
        std::size_t touching[chunk];
        vec3 sep[chunk];
        double sep2[chunk];

        for (std::size_t c0 = lo; c0 < hi; c0 += chunk)
        {
            const std::size_t c1 = std::min(hi, c0 + chunk);
            // The pairs that may touch, picked without a branch per pair:
            // about half the listed pairs are surely apart, in an order no
            // branch predictor learns (in the cell or Hilbert order of a
            // bed a mispredicted skip cost about 10 % of the sweep)
            std::size_t near[chunk];
            std::size_t nNear = 0;
            for (std::size_t k = c0; k < c1; ++k)
            {
                near[nNear] = k;
                nNear += !(ps[k].gap > reach);
            }

            std::size_t nt2 = 0;
            for (std::size_t q = 0; q < nNear; ++q)
            {
                const std::size_t k = near[q];
                const std::uint32_t i = I[k];
                const std::uint32_t j = J[k];
                vec3 d = x[i] - x[j];
                if (periodic)
                {
                    image.fold(d);
                }
                const double r2 = d.squaredNorm();
                const double Rsum = R[i] + R[j];

                if (!(r2 < Rsum*Rsum))
                {
                    // Apart: no force, and the history is forgotten
                    if (touch[k])
                    {
                        touch[k] = 0;
                        S[k].setZero();
                        M[k].setZero();
                        if (!scatter)
                        {
                            PF[k].setZero();
                            PTI[k].setZero();
                            PTJ[k].setZero();
                        }
                    }
                    continue;
                }
                touch[k] = 1;
                touching[nt2] = k;
                sep[nt2] = d;
                sep2[nt2] = r2;
                ++nt2;
            }
            nTouch += nt2;

            for (std::size_t q = 0; q < nt2; q += width)
            {
                const int count = int(std::min<std::size_t>(width, nt2 - q));
                demLib::kernelLane lane[width];
                const demLib::kernelLane* batch[width];
                for (int l = 0; l < count; ++l)
                {
                    const std::size_t k = touching[q + l];
                    const std::uint32_t i = I[k];
                    const std::uint32_t j = J[k];
                    demLib::kernelLane& L = lane[l];
                    L.d = &sep[q + l];
                    L.r2 = sep2[q + l];
                    L.Ri = R[i];
                    L.Rj = R[j];
                    L.mI = m[i];
                    L.mJ = m[j];
                    L.vI = &v[i];
                    L.wI = &w[i];
                    L.vJ = &v[j];
                    L.wJ = &w[j];
                    L.c = &consts[ps[k].coeffs];
                    L.s = &S[k];
                    L.M = &M[k];
                }
                for (int l = 0; l < width; ++l)
                {
                    batch[l] = &lane[std::min(l, count - 1)];
                }

                vec3 f[width], tI[width], tJ[width];
                double ov[width];
                demLib::contactKernelBatch<pack>(law, batch, dt, f, tI, tJ, ov);

                for (int l = 0; l < count; ++l)
                {
                    const std::size_t k = touching[q + l];
                    maxOverlap = std::max(maxOverlap, ov[l]);
                    if (scatter)
                    {
                        bodyLoad& si = sum[I[k]];
                        bodyLoad& sj = sum[J[k]];
                        si.F += f[l];
                        si.T += tI[l];
                        sj.F -= f[l];
                        sj.T += tJ[l];
                    }
                    else
                    {
                        PF[k] = f[l];
                        PTI[k] = tI[l];
                        PTJ[k] = tJ[l];
                    }
                }
            }
        }
    }

    nPairContacts_ = nTouch;
    maxPairOverlap_ = maxOverlap;
}


void Foam::slurry::particleModels::dem::particleSweep
(
    const scalar dt,
    const bool kick
)
{
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    vec3* v = set_.velocity();
    vec3* w = set_.get<vec3>("angularVelocity").begin();
    vec3* F = set_.get<vec3>("force").begin();
    vec3* T = set_.get<vec3>("torque").begin();
    const double* R = set_.get<double>("radius").begin();
    const std::int64_t* mat = set_.get<std::int64_t>("material").begin();
    const double* m = mass_.data();
    const double* im = invMass_.data();
    const double* iI = invInertia_.data();

    const vec3* PF = pairForce_.data();
    const vec3* PTI = pairTorqueI_.data();
    const vec3* PTJ = pairTorqueJ_.data();

    const demLib::contactLaw law = table_.law();
    const demLib::pairConstants* consts = constants_.data();
    const label nMat = table_.size();
    const double hh = 0.5*dt;
    const bool withWalls = !walls_.empty();
    const bool inheriting = wallContacts_.indexed();
    const int nt = nThreads();
    const threadBlocks blocks(n, nt);
    const bool gather = (nt > 1) || bool(images_);
    const std::size_t nImages = images_ ? images_->nImages() : 0;

    wallBuffers_.resize(nt);

    #pragma omp parallel num_threads(nt)
    {
        const int t = threadBlocks::thread();
        const std::size_t lo = blocks.begin(t);
        const std::size_t hi = blocks.end(t);

        std::vector<demLib::wallContactRecord>& buf = wallBuffers_[t];
        buf.clear();
        std::vector<std::int32_t> tris;
        std::vector<demLib::meshContact> found;

        for (std::size_t p = lo; p < hi; ++p)
        {
            vec3 Fp = sums_[p].F;
            vec3 Tp = sums_[p].T;

            if (gather)
            {
                // Pairs in ascending partner order: p second, then p first
                for
                (
                    std::size_t q = pairs_.secondBegin(p);
                    q < pairs_.secondEnd(p);
                    ++q
                )
                {
                    const std::size_t k = pairs_.secondPair(q);
                    Fp -= PF[k];
                    Tp += PTJ[k];
                }
                for
                (
                    std::size_t k = pairs_.rowBegin(p);
                    k < pairs_.rowEnd(p);
                    ++k
                )
                {
                    Fp += PF[k];
                    Tp += PTI[k];
                }

                // Then the reactions on p's images, turned back to p
                if (nImages)
                {
                    for
                    (
                        std::size_t g = images_->begin(p);
                        g < images_->end(p);
                        ++g
                    )
                    {
                        const std::size_t gi = n + g;
                        if (pairs_.secondBegin(gi) == pairs_.secondEnd(gi))
                        {
                            continue;
                        }
                        const Eigen::Matrix3d& back =
                            images_->turn(-images_->turnOf(g));
                        vec3 Fg = vec3::Zero(), Tg = vec3::Zero();
                        for
                        (
                            std::size_t q = pairs_.secondBegin(gi);
                            q < pairs_.secondEnd(gi);
                            ++q
                        )
                        {
                            const std::size_t k = pairs_.secondPair(q);
                            Fg -= PF[k];
                            Tg += PTJ[k];
                        }
                        Fp += back*Fg;
                        Tp += back*Tg;
                    }
                }
            }

            // Walls near p
            if (withWalls && candStart_[p] < candStart_[p + 1])
            {
                const std::size_t r0 = buf.size();
                const double Rp = R[p];
                std::size_t c = candStart_[p];
                const std::size_t ce = candStart_[p + 1];
                while (c < ce)
                {
                    const std::int32_t wi = cands_[c].wall;
                    const demLib::demWall& W = *walls_[wi];
                    const vec3 x0 = toReference(wi, x[p]);
                    found.clear();
                    if (!W.isSurface())
                    {
                        demLib::meshContact mc[3];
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
                        W.mesh().sphereContacts
                        (
                            x0, Rp, tris.data(), tris.size(), found
                        );
                    }

                    const bool moving = W.moving();
                    const wallMotion::pose& pose = pose_[wi];
                    for (const demLib::meshContact& mc : found)
                    {
                        demLib::wallContactRecord r;
                        r.particle = std::uint32_t(p);
                        r.wall = wi;
                        r.feature = mc.feature;
                        r.overlap = Rp - mc.distance;
                        if (moving)
                        {
                            r.normal = pose.rotation*mc.normal;
                            r.point = pose.position
                            (
                                mc.point, W.motion().origin()
                            );
                        }
                        else
                        {
                            r.normal = mc.normal;
                            r.point = mc.point;
                        }
                        buf.push_back(r);
                    }
                }

                const std::size_t nr = buf.size() - r0;
                if (nr && inheriting)
                {
                    wallContacts_.inherit(p, buf.data() + r0, nr);
                }

                for (std::size_t k = r0; k < buf.size(); ++k)
                {
                    demLib::wallContactRecord& r = buf[k];
                    const demLib::demWall& W = *walls_[r.wall];
                    const wallMotion::pose& pose = pose_[r.wall];
                    const bool moving = W.moving();
                    const vec3 vWall =
                        moving ? pose.velocityAt(r.point) : vec3(vec3::Zero());
                    const vec3 wWall =
                        moving ? pose.omega : vec3(vec3::Zero());

                    vec3 f, tI, tJ;
                    demLib::contactKernel
                    (
                        law, consts[mat[p]*nMat + W.material()], Rp, m[p],
                        r.normal, r.overlap,
                        Rp - r.overlap, v[p], w[p],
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
