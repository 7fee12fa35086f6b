/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::relativeViscosityModels::Einstein

Description
    Einstein's relative viscosity of a dilute suspension of spheres,
    \f[
        \mu_r = 1 + [\eta]\,\phi, \qquad [\eta] = 2.5
    \f]
    the stresslet of force- and torque-free spheres that do not see each
    other (Einstein 1906, 1911): exact as phi -> 0, an underestimate beyond
    phi of a few per cent (Batchelor & Green 1972 add about 5-7.6 phi^2).

Usage
    \verbatim
        relativeViscosity   Einstein;
        EinsteinCoeffs { intrinsicViscosity 2.5; }      // optional
    \endverbatim

    \table
        Property           | Description                  | Required | Default
        intrinsicViscosity | [eta], > 0                   | no       | 2.5
    \endtable

SourceFiles
    EinsteinViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_relativeViscosityModels_Einstein_H
#define slurry_relativeViscosityModels_Einstein_H

#include "relativeViscosityModel.H"

namespace Foam
{
namespace slurry
{
namespace relativeViscosityModels
{

/*---------------------------------------------------------------------------*\
                          Class Einstein Declaration
\*---------------------------------------------------------------------------*/

class Einstein
:
    public relativeViscosityModel
{
    //- Intrinsic viscosity [eta]
    const double intrinsic_;

public:

    TypeName("Einstein");

    explicit Einstein(const dictionary& coeffs);

    double operator()(const double phi) const override
    {
        return 1 + intrinsic_*phi;
    }

    void writeInfo(Ostream& os) const override;
};


} // End namespace relativeViscosityModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
