/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The linearOperator as an Eigen matrix-free operand (Eigen's
    "matrix-free solvers" pattern: an EigenBase with a product
    implementation), and a Jacobi preconditioner from its diagonal (or the
    operator's own).

\*---------------------------------------------------------------------------*/

#include "conjugateGradientSolver.H"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <Eigen/IterativeLinearSolvers>

namespace
{
    class matrixFree;
}

namespace Eigen
{
namespace internal
{
    template<>
    struct traits<matrixFree>
    :
        public Eigen::internal::traits<Eigen::SparseMatrix<double>>
    {};
}
}

namespace
{

//- A linearOperator seen by Eigen as a (square) matrix
class matrixFree
:
    public Eigen::EigenBase<matrixFree>
{
    const Foam::slurry::linearOperator& A_;

    //- The product of the last apply (kept: no allocation per product)
    mutable Eigen::VectorXd y_;

public:

    typedef double Scalar;
    typedef double RealScalar;
    typedef int StorageIndex;
    enum
    {
        ColsAtCompileTime = Eigen::Dynamic,
        MaxColsAtCompileTime = Eigen::Dynamic,
        IsRowMajor = false
    };

    explicit matrixFree(const Foam::slurry::linearOperator& A) : A_(A) {}

    Eigen::Index rows() const { return Eigen::Index(A_.size()); }
    Eigen::Index cols() const { return Eigen::Index(A_.size()); }

    const Foam::slurry::linearOperator& op() const { return A_; }

    Eigen::VectorXd& product() const { return y_; }

    template<class Rhs>
    Eigen::Product<matrixFree, Rhs, Eigen::AliasFreeProduct> operator*
    (
        const Eigen::MatrixBase<Rhs>& x
    ) const
    {
        return Eigen::Product<matrixFree, Rhs, Eigen::AliasFreeProduct>
        (
            *this, x.derived()
        );
    }
};


//- The inverse of the operator's diagonal, or the operator's own
//  preconditioner
class jacobiPreconditioner
{
    Eigen::VectorXd inverseDiagonal_;
    const Foam::slurry::linearOperator* own_ = nullptr;

public:

    typedef Eigen::VectorXd::Scalar Scalar;

    jacobiPreconditioner() = default;

    template<class MatrixType>
    explicit jacobiPreconditioner(const MatrixType& A)
    {
        compute(A);
    }

    template<class MatrixType>
    jacobiPreconditioner& analyzePattern(const MatrixType&) { return *this; }

    template<class MatrixType>
    jacobiPreconditioner& factorize(const MatrixType& A)
    {
        return compute(A);
    }

    jacobiPreconditioner& compute(const matrixFree& A)
    {
        if (A.op().preconditions())
        {
            own_ = &A.op();
            return *this;
        }
        inverseDiagonal_.resize(A.rows());
        A.op().diagonal(inverseDiagonal_.data());
        inverseDiagonal_ = inverseDiagonal_.cwiseInverse();
        return *this;
    }

    template<class Rhs>
    Eigen::VectorXd solve(const Rhs& b) const
    {
        if (own_)
        {
            const Eigen::VectorXd r(b);
            Eigen::VectorXd z(r.size());
            own_->precondition(r.data(), z.data());
            return z;
        }
        return inverseDiagonal_.cwiseProduct(b);
    }

    Eigen::ComputationInfo info() const { return Eigen::Success; }
};

} // End anonymous namespace


namespace Eigen
{
namespace internal
{
    template<class Rhs>
    struct generic_product_impl
    <
        matrixFree, Rhs, SparseShape, DenseShape, GemvProduct
    >
    :
        generic_product_impl_base
        <
            matrixFree, Rhs, generic_product_impl<matrixFree, Rhs>
        >
    {
        typedef typename Product<matrixFree, Rhs>::Scalar Scalar;

        template<class Dest>
        static void scaleAndAddTo
        (
            Dest& dst,
            const matrixFree& lhs,
            const Rhs& rhs,
            const Scalar& alpha
        )
        {
            const Eigen::Ref<const Eigen::VectorXd> x(rhs);
            Eigen::VectorXd& y = lhs.product();
            y.resize(x.size());
            lhs.op().apply(x.data(), y.data());
            dst += alpha*y;
        }
    };
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::conjugateGradientSolver::conjugateGradientSolver
(
    const double tolerance,
    const int maxIterations
)
:
    tolerance_(tolerance),
    maxIterations_(maxIterations)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::slurry::conjugateGradientSolver::result
Foam::slurry::conjugateGradientSolver::solve
(
    const linearOperator& A,
    const double* b,
    double* x
) const
{
    const Eigen::Index n = Eigen::Index(A.size());
    const matrixFree M(A);
    Eigen::ConjugateGradient
    <
        matrixFree, Eigen::Lower|Eigen::Upper, jacobiPreconditioner
    > cg;
    cg.setTolerance(tolerance_);
    cg.setMaxIterations(maxIterations_);
    cg.compute(M);

    const Eigen::Map<const Eigen::VectorXd> rhs(b, n);
    Eigen::Map<Eigen::VectorXd> guess(x, n);
    const Eigen::VectorXd solution = cg.solveWithGuess(rhs, guess);
    guess = solution;

    result r;
    r.iterations = int(cg.iterations());
    r.residual = cg.error();
    r.converged = (cg.info() == Eigen::Success);
    return r;
}


// ************************************************************************* //
