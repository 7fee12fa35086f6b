/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The implicit viscous step of the SPH model ('viscousIntegration
    implicit', viscousIntegration.H): after the leapfrog's kicks of the
    explicit forces, v^{n+1} from the backward-Euler system of the
    viscous sum (implicitViscousTerm) on the state of the step's
    evaluation (positions, densities, the dummies' state), with its
    viscosities (picardIterations 1) or those of the last solve's
    velocities (each further iteration: the shear rate and the mixture's
    viscosity again).  The solution's viscous acceleration is kept for the
    next step's predictor and for the restart, and its loads are added to
    the walls' (the force pass gave their pressure parts).  A solve that
    does not reach the tolerance stops the run through check().

\*---------------------------------------------------------------------------*/

#include "sph.H"
#include "implicitViscousTerm.H"
#include "monaghanCleary.H"
#include "morris.H"
#include "particleFields.H"
#include "Time.H"
#include "OSspecific.H"

#include <sstream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::solveViscosity(const scalar dt)
{
    switch (settings_.kernel)
    {
        case kernels::kernelType::wendlandC2:
            dispatchViscousSolve<kernels::wendlandC2>(dt);
            break;
        case kernels::kernelType::wendlandC4:
            dispatchViscousSolve<kernels::wendlandC4>(dt);
            break;
        case kernels::kernelType::cubicSpline:
            dispatchViscousSolve<kernels::cubicSpline>(dt);
            break;
    }
    writeSolverRecord(time_);
}


template<template<int> class Kernel>
void Foam::slurry::particleModels::sph::dispatchViscousSolve(const scalar dt)
{
    const bool morris = (settings_.viscous == viscousForm::morris);
    if (settings_.dim == 2)
    {
        const Kernel<2> K(settings_.h);
        morris
      ? viscousSolve<Kernel<2>, viscousTerms::morris>(K, dt)
      : viscousSolve<Kernel<2>, viscousTerms::monaghanCleary>(K, dt);
    }
    else
    {
        const Kernel<3> K(settings_.h);
        morris
      ? viscousSolve<Kernel<3>, viscousTerms::morris>(K, dt)
      : viscousSolve<Kernel<3>, viscousTerms::monaghanCleary>(K, dt);
    }
}


template<class Kernel, class Viscous>
void Foam::slurry::particleModels::sph::viscousSolve
(
    const Kernel& K,
    const scalar dt
)
{
    const std::size_t nF = set_.size();
    const viscousIntegration& vi = settings_.integration;
    vec3* v = set_.velocity();
    vec3* aV = set_.get<vec3>("viscousAcceleration").begin();
    const double* m = set_.get<double>("mass").begin();
    const minimumImage separation(context_.domain);

    vStar_.assign(v, v + nF);
    viscousRhs_.resize(nF);
    viscousSolution_.resize(nF);

    // The unknown is the increment v^{n+1} - v*, its first guess the last
    // step's viscous acceleration continued
    for (std::size_t a = 0; a < nF; ++a)
    {
        viscousSolution_[a] = dt*aV[a];
    }

    const conjugateGradientSolver cg(vi.tolerance, int(vi.maxIterations));
    const dummyFields dummies = dummies_.fields(nF);
    const double* P =
        images_.withImages(set_.get<double>("pressure").begin(), nF, pAll_);
    const forceConstants c = forceConstantsOf(K.support());
    const sphPairFields fluid
    {
        nF, nFluidAll(), search_->positions(), vEval_.data(), rhoEval_.data(),
        m
    };

    lastSolve_ = conjugateGradientSolver::result();
    lastSolve_.converged = true;
    for (label it = 0; it < vi.picardIterations; ++it)
    {
        if (it > 0)
        {
            // Picard: the viscosity of the last solve's velocities
            for (std::size_t a = 0; a < nF; ++a)
            {
                v[a] = vStar_[a] + viscousSolution_[a];
            }
            const vec3* vAll = images_.withImages(v, nF, vAll_);
            if (!rheology_->isNewtonian())
            {
                shearRatePass
                (
                    K, separation, vAll,
                    images_.withImages(rhoEval_.data(), nF, rhoAll_)
                );
            }
            if (suspension_)
            {
                mixViscosity
                (
                    rheology_->isNewtonian()
                  ? nullptr
                  : set_.get(fields::shearRate).begin()
                );
            }
        }
        const double* mu = images_.withImages
        (
            set_.get<double>("viscosity").begin(), nF, muAll_
        );
        const forceFields f = forceFieldsOf(P, mu);
        const implicitViscousTerm<Kernel, Viscous> A
        (
            K, search_->list(), separation, fluid, dummies, images_, f, c, dt,
            viscousPairs_
        );
        A.rightHandSide(vStar_.data(), viscousRhs_.data());
        const conjugateGradientSolver::result r = cg.solve
        (
            A,
            viscousRhs_[0].data(),
            viscousSolution_[0].data()
        );
        lastSolve_.iterations += r.iterations;
        lastSolve_.residual = std::max(lastSolve_.residual, r.residual);
        lastSolve_.converged = lastSolve_.converged && r.converged;
        nSolveIterations_ += r.iterations;
        ++nSolves_;

        if (!r.converged && viscousFailure_.empty())
        {
            std::ostringstream os;
            os  << "implicit viscosity did not converge at step "
                << context_.runTime.timeIndex() << " (t = " << time_
                << " s, Picard iteration " << it + 1 << "): relative"
                << " residual " << r.residual << " after " << r.iterations
                << " conjugate-gradient iterations, tolerance "
                << vi.tolerance << " (implicitCoeffs in "
                << sphDict_.name() << ": maxIterations "
                << vi.maxIterations << "; or a smaller time step)";
            viscousFailure_ = os.str();
        }

        if (it + 1 == vi.picardIterations)
        {
            // The step's velocities, viscous acceleration and loads
            for (std::size_t a = 0; a < nF; ++a)
            {
                v[a] = vStar_[a] + viscousSolution_[a];
            }
            A.acceleration(v, aV);
            A.addWallLoads(v, f, loads_);
        }
    }
}


void Foam::slurry::particleModels::sph::writeSolverRecord(const scalar t)
{
    if (!solverFile_)
    {
        const Time& runTime = context_.runTime;
        const fileName dir =
            runTime.path()/"postProcessing"/"viscousSolver"
           /runTime.timeName(runTime.startTime().value());
        mkDir(dir);
        solverFile_.reset(new OFstream(dir/"viscousSolver.dat"));
        *solverFile_
            << "# Implicit viscosity of set '" << set_.name().c_str()
            << "': per step the conjugate-gradient iterations of its "
            << settings_.integration.picardIterations
            << " solve(s) and the largest final relative residual" << nl
            << "# Time step iterations residual" << endl;
        solverFile_->precision(10);
    }
    // (flushed every 100 steps and at the end: a line per step costs no
    // system call)
    const label step = context_.runTime.timeIndex();
    *solverFile_
        << t << ' ' << step << ' ' << lastSolve_.iterations << ' '
        << lastSolve_.residual << '\n';
    if (step % 100 == 0)
    {
        solverFile_->flush();
    }
}


Foam::scalar Foam::slurry::particleModels::sph::viscousTimeStep() const
{
    // (coupled: the viscous term divides by the superficial density
    // eps rho, so the liquid diffuses momentum at mu/(eps rho))
    const std::size_t n = set_.size();
    const double* mu = set_.get<double>("viscosity").begin();
    const double* eps = fluidFraction();
    double muMax = 0;
    #pragma omp parallel for reduction(max:muMax) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        muMax = std::max(muMax, eps ? mu[i]/eps[i] : mu[i]);
    }
    if (!(muMax > 0))
    {
        return VGREAT;
    }
    // The viscous operator's slowest-decaying mode sets the step
    const scalar modeFactor =
        settings_.viscous == viscousForm::morris
      ? viscousTerms::morris::modeFactor
      : viscousTerms::monaghanCleary::modeFactor;
    const scalar h = settings_.h;
    return settings_.viscousNumber*settings_.eos.rho0*h*h/(modeFactor*muMax);
}


void Foam::slurry::particleModels::sph::reportViscousSolves() const
{
    if (nSolves_ > 0)
    {
        Info<< "sph (" << set_.name().c_str() << "): implicit viscosity, "
            << nSolves_ << " solves, " << nSolveIterations_
            << " conjugate-gradient iterations ("
            << double(nSolveIterations_)/nSolves_ << " per solve); per step"
            << " in postProcessing/viscousSolver" << endl;
    }
}


// ************************************************************************* //
