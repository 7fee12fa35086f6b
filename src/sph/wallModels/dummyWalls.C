/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dummyWalls.H"
#include "inputChecks.H"
#include "vectorString.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::dummyWalls::keepSector
(
    const sectorPeriodicity& sector,
    const std::size_t from,
    std::vector<scalar>& volume
)
{
    std::size_t kept = from;
    for (std::size_t k = from; k < x0_.size(); ++k)
    {
        if (sector.inside(x0_[k]))
        {
            x0_[kept] = x0_[k];
            volume[kept] = volume[k];
            ++kept;
        }
    }
    x0_.resize(kept);
    volume.resize(kept);
}


void Foam::slurry::dummyWalls::wrapIntoDomain
(
    const label w,
    const std::size_t from,
    const domainBox& domain,
    const scalar wallDepth,
    const dictionary& sphDict
)
{
    for (std::size_t k = from; k < x0_.size(); ++k)
    {
        // The neighbour search needs positions inside the box along
        // periodic axes
        domain.wrap(x0_[k]);
        if (!domain.contains(x0_[k]))
        {
            FatalIOErrorInFunction(sphDict)
                << "Dummy particles of wall '" << walls_[w].name()
                << "' (to " << wallDepth << " m behind it) reach "
                << vectorString(x0_[k]).c_str()
                << ", outside the domain of constant/sphDemProperties:"
                << " enlarge the domain by " << wallDepth
                << " m beyond the wall" << nl << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::dummyWalls::read
(
    const dictionary& sphDict,
    const domainBox& domain
)
{
    if (const dictionary* wd = input::optionalSubDict(sphDict, "walls"))
    {
        for (const entry& e : *wd)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(*wd)
                    << "Entry '" << e.keyword() << "' in " << wd->name()
                    << " must be a wall sub-dictionary" << nl
                    << exit(FatalIOError);
            }
            walls_.append(wall::New(e.keyword(), e.dict(), domain));
        }
    }
}


void Foam::slurry::dummyWalls::make
(
    const particleSet& set,
    const sphSettings& settings,
    const domainBox& domain,
    const dictionary& sphDict
)
{
    const scalar dx = settings.dx;
    const sectorPeriodicity* sector = settings.sector.get();

    // The layouts continue the fluid's packing: fitted to the positions of
    // a fresh start, restored from the checkpoint on a restart
    if (layouts_.size() != std::size_t(walls_.size()))
    {
        layouts_.clear();
        forAll(walls_, w)
        {
            layouts_.push_back
            (
                walls_[w].fitLayout(set.position(), set.size(), dx)
            );
        }
    }

    x0_.clear();
    wall_.clear();
    std::vector<scalar> volume;
    forAll(walls_, w)
    {
        const std::size_t before = x0_.size();
        wall::dummyLayout layout = layouts_[w];
        if (sector)
        {
            layout.sectors = sector->sectors();
        }
        walls_[w].dummyParticles
        (
            dx, settings.wallDepth, layout, x0_, volume
        );
        if (sector)
        {
            // Keep one sector's dummies (curved walls give only those)
            keepSector(*sector, before, volume);
        }
        wall_.resize(x0_.size(), int(w));
        wrapIntoDomain(w, before, domain, settings.wallDepth, sphDict);
    }

    const std::size_t nW = x0_.size();
    depth_.resize(nW);
    for (std::size_t k = 0; k < nW; ++k)
    {
        depth_[k] = -walls_[wall_[k]].signedDistance0(x0_[k]);
    }
    x_ = x0_;
    turn_.assign(nW, 0);
    v_.assign(nW, vec3::Zero());
    a_.assign(nW, vec3::Zero());
    vGhost_.assign(nW, vec3::Zero());
    p_.assign(nW, 0);
    rho_.assign(nW, settings.eos.rho0);
    mass_.resize(nW);
    for (std::size_t k = 0; k < nW; ++k)
    {
        mass_[k] = settings.eos.rho0*volume[k];
    }
}


bool Foam::slurry::dummyWalls::place
(
    const scalar t,
    const domainBox& domain,
    const sectorPeriodicity* sector
)
{
    poses_.resize(walls_.size());
    bool turned = false;
    forAll(walls_, w)
    {
        const wallMotion& m = walls_[w].motion();
        poses_[w] = m.at(t);
        if (!m.moving())
        {
            continue;
        }
        const wallMotion::pose& p = poses_[w];
        const vec3 o0 = m.origin();
        const std::size_t n = x0_.size();   // (not the images)
        #pragma omp parallel for reduction(||:turned) schedule(static) if(n >= parallelThreshold)
        for (std::size_t k = 0; k < n; ++k)
        {
            if (wall_[k] != w)
            {
                continue;
            }
            x_[k] = p.position(x0_[k], o0);
            domain.wrap(x_[k]);
            if (sector)
            {
                const int turn = sector->wrap(x_[k]);
                if (turn != turn_[k])
                {
                    turn_[k] = turn;
                    turned = true;
                }
            }
            v_[k] = p.velocityAt(x_[k]);
            a_[k] = p.accelerationAt(x_[k]);
        }
    }
    return turned;
}


void Foam::slurry::dummyWalls::measureFluidDistances
(
    const scalar t,
    const vec3* x,
    const std::size_t n
)
{
    fluidDistance_.resize(walls_.size()*n);
    forAll(walls_, w)
    {
        const wallMotion::pose p = walls_[w].motion().at(t);
        const wall& W = walls_[w];
        scalar* dist = fluidDistance_.data() + w*n;
        #pragma omp parallel for schedule(static) if(n >= parallelThreshold)
        for (std::size_t i = 0; i < n; ++i)
        {
            dist[i] = W.signedDistance(x[i], p);
        }
    }
}


void Foam::slurry::dummyWalls::resizeForImages(const sphSectorImages& images)
{
    const std::size_t nW = x0_.size();
    const std::size_t nWI = images.nDummy();
    for (auto* f : {&x_, &v_, &a_, &vGhost_})
    {
        f->resize(nW + nWI);
    }
    for (auto* f : {&p_, &rho_, &mass_, &depth_})
    {
        f->resize(nW + nWI);
    }
    wall_.resize(nW + nWI);
    for (std::size_t g = 0; g < nWI; ++g)
    {
        const std::size_t k = nW + g;
        const std::size_t src = images.dummySource(g);
        mass_[k] = mass_[src];
        depth_[k] = depth_[src];
        wall_[k] = wall_[src];
    }
}


void Foam::slurry::dummyWalls::placeImages(const sphSectorImages& images)
{
    // Turned copies of their sources' prescribed motion (the pressure and
    // no-slip velocity follow after the extrapolation)
    const std::size_t nW = x0_.size();
    const std::size_t nWI = x_.size() - nW;
    for (std::size_t g = 0; g < nWI; ++g)
    {
        const std::size_t k = nW + g;
        const std::size_t src = images.dummySource(g);
        const int turn = images.dummyTurn(g);
        const sectorPeriodicity& sector = *images.sector();
        x_[k] = images.turnedPoint(x_[src], turn);
        v_[k] = sector.turned(v_[src], turn);
        a_[k] = sector.turned(a_[src], turn);
    }
}


void Foam::slurry::dummyWalls::updateImages(const sphSectorImages& images)
{
    const std::size_t nW = x0_.size();
    for (std::size_t k = nW; k < x_.size(); ++k)
    {
        const std::size_t g = k - nW;
        const std::size_t src = images.dummySource(g);
        p_[k] = p_[src];
        rho_[k] = rho_[src];
        vGhost_[k] = images.sector()->turned(vGhost_[src], images.dummyTurn(g));
    }
}


void Foam::slurry::dummyWalls::repel
(
    const scalar t,
    const vec3* x,
    const double* m,
    vec3* acc,
    const std::size_t n,
    const sphSettings& settings,
    std::vector<wallLoad>& loads
) const
{
    // Wall force per unit mass of Monaghan's (1994) form, with the softer
    // powers 4 and 2, on a fluid particle closer than r0 to a wall:
    // f = D [(r0/s)^4 - (r0/s)^2]/s along the wall
    // normal (the gradient of the signed distance), D = strength c0^2
    const double r0 = settings.repulsionDistance*settings.dx;
    const double D = settings.repulsionStrength*settings.eos.c0*settings.eos.c0;
    const double e = 1e-4*settings.dx;
    forAll(walls_, w)
    {
        const wallMotion::pose p = walls_[w].motion().at(t);
        const wall& W = walls_[w];
        const vec3 centre = W.torqueCentre();
        const scalar* dist = fluidDistance_.data() + w*n;
        vec3 F = vec3::Zero(), T = vec3::Zero();
        for (std::size_t i = 0; i < n; ++i)
        {
            const double s0 = dist[i];
            if (s0 >= r0)
            {
                continue;
            }
            const double s = std::max(s0, 0.05*r0);
            vec3 normal;
            for (int k = 0; k < 3; ++k)
            {
                vec3 dp = x[i], dm = x[i];
                dp[k] += e;
                dm[k] -= e;
                normal[k] =
                    (W.signedDistance(dp, p) - W.signedDistance(dm, p))/(2*e);
            }
            if (settings.dim == 2)
            {
                normal[2] = 0;
            }
            normal.normalize();
            const double q = r0/s;
            const double q2 = q*q;
            const vec3 f = (D*(q2*q2 - q2)/s)*normal;
            acc[i] += f;
            F -= m[i]*f;
            // (about the reference centre, as the pair sweep's loads)
            T -= (x[i] - centre).cross(m[i]*f);
        }
        loads[w].forcePressure += F;
        loads[w].torquePressure += T;
    }
}


Foam::slurry::dummyFields Foam::slurry::dummyWalls::fields
(
    const std::size_t nFluid
) const
{
    return dummyFields
    {
        v_.data(), vGhost_.data(), p_.data(), rho_.data(), mass_.data(),
        wall_.data(), depth_.data(), poses_.data(), fluidDistance_.data(),
        nFluid
    };
}


Foam::scalar Foam::slurry::dummyWalls::maxSpeedSqr() const
{
    scalar v2 = 0;
    for (const vec3& w : v_)
    {
        v2 = std::max(v2, w.squaredNorm());
    }
    return v2;
}


void Foam::slurry::dummyWalls::saveLayouts
(
    const std::string& prefix,
    std::map<std::string, double>& s
) const
{
    for (std::size_t w = 0; w < layouts_.size(); ++w)
    {
        const std::string key = prefix + walls_[w].name() + ".";
        s[key + "spacing"] = layouts_[w].spacing;
        s[key + "firstDepth"] = layouts_[w].firstDepth;
        s[key + "stagger"] = layouts_[w].stagger;
        for (int k = 0; k < 3; ++k)
        {
            s[key + "offset" + char('x' + k)] = layouts_[w].offset[k];
        }
    }
}


void Foam::slurry::dummyWalls::restoreLayouts
(
    const std::string& prefix,
    const std::map<std::string, double>& s
)
{
    layouts_.clear();
    forAll(walls_, w)
    {
        const std::string key = prefix + walls_[w].name() + ".";
        if (!s.count(key + "spacing"))
        {
            layouts_.clear();
            return;
        }
        wall::dummyLayout L;
        L.spacing = s.at(key + "spacing");
        L.firstDepth = s.at(key + "firstDepth");
        L.stagger = s.at(key + "stagger") > 0;
        for (int k = 0; k < 3; ++k)
        {
            L.offset[k] = s.at(key + "offset" + char('x' + k));
        }
        layouts_.push_back(L);
    }
}


void Foam::slurry::dummyWalls::writeInfo(Ostream& os, const scalar dx) const
{
    forAll(walls_, w)
    {
        os  << "      " << walls_[w].name() << ": ";
        walls_[w].writeInfo(os);
        if (std::size_t(w) < layouts_.size())
        {
            const wall::dummyLayout& L = layouts_[w];
            os  << nl << "        dummy layers " << L.spacing/dx
                << " dx apart, first " << L.firstDepth/dx
                << " dx behind, offset (" << L.offset[0] << ' '
                << L.offset[1] << ' ' << L.offset[2] << ") dx"
                << (L.stagger ? ", staggered" : "");
        }
        os  << nl;
    }
}


// ************************************************************************* //
