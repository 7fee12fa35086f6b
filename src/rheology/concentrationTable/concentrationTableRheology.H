/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::concentrationTable

Description
    Power-law slurry whose K and n come from a table of measured points
    against the solids mass concentration, after Chen, Glowinski & Wheeler
    (2020, section 5.1 and Fig. 7: "a pseudo-linear relationship between
    the solids concentration and the flow consistency index as well as the
    flow behaviour index", so that the rheology at an untested
    concentration may be approximated):
    \f[
        \mu(\dot\gamma) = K(c)\, \dot\gamma^{\,n(c)-1}
    \f]
    K(c) and n(c) are interpolated piecewise between the neighbouring
    table points once, at construction (concentrationTableFormula.H): n
    linearly, K linearly by default ('interpolation linear', the paper's
    pseudo-linear correlation) or log-linearly ('interpolation logK',
    geometric, for K spanning orders of magnitude).  A concentration
    outside the table stops the run: the table is not extrapolated.
    Regularisation as for powerLaw (viscosityLimits.H): for n(c) < 1 with
    neither gammaDotMin nor muMax given, gammaDotMin = 1e-3 1/s (printed
    as a default); muMax is required if n(c) > 1.

    The example below holds the four copper slurries of the paper, mass
    concentrations 30, 50, 65 and 80 %.  Caution: in the extracted text
    of the pre-proof (table captioned "Table 3", with Table 1's caption;
    values K = 1.49, 6.22, 10.87, 11.87 and n = 0.132, 0.142, 0.244,
    0.298, in that order, among concentration headers printed as 65, 80,
    50, 30 %) the column order is uncertain.  K rising with solids is
    safe; n is listed here as extracted, rising with solids (0.132 at
    30 %), while the reversed order (0.298 at 30 % down to 0.132 at 80 %,
    more shear thinning at high solids) is equally possible.  Check the
    published table before using these numbers as data.

    Reference:
    \verbatim
        Chen, W., Glowinski, D., & Wheeler, C. (2020). Modelling mineral
        slurries using coupled discrete element method and smoothed
        particle hydrodynamics. Powder Technology.
        doi:10.1016/j.powtec.2020.02.011
    \endverbatim

Usage
    In constant/rheologyProperties:
    \verbatim
        rheologyModel   concentrationTable;

        concentrationTableCoeffs
        {
            concentration   0.4;    // solids mass fraction [-]
            interpolation   linear; // optional: linear | logK

            // Chen, Glowinski & Wheeler (2020), Table 1 as extracted,
            // column order uncertain (see the class description)
            table
            (
                // c [-]   K [Pa s^n]   n [-]
                (0.30       1.49       0.132)
                (0.50       6.22       0.142)
                (0.65      10.87       0.244)
                (0.80      11.87       0.298)
            );

            gammaDotMin     0.1;    // optional shear-rate floor [1/s]
        }
    \endverbatim

    \table
        Property      | Description                         | Required | Default
        concentration | solids mass fraction c [-] (1)      | yes      |
        table         | measured points (c K n) (2)         | yes      |
        interpolation | K(c): linear or logK; n(c) linear   | no       | linear
        gammaDotMin   | shear-rate floor [1/s], >= 0        | no       | (3)
        muMin         | lower viscosity clamp [Pa s], >= 0  | no       | 0
        muMax         | upper viscosity clamp [Pa s], > 0   | (4)      | none
    \endtable
    (1) Within the table's range of c.
    (2) At least 2 rows; c [-] in [0, 1], strictly increasing; K [Pa s^n]
        > 0; n [-] > 0.
    (3) 1e-3 if n(c) < 1 and muMax is not given, else 0.
    (4) Required if n(c) > 1.

SourceFiles
    concentrationTableFormula.H
    concentrationTableRheology.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_concentrationTable_H
#define slurry_rheologyModels_concentrationTable_H

#include "formulaRheology.H"
#include "concentrationTableFormula.H"

#include <vector>

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

/*---------------------------------------------------------------------------*\
                     Class concentrationTable Declaration
\*---------------------------------------------------------------------------*/

class concentrationTable final
:
    public formulaRheology<concentrationTableFormula>
{
    // Private data

        //- The measured points, by increasing concentration
        std::vector<concentrationPoint> table_;

        //- Solids mass concentration [-]
        double concentration_;

        //- K interpolated log-linearly (else linearly)
        bool logK_;

        //- Whether 'interpolation' took its default
        bool interpolationDefault_;


    // Private member functions

        //- Read and check the table
        void readTable(const dictionary& coeffs);


public:

    // Constructors

        //- Construct from the contents of rheologyProperties
        explicit concentrationTable(const dictionary& dict);


    // Member functions

        //- The solids mass concentration [-]
        double concentration() const
        {
            return concentration_;
        }

        void writeInfo(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
