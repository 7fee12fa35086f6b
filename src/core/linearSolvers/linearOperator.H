/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::linearOperator

Description
    A symmetric positive definite linear operator on n doubles, applied
    without its matrix (conjugateGradientSolver): y = A x and the diagonal
    of A, or a preconditioner of its own (a block-diagonal one, say).
    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_linearOperator_H
#define slurry_linearOperator_H

#include <cstddef>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                       Class linearOperator Declaration
\*---------------------------------------------------------------------------*/

class linearOperator
{
public:

    virtual ~linearOperator() = default;

    //- Number of unknowns
    virtual std::size_t size() const = 0;

    //- y = A x
    virtual void apply(const double* x, double* y) const = 0;

    //- The diagonal of A
    virtual void diagonal(double* d) const = 0;

    //- Whether the operator gives its own preconditioner (else the
    //  solver's is Jacobi, from the diagonal)
    virtual bool preconditions() const { return false; }

    //- z = P^-1 r for the operator's own preconditioner P
    virtual void precondition(const double* r, double* z) const {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
