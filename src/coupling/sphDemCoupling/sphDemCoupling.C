/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphDemCoupling.H"
#include "inputChecks.H"
#include "fluidFractionSweeps.H"
#include "particleFields.H"
#include "mathematicalConstants.H"
#include "OSspecific.H"

#include <chrono>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::slurry::particleSet& Foam::slurry::sphDemCoupling::findSet
(
    std::vector<std::unique_ptr<particleSet>>& sets,
    const dictionary& dict,
    const word& key
)
{
    const word name = dict.get<word>(key);
    wordList names;
    for (auto& s : sets)
    {
        if (s->name() == name)
        {
            return *s;
        }
        names.append(word(s->name()));
    }
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << " " << name << "' in dictionary "
        << dict.name() << ": no particle set of that name in"
        << " sphDemProperties; the sets are " << flatOutput(names) << nl
        << exit(FatalIOError);
    return *sets.front();
}


void Foam::slurry::sphDemCoupling::search()
{
    const double rc = kernel_->support();
    if (!fluidCells_)
    {
        try
        {
            fluidCells_.reset(new cellLinkedList(domain_, rc));
            solidCells_.reset(new cellLinkedList(domain_, rc));
        }
        catch (const std::exception& err)
        {
            FatalIOErrorInFunction(dict_)
                << "Coupling search with support 2 h_c = " << rc << " m: "
                << err.what() << nl << exit(FatalIOError);
        }
    }
    // (with a sector: the particles and their images within the support)
    fluidImages_.choose(fluid_.position(), fluid_.size(), rc);
    solidImages_.choose(solids_.position(), solids_.size(), rc);
    fluidCells_->build(fluidImages_.x(), fluidImages_.size());
    solidCells_->build(solidImages_.x(), solidImages_.size());
}


void Foam::slurry::sphDemCoupling::updateVolumes()
{
    const std::size_t nS = solids_.size();
    const double* R = solids_.get<double>("radius").begin();
    volume_.resize(nS);
    sphereVolume_.resize(nS);
    for (std::size_t i = 0; i < nS; ++i)
    {
        sphereVolume_[i] = 4.0/3.0*constant::mathematical::pi*std::pow(R[i], 3);
        volume_[i] = sphereVolume_[i]/depth_;
    }
}


void Foam::slurry::sphDemCoupling::fluidFraction()
{
    // (the solids and their images, as the cells were built on)
    solidImages_.copy(volume_.data(), volumeAll_);
    const vec3* xF = fluid_.position();
    const vec3* xS = solidImages_.x();
    const cellLinkedList& cells = *solidCells_;
    const auto forSolid = [&](std::size_t a, const auto& visit)
    {
        cells.forNeighboursOfPoint
        (
            xF[a], xS,
            [&](std::size_t i, const vec3&, double r2)
            {
                visit(i, std::sqrt(r2));
            }
        );
    };
    nClipped_ = kernel_->withKernel
    (
        [&](const auto& K)
        {
            return fluidFractionSweep
            (
                K, kernel_->epsMin(), fluid_.size(), volumeAll_.data(),
                forSolid, fluid_.get<double>("fluidFraction").begin()
            );
        }
    );
    if (suspensionStress())
    {
        suspensionFactors();
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::sphDemCoupling::sphDemCoupling
(
    const Time& runTime,
    const domainBox& domain,
    std::vector<std::unique_ptr<particleSet>>& sets,
    const std::shared_ptr<const sectorPeriodicity>& sector
)
:
    dict_
    (
        IOobject
        (
            "couplingProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    domain_(domain),
    mode_
    (
        input::readChoice(dict_, "coupling", {"none", "oneWay", "twoWay"})
     == "oneWay"
      ? mode::oneWay
      : mode::twoWay
    ),
    fluid_(findSet(sets, dict_, "fluid")),
    solids_(findSet(sets, dict_, "solids")),
    drag_(dragModel::New(dict_)),
    suspension_
    (
        input::optionalSubDict(dict_, "suspensionStress")
      ? dict_.subDict("suspensionStress") : dictionary()
    ),
    runTime_(runTime),
    sector_(sector),
    fluidImages_(sector.get()),
    solidImages_(sector.get()),
    depth_(1),
    nOrphans_(0),
    nClipped_(0),
    seconds_(0)
{
    input::checkEntries
    (
        dict_,
        {
            "coupling", "fluid", "solids", "dragModel", "dragViscosity",
            "fluidFraction", "depth", "suspensionStress"
        },
        true
    );
    if
    (
        dict_.found("dragViscosity")
     && input::readChoice(dict_, "dragViscosity", {"local", "slip"}) == "slip"
    )
    {
        IOdictionary rheologyDict
        (
            IOobject
            (
                "rheologyProperties",
                runTime.constant(),
                runTime,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        slipRheology_ = rheologyModel::New(rheologyDict);
    }
    if (domain.dimension() == 2)
    {
        depth_ = input::readPositive
        (
            dict_, "depth", "thickness of the solids' layer of a 2D case [m]"
        );
    }
    else if (dict_.found("depth"))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'depth' in dictionary " << dict_.name()
            << " is for 2D cases only (this case is 3D)" << nl
            << exit(FatalIOError);
    }
    if (&fluid_ == &solids_)
    {
        FatalIOErrorInFunction(dict_)
            << "Entries 'fluid' and 'solids' in dictionary " << dict_.name()
            << " name the same particle set" << nl << exit(FatalIOError);
    }
    for (const char* f : {"mass", "density", "pressure", "viscosity"})
    {
        if (!fluid_.found(f))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'fluid " << fluid_.name().c_str() << "' in"
                << " dictionary " << dict_.name() << ": the set has no field '"
                << f << "': is its model sph?" << nl << exit(FatalIOError);
        }
    }
    if (!solids_.found("radius"))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'solids " << solids_.name().c_str() << "' in"
            << " dictionary " << dict_.name() << ": the set has no field"
            << " 'radius': is its model dem?" << nl << exit(FatalIOError);
    }

    // Fields the models read (absent: uncoupled)
    solids_.add<vec3>("fluidForce", output, vec3::Zero());
    solids_.add<double>("dragCoefficient", noFlags, 0.0);
    solids_.add<vec3>("fluidVelocity", outputAndRestart, vec3::Zero());
    solids_.add<vec3>("dragForce", outputAndRestart, vec3::Zero());
    solids_.add<vec3>("fluidForceLast", restart, vec3::Zero());
    solids_.add<double>("fluidFraction", output, 1.0);
    if (mode_ == mode::twoWay)
    {
        fluid_.add<double>("fluidFraction", output, 1.0);
        // (restart: the liquid's step limit of the next step reads it)
        fluid_.add<vec3>("couplingForce", restart, vec3::Zero());
        // The liquid's own density at the solids: with their fluid
        // fraction, the mass ratio of solids to liquid of the DEM model's
        // semi-implicit exchange (the liquid round a sphere gives up the
        // momentum the sphere gains)
        solids_.add<double>("fluidDensity", noFlags, 0.0);
    }
    warnDoubleCounting();
    if (suspensionStress())
    {
        // (the sph model mixes its viscosity from them; restart: the drag
        // of the first step reads the carrier's viscosity)
        fluid_.add(fields::relativeViscosity, output, 1.0);
        fluid_.add(fields::shearRateFactor, noFlags, 1.0);
        fluid_.add(fields::carrierViscosity, outputAndRestart, 0.0);
        fluid_.add(fields::kernelFill, restart, 0.0);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::slurry::sphDemCoupling::present(const Time& runTime)
{
    const fileName file =
        runTime.path()/runTime.constant()/"couplingProperties";
    if (!isFile(file))
    {
        return false;
    }
    IOdictionary d
    (
        IOobject
        (
            "couplingProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    return
        input::readChoice(d, "coupling", {"none", "oneWay", "twoWay"})
     != "none";
}


void Foam::slurry::sphDemCoupling::start(const bool freshStart)
{
    // The kernel width may scale with the largest solid diameter
    const std::size_t nS = solids_.size();
    const double* R = solids_.get<double>("radius").begin();
    double dMax = 0;
    for (std::size_t i = 0; i < nS; ++i)
    {
        dMax = max(dMax, 2*R[i]);
    }
    kernel_.reset
    (
        new couplingKernel
        (
            input::subDict(dict_, "fluidFraction"),
            domain_.dimension(),
            dMax
        )
    );

    updateVolumes();

    if (mode_ == mode::twoWay)
    {
        search();
        fluidFraction();
        if (freshStart)
        {
            // The liquid at its own density: superficial density and mass
            // scaled by eps
            const std::size_t nF = fluid_.size();
            const double* eps = fluid_.get<double>("fluidFraction").begin();
            double* rho = fluid_.get<double>("density").begin();
            double* m = fluid_.get<double>("mass").begin();
            const double* V =
                fluid_.found("volume")
              ? fluid_.get<double>("volume").begin()
              : nullptr;
            for (std::size_t a = 0; a < nF; ++a)
            {
                if (!(m[a] > 0))
                {
                    if (!V)
                    {
                        FatalIOErrorInFunction(dict_)
                            << "The fluid set '" << fluid_.name().c_str()
                            << "' has no 'volume' field to give its"
                            << " particles their mass (fillParticles"
                            << " writes it)" << nl << exit(FatalIOError);
                    }
                    m[a] = rho[a]*V[a]*eps[a];
                }
                rho[a] *= eps[a];
            }
        }
    }
}


void Foam::slurry::sphDemCoupling::beforeStep()
{
    const auto t0 = std::chrono::steady_clock::now();

    // Volumes follow the radii (a sort permutes the set)
    const std::size_t nS = solids_.size();
    const double* R = solids_.get<double>("radius").begin();
    updateVolumes();

    search();
    if (mode_ == mode::twoWay)
    {
        fluidFraction();
    }

    // The liquid and its images: positions, turned velocities, and the
    // particle of each for the scalar fields
    const vec3* xF = fluidImages_.x();
    const std::uint32_t* src = fluidImages_.index();
    fluidImages_.turnedCopy(fluid_.velocity(), fluidVelocityAll_);
    const vec3* uF = fluidVelocityAll_.data();
    const double* mF = fluid_.get<double>("mass").begin();
    const double* rhoF = fluid_.get<double>("density").begin();
    const double* pF = fluid_.get<double>("pressure").begin();
    // (the drag: the carrier's own viscosity, not the mixture's)
    const double* muF =
        suspensionStress()
      ? fluid_.get(fields::carrierViscosity).begin()
      : fluid_.get(fields::viscosity).begin();
    const double* epsF =
        (mode_ == mode::twoWay)
      ? fluid_.get<double>("fluidFraction").begin()
      : nullptr;

    const vec3* xS = solids_.position();
    const vec3* vS = solids_.velocity();
    vec3* Fp = solids_.get<vec3>("fluidForce").begin();
    double* beta = solids_.get<double>("dragCoefficient").begin();
    vec3* uAt = solids_.get<vec3>("fluidVelocity").begin();
    double* epsAt = solids_.get<double>("fluidFraction").begin();
    double* rhoAt =
        (mode_ == mode::twoWay)
      ? solids_.get<double>("fluidDensity").begin()
      : nullptr;
    const double* V = sphereVolume_.data();
    invNorm_.assign(nS, 0);
    double* invNorm = invNorm_.data();
    const cellLinkedList& cells = *fluidCells_;
    const dragModel& drag = *drag_;
    const rheologyModel* slip = slipRheology_.get();

    std::size_t orphans = 0;
    kernel_->withKernel
    (
        [&](const auto& K)
        {
            #pragma omp parallel for reduction(+:orphans) schedule(static) if(nS >= neighbourThreshold)
            for (std::size_t i = 0; i < nS; ++i)
            {
                // Shepard sums of the liquid at the particle
                double sW = 0, sEps = 0, sRho = 0, sMu = 0, sP = 0;
                vec3 sU = vec3::Zero();
                cells.forNeighboursOfPoint
                (
                    xS[i], xF,
                    [&](std::size_t k, const vec3&, double r2)
                    {
                        const std::size_t a = src[k];
                        const double W = K.W(std::sqrt(r2));
                        const double e = epsF ? epsF[a] : 1.0;
                        sW += W;
                        sEps += W*e;
                        sRho += W*rhoF[a]/e;
                        sMu += W*muF[a];
                        sP += W*pF[a];
                        sU += W*uF[k];
                    }
                );
                if (!(sW > 0))
                {
                    ++orphans;
                    Fp[i].setZero();
                    beta[i] = 0;
                    uAt[i].setZero();
                    epsAt[i] = 1;
                    if (rhoAt)
                    {
                        rhoAt[i] = 0;
                    }
                    continue;
                }
                const double iw = 1/sW;
                invNorm[i] = iw;
                const double eps = sEps*iw;
                const double rho = sRho*iw;
                const double mu = sMu*iw;
                const double p = sP*iw;
                const vec3 u = iw*sU;

                // Pressure gradient, difference form (exact for a
                // constant field), volumes m/(eps rho) of the liquid
                vec3 gradP = vec3::Zero();
                cells.forNeighboursOfPoint
                (
                    xS[i], xF,
                    [&](std::size_t k, const vec3& d, double r2)
                    {
                        const std::size_t a = src[k];
                        const double Va = mF[a]/rhoF[a];
                        gradP += (Va*(pF[a] - p)*K.F(std::sqrt(r2)))*d;
                    }
                );
                // (d = x_i - x_a: grad_i W = F d)

                Fp[i] = -V[i]*gradP;
                epsAt[i] = eps;
                if (rhoAt)
                {
                    rhoAt[i] = rho;
                }
                uAt[i] = u;
                const double dI = 2*R[i];
                const double ur = (u - vS[i]).norm();
                beta[i] = drag.betaNoCheck
                (
                    dI, eps, rho,
                    slip ? slip->viscosity(ur/dI) : mu,
                    ur
                );
            }
            return 0;
        }
    );
    nOrphans_ = orphans;
    if (orphans > 0)
    {
        WarningInFunction
            << orphans << " particles of '" << solids_.name().c_str()
            << "' have no liquid within 2 h_c = " << kernel_->support()
            << " m: no fluid force on them" << endl;
    }
    seconds_ += secondsSince(t0);
}


void Foam::slurry::sphDemCoupling::afterSolids()
{
    if (mode_ != mode::twoWay)
    {
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();

    // The impulse of all fluid forces in the solids' step, over its
    // length, per unit depth of the liquid in 2D
    const std::size_t nS = solids_.size();
    const vec3* J = solids_.get<vec3>("dragForce").begin();
    reaction_.resize(nS);
    for (std::size_t i = 0; i < nS; ++i)
    {
        reaction_[i] = J[i]/depth_;
    }

    // Spread with the weights of beforeStep (the solids' positions then,
    // and their images then, the reaction turned with them): the same
    // pairs and kernel values, so sum_a f_a = -sum_i F_i
    solidImages_.turnedCopy(reaction_.data(), reactionAll_);
    solidImages_.copy(invNorm_.data(), invNormAll_);
    const vec3* xF = fluid_.position();
    const vec3* xs0 = solidImages_.x();
    const cellLinkedList& cells = *solidCells_;
    const auto forSolid = [&](std::size_t a, const auto& visit)
    {
        cells.forNeighboursOfPoint
        (
            xF[a], xs0,
            [&](std::size_t i, const vec3&, double r2)
            {
                visit(i, std::sqrt(r2));
            }
        );
    };
    kernel_->withKernel
    (
        [&](const auto& K)
        {
            spreadReactionSweep
            (
                K, fluid_.size(), invNormAll_.data(), reactionAll_.data(),
                forSolid, fluid_.get<vec3>("couplingForce").begin()
            );
            return 0;
        }
    );
    seconds_ += secondsSince(t0);
}


void Foam::slurry::sphDemCoupling::writeInfo(Ostream& os) const
{
    os  << "Coupling (" << dict_.name() << "): "
        << (mode_ == mode::twoWay ? "twoWay" : "oneWay") << ", fluid '"
        << fluid_.name().c_str() << "', solids '" << solids_.name().c_str()
        << "'" << nl;
    drag_->writeInfo(os);
    os  << "    dragViscosity: "
        << (slipRheology_ ? "slip (rheology at |u_r|/d)" : "local (the liquid's)")
        << nl;
    if (kernel_)
    {
        os  << "    fluidFraction: kernel " << kernel_->kernelName()
            << ", h_c " << kernel_->h() << " m (support "
            << kernel_->support() << " m), epsMin " << kernel_->epsMin()
            << nl;
    }
    if (mode_ == mode::twoWay)
    {
        os  << "    ";
        suspension_.writeInfo(os);
    }
    if (domain_.dimension() == 2)
    {
        os  << "    2D: solids' layer depth " << depth_ << " m" << nl;
    }
    if (sector_)
    {
        os  << "    rotational periodicity: the searches see the images of"
            << " both sets across the seams (" << fluidImages_.size()
            - fluid_.size() << " of the liquid, " << solidImages_.size()
            - solids_.size() << " of the solids)" << nl;
    }
}


// ************************************************************************* //
