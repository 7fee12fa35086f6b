/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::dragModel

Description
    Abstract base of the fluid-particle drag laws of the unresolved SPH-DEM
    coupling, selected at run time by the keyword 'dragModel' (of
    constant/couplingProperties), with optional coefficients in the
    '<model>Coeffs' sub-dictionary (the v1912 convention).  Models:

        DiFelice     Di Felice (1994) + Dallavalle Cd (the documented
                     choice, as in Chen, Glowinski & Wheeler 2020 eq 19-20)
        ErgunWenYu   Gidaspow (1994): Ergun for eps < epsSwitch, Wen-Yu above
        Beetstra     Beetstra, van der Hoef & Kuipers (2007)
        Stokes       3 pi mu d u_r, no eps correction (tests)

    Every law gives the drag on ONE particle as
    \f[
        \mathbf{F}_d = \beta(d, \varepsilon, \rho_f, \mu, |\mathbf{u}_r|)
                       \, \mathbf{u}_r
    \f]
    Conventions (see dragLaw.H):
      - u_r = u_f - u_p is the INTERSTITIAL slip (u_f the SPH fluid
        velocity interpolated to the particle); the superficial slip is
        eps u_r.  In Di Felice's law eps^2 multiplies |u_r| u_r, so
        F = 1/2 Cd rhoF (pi d^2/4) |eps u_r| (eps u_r) eps^-chi: Cd, Re and
        the voidage function act on the superficial slip.  (Chen et al.
        2020 eq 19, as far as the extracted text reads, prints
        F = 1/2 Cd rho |u_r| u_r eps^-chi A with Re = 2 r rho |u_r|/mu,
        i.e. without the eps^2 and the eps in Re: the same law if their
        u_r is the superficial slip; with an interstitial u_r it would
        overestimate the drag by 1/eps^2.)
      - Re = eps rhoF d |u_r|/mu for all laws.
      - mu is the local APPARENT viscosity for a non-Newtonian carrier:
        the rheology model's mu at the fluid's shear rate, interpolated to
        the particle (not a particle-scale shear rate).
      - F_d is the drag alone; the particle also feels the pressure-
        gradient force -V_p grad(p) (pressureGradientForce.H) with p the
        fluid pressure including its hydrostatic part; do not add a
        separate Archimedes buoyancy as well.
      - beta >= 0 [kg/s] is finite at u_r = 0, for implicit updates such as
        v^{n+1} = (m v^n + dt (beta u_f + F_other))/(m + dt beta).

    Three layers, as in the rheology models:
      -# inline formulas on POD structs (<model>DragFormula.H, no OpenFOAM
         types), e.g. DiFeliceFormula{}(d, eps, rhoF, mu, magUr), with
         their keyword and coefficient entries;
      -# batch betaSweep / forceSweep over raw arrays (dragSweepInputs):
         an OpenMP loop with the formula inlined, one virtual call per
         sweep, no argument checks (checkSweepInputs for debugging);
      -# the OpenFOAM shell formulaDragModel<Formula>, shared by every law
         (dictionary checks, writeInfo()), and this base: run-time
         selection, checked one-particle beta() and force().

    New() reads only 'dragModel' and '<model>Coeffs' from the dictionary:
    the other entries of couplingProperties belong to the caller, who
    checks them (allowing 'dragModel' and '*Coeffs').  An unknown model
    keyword stops with the list of valid ones; an unknown entry of the
    selected Coeffs dictionary stops with the list of valid entries.

Usage
    In constant/couplingProperties:
    \verbatim
        dragModel       DiFelice;
    \endverbatim

    \table
        Property      | Description                  | Required | Default
        dragModel     | DiFelice, ErgunWenYu, Beetstra, Stokes | yes |
        <model>Coeffs | the model's coefficients     | no       | {}
    \endtable

See also
    Foam::slurry::dragModels::DiFelice
    Foam::slurry::dragModels::ErgunWenYu
    Foam::slurry::dragModels::Beetstra
    Foam::slurry::dragModels::Stokes
    Foam::slurry::settling (terminal and hindered settling velocities)

SourceFiles
    dragLaw.H
    dragModel.C
    dragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_dragModel_H
#define slurry_dragModel_H

#include "dragLaw.H"
#include "dictionary.H"
#include "wordList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

#include <cstddef>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                         Class dragModel Declaration
\*---------------------------------------------------------------------------*/

class dragModel
{
protected:

    // Protected member functions

        //- The optional '<modelType>Coeffs' sub-dictionary of dict (an
        //  empty dictionary if absent), its entries checked against valid
        static const dictionary& coeffsDict
        (
            const dictionary& dict,
            const word& modelType,
            const wordList& valid
        );


public:

    //- Runtime type information
    TypeName("dragModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dragModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        dragModel() = default;

        dragModel(const dragModel&) = delete;
        void operator=(const dragModel&) = delete;


    //- Selector: reads 'dragModel' from dict (e.g. the contents of
    //  constant/couplingProperties) and the model's optional
    //  '<model>Coeffs'; other entries of dict are not looked at
    static autoPtr<dragModel> New(const dictionary& dict);


    //- Destructor
    virtual ~dragModel() = default;


    // Member functions

        // One particle, checked (tests, analytics, one-off evaluations)

            //- Drag coefficient beta [kg/s] of one particle, F = beta u_r.
            //  Stops with a message naming the argument if d, rhoF, mu are
            //  not > 0, eps is not in (0, 1] or magUr is not >= 0 (finite)
            double beta
            (
                const double d,
                const double eps,
                const double rhoF,
                const double mu,
                const double magUr
            ) const;

            //- Drag force [N] on one particle, beta(|u_r|) u_r; checked
            vec3 force
            (
                const double d,
                const double eps,
                const double rhoF,
                const double mu,
                const vec3& ur
            ) const;

            //- Stop with a message naming the argument unless d > 0,
            //  eps in (0, 1], rhoF > 0, mu > 0, magUr >= 0, all finite;
            //  particle >= 0: its index, named in the message
            void checkArguments
            (
                const double d,
                const double eps,
                const double rhoF,
                const double mu,
                const double magUr,
                const label particle = -1
            ) const;


        // One particle, unchecked

            //- beta [kg/s] without argument checks (the model's formula)
            virtual double betaNoCheck
            (
                const double d,
                const double eps,
                const double rhoF,
                const double mu,
                const double magUr
            ) const = 0;


        // Batch over raw arrays: one virtual call per sweep, unchecked

            //- beta[i] for i < in.n
            virtual void betaSweep
            (
                const dragSweepInputs& in,
                double* beta
            ) const = 0;

            //- F[i] = beta_i u_r,i for i < in.n
            virtual void forceSweep
            (
                const dragSweepInputs& in,
                vec3* F
            ) const = 0;

            //- Stop at the first particle whose inputs fail checkArguments,
            //  naming its index (O(n); for debugging and tests)
            void checkSweepInputs(const dragSweepInputs& in) const;


        // Output

            //- Print the effective set-up: every coefficient, defaults too
            virtual void writeInfo(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
