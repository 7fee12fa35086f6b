/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::relativeViscosityModels::KriegerDougherty

Description
    Krieger & Dougherty's (1959) relative viscosity,
    \f[
        \mu_r = \left(1 - \frac{\phi}{\phi_m}\right)^{-[\eta]\phi_m}
    \f]
    Einstein's slope [eta] as phi -> 0 and a divergence at the maximum
    packing phi_m.  It is a fit of the whole stress of a suspension
    (hydrodynamic and contact); selected for the liquid, the DEM contacts
    of the solids count a second time in the dense range (use
    BoyerHydrodynamic there).

Usage
    \verbatim
        relativeViscosity   KriegerDougherty;
        KriegerDoughertyCoeffs
        {
            phiMax              0.58;   // optional
            intrinsicViscosity  2.5;    // optional
        }
    \endverbatim

    \table
        Property           | Description                  | Required | Default
        phiMax             | maximum packing, in (0, 1)   | no       | 0.58
        intrinsicViscosity | [eta], > 0                   | no       | 2.5
    \endtable

SourceFiles
    KriegerDoughertyViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_relativeViscosityModels_KriegerDougherty_H
#define slurry_relativeViscosityModels_KriegerDougherty_H

#include "relativeViscosityModel.H"

#include <cmath>

namespace Foam
{
namespace slurry
{
namespace relativeViscosityModels
{

/*---------------------------------------------------------------------------*\
                      Class KriegerDougherty Declaration
\*---------------------------------------------------------------------------*/

class KriegerDougherty
:
    public relativeViscosityModel
{
    const double phiMax_;
    const double intrinsic_;

public:

    TypeName("KriegerDougherty");

    explicit KriegerDougherty(const dictionary& coeffs);

    double operator()(const double phi) const override
    {
        return std::pow(1 - phi/phiMax_, -intrinsic_*phiMax_);
    }

    double phiMax() const override
    {
        return phiMax_;
    }

    void writeInfo(Ostream& os) const override;
};


} // End namespace relativeViscosityModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
