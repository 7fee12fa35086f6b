/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The suspension stress of sphDemCoupling: the solids fraction at every
    fluid particle, phi_a = (1 - eps_a)/S_a over the kernel's fill S_a
    (wallCorrection; else 1 - eps_a), and from it the relative viscosity
    and the carrier's shear-rate factor that the sph model mixes its
    viscosity from (suspensionViscosity, mixtureViscosity.H); the warning
    when the solids' lubrication would count the near field twice.

\*---------------------------------------------------------------------------*/

#include "sphDemCoupling.H"
#include "fluidFractionSweeps.H"
#include "particleFields.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::sphDemCoupling::kernelFill()
{
    const std::size_t nF = fluid_.size();
    const double* m = fluid_.get(fields::mass).begin();
    const double* rho = fluid_.get(fields::density).begin();
    // (a fresh start before the liquid's masses are set: the volumes
    // that fillParticles gave the particles)
    const double* V0 =
        fluid_.found(fields::volume) ? fluid_.get(fields::volume).begin()
      : nullptr;
    std::vector<double> V(nF);
    for (std::size_t a = 0; a < nF; ++a)
    {
        V[a] =
            m[a] > 0 && rho[a] > 0 ? m[a]/rho[a]
          : V0 ? V0[a]
          : 0;
    }
    // (2D: the kernel is 2D-normalised and V is per unit depth, as the
    // liquid's own volumes are)
    fluidImages_.copy(V.data(), fluidVolumeAll_);

    const vec3* xF = fluid_.position();
    const vec3* xAll = fluidImages_.x();
    const cellLinkedList& cells = *fluidCells_;
    const auto forFluid = [&](std::size_t a, const auto& visit)
    {
        cells.forNeighboursOfPoint
        (
            xF[a], xAll,
            [&](std::size_t b, const vec3&, double r2)
            {
                visit(b, std::sqrt(r2));
            }
        );
    };
    double* S = fluid_.get(fields::kernelFill).begin();
    kernel_->withKernel
    (
        [&](const auto& K)
        {
            kernelFillSweep(K, nF, fluidVolumeAll_.data(), forFluid, S);
            return 0;
        }
    );
}


void Foam::slurry::sphDemCoupling::suspensionFactors()
{
    const std::size_t nF = fluid_.size();
    const double* eps = fluid_.get(fields::fluidFraction).begin();
    phi_.resize(nF);
    if (suspension_.wallCorrection())
    {
        const double* S = fluid_.get(fields::kernelFill).begin();
        const bool due =
            nF > 0
         && (
                !(S[0] > 0)
             || runTime_.timeIndex() % suspension_.wallCorrectionInterval()
             == 0
            );
        if (due)
        {
            kernelFill();
        }
        for (std::size_t a = 0; a < nF; ++a)
        {
            // (the fill of a fluid particle's own volume bounds S below)
            phi_[a] = std::min((1 - eps[a])/std::max(S[a], 0.25), 1.0);
        }
    }
    else
    {
        for (std::size_t a = 0; a < nF; ++a)
        {
            phi_[a] = 1 - eps[a];
        }
    }
    suspension_.factors
    (
        phi_.data(), nF,
        fluid_.get(fields::relativeViscosity).begin(),
        fluid_.get(fields::shearRateFactor).begin()
    );
}


void Foam::slurry::sphDemCoupling::warnDoubleCounting() const
{
    // The solids' lubrication films are the near field that the
    // hydrodynamic laws hold already (their divergence at jamming)
    const word law = suspension_.lawName();
    if (!suspensionStress() || law == "Einstein")
    {
        return;
    }
    IOdictionary demDict
    (
        IOobject
        (
            "demProperties",
            runTime_.constant(),
            runTime_,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );
    if (demDict.found("lubrication", keyType::LITERAL))
    {
        WarningInFunction
            << "The solids' lubrication (" << demDict.name() << ") and the"
            << " liquid's relativeViscosity " << law << " ("
            << dict_.name() << ") both give the near-field stress of close"
            << " spheres: it is counted twice. With lubrication the liquid"
            << " takes the far field only: relativeViscosity Einstein" << endl;
    }
}


// ************************************************************************* //
