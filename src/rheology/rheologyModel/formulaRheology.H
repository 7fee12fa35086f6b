/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::formulaRheology

Description
    The shell every rheology model shares: a rheologyModel whose viscosity,
    at one shear rate or over a sweep, is that of a plain formula struct
    (<model>Formula.H, free of OpenFOAM), so a model is its formula plus
    one line of registration, makeFormulaRheology(Model), which names the
    model keyword Model and its formula struct ModelFormula.  The formula
    struct gives:

        entries          the coefficients as formulaCoeff entries of its
                         plain coefficient struct, in the order they are
                         read and printed
        viscosity        double (const coeffsType&, gammaDot), unlimited
        regularised      false only for a constant viscosity (Newtonian):
                         no limit entries, isNewtonian(), the shear rate
                         is not read
        singularAtRest   bool (const coeffsType&): infinite at rest, so
                         gammaDotMin takes its default unless muMax is given
        unboundedAbove   bool (const coeffsType&): grows without limit with
                         the shear rate (otherwise it decreases, and its
                         supremum is at the floor gammaDotMin)
        whyUnbounded     the reasons printed when the viscosity is
                         unbounded: {growing, infinite at rest}

    The last four usually come from the shape of the law, inherited from
    powerLawRegularisation or decreasingRegularisation (viscosityLimits.H).

    The shell reads the '<model>Coeffs' dictionary (its entries, and
    gammaDotMin, muMin, muMax when regularised), sets maxViscosity and
    prints the set-up.

SourceFiles
    formulaRheology.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_formulaRheology_H
#define slurry_formulaRheology_H

#include "rheologyModel.H"
#include "formulaCoeffsIO.H"
#include "makeFormulaModel.H"

#include <array>
#include <type_traits>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                       Class formulaRheology Declaration
\*---------------------------------------------------------------------------*/

template<class Formula>
class formulaRheology
:
    public rheologyModel
{
public:

    //- The plain coefficient struct of the formula
    typedef typename std::decay_t<decltype(Formula::entries)>::value_type
        ::coeffsType coeffsType;


protected:

    // Protected data

        //- The coefficients
        coeffsType coeffs_;

        //- Which entries took their default (for writeInfo)
        std::array<bool, Formula::entries.size()> isDefault_;


    // Protected constructors

        //- Construct with the coefficients unset, for a model that reads
        //  them itself and then calls setLimits
        formulaRheology();


    // Protected member functions

        //- Read gammaDotMin, muMin, muMax from the Coeffs dictionary and
        //  set maxViscosity for coeffs_
        void setLimits(const dictionary& coeffs);


public:

    //- Runtime type information (the model keyword, given by
    //  makeFormulaRheology)
    TypeName("formulaRheology");


    // Constructors

        //- Construct from the contents of rheologyProperties
        explicit formulaRheology(const dictionary& dict);


    // Member functions

        //- The coefficients
        const coeffsType& coeffs() const
        {
            return coeffs_;
        }

        double viscosity(const double gammaDot) const override;

        //- mu[i] for i < n; a constant viscosity does not read gammaDot
        //  (which may then be nullptr)
        void correct
        (
            const double* gammaDot,
            double* mu,
            const std::size_t n
        ) const override;

        bool isNewtonian() const override
        {
            return !Formula::regularised;
        }

        void writeInfo(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam


// * * * * * * * * * * * * * * * * Registration  * * * * * * * * * * * * * * //

//- Define the keyword Model and debug switch of formulaRheology<ModelFormula>
//  and add it to the run-time selection table of rheologyModel (at global
//  scope)
#define makeFormulaRheology(Model)                                             \
    makeFormulaModel(rheologyModel, formulaRheology, Model)


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "formulaRheology.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
