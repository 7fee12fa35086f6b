/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::rheologyModels::Newtonian

Description
    Newtonian fluid: a constant dynamic viscosity,
    \f[
        \mu(\dot\gamma) = \mu
    \f]
    e.g. water at 25 C, 8.9e-4 Pa s (the paper's Newtonian setting, Chen,
    Glowinski & Wheeler 2020, Table 2).  isNewtonian() is true, so the SPH
    solver skips the shear-rate pass.  No regularisation entries (the
    viscosity is bounded by itself: maxViscosity = mu).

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
        rheologyModel   Newtonian;

        NewtonianCoeffs
        {
            mu      8.9e-4;     // dynamic viscosity [Pa s]
        }
    \endverbatim

    \table
        Property | Description                     | Required | Default
        mu       | dynamic viscosity [Pa s], > 0   | yes      |
    \endtable

SourceFiles
    NewtonianFormula.H
    NewtonianRheology.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyModels_Newtonian_H
#define slurry_rheologyModels_Newtonian_H

#include "rheologyModel.H"
#include "NewtonianFormula.H"

namespace Foam
{
namespace slurry
{
namespace rheologyModels
{

/*---------------------------------------------------------------------------*\
                          Class Newtonian Declaration
\*---------------------------------------------------------------------------*/

class Newtonian final
:
    public rheologyModel
{
    // Private data

        NewtonianCoeffs coeffs_;


public:

    //- Runtime type information
    TypeName("Newtonian");


    // Constructors

        //- Construct from the contents of rheologyProperties
        explicit Newtonian(const dictionary& dict);


    // Member functions

        //- The coefficients
        const NewtonianCoeffs& coeffs() const
        {
            return coeffs_;
        }

        double viscosity(const double gammaDot) const override
        {
            return NewtonianViscosity(coeffs_, gammaDot);
        }

        //- mu[i] = mu for i < n; gammaDot is not read (may be nullptr)
        void correct
        (
            const double* gammaDot,
            double* mu,
            const std::size_t n
        ) const override;

        bool isNewtonian() const override
        {
            return true;
        }

        void writeInfo(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace rheologyModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
