/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sph.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "OSspecific.H"

#include <algorithm>
#include <chrono>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
namespace particleModels
{
    defineTypeNameAndDebug(sph, 0);
    addToRunTimeSelectionTable(particleModel, sph, dictionary);
}
}
}

namespace
{

Foam::IOobject caseDict(const Foam::Time& runTime, const Foam::word& name)
{
    return Foam::IOobject
    (
        name,
        runTime.constant(),
        runTime,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE,
        false
    );
}

std::string str(const Foam::slurry::vec3& v)
{
    std::ostringstream os;
    os << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::readSettings()
{
    const dictionary& d = sphDict_;
    input::checkEntries
    (
        d,
        {
            "kernel", "particleSpacing", "hByDx", "referenceDensity",
            "speedOfSound", "referenceVelocity", "backgroundPressure",
            "viscousTerm", "shearRateCorrection", "densityDiffusion",
            "maxDensityVariation", "timeStep", "wallLayers", "wallLoads",
            "walls", "viscousCalibration", "wallVelocity",
            "hydrostaticSurface", "wallRepulsion", "bodyForce",
            "rotationalPeriodicity", "neighbourSkin"
        }
    );
    sector_ = context_.sector;
    if (sector_ && d.found("rotationalPeriodicity"))
    {
        FatalIOErrorInFunction(d)
            << "Entry 'rotationalPeriodicity' in " << d.name()
            << ": the domain of sphDemProperties has one already (give it"
            << " once, there, so that every set shares it)" << nl
            << exit(FatalIOError);
    }
    const dictionary* own = d.findDict("rotationalPeriodicity");
    if (!sector_ && own)
    {
        sector_ = std::make_shared<const sectorPeriodicity>(*own);
    }
    else if (d.found("rotationalPeriodicity"))
    {
        FatalIOErrorInFunction(d)
            << "Entry 'rotationalPeriodicity' in " << d.name()
            << " must be a sub-dictionary {axis; angle; origin;}" << nl
            << exit(FatalIOError);
    }
    if (const dictionary* r = d.findDict("wallRepulsion"))
    {
        input::checkEntries(*r, {"distance", "strength"});
        repulsionDistance_ = input::readInRangeOrDefault
        (
            *r, "distance", 1e-3, 1, 0.25,
            "repulsion range over the particle spacing [-]"
        );
        repulsionStrength_ = input::readPositiveOrDefault
        (
            *r, "strength", 1, "repulsion strength D over c0^2 [-]"
        );
    }
    if (d.found("bodyForce"))
    {
        const vector b = input::readVector
        (
            d, "bodyForce", "body force per unit mass of the liquid [m/s^2]"
        );
        bodyForce_ = vec3(b.x(), b.y(), b.z());
    }
    hydrostatic_ = d.found("hydrostaticSurface");
    if (hydrostatic_)
    {
        const vector xs = input::readVector
        (
            d, "hydrostaticSurface", "a point of the free surface [m]"
        );
        surface_ = vec3(xs.x(), xs.y(), xs.z());
    }

    wordList kernelNames;
    for (const std::string& n : kernels::names())
    {
        kernelNames.append(word(n));
    }
    const word k = input::readChoice(d, "kernel", kernelNames);
    kernel_ = kernels::kernelType(kernelNames.find(k));

    dx_ = input::readPositive(d, "particleSpacing", "particle spacing [m]");
    h_ = dx_*input::readInRange(d, "hByDx", 1.0, 3.0, "smoothing length ratio h/dx");

    eos_.rho0 = input::readPositive(d, "referenceDensity", "density [kg/m^3]");
    eos_.gamma = 7;
    eos_.pBackground = d.getOrDefault<scalar>("backgroundPressure", 0);
    const bool hasC = d.found("speedOfSound");
    const bool hasV = d.found("referenceVelocity");
    if (hasC == hasV)
    {
        FatalIOErrorInFunction(d)
            << "Dictionary " << d.name() << " must give exactly one of"
            << " 'speedOfSound' [m/s] and 'referenceVelocity' [m/s]"
            << " (c0 = 10 V, paper eq 18)" << nl << exit(FatalIOError);
    }
    eos_.c0 =
        hasC
      ? input::readPositive(d, "speedOfSound", "speed of sound [m/s]")
      : 10*input::readPositive(d, "referenceVelocity", "reference velocity [m/s]");

    const word v = input::readChoice
    (
        d, "viscousTerm", {"monaghanCleary", "morris"}
    );
    viscous_ =
        (v == "morris") ? viscousForm::morris : viscousForm::monaghanCleary;
    calibration_ =
        d.found("viscousCalibration")
      ? input::readChoice
        (
            d, "viscousCalibration", {"continuum", "squareLattice", "none"}
        )
      : word("continuum");
    morrisWallVelocity_ =
        (
            d.found("wallVelocity")
          ? input::readChoice(d, "wallVelocity", {"morris", "adami"})
          : word("morris")
        ) == "morris";
    // Morris et al. (1997) capped beta at 1.5; fluid particles stay about
    // dx/2 from a wall, where beta = 1 + d_w/d_a is at most 1 + 2 nLayers:
    // the cap of 1.5 left a slip of 4 % of u_max in the Poiseuille test,
    // a cap of 8 keeps the linear extrapolation exact for the inner layers
    betaMax_ = 8;

    // Prefactor of the viscous sum: exact for a shear flow on the lattice
    // of the fill, or the continuum value (d + 2 for monaghanCleary, 1
    // for morris)
    xi_ = (viscous_ == viscousForm::morris) ? 1 : dim_ + 2;
    if (calibration_ == "continuum")
    {
        xi_ /= etaResponse();
    }
    else if (calibration_ == "squareLattice")
    {
        const std::pair<scalar, scalar> r = latticeShearResponse();
        xi_ = 1/(viscous_ == viscousForm::morris ? r.second : r.first);
    }

    shearRateForm_ = shearRateForm::none;
    if (d.found("shearRateCorrection"))
    {
        // (the switch words of the former on/off entry are kept)
        const word c = d.get<word>("shearRateCorrection", keyType::LITERAL);
        if (c == "none" || c == "false" || c == "off" || c == "no")
        {
            shearRateForm_ = shearRateForm::none;
        }
        else if
        (
            c == "kernelGradient" || c == "true" || c == "on" || c == "yes"
        )
        {
            shearRateForm_ = shearRateForm::kernelGradient;
        }
        else if (c == "quadraticFit")
        {
            shearRateForm_ = shearRateForm::quadraticFit;
        }
        else if (c == "cubicFit")
        {
            shearRateForm_ = shearRateForm::cubicFit;
        }
        else
        {
            FatalIOErrorInFunction(d)
                << "Entry 'shearRateCorrection' in dictionary " << d.name()
                << " is '" << c << "'" << nl
                << "Valid choices are: (none kernelGradient quadraticFit cubicFit)"
                << " (or false | true for none | kernelGradient)" << nl
                << exit(FatalIOError);
        }
    }
    delta_ = input::readInRangeOrDefault
    (
        d, "densityDiffusion", 0, 1, 0, "density diffusion coefficient delta"
    );
    maxDensityVariation_ = input::readInRangeOrDefault
    (
        d, "maxDensityVariation", 1e-3, 10, 0.3, "relative density variation"
    );

    cfl_ = 0.25;
    viscousNumber_ = 0.125;
    forceNumber_ = 0.25;
    if (const dictionary* ts = d.findDict("timeStep"))
    {
        input::checkEntries(*ts, {"cfl", "viscous", "force"});
        cfl_ = input::readInRangeOrDefault(*ts, "cfl", 1e-6, 2, cfl_, "CFL number");
        viscousNumber_ = input::readInRangeOrDefault
        (
            *ts, "viscous", 1e-6, 2, viscousNumber_, "viscous number"
        );
        forceNumber_ = input::readInRangeOrDefault
        (
            *ts, "force", 1e-6, 2, forceNumber_, "force number"
        );
    }

    wallDepth_ = 2*h_;
    if (d.found("wallLayers"))
    {
        wallDepth_ =
            dx_*input::readLabelAtLeast(d, "wallLayers", 1, "wall layers");
    }
    skinByH_ = input::readInRangeOrDefault
    (
        d, "neighbourSkin", 0, 2, 0.3, "Verlet skin of the neighbour list over h"
    );

    loadInterval_ = 1;
    if (const dictionary* wl = d.findDict("wallLoads"))
    {
        input::checkEntries(*wl, {"writeInterval"});
        loadInterval_ = input::readLabelAtLeast
        (
            *wl, "writeInterval", 1, "wall-load write interval [steps]"
        );
    }
}


void Foam::slurry::particleModels::sph::makeWalls()
{
    if (const dictionary* wd = sphDict_.findDict("walls"))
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
            walls_.append(wall::New(e.keyword(), e.dict(), context_.domain));
        }
    }
    loads_.assign(walls_.size(), wallLoad());
}


void Foam::slurry::particleModels::sph::makeDummies()
{
    // The layouts continue the fluid's packing: fitted to the positions of
    // a fresh start, restored from the checkpoint on a restart
    if (layouts_.size() != std::size_t(walls_.size()))
    {
        layouts_.clear();
        forAll(walls_, w)
        {
            layouts_.push_back
            (
                walls_[w].fitLayout(set_.position(), set_.size(), dx_)
            );
        }
    }

    wx0_.clear();
    wWall_.clear();
    std::vector<scalar> volume;
    forAll(walls_, w)
    {
        const std::size_t before = wx0_.size();
        wall::dummyLayout layout = layouts_[w];
        if (sector_)
        {
            layout.sectors = sector_->sectors();
        }
        walls_[w].dummyParticles(dx_, wallDepth_, layout, wx0_, volume);
        if (sector_)
        {
            // Keep one sector's dummies (curved walls give only those)
            std::size_t kept = before;
            for (std::size_t k = before; k < wx0_.size(); ++k)
            {
                if (sector_->inside(wx0_[k]))
                {
                    wx0_[kept] = wx0_[k];
                    volume[kept] = volume[k];
                    ++kept;
                }
            }
            wx0_.resize(kept);
            volume.resize(kept);
        }
        wWall_.resize(wx0_.size(), int(w));
        for (std::size_t k = before; k < wx0_.size(); ++k)
        {
            // The neighbour search needs positions inside the box along
            // periodic axes
            context_.domain.wrap(wx0_[k]);
            if (!context_.domain.contains(wx0_[k]))
            {
                FatalIOErrorInFunction(sphDict_)
                    << "Dummy particles of wall '" << walls_[w].name()
                    << "' (to " << wallDepth_ << " m behind it) reach "
                    << str(wx0_[k]).c_str()
                    << ", outside the domain of constant/sphDemProperties:"
                    << " enlarge the domain by " << wallDepth_
                    << " m beyond the wall" << nl << exit(FatalIOError);
            }
        }
    }

    const std::size_t nW = wx0_.size();
    wDist_.resize(nW);
    for (std::size_t k = 0; k < nW; ++k)
    {
        wDist_[k] = -walls_[wWall_[k]].signedDistance0(wx0_[k]);
    }
    wx_ = wx0_;
    wTurn_.assign(nW, 0);
    rebuild_ = true;
    wv_.assign(nW, vec3::Zero());
    wa_.assign(nW, vec3::Zero());
    wvGhost_.assign(nW, vec3::Zero());
    wP_.assign(nW, 0);
    wRho_.assign(nW, eos_.rho0);
    wMass_.resize(nW);
    for (std::size_t k = 0; k < nW; ++k)
    {
        wMass_[k] = eos_.rho0*volume[k];
    }
}


void Foam::slurry::particleModels::sph::placeWalls(const scalar t)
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
        const std::size_t n = wx0_.size();   // (not the images)
        #pragma omp parallel for reduction(||:turned) schedule(static) if(n >= parallelThreshold)
        for (std::size_t k = 0; k < n; ++k)
        {
            if (wWall_[k] != w)
            {
                continue;
            }
            wx_[k] = p.position(wx0_[k], o0);
            context_.domain.wrap(wx_[k]);
            if (sector_)
            {
                const int turn = sector_->wrap(wx_[k]);
                if (turn != wTurn_[k])
                {
                    wTurn_[k] = turn;
                    turned = true;
                }
            }
            wv_[k] = p.velocityAt(wx_[k]);
            wa_[k] = p.accelerationAt(wx_[k]);
        }
    }
    if (turned)
    {
        // A dummy came into the sector through a seam: its images change
        rebuild_ = true;
    }
}


void Foam::slurry::particleModels::sph::wallDistances(const scalar t)
{
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    fluidWallDist_.resize(walls_.size()*n);
    forAll(walls_, w)
    {
        const wallMotion::pose p = walls_[w].motion().at(t);
        const wall& W = walls_[w];
        scalar* dist = fluidWallDist_.data() + w*n;
        #pragma omp parallel for schedule(static) if(n >= parallelThreshold)
        for (std::size_t i = 0; i < n; ++i)
        {
            dist[i] = W.signedDistance(x[i], p);
        }
    }
}


void Foam::slurry::particleModels::sph::placeImages(const vec3* x)
{
    const std::size_t nF = set_.size();
    const std::size_t nW = wx0_.size();
    const std::size_t nWI = wx_.size() - nW;
    const std::size_t nFA = nF + nFluidImages_;

    // Dummy images: turned copies of their sources' prescribed motion
    // (the pressure and no-slip velocity follow after the wall pass)
    for (std::size_t g = 0; g < nWI; ++g)
    {
        const std::size_t k = nW + g;
        const std::size_t src = imageSource_[nFluidImages_ + g];
        const int turn = imageTurn_[nFluidImages_ + g];
        wx_[k] = sector_->origin() + sector_->turned(wx_[src] - sector_->origin(), turn);
        wv_[k] = sector_->turned(wv_[src], turn);
        wa_[k] = sector_->turned(wa_[src], turn);
    }

    allX_.resize(nFA + nW + nWI);
    vec3* all = allX_.data();
    #pragma omp parallel for schedule(static) if(nF >= parallelThreshold)
    for (std::size_t i = 0; i < nF; ++i)
    {
        all[i] = x[i];
    }
    for (std::size_t g = 0; g < nFluidImages_; ++g)
    {
        all[nF + g] =
            sector_->origin()
          + sector_->turned(x[imageSource_[g]] - sector_->origin(), imageTurn_[g]);
    }
    std::copy(wx_.begin(), wx_.end(), all + nFA);
}


void Foam::slurry::particleModels::sph::buildList(const vec3* x)
{
    const std::size_t nF = set_.size();
    const std::size_t nW = wx0_.size();

    // Images of the particles to 2h + skin from the sector: with no
    // particle moving more than skin/2 before the next build, they hold
    // every image within 2h of it until then
    imageSource_.clear();
    imageTurn_.clear();
    nFluidImages_ = 0;
    std::size_t nWI = 0;
    if (sector_)
    {
        const scalar rc = 2*h_ + list_->skin();
        sector_->images(x, nF, rc, imageSource_, imageTurn_);
        nFluidImages_ = imageSource_.size();
        sector_->images(wx_.data(), nW, rc, imageSource_, imageTurn_);
        nWI = imageSource_.size() - nFluidImages_;
    }

    for (auto* f : {&wx_, &wv_, &wa_, &wvGhost_})
    {
        f->resize(nW + nWI);
    }
    for (auto* f : {&wP_, &wRho_, &wMass_, &wDist_})
    {
        f->resize(nW + nWI);
    }
    wWall_.resize(nW + nWI);
    for (std::size_t g = 0; g < nWI; ++g)
    {
        const std::size_t k = nW + g;
        const std::size_t src = imageSource_[nFluidImages_ + g];
        wMass_[k] = wMass_[src];
        wDist_[k] = wDist_[src];
        wWall_[k] = wWall_[src];
    }

    placeImages(x);

    if (sector_)
    {
        // The images within 2h of the sector must lie in the domain (those
        // of the skin beyond it are binned in the edge cells)
        const std::size_t nFA = nF + nFluidImages_;
        for (std::size_t k = nF; k < allX_.size(); ++k)
        {
            if
            (
                (k < nFA || k >= nFA + nW)
             && !context_.domain.contains(allX_[k])
             && sector_->distanceToSector(allX_[k]) < 2*h_
            )
            {
                FatalIOErrorInFunction(sphDict_)
                    << "The image across the seam of rotational periodicity"
                    << " of a particle lies at " << str(allX_[k]).c_str()
                    << ", outside the domain of constant/sphDemProperties:"
                    << " the domain must hold the sector and 2h = " << 2*h_
                    << " m beyond its seams (and the walls' dummies)" << nl
                    << exit(FatalIOError);
            }
        }
    }

    try
    {
        // (dummies need only their fluid neighbours: the wall pass)
        list_->build(allX_.data(), allX_.size(), nF + nFluidImages_);
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(sphDict_)
            << "Neighbour search: " << err.what() << nl << exit(FatalIOError);
    }
    const std::int64_t* id = set_.id();
    listIds_.assign(id, id + nF);
    rebuild_ = false;
}


void Foam::slurry::particleModels::sph::search(const vec3* x)
{
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t nF = set_.size();

    // Kept if no particle was permuted (the solver's sorting) or wrapped
    // into the sector, and none moved more than skin/2 since the build
    const std::int64_t* id = set_.id();
    bool build =
        rebuild_
     || listIds_.size() != nF
     || !std::equal(id, id + nF, listIds_.begin());
    if (!build)
    {
        placeImages(x);
        build = list_->needsBuild(allX_.data(), allX_.size());
    }
    if (build)
    {
        buildList(x);
    }

    ++nSearches_;
    searchSeconds_ +=
        std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0
        ).count();
}


const Foam::scalar* Foam::slurry::particleModels::sph::withImages
(
    const scalar* f,
    std::vector<scalar>& all
) const
{
    if (nFluidImages_ == 0)
    {
        return f;
    }
    const std::size_t nF = set_.size();
    all.resize(nF + nFluidImages_);
    std::copy(f, f + nF, all.begin());
    for (std::size_t g = 0; g < nFluidImages_; ++g)
    {
        all[nF + g] = f[imageSource_[g]];
    }
    return all.data();
}


const Foam::slurry::vec3* Foam::slurry::particleModels::sph::withImages
(
    const vec3* v,
    std::vector<vec3>& all
) const
{
    if (nFluidImages_ == 0)
    {
        return v;
    }
    const std::size_t nF = set_.size();
    all.resize(nF + nFluidImages_);
    std::copy(v, v + nF, all.begin());
    for (std::size_t g = 0; g < nFluidImages_; ++g)
    {
        all[nF + g] = sector_->turned(v[imageSource_[g]], imageTurn_[g]);
    }
    return all.data();
}


void Foam::slurry::particleModels::sph::updateDummyImages()
{
    const std::size_t nW = wx0_.size();
    for (std::size_t k = nW; k < wx_.size(); ++k)
    {
        const std::size_t g = nFluidImages_ + (k - nW);
        const std::size_t src = imageSource_[g];
        wP_[k] = wP_[src];
        wRho_[k] = wRho_[src];
        wvGhost_[k] = sector_->turned(wvGhost_[src], imageTurn_[g]);
    }
}


void Foam::slurry::particleModels::sph::computeDerivatives
(
    const scalar t,
    const vec3* v,
    const scalar* rho
)
{
    placeWalls(t);
    if (morrisWallVelocity_ || repulsionDistance_ > 0)
    {
        wallDistances(t);
    }
    search(set_.position());

    evaluate(v, rho);
    if (repulsionDistance_ > 0)
    {
        repulsionPass(t);
    }
    ++nEvaluations_;
}


void Foam::slurry::particleModels::sph::repulsionPass(const scalar t)
{
    // Wall force per unit mass of Monaghan's (1994) form, with the softer
    // powers 4 and 2, on a fluid particle closer than r0 to a wall:
    // f = D [(r0/s)^4 - (r0/s)^2]/s along the wall
    // normal (the gradient of the signed distance), D = strength c0^2
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    const double* m = set_.get<double>("mass").begin();
    vec3* acc = set_.get<vec3>("acceleration").begin();
    const double r0 = repulsionDistance_*dx_;
    const double D = repulsionStrength_*eos_.c0*eos_.c0;
    const double e = 1e-4*dx_;
    forAll(walls_, w)
    {
        const wallMotion::pose p = walls_[w].motion().at(t);
        const wall& W = walls_[w];
        const vec3 centre = W.torqueCentre();
        const scalar* dist = fluidWallDist_.data() + w*n;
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
            if (dim_ == 2)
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
        loads_[w].forcePressure += F;
        loads_[w].torquePressure += T;
    }
}


void Foam::slurry::particleModels::sph::writeLoads(const scalar t)
{
    if (walls_.empty())
    {
        return;
    }
    if (!loadFile_)
    {
        const Time& runTime = context_.runTime;
        const fileName dir =
            runTime.path()/"postProcessing"/"wallLoads"
           /runTime.timeName(runTime.startTime().value());
        mkDir(dir);
        loadFile_.reset(new OFstream(dir/"wallLoads.dat"));
        OFstream& os = *loadFile_;
        os  << "# Force [N] and torque [N m] of the fluid on each wall"
            << (dim_ == 2 ? " (2D: per metre of depth)" : "") << nl
            << "# torque about the wall's centre; p: pressure part,"
            << " v: viscous part; axial: torque component along the"
            << " motion axis (total)" << nl << "# Time";
        forAll(walls_, w)
        {
            const word& n = walls_[w].name();
            for (const char* part : {"Fp", "Fv", "Tp", "Tv"})
            {
                for (const char* c : {"x", "y", "z"})
                {
                    os  << ' ' << n << ':' << part << c;
                }
            }
            os  << ' ' << n << ":Taxial";
        }
        os  << endl;
        os.precision(10);
    }
    OFstream& os = *loadFile_;
    os  << t;
    forAll(walls_, w)
    {
        const wallLoad& l = loads_[w];
        for (const vec3* v :
            {&l.forcePressure, &l.forceViscous, &l.torquePressure,
             &l.torqueViscous})
        {
            os  << ' ' << (*v)[0] << ' ' << (*v)[1] << ' ' << (*v)[2];
        }
        os  << ' '
            << (l.torquePressure + l.torqueViscous).dot
               (
                   walls_[w].motion().axis()
               );
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleModels::sph::sph
(
    particleSet& set,
    const dictionary& dict,
    const solverContext& context
)
:
    particleModel(set, dict, context),
    sphDict_(caseDict(context.runTime, "sphProperties")),
    rheologyDict_(caseDict(context.runTime, "rheologyProperties")),
    dim_(context.domain.dimension()),
    repulsionDistance_(0),
    repulsionStrength_(0),
    bodyForce_(vec3::Zero()),
    hydrostatic_(false),
    surface_(vec3::Zero()),
    nFluidImages_(0),
    skinByH_(0),
    rebuild_(true),
    nSearches_(0),
    searchSeconds_(0),
    initialised_(false),
    time_(0),
    nEvaluations_(0)
{
    input::checkEntries(dict, {"model"});
    readSettings();
    rheology_ = rheologyModel::New(rheologyDict_);

    try
    {
        list_.reset(new verletList(context.domain, 2*h_, skinByH_*h_));
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(sphDict_)
            << "Neighbour search with support 2h = " << 2*h_ << " m: "
            << err.what() << nl << exit(FatalIOError);
    }

    makeWalls();

    set_.add<double>("density", outputAndRestart, eos_.rho0);
    set_.add<double>("mass", restart, 0.0);
    set_.add<vec3>("acceleration", restart, vec3::Zero());
    set_.add<double>("densityRate", restart, 0.0);
    set_.add<double>("pressure", outputAndRestart, 0.0);  // (the coupling reads it before the step)
    set_.add<double>("viscosity", outputAndRestart, 0.0);
    if (!rheology_->isNewtonian())
    {
        set_.add<double>("shearRate", output, 0.0);
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::slurry::particleModels::sph::~sph()
{
    if (debug && list_)
    {
        Info<< "sph (" << set_.name().c_str() << "): " << nSearches_
            << " neighbour searches, " << list_->nBuilds()
            << " list builds (skin " << list_->skin()/h_ << " h), "
            << searchSeconds_ << " s in the search, "
            << list_->nPairs() << " pairs in the last list" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::start()
{
    const std::size_t n = set_.size();
    time_ = context_.runTime.value();
    rebuild_ = true;

    if (!initialised_)
    {
        layouts_.clear();
    }
    if (sector_)
    {
        if (set_.found("fluidFraction") && sector_ != context_.sector)
        {
            FatalIOErrorInFunction(sphDict_)
                << "Entry 'rotationalPeriodicity' in " << sphDict_.name()
                << ": the liquid is coupled to solids, which must share"
                << " the sector: give it in the domain of sphDemProperties"
                << " instead" << nl << exit(FatalIOError);
        }
        // Particles on or beyond a seam come into the sector
        vec3* x = set_.position();
        vec3* v = set_.velocity();
        vec3* a = set_.get<vec3>("acceleration").begin();
        for (std::size_t i = 0; i < n; ++i)
        {
            const int k = sector_->wrap(x[i]);
            v[i] = sector_->turned(v[i], k);
            a[i] = sector_->turned(a[i], k);
        }
    }
    makeDummies();

    double* m = set_.get<double>("mass").begin();
    const double* V = set_.found("volume") ? set_.get<double>("volume").begin() : nullptr;
    const double V0 = std::pow(dx_, dim_);
    double volumeError = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(m[i] > 0))
        {
            m[i] = eos_.rho0*(V ? V[i] : V0);
        }
        if (V)
        {
            volumeError = std::max(volumeError, std::abs(V[i]/V0 - 1));
        }
    }
    if (volumeError > 0.25)
    {
        WarningInFunction
            << "particle volumes of set '" << set_.name().c_str()
            << "' differ from particleSpacing^" << dim_ << " by up to "
            << 100*volumeError << " %: is particleSpacing in"
            << " constant/sphProperties the spacing of system/fillDict?"
            << endl;
    }

    // A fresh start in hydrostatic equilibrium: p = rho0 g.(x - x_s)
    // (superficial density eps rho with a coupling)
    if (!initialised_ && hydrostatic_)
    {
        const vec3* x = set_.position();
        double* rho = set_.get<double>("density").begin();
        const double* eps =
            set_.found("fluidFraction")
          ? set_.get<double>("fluidFraction").begin()
          : nullptr;
        const vec3 g = context_.gravity + bodyForce_;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double p = eos_.rho0*g.dot(x[i] - surface_);
            rho[i] = eos_.density(p + eos_.pBackground)*(eps ? eps[i] : 1.0);
        }
    }

    // Viscosity of a Newtonian liquid is set once
    double* mu = set_.get<double>("viscosity").begin();
    if (rheology_->isNewtonian())
    {
        const double mu0 = rheology_->viscosity(0);
        std::fill(mu, mu + n, mu0);
    }

    if (!initialised_)
    {
        computeDerivatives
        (
            time_,
            set_.velocity(),
            set_.get<double>("density").begin()
        );
        initialised_ = true;
    }
    else
    {
        // Wall positions and the search at the restart time, for check()
        // and for the first step (derivatives come from the checkpoint)
        placeWalls(time_);
    }
}


Foam::scalar Foam::slurry::particleModels::sph::maxDeltaT() const
{
    const std::size_t n = set_.size();
    const vec3* v = set_.velocity();
    const vec3* a = set_.get<vec3>("acceleration").begin();
    const double* mu = set_.get<double>("viscosity").begin();
    // (a coupling's reaction of the last step accelerates the liquid too)
    const vec3* fc =
        set_.found("couplingForce")
      ? set_.get<vec3>("couplingForce").begin()
      : nullptr;
    const double* m = set_.get<double>("mass").begin();
    double v2 = 0, a2 = 0, muMax = 0;

    #pragma omp parallel for reduction(max:v2, a2, muMax) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        v2 = std::max(v2, v[i].squaredNorm());
        const vec3 ai = fc ? vec3(a[i] + fc[i]/m[i]) : a[i];
        a2 = std::max(a2, ai.squaredNorm());
        muMax = std::max(muMax, mu[i]);
    }
    for (const vec3& w : wv_)
    {
        v2 = std::max(v2, w.squaredNorm());
    }

    scalar dt = cfl_*h_/(eos_.c0 + std::sqrt(v2));
    if (muMax > 0)
    {
        // The monaghanCleary sum acts as nu [lap v + 2 grad div v]: its
        // compressive modes diffuse at 3 nu, so its step is 3 times shorter
        const scalar modeFactor =
            (viscous_ == viscousForm::morris) ? 1 : 3;
        dt = min(dt, viscousNumber_*eos_.rho0*h_*h_/(modeFactor*muMax));
    }
    if (a2 > 0)
    {
        dt = min(dt, forceNumber_*std::sqrt(h_/std::sqrt(a2)));
    }
    return dt;
}


void Foam::slurry::particleModels::sph::evolve
(
    const scalar t,
    const scalar dt
)
{
    const std::size_t n = set_.size();
    vec3* x = set_.position();
    vec3* v = set_.velocity();
    vec3* a = set_.get<vec3>("acceleration").begin();
    double* rho = set_.get<double>("density").begin();
    double* drho = set_.get<double>("densityRate").begin();
    const domainBox& box = context_.domain;
    const double half = 0.5*dt;

    vEval_.resize(n);
    rhoEval_.resize(n);

    // The particles' reaction of a coupling, held over the step and given
    // half in each kick, so the liquid gets exactly the step's impulse
    const vec3* fc =
        set_.found("couplingForce")
      ? set_.get<vec3>("couplingForce").begin()
      : nullptr;
    const double* m = set_.get<double>("mass").begin();

    // Kick (half step) and drift; predicted end-of-step velocity and
    // density for the force evaluation
    bool wrapped = false;
    #pragma omp parallel for reduction(||:wrapped) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (fc)
        {
            v[i] += (half/m[i])*fc[i];
        }
        v[i] += half*a[i];
        rho[i] += half*drho[i];
        x[i] += dt*v[i];
        box.wrap(x[i]);
        if (sector_)
        {
            const int k = sector_->wrap(x[i]);
            if (k != 0)
            {
                v[i] = sector_->turned(v[i], k);
                a[i] = sector_->turned(a[i], k);
                wrapped = true;
            }
        }
        vEval_[i] = v[i] + half*a[i];
        rhoEval_[i] = rho[i] + half*drho[i];
    }

    if (wrapped)
    {
        // (the images of the particle change: not a displacement)
        rebuild_ = true;
    }

    time_ = t + dt;
    computeDerivatives(time_, vEval_.data(), rhoEval_.data());

    // Kick (second half) with the new derivatives
    #pragma omp parallel for schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (fc)
        {
            v[i] += (half/m[i])*fc[i];
        }
        v[i] += half*a[i];
        rho[i] += half*drho[i];
    }

    if (context_.runTime.timeIndex() % loadInterval_ == 0)
    {
        writeLoads(time_);
    }
}


std::string Foam::slurry::particleModels::sph::check() const
{
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    const double* rho = set_.get<double>("density").begin();
    const double* eps =
        set_.found("fluidFraction")
      ? set_.get<double>("fluidFraction").begin()
      : nullptr;
    const double lo = eos_.rho0*(1 - maxDensityVariation_);
    const double hi = eos_.rho0*(1 + maxDensityVariation_);

    std::size_t bad = n;
    #pragma omp parallel for reduction(min:bad) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        const double r = eps ? rho[i]/eps[i] : rho[i];
        if (!(r >= lo && r <= hi))
        {
            bad = std::min(bad, i);
        }
    }
    if (bad < n)
    {
        std::ostringstream os;
        os  << "density blow-up: particle " << set_.id()[bad] << " at "
            << str(x[bad]) << " has density " << rho[bad]
            << " kg/m^3, outside rho0 (1 +- " << maxDensityVariation_
            << ") = [" << lo << ", " << hi << "] (speed of sound "
            << eos_.c0 << " m/s too low, or time step too large?)";
        return os.str();
    }

    // Faster than sound: the weakly compressible liquid (Mach < 0.1 by
    // its c0) has broken down locally, whatever its density says yet
    const vec3* v = set_.velocity();
    const double c2 = eos_.c0*eos_.c0;
    std::size_t fast = n;
    #pragma omp parallel for reduction(min:fast) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(v[i].squaredNorm() <= c2))
        {
            fast = std::min(fast, i);
        }
    }
    if (fast < n)
    {
        std::ostringstream os;
        os  << "particle " << set_.id()[fast] << " at " << str(x[fast])
            << " moves at " << v[fast].norm() << " m/s, faster than the"
            << " speed of sound " << eos_.c0 << " m/s (the weakly"
            << " compressible liquid has broken down there)";
        return os.str();
    }

    forAll(walls_, w)
    {
        const wallMotion::pose p = walls_[w].motion().at(time_);
        std::size_t crossed = n;
        double dist = 0;
        #pragma omp parallel for reduction(min:crossed) schedule(static) if(n >= parallelThreshold)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (walls_[w].signedDistance(x[i], p) < 0)
            {
                crossed = std::min(crossed, i);
            }
        }
        if (crossed < n)
        {
            dist = walls_[w].signedDistance(x[crossed], p);
            std::ostringstream os;
            os  << "particle " << set_.id()[crossed] << " at "
                << str(x[crossed]) << " crossed wall '"
                << walls_[w].name() << "' (" << -dist
                << " m behind it)";
            return os.str();
        }
    }
    return std::string();
}


void Foam::slurry::particleModels::sph::saveState
(
    std::map<std::string, double>& s
) const
{
    s[set_.name() + ".sph.initialised"] = initialised_ ? 1 : 0;
    for (std::size_t w = 0; w < layouts_.size(); ++w)
    {
        const std::string key =
            set_.name() + ".sph.wall." + walls_[w].name() + ".";
        s[key + "spacing"] = layouts_[w].spacing;
        s[key + "firstDepth"] = layouts_[w].firstDepth;
        s[key + "stagger"] = layouts_[w].stagger;
        for (int k = 0; k < 3; ++k)
        {
            s[key + "offset" + char('x' + k)] = layouts_[w].offset[k];
        }
    }
}


void Foam::slurry::particleModels::sph::restoreState
(
    const std::map<std::string, double>& s
)
{
    const auto it = s.find(set_.name() + ".sph.initialised");
    initialised_ = (it != s.end() && it->second > 0);
    rebuild_ = true;
    layouts_.clear();
    forAll(walls_, w)
    {
        const std::string key =
            set_.name() + ".sph.wall." + walls_[w].name() + ".";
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


void Foam::slurry::particleModels::sph::wallSurfaces
(
    std::vector<vec3>& points,
    std::vector<std::vector<label>>& faces,
    std::vector<label>& index
) const
{
    forAll(walls_, w)
    {
        walls_[w].surface(points, faces);
        index.resize(faces.size(), label(w));
    }
}


void Foam::slurry::particleModels::sph::writeInfo(Ostream& os) const
{
    os  << "    model               " << typeName << " (constant/sphProperties)" << nl
        << "    kernel              " << kernels::names()[int(kernel_)].c_str()
        << ", support 2h = " << 2*h_ << " m" << nl
        << "    particleSpacing     " << dx_ << " m, h = " << h_ << " m" << nl
        << "    referenceDensity    " << eos_.rho0 << nl
        << "    speedOfSound        " << eos_.c0 << " m/s (Tait, gamma 7, B = "
        << eos_.B() << " Pa)" << nl
        << "    backgroundPressure  " << eos_.pBackground << nl
        << "    viscousTerm         "
        << (viscous_ == viscousForm::morris ? "morris" : "monaghanCleary")
        << ", prefactor " << xi_
        << " (calibration " << calibration_ << ")"
        << nl
        << "    wallVelocity        "
        << (morrisWallVelocity_ ? "morris (beta max 8)" : "adami") << nl
        << "    bodyForce           (" << bodyForce_[0] << ' ' << bodyForce_[1]
        << ' ' << bodyForce_[2] << ") m/s^2" << nl
        << "    wallRepulsion       ";
    if (repulsionDistance_ > 0)
    {
        os  << "distance " << repulsionDistance_ << " dx, strength "
            << repulsionStrength_ << " c0^2 (Monaghan 1994 form, powers 4-2)" << nl;
    }
    else
    {
        os  << "none" << nl;
    }
    os
        << "    shearRateCorrection "
        << (
               shearRateForm_ == shearRateForm::kernelGradient
             ? "kernelGradient (Bonet & Lok)"
             : shearRateForm_ == shearRateForm::quadraticFit
             ? "quadraticFit (least squares, wall no-slip points)"
             : shearRateForm_ == shearRateForm::cubicFit
             ? "cubicFit (least squares, wall no-slip points)"
             : "none"
           )
        << nl
        << "    densityDiffusion    " << delta_ << nl
        << "    maxDensityVariation " << maxDensityVariation_ << nl
        << "    timeStep            cfl " << cfl_ << ", viscous "
        << viscousNumber_ << ", force " << forceNumber_ << nl
        << "    neighbourSkin       " << list_->skin()/h_ << " h";
    if (list_->skin() < skinByH_*h_)
    {
        os  << " (" << skinByH_ << " h read, reduced to fit two cut-offs"
            << " in the periodic length)";
    }
    os  << ": Verlet list to 2h + skin = " << 2*h_ + list_->skin() << " m, "
        << (
               list_->skin() > 0
             ? "built again when a particle moved skin/2"
             : "built at every step"
           )
        << nl
        << "    rheology            ";
    rheology_->writeInfo(os);
    if (sector_)
    {
        os  << nl << "    periodicity         ";
        sector_->writeInfo(os);
    }
    os  << nl << "    walls               " << walls_.size()
        << ", dummy particles to " << wallDepth_ << " m behind each" << nl;
    forAll(walls_, w)
    {
        os  << "      " << walls_[w].name() << ": ";
        walls_[w].writeInfo(os);
        if (std::size_t(w) < layouts_.size())
        {
            const wall::dummyLayout& L = layouts_[w];
            os  << nl << "        dummy layers " << L.spacing/dx_
                << " dx apart, first " << L.firstDepth/dx_
                << " dx behind, offset (" << L.offset[0] << ' '
                << L.offset[1] << ' ' << L.offset[2] << ") dx"
                << (L.stagger ? ", staggered" : "");
        }
        os  << nl;
    }
}


bool Foam::slurry::particleModels::sph::loadOnWall
(
    const word& wallName,
    vec3& force,
    vec3& torque
) const
{
    for (label w = 0; w < walls_.size(); ++w)
    {
        if (walls_[w].name() == wallName)
        {
            const wallLoad& l = loads_[w];
            force = l.forcePressure + l.forceViscous;
            torque = l.torquePressure + l.torqueViscous;
            if (sector_)
            {
                // (the whole wall)
                sector_->wholeRingLoad(force, torque);
            }
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
