/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::relativeViscosityModels::BoyerHydrodynamic

Description
    The hydrodynamic part of the relative viscosity in the constitutive law
    of Boyer, Guazzelli & Pouliquen (2011, PRL 107, 188301).  Their
    friction coefficient is the sum of a contact and a hydrodynamic part,
    mu(J) = mu_c(J) + mu_h(J), with mu_h(J) = J + (5/2) phi_m J^(1/2) and
    phi(J) = phi_m/(1 + J^(1/2)); at a given phi, J^(1/2) = phi_m/phi - 1
    and the hydrodynamic shear viscosity mu_h/J is
    \f[
        \mu_{r,h} = 1 + \frac{5}{2}\,\frac{\phi}{1 - \phi/\phi_m}
    \f]
    Einstein as phi -> 0, a (phi_m - phi)^-1 divergence at the jamming
    fraction (the lubrication films between close spheres).  The contact
    part mu_c(J)/J, which diverges as (phi_m - phi)^-2, is left to the DEM
    contacts of the solids; together they give the suspension's stress.

Usage
    \verbatim
        relativeViscosity   BoyerHydrodynamic;
        BoyerHydrodynamicCoeffs { phiMax 0.585; }       // optional
    \endverbatim

    \table
        Property | Description                        | Required | Default
        phiMax   | jamming fraction phi_m, in (0, 1)  | no       | 0.585
    \endtable

SourceFiles
    BoyerHydrodynamicViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_relativeViscosityModels_BoyerHydrodynamic_H
#define slurry_relativeViscosityModels_BoyerHydrodynamic_H

#include "relativeViscosityModel.H"

namespace Foam
{
namespace slurry
{
namespace relativeViscosityModels
{

/*---------------------------------------------------------------------------*\
                     Class BoyerHydrodynamic Declaration
\*---------------------------------------------------------------------------*/

class BoyerHydrodynamic
:
    public relativeViscosityModel
{
    const double phiMax_;

public:

    TypeName("BoyerHydrodynamic");

    explicit BoyerHydrodynamic(const dictionary& coeffs);

    double operator()(const double phi) const override
    {
        return 1 + 2.5*phi/(1 - phi/phiMax_);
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
