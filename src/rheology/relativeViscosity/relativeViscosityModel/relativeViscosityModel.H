/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::relativeViscosityModel

Description
    Abstract base of the relative viscosity laws of a suspension of
    non-Brownian, non-colloidal spheres in a Newtonian liquid:
    \f[
        \mu_r(\phi) = \frac{\eta_{suspension}}{\eta_{liquid}}
    \f]
    as a function of the solids volume fraction phi, selected at run time
    by the keyword 'relativeViscosity' of the dictionary that holds it
    (couplingProperties' suspensionStress, see suspensionViscosity), with
    the coefficients in the optional '<model>Coeffs' sub-dictionary:
    \verbatim
        relativeViscosity   BoyerHydrodynamic;
        BoyerHydrodynamicCoeffs { phiMax 0.585; }
    \endverbatim

    The laws (each its own class):
      - Einstein: 1 + 2.5 phi, the dilute limit;
      - KriegerDougherty: (1 - phi/phiMax)^(-[eta] phiMax), the whole
        stress of the suspension;
      - BoyerHydrodynamic: 1 + 2.5 phi/(1 - phi/phiMax), the hydrodynamic
        part of Boyer, Guazzelli & Pouliquen (2011), without the contact
        part that DEM contacts carry.

    phiMax() is where the law diverges (infinity for a law that does not).

SourceFiles
    relativeViscosityModel.C
    relativeViscosityModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_relativeViscosityModel_H
#define slurry_relativeViscosityModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

#include <limits>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                   Class relativeViscosityModel Declaration
\*---------------------------------------------------------------------------*/

class relativeViscosityModel
{
public:

    //- Runtime type information
    TypeName("relativeViscosityModel");

    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            relativeViscosityModel,
            dictionary,
            (const dictionary& coeffs),
            (coeffs)
        );


    // Constructors

        relativeViscosityModel() = default;
        relativeViscosityModel(const relativeViscosityModel&) = delete;
        void operator=(const relativeViscosityModel&) = delete;


    // Selectors

        //- The law named by dict's 'relativeViscosity', with its
        //  '<model>Coeffs' sub-dictionary (empty if absent)
        static autoPtr<relativeViscosityModel> New(const dictionary& dict);


    //- Destructor
    virtual ~relativeViscosityModel() = default;


    // Member functions

        //- mu_r at the volume fraction phi, 0 <= phi < phiMax()
        virtual double operator()(const double phi) const = 0;

        //- The volume fraction where the law diverges (infinity if none)
        virtual double phiMax() const
        {
            return std::numeric_limits<double>::infinity();
        }

        //- The entries of the model's Coeffs dictionary
        virtual void writeInfo(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
