/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::BinghamPapanastasiou

Description
    Bingham plastic, regularised after Papanastasiou (1987):
    \f[
        \mu(\dot\gamma) = \mu_p
          + \tau_y \frac{1 - e^{-m\dot\gamma}}{\dot\gamma}
    \f]
    with plastic viscosity \f$ \mu_p \f$, yield stress \f$ \tau_y \f$ and
    regularisation exponent m [s].  As m grows the stress approaches the
    ideal Bingham law \f$ \tau = \tau_y + \mu_p\dot\gamma \f$ above the
    yield stress; at rest the viscosity is finite,
    \f$ \mu(0) = \mu_p + \tau_y m \f$ (evaluated exactly, no NaN), which is
    maxViscosity (less if muMax is given).  The regularisation is
    therefore built in; gammaDotMin, muMin and muMax are optional extras
    (viscosityLimits.H), all off by default.

    Reference:
    \verbatim
        Papanastasiou, T. C. (1987). Flows of materials with yield.
        Journal of Rheology, 31(5), 385-404.
    \endverbatim

Usage
    In constant/rheologyProperties:
    \verbatim
        rheologyModel   BinghamPapanastasiou;

        BinghamPapanastasiouCoeffs
        {
            muP     0.01;       // plastic viscosity [Pa s]
            tauY    2;          // yield stress [Pa]
            m       100;        // regularisation exponent [s]
        }
    \endverbatim

    \table
        Property    | Description                        | Required | Default
        muP         | plastic viscosity [Pa s], > 0      | yes      |
        tauY        | yield stress [Pa], >= 0            | yes      |
        m           | regularisation exponent [s], > 0   | yes      |
        gammaDotMin | shear-rate floor [1/s], >= 0       | no       | 0
        muMin       | lower viscosity clamp [Pa s], >= 0 | no       | 0
        muMax       | upper viscosity clamp [Pa s], > 0  | no       | none
    \endtable

SourceFiles
    BinghamPapanastasiouFormula.H
    BinghamPapanastasiouRheology.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_BinghamPapanastasiou_H
#define slurry_rheologyModels_BinghamPapanastasiou_H

#include "rheologyModel.H"
#include "BinghamPapanastasiouFormula.H"

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

/*---------------------------------------------------------------------------*\
                    Class BinghamPapanastasiou Declaration
\*---------------------------------------------------------------------------*/

class BinghamPapanastasiou final
:
    public rheologyModel
{
    // Private data

        BinghamPapanastasiouCoeffs coeffs_;


public:

    //- Runtime type information
    TypeName("BinghamPapanastasiou");


    // Constructors

        //- Construct from the contents of rheologyProperties
        explicit BinghamPapanastasiou(const dictionary& dict);


    // Member functions

        //- The coefficients
        const BinghamPapanastasiouCoeffs& coeffs() const
        {
            return coeffs_;
        }

        double viscosity(const double gammaDot) const override;

        void correct
        (
            const double* gammaDot,
            double* mu,
            const std::size_t n
        ) const override;

        void writeInfo(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
