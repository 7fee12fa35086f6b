/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::conjugateGradientSolver

Description
    Solves A x = b for a symmetric positive definite linearOperator,
    matrix-free, with Eigen's ConjugateGradient (Jacobi-preconditioned:
    the operator's diagonal), from a starting guess.  Converged when
    |A x - b| <= tolerance |b|.

    Conjugate gradients, not BiCGSTAB or GMRES: the mass-weighted implicit
    viscous system is symmetric positive definite, where CG minimises the
    error in the energy norm with one product per iteration and no
    restarts, in a fixed order of operations (restarts stay bit-identical).

SourceFiles
    conjugateGradientSolver.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_conjugateGradientSolver_H
#define slurry_conjugateGradientSolver_H

#include "linearOperator.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                  Class conjugateGradientSolver Declaration
\*---------------------------------------------------------------------------*/

class conjugateGradientSolver
{
public:

    //- The outcome of a solve
    struct result
    {
        int iterations = 0;

        //- |A x - b|/|b| at the end
        double residual = 0;

        bool converged = false;
    };


private:

    double tolerance_;
    int maxIterations_;


public:

    // Constructors

        conjugateGradientSolver(const double tolerance, const int maxIterations);


    // Member functions

        //- Solve A x = b, x holding the starting guess on entry
        result solve(const linearOperator& A, const double* b, double* x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
