/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "suspensionViscosity.H"
#include "inputChecks.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::suspensionViscosity::suspensionViscosity
(
    const dictionary& dict
)
:
    law_(),
    amplified_(true),
    maxRatio_(100),
    phiCap_(1),
    wallCorrection_(true),
    wallCorrectionInterval_(10)
{
    input::checkEntries
    (
        dict,
        {
            "relativeViscosity", "carrierShearRate", "maxRelativeViscosity",
            "wallCorrection", "wallCorrectionInterval"
        },
        true
    );
    const word law
    (
        dict.getOrDefault<word>
        (
            "relativeViscosity", "BoyerHydrodynamic", keyType::LITERAL
        )
    );
    if (law == "none")
    {
        return;
    }
    if (dict.found("relativeViscosity", keyType::LITERAL))
    {
        law_ = relativeViscosityModel::New(dict);
    }
    else
    {
        dictionary withDefault(dict);
        withDefault.add("relativeViscosity", law);
        law_ = relativeViscosityModel::New(withDefault);
    }

    if (dict.found("carrierShearRate", keyType::LITERAL))
    {
        amplified_ =
            input::readChoice
            (
                dict, "carrierShearRate", {"amplified", "bulk"}
            ) == "amplified";
    }
    wallCorrection_ =
        dict.getOrDefault<bool>("wallCorrection", true, keyType::LITERAL);
    if (dict.found("wallCorrectionInterval", keyType::LITERAL))
    {
        wallCorrectionInterval_ = input::readLabelAtLeast
        (
            dict, "wallCorrectionInterval", 1,
            "steps between evaluations of the kernel's fill"
        );
    }
    maxRatio_ =
        input::readInRangeOrDefault
        (
            dict, "maxRelativeViscosity", 1, 1e6, 100,
            "cap of the relative viscosity [-]"
        );

    // The largest phi below the law's divergence whose mu_r is the cap
    const double phiMax = std::min(law_->phiMax(), 0.999);
    double lo = 0, hi = phiMax;
    if ((*law_)(std::nextafter(phiMax, 0.0)) <= maxRatio_)
    {
        lo = phiMax;
    }
    else
    {
        for (int it = 0; it < 200 && hi - lo > 1e-15; ++it)
        {
            const double mid = 0.5*(lo + hi);
            ((*law_)(mid) < maxRatio_ ? lo : hi) = mid;
        }
    }
    phiCap_ = lo;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::slurry::suspensionViscosity::ratio(const double phi) const
{
    if (!law_.valid() || phi <= 0)
    {
        return 1;
    }
    return std::min((*law_)(std::min(phi, phiCap_)), maxRatio_);
}


double Foam::slurry::suspensionViscosity::shearRateFactor
(
    const double phi
) const
{
    if (!amplified_ || !law_.valid() || phi <= 0)
    {
        return 1;
    }
    const double p = std::min(phi, phiCap_);
    return std::sqrt(ratio(p)/(1 - p));
}


void Foam::slurry::suspensionViscosity::factors
(
    const double* phi,
    const std::size_t n,
    double* r,
    double* X
) const
{
    #pragma omp parallel for schedule(static) if (n > 4096)
    for (std::size_t a = 0; a < n; ++a)
    {
        r[a] = ratio(phi[a]);
        X[a] = shearRateFactor(phi[a]);
    }
}


void Foam::slurry::suspensionViscosity::writeInfo(Ostream& os) const
{
    os  << "suspension stress: ";
    if (!law_.valid())
    {
        os  << "none (the solids add no stress of their own)" << nl;
        return;
    }
    law_->writeInfo(os);
    os  << nl << "    carrier at the "
        << (amplified_ ? "amplified shear rate sqrt(mu_r/(1 - phi)) x"
                       : "bulk shear rate")
        << " (Chateau, Ovarlez & Trung 2008), mu_r capped at " << maxRatio_
        << " (phi " << phiCap_ << ")" << nl
        << "    phi: ";
    if (wallCorrection_)
    {
        os  << "(1 - eps)/(the kernel's fill), the fill every "
            << wallCorrectionInterval_ << " steps" << nl;
    }
    else
    {
        os  << "1 - eps" << nl;
    }
}


// ************************************************************************* //
