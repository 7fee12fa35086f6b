/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sph.H"
#include "monaghanCleary.H"
#include "morris.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "OSspecific.H"

#include <algorithm>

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


//- The settings of sphDict, after the check of the set's own entry
Foam::slurry::sphSettings readSettings
(
    const Foam::dictionary& setDict,
    const Foam::dictionary& sphDict,
    const Foam::slurry::solverContext& context
)
{
    Foam::slurry::input::checkEntries(setDict, {"model"});
    return Foam::slurry::sphSettings(sphDict, context);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::placeWalls(const scalar t)
{
    if (dummies_.place(t, context_.domain, settings_.sector.get()))
    {
        // A dummy came into the sector through a seam: its images change
        search_->invalidate();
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
    if (settings_.morrisWallVelocity() || settings_.wallRepulsion())
    {
        dummies_.measureFluidDistances(t, set_.position(), set_.size());
    }
    search_->search(set_.position(), set_.id(), set_.size());

    evaluate(v, rho);
    if (settings_.wallRepulsion())
    {
        dummies_.repel
        (
            t,
            set_.position(),
            set_.get<double>("mass").begin(),
            set_.get<vec3>("acceleration").begin(),
            set_.size(),
            settings_,
            loads_
        );
    }
    ++nEvaluations_;
}


void Foam::slurry::particleModels::sph::writeLoads(const scalar t)
{
    const PtrList<wall>& walls = dummies_.walls();
    if (walls.empty())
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
            << (settings_.dim == 2 ? " (2D: per metre of depth)" : "") << nl
            << "# torque about the wall's centre; p: pressure part,"
            << " v: viscous part; axial: torque component along the"
            << " motion axis (total)" << nl << "# Time";
        forAll(walls, w)
        {
            const word& n = walls[w].name();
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
    forAll(walls, w)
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
                   walls[w].motion().axis()
               );
    }
    os  << endl;
}


void Foam::slurry::particleModels::sph::wrapIntoSector()
{
    const sectorPeriodicity& sector = *settings_.sector;
    if (twoWayLiquid() && settings_.sector != context_.sector)
    {
        FatalIOErrorInFunction(sphDict_)
            << "Entry 'rotationalPeriodicity' in " << sphDict_.name()
            << ": the liquid is coupled to solids, which must share"
            << " the sector: give it in the domain of sphDemProperties"
            << " instead" << nl << exit(FatalIOError);
    }
    const std::size_t n = set_.size();
    vec3* x = set_.position();
    vec3* v = set_.velocity();
    vec3* a = set_.get<vec3>("acceleration").begin();
    for (std::size_t i = 0; i < n; ++i)
    {
        const int k = sector.wrap(x[i]);
        v[i] = sector.turned(v[i], k);
        a[i] = sector.turned(a[i], k);
    }
}


void Foam::slurry::particleModels::sph::setMasses()
{
    const std::size_t n = set_.size();
    const int dim = settings_.dim;
    double* m = set_.get<double>("mass").begin();
    const double* V = optionalField<double>("volume");
    const double V0 = std::pow(settings_.dx, dim);
    double volumeError = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(m[i] > 0))
        {
            m[i] = settings_.eos.rho0*(V ? V[i] : V0);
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
            << "' differ from particleSpacing^" << dim << " by up to "
            << 100*volumeError << " %: is particleSpacing in"
            << " constant/sphProperties the spacing of system/fillDict?"
            << endl;
    }
}


void Foam::slurry::particleModels::sph::setHydrostaticDensity()
{
    // p = rho0 g.(x - x_s) (superficial density eps rho with a coupling)
    const std::size_t n = set_.size();
    const taitEquation& eos = settings_.eos;
    const vec3* x = set_.position();
    double* rho = set_.get<double>("density").begin();
    const double* eps = fluidFraction();
    const vec3 g = gravity();
    for (std::size_t i = 0; i < n; ++i)
    {
        const double p = eos.rho0*g.dot(x[i] - settings_.surface);
        rho[i] = eos.density(p + eos.pBackground)*(eps ? eps[i] : 1.0);
    }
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
    settings_(readSettings(dict, sphDict_, context)),
    images_(settings_.sector),
    shearRate_(settings_),
    suspension_(false),
    initialised_(false),
    time_(0),
    nEvaluations_(0),
    nSolves_(0),
    nSolveIterations_(0)
{
    rheology_ = rheologyModel::New(rheologyDict_);

    search_.reset
    (
        new sphNeighbourSearch
        (
            context.domain, settings_.h, settings_.skinByH, sphDict_,
            dummies_, images_
        )
    );

    dummies_.read(sphDict_, context.domain);
    loads_.assign(dummies_.walls().size(), wallLoad());

    set_.add<double>("density", outputAndRestart, settings_.eos.rho0);
    set_.add<double>("mass", restart, 0.0);
    set_.add<vec3>("acceleration", restart, vec3::Zero());
    if (settings_.integration.implicit)
    {
        // (the last step's, from the viscous solve; 'acceleration' holds
        // the explicit rest)
        set_.add<vec3>("viscousAcceleration", restart, vec3::Zero());
    }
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
    reportViscousSolves();
    if (debug && search_)
    {
        const verletList& list = search_->list();
        Info<< "sph (" << set_.name().c_str() << "): "
            << search_->nSearches() << " neighbour searches, "
            << list.nBuilds() << " list builds (skin "
            << list.skin()/settings_.h << " h), "
            << search_->searchSeconds() << " s in the search, "
            << list.nPairs() << " pairs in the last list" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::start()
{
    const std::size_t n = set_.size();
    time_ = context_.runTime.value();
    search_->invalidate();

    if (!initialised_)
    {
        dummies_.clearLayouts();
    }
    checkStartState();
    if (settings_.sector)
    {
        wrapIntoSector();
    }
    dummies_.make(set_, settings_, context_.domain, sphDict_);
    search_->invalidate();

    setMasses();

    // A fresh start in hydrostatic equilibrium
    if (!initialised_ && settings_.hydrostatic)
    {
        setHydrostaticDensity();
    }

    // The coupling's suspension stress (its fields on the set), else the
    // viscosity of a Newtonian liquid is set once
    suspension_ =
        context_.coupling.fluid == &set_ && context_.coupling.suspensionStress;
    double* mu = set_.get<double>("viscosity").begin();
    if (suspension_)
    {
        // (a restart keeps the checkpoint's viscosity)
        if (!initialised_ && rheology_->isNewtonian())
        {
            mixViscosity(nullptr);
        }
    }
    else if (rheology_->isNewtonian())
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
    // (a coupling's reaction of the last step accelerates the liquid too)
    const vec3* fc = couplingForce();
    const double* m = set_.get<double>("mass").begin();
    double v2 = 0, a2 = 0;

    #pragma omp parallel for reduction(max:v2, a2) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        v2 = std::max(v2, v[i].squaredNorm());
        const vec3 ai = fc ? vec3(a[i] + fc[i]/m[i]) : a[i];
        a2 = std::max(a2, ai.squaredNorm());
    }
    v2 = std::max(v2, dummies_.maxSpeedSqr());

    // (the larger of the speeds of sound before and after new flow scales)
    const scalar h = settings_.h;
    const scalar c0 = std::max(settings_.eos.c0, pendingSoundSpeed());
    scalar dt = settings_.cfl*h/(c0 + std::sqrt(v2));
    if (!settings_.integration.implicit)
    {
        dt = min(dt, viscousTimeStep());
    }
    if (a2 > 0)
    {
        dt = min(dt, settings_.forceNumber*std::sqrt(h/std::sqrt(a2)));
    }
    return dt;
}


void Foam::slurry::particleModels::sph::evolve
(
    const scalar t,
    const scalar dt
)
{
    followFlowScale();

    const std::size_t n = set_.size();
    vec3* x = set_.position();
    vec3* v = set_.velocity();
    vec3* a = set_.get<vec3>("acceleration").begin();
    double* rho = set_.get<double>("density").begin();
    double* drho = set_.get<double>("densityRate").begin();
    const domainBox& box = context_.domain;
    const sectorPeriodicity* sector = settings_.sector.get();
    const double half = 0.5*dt;

    vEval_.resize(n);
    rhoEval_.resize(n);

    // The particles' reaction of a coupling, held over the step and given
    // half in each kick, so the liquid gets exactly the step's impulse
    const vec3* fc = couplingForce();
    const double* m = set_.get<double>("mass").begin();

    // (implicit: 'acceleration' is the explicit part, the predictor takes
    // the last step's viscous acceleration too)
    const vec3* aV =
        settings_.integration.implicit
      ? set_.get<vec3>("viscousAcceleration").begin()
      : nullptr;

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
        if (sector)
        {
            const int k = sector->wrap(x[i]);
            if (k != 0)
            {
                v[i] = sector->turned(v[i], k);
                a[i] = sector->turned(a[i], k);
                wrapped = true;
            }
        }
        vEval_[i] = v[i] + half*(aV ? vec3(a[i] + aV[i]) : a[i]);
        rhoEval_[i] = rho[i] + half*drho[i];
    }

    if (wrapped)
    {
        // (the images of the particle change: not a displacement)
        search_->invalidate();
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

    if (settings_.integration.implicit)
    {
        solveViscosity(dt);
    }

    if (context_.runTime.timeIndex() % settings_.loadInterval == 0)
    {
        writeLoads(time_);
    }
}


// ************************************************************************* //
