/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The particle sweeps of the SPH model, templated on the kernel and the
    dimension (dispatched once per evaluation): wall extrapolation
    (dummyWalls), shear rate (shearRateEstimate), the mixture's viscosity
    with the coupling's suspension stress (mixtureViscosity), and the
    continuity and momentum sums (sphForcePass, on the selected viscous
    term).

\*---------------------------------------------------------------------------*/

#include "sph.H"
#include "liquidPressure.H"
#include "sphForcePass.H"
#include "monaghanCleary.H"
#include "morris.H"
#include "inviscid.H"
#include "mixtureViscosity.H"
#include "particleFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::mixViscosity(const scalar* gammaDot)
{
    const std::size_t n = set_.size();
    suspensionShare_.resize(n);
    const mixtureFields f
    {
        set_.get(fields::relativeViscosity).begin(),
        set_.get(fields::shearRateFactor).begin(),
        set_.get(fields::carrierViscosity).begin(),
        suspensionShare_.data()
    };
    mixtureViscosity
    (
        *rheology_, gammaDot, f, n, set_.get(fields::viscosity).begin(),
        mixtureScratch_
    );
    if (gammaDot)
    {
        shearRate_.mixWallViscosity
        (
            *rheology_, f.relativeViscosity, f.shearRateFactor, n
        );
    }
}


void Foam::slurry::particleModels::sph::evaluate
(
    const vec3* v,
    const scalar* rho
)
{
    switch (settings_.kernel)
    {
        case kernels::kernelType::wendlandC2:
            dispatch<kernels::wendlandC2>(v, rho);
            break;
        case kernels::kernelType::wendlandC4:
            dispatch<kernels::wendlandC4>(v, rho);
            break;
        case kernels::kernelType::cubicSpline:
            dispatch<kernels::cubicSpline>(v, rho);
            break;
    }
}


template<template<int> class Kernel>
void Foam::slurry::particleModels::sph::dispatch
(
    const vec3* v,
    const scalar* rho
)
{
    // With rotational periodicity the images' data follow their sources'
    const std::size_t nF = set_.size();
    v = images_.withImages(v, nF, vAll_);
    rho = images_.withImages(rho, nF, rhoAll_);

    if (settings_.dim == 2)
    {
        sweeps(Kernel<2>(settings_.h), v, rho);
    }
    else
    {
        sweeps(Kernel<3>(settings_.h), v, rho);
    }
}


template<class Kernel>
void Foam::slurry::particleModels::sph::sweeps
(
    const Kernel& K,
    const vec3* v,
    const scalar* rho
)
{
    const minimumImage separation(context_.domain);
    wallPass(K, separation, v, rho);
    if (!rheology_->isNewtonian())
    {
        shearRatePass(K, separation, v, rho);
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
    forcePass(K, separation, v, rho);
}


template<class Kernel>
void Foam::slurry::particleModels::sph::wallPass
(
    const Kernel& K,
    const minimumImage& separation,
    const vec3* v,
    const scalar* rho
)
{
    const std::size_t nF = set_.size();
    double* P = set_.get<double>("pressure").begin();
    const double* eps = fluidFraction();
    liquidPressure(settings_.eos, rho, eps, nF, P);

    const fluidSample fluid
    {
        nFluidAll(),
        search_->positions(),
        v,
        rho,
        images_.withImages(P, nF, pAll_)
    };
    dummies_.extrapolate
    (
        K, search_->list(), separation, fluid, gravity(), settings_.eos
    );
    if (settings_.sector)
    {
        dummies_.updateImages(images_);
    }
}


template<class Kernel>
void Foam::slurry::particleModels::sph::shearRatePass
(
    const Kernel& K,
    const minimumImage& separation,
    const vec3* v,
    const scalar* rho
)
{
    const std::size_t nF = set_.size();
    const sphPairFields fluid
    {
        nF,
        nFluidAll(),
        search_->positions(),
        v,
        rho,
        images_.withImages(set_.get<double>("mass").begin(), nF, massAll_)
    };
    shearRate_.correct
    (
        K,
        search_->list(),
        separation,
        fluid,
        dummies_.fields(nF),
        dummies_.walls().size(),
        *rheology_,
        set_.get<double>("shearRate").begin(),
        set_.get<double>("viscosity").begin()
    );
}


void Foam::slurry::particleModels::sph::pairTerms
(
    const scalar* P,
    const scalar* rho,
    const scalar* m
)
{
    // Per particle once, not per pair: p/rho^2 and m/rho (fluid with its
    // images, then the dummies), so that a pair costs two divisions (the
    // harmonic mean and 1/(r^2 + eta^2)) instead of four
    const std::size_t nFA = nFluidAll();
    const dummyFields W = dummies_.fields(set_.size());
    const std::size_t nW = dummies_.positions().size();
    pOverRho2_.resize(nFA + nW);
    mOverRho_.resize(nFA + nW);
    double* pr2 = pOverRho2_.data();
    double* mr = mOverRho_.data();
    #pragma omp parallel for schedule(static) if(nFA >= neighbourThreshold)
    for (std::size_t b = 0; b < nFA; ++b)
    {
        pr2[b] = P[b]/(rho[b]*rho[b]);
        mr[b] = m[b]/rho[b];
    }
    for (std::size_t w = 0; w < nW; ++w)
    {
        pr2[nFA + w] = W.p[w]/(W.rho[w]*W.rho[w]);
        mr[nFA + w] = W.mass[w]/W.rho[w];
    }
}


Foam::slurry::forceConstants
Foam::slurry::particleModels::sph::forceConstantsOf
(
    const scalar support
) const
{
    // With a coupling the density is the superficial one, eps rho, which
    // varies with the solids and not with the pressure: the pressure term
    // takes the volume form (p_a + p_b)/(rho_a rho_b), whose sum vanishes
    // for a uniform pressure whatever eps (the form p/rho^2 would push the
    // liquid along grad eps by p grad(eps rho)/(eps rho)^2)
    const sphSettings& s = settings_;
    return forceConstants
    {
        gravity(),
        0.01*s.h*s.h,
        s.xi,
        2*s.delta*s.h*s.eos.c0,
        s.morrisWallVelocity(),
        s.betaMax,
        0.01*s.dx,
        support*support,
        twoWayLiquid()
    };
}


Foam::slurry::forceFields Foam::slurry::particleModels::sph::forceFieldsOf
(
    const scalar* P,
    const scalar* mu
)
{
    const PtrList<wall>& walls = dummies_.walls();
    const label nWalls = walls.size();
    wallCentres_.resize(nWalls);
    for (label w = 0; w < nWalls; ++w)
    {
        wallCentres_[w] = walls[w].torqueCentre();
    }
    return forceFields
    {
        P,
        mu,
        pOverRho2_.data(),
        mOverRho_.data(),
        fluidFraction(),
        // quadraticFit, cubicFit: a dummy carries the viscosity of the
        // wall shear rate of the fit (else that of the fluid particle)
        shearRate_.wallViscosity(nWalls, set_.size()),
        wallCentres_.data(),
        suspension_ ? suspensionShare_.data() : nullptr
    };
}


template<class Kernel>
void Foam::slurry::particleModels::sph::forcePass
(
    const Kernel& K,
    const minimumImage& separation,
    const vec3* v,
    const scalar* rho
)
{
    const std::size_t nF = set_.size();
    const double* m =
        images_.withImages(set_.get<double>("mass").begin(), nF, massAll_);
    const double* P =
        images_.withImages(set_.get<double>("pressure").begin(), nF, pAll_);
    const double* mu =
        images_.withImages(set_.get<double>("viscosity").begin(), nF, muAll_);
    const label nWalls = dummies_.walls().size();

    pairTerms(P, rho, m);
    const forceConstants c = forceConstantsOf(K.support());
    const forceFields fields = forceFieldsOf(P, mu);
    const sphPairFields fluid
    {
        nF, nFluidAll(), search_->positions(), v, rho, m
    };
    const dummyFields dummies = dummies_.fields(nF);
    vec3* acc = set_.get<vec3>("acceleration").begin();
    double* drho = set_.get<double>("densityRate").begin();

    if (settings_.integration.implicit)
    {
        // (the viscous term follows the kicks: sphViscousSolve.C)
        sphForcePass<Kernel, viscousTerms::inviscid>
        (
            K, search_->list(), separation, fluid, dummies, fields, c
        ).evaluate(acc, drho, nWalls, loads_);
    }
    else if (settings_.viscous == viscousForm::morris)
    {
        sphForcePass<Kernel, viscousTerms::morris>
        (
            K, search_->list(), separation, fluid, dummies, fields, c
        ).evaluate(acc, drho, nWalls, loads_);
    }
    else
    {
        sphForcePass<Kernel, viscousTerms::monaghanCleary>
        (
            K, search_->list(), separation, fluid, dummies, fields, c
        ).evaluate(acc, drho, nWalls, loads_);
    }
}


// ************************************************************************* //
