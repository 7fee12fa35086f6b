/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::formulaDragModel

Description
    The shell every drag law shares: a dragModel whose drag coefficient,
    one particle or a sweep, is that of a plain formula struct (Formula:
    double operator()(d, eps, rhoF, mu, magUr), free of OpenFOAM), so a
    law is its formula plus one line of registration,
    makeFormulaDragModel(Model, description), which names the keyword Model,
    the formula struct ModelFormula and the law in a few words (printed by
    writeInfo).  The formula struct gives, besides operator(), its
    coefficients (members of the struct) as formulaCoeff entries, read from
    the optional '<model>Coeffs' dictionary and printed in that order.

SourceFiles
    formulaDragModel.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_formulaDragModel_H
#define slurry_formulaDragModel_H

#include "dragModel.H"
#include "formulaCoeffsIO.H"
#include "makeFormulaModel.H"

#include <array>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                      Class formulaDragModel Declaration
\*---------------------------------------------------------------------------*/

template<class Formula>
class formulaDragModel
:
    public dragModel
{
    // Private data

        //- The formula and its coefficients
        Formula formula_;

        //- Which entries took their default (for writeInfo)
        std::array<bool, Formula::entries.size()> isDefault_;


public:

    //- Runtime type information (the model keyword, given by
    //  makeFormulaDragModel)
    TypeName("formulaDragModel");

    //- The law in a few words, given by makeFormulaDragModel
    static const char* const description;


    // Constructors

        //- Construct from the contents of couplingProperties
        explicit formulaDragModel(const dictionary& dict);


    // Member functions

        //- The formula with its coefficients
        const Formula& coeffs() const
        {
            return formula_;
        }

        double betaNoCheck
        (
            const double d,
            const double eps,
            const double rhoF,
            const double mu,
            const double magUr
        ) const override
        {
            return formula_(d, eps, rhoF, mu, magUr);
        }

        void betaSweep(const dragSweepInputs& in, double* beta) const override
        {
            sweepDrag(formula_, in, beta);
        }

        void forceSweep(const dragSweepInputs& in, vec3* F) const override
        {
            sweepDrag(formula_, in, F);
        }

        void writeInfo(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam


// * * * * * * * * * * * * * * * * Registration  * * * * * * * * * * * * * * //

//- Define the keyword Model, the description and the debug switch of
//  formulaDragModel<ModelFormula> and add it to the run-time selection table
//  of dragModel (at global scope)
#define makeFormulaDragModel(Model, Description)                               \
                                                                               \
    template<>                                                                 \
    const char* const                                                          \
    Foam::slurry::formulaDragModel<Foam::slurry::Model##Formula>::description  \
        = Description;                                                         \
                                                                               \
    makeFormulaModel(dragModel, formulaDragModel, Model)


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "formulaDragModel.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
