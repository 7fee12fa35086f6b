/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModel

Description
    Abstract base of the generalised-Newtonian viscosity models: the
    dynamic viscosity \f$ \mu(\dot\gamma) \f$ [Pa s] as a function of the
    shear rate \f$ \dot\gamma = \sqrt{2 D:D} \f$ [1/s] (a magnitude, >= 0),
    selected at run time by the keyword 'rheologyModel' of
    constant/rheologyProperties, with the coefficients in the
    '<model>Coeffs' sub-dictionary (the v1912 convention):
    \verbatim
        rheologyModel   powerLaw;

        powerLawCoeffs
        {
            K       1.49;
            n       0.132;
        }
    \endverbatim
    Coefficients of models not selected ('<other>Coeffs') may stay in the
    file; any other top-level entry, and any unknown entry of the selected
    Coeffs dictionary, stops the run with the list of valid ones.  An
    unknown model keyword stops with the list of valid keywords.

    Each model has three layers:
      -# an inline formula struct (<model>Formula.H, no OpenFOAM types):
         its viscosity on a POD coefficient struct, e.g.
         powerLawFormula::viscosity(powerLawCoeffs, gammaDot), its
         coefficient entries and the shape of the law;
      -# the batch correct(gammaDot, mu, n) over raw arrays: an OpenMP loop
         with the formula inlined, one virtual call per sweep;
      -# the OpenFOAM shell formulaRheology<Formula>, shared by every model:
         reading and checking the dictionary, viscosity() at one point,
         maxViscosity(), writeInfo(); and this base: run-time selection.

    Regularisation (every model but Newtonian): a shear-rate floor
    gammaDotMin and a viscosity clamp muMin/muMax, see viscosityLimits.H.
    For a model whose formula is infinite at rest (a power-law term with
    n < 1) that is not given muMax, gammaDotMin defaults to
    defaultGammaDotMin = 1e-3 1/s; otherwise gammaDotMin defaults to 0,
    muMin to 0 and muMax to none.  A model whose viscosity is still
    unbounded under the given limits (e.g. shear thickening, n > 1, without
    muMax) stops with a message asking for muMax: maxViscosity() must be
    finite, the viscous time-step limit uses it.  writeInfo() prints every
    effective value, marking defaults.

Usage
    \verbatim
        rheologyModel   <keyword>;   // Newtonian, powerLaw, ...
        <keyword>Coeffs
        {
            ...                      // the model's coefficients
            gammaDotMin 1e-3;        // optional, shear-rate floor [1/s]
            muMin       0;           // optional, viscosity clamp [Pa s]
            muMax       100;         // optional, viscosity clamp [Pa s]
        }
    \endverbatim

    \table
        Property      | Description                        | Required | Default
        rheologyModel | model keyword                      | yes      |
        gammaDotMin   | shear-rate floor [1/s], >= 0       | no   | 1e-3 or 0
        muMin         | lower viscosity clamp [Pa s], >= 0 | no       | 0
        muMax         | upper viscosity clamp [Pa s], > 0  | no       | none
    \endtable
    (gammaDotMin, muMin, muMax: not for Newtonian.)

See also
    Foam::slurry::formulaRheology
    Foam::slurry::viscosityLimits

SourceFiles
    rheologyModel.C
    rheologyModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModel_H
#define slurry_rheologyModel_H

#include "viscosityLimits.H"
#include "dictionary.H"
#include "wordList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

#include <cstddef>

namespace Foam
{
namespace slurry
{

// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- mu[i] = f(gammaDot[i]) for i < n: the OpenMP loop of every correct()
template<class Formula>
inline void sweepViscosity
(
    const Formula& f,
    const double* gammaDot,
    double* mu,
    const std::size_t n
)
{
    #pragma omp parallel for schedule(static) if (n > 4096)
    for (std::size_t i = 0; i < n; ++i)
    {
        mu[i] = f(gammaDot[i]);
    }
}


/*---------------------------------------------------------------------------*\
                        Class rheologyModel Declaration
\*---------------------------------------------------------------------------*/

class rheologyModel
{
protected:

    // Protected data

        //- Shear-rate floor and viscosity clamp (unused by Newtonian)
        viscosityLimits limits_;

        //- Which limits took their default (for writeInfo)
        bool gammaDotMinDefault_;
        bool muMinDefault_;
        bool muMaxDefault_;

        //- Upper bound of the viscosity [Pa s], set by the model
        double maxViscosity_;


    // Protected member functions

        //- The required '<modelType>Coeffs' sub-dictionary of dict
        static const dictionary& coeffsDict
        (
            const dictionary& dict,
            const word& modelType
        );

        //- The model's entries plus gammaDotMin, muMin, muMax
        static wordList withLimitEntries(const wordList& modelEntries);

        //- Read gammaDotMin, muMin and muMax from the Coeffs dictionary.
        //  singularAtRest: the formula is infinite at gammaDot = 0, so
        //  gammaDotMin defaults to defaultGammaDotMin unless muMax is given
        void readLimits(const dictionary& coeffs, const bool singularAtRest);

        //- Set maxViscosity from supFormula, the supremum of the formula
        //  over gammaDot >= gammaDotMin (infinity if unbounded), clamped
        //  to [muMin, muMax]; stop naming muMax if that is still infinite,
        //  with whyUnbounded as the reason
        void setMaxViscosity
        (
            const dictionary& coeffs,
            const double supFormula,
            const char* whyUnbounded
        );

        //- Print gammaDotMin, muMin, muMax and maxViscosity
        void writeLimits(Ostream& os) const;


public:

    //- Shear-rate floor for a formula infinite at rest, when neither
    //  gammaDotMin nor muMax is given [1/s]
    static constexpr double defaultGammaDotMin = 1e-3;


    //- Runtime type information
    TypeName("rheologyModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            rheologyModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct with no limits; the model sets maxViscosity
        rheologyModel();

        rheologyModel(const rheologyModel&) = delete;
        void operator=(const rheologyModel&) = delete;


    //- Selector: reads 'rheologyModel' from dict (the contents of
    //  constant/rheologyProperties) and the model from '<model>Coeffs'
    static autoPtr<rheologyModel> New(const dictionary& dict);


    //- Destructor
    virtual ~rheologyModel() = default;


    // Member functions

        //- Dynamic viscosity [Pa s] at one shear rate [1/s] (>= 0),
        //  regularised; for tests, analytics and one-off evaluations
        virtual double viscosity(const double gammaDot) const = 0;

        //- mu[i] = viscosity(gammaDot[i]) for i < n, one OpenMP sweep
        virtual void correct
        (
            const double* gammaDot,
            double* mu,
            const std::size_t n
        ) const = 0;

        //- True only for the Newtonian model: the caller may then skip
        //  computing the shear rate (any gammaDot gives the same mu)
        virtual bool isNewtonian() const
        {
            return false;
        }

        //- Upper bound of viscosity() over all gammaDot >= 0 [Pa s],
        //  finite; for the viscous time-step limit
        double maxViscosity() const
        {
            return maxViscosity_;
        }

        //- The effective regularisation
        const viscosityLimits& limits() const
        {
            return limits_;
        }

        //- Print the effective set-up: every coefficient, defaults too
        virtual void writeInfo(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
