/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::formulaDragModel

Description
    The shell every drag law shares: a dragModel whose drag coefficient,
    one particle or a sweep, is that of a plain formula struct (Formula:
    double operator()(d, eps, rhoF, mu, magUr), free of OpenFOAM), so a
    leaf gives only its formula, its coefficients and its description.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_formulaDragModel_H
#define slurry_formulaDragModel_H

#include "dragModel.H"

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
protected:

    // Protected data

        Formula formula_;


public:

    // Constructors

        formulaDragModel() = default;


    // Member functions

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
            sweepDragBeta(formula_, in, beta);
        }

        void forceSweep(const dragSweepInputs& in, vec3* F) const override
        {
            sweepDragForce(formula_, in, F);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
