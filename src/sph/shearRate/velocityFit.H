/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::velocityFit

Description
    Kernel-weighted least-squares fit of a polynomial of degree 2 or 3 in
    r = x - x_a through v_a ('shearRateCorrection quadraticFit | cubicFit',
    see sph.H): the normal equations A = sum w q q^T (lower triangle),
    B = sum w q (v_b - v_a)^T over the samples, q the monomials of r/h of
    degree 1 to the order (the linear ones first, 2D: 5 quadratic, 9
    cubic; 3D: 9, 19).  The rows of the solution for the linear monomials,
    over h, are the velocity gradient.  Beside the sums, the walls whose
    dummies a sees, with the weighted sum of the points where the
    segments to them cross the wall, give the fit's gradient midway to
    each wall.

\*---------------------------------------------------------------------------*/

#ifndef slurry_velocityFit_H
#define slurry_velocityFit_H

#include "particleField.H"

#include <Eigen/Dense>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                         Class velocityFit Declaration
\*---------------------------------------------------------------------------*/

class velocityFit
{
public:

    //- Size of the largest polynomial basis (cubic in 3D)
    static constexpr int maxMonomials = 19;

    //- Walls whose crossing points one particle keeps
    static constexpr int maxWallsSeen = 4;

    typedef Eigen::Matrix<double, maxMonomials, 3> coefficients;

    static int nMonomials(const int dim, const int order)
    {
        return dim == 2 ? (order == 2 ? 5 : 9) : (order == 2 ? 9 : 19);
    }


private:

    // Private data

        const int dim_;
        const int order_;
        const int nq_;

        //- The normal equations and the monomials of the last sample
        Eigen::Matrix<double, maxMonomials, maxMonomials> A_;
        coefficients B_;
        Eigen::Matrix<double, maxMonomials, 1> q_;

        //- The walls seen, with the weighted sum of the crossing points
        //  (over h, from a)
        int wallSeen_[maxWallsSeen];
        double wallWeight_[maxWallsSeen];
        vec3 wallPoint_[maxWallsSeen];
        int nWallsSeen_;


    // Private member functions

        //- The monomials of s (= r/h) of degree 1 to order, the linear
        //  ones first
        void monomials(const vec3& s);

        //- Derivatives dq_k/ds_l of the monomials (rows k as in
        //  monomials())
        void monomialDerivatives
        (
            const vec3& s,
            Eigen::Matrix<double, maxMonomials, 3>& dq
        ) const;

        //- Solve the normal equations of N monomials: false (G
        //  untouched) where A is singular or badly conditioned
        template<int N>
        bool solve(const double invH, Eigen::Matrix3d& G, coefficients& X)
            const;


public:

    // Constructors

        //- Empty sums of the fit of the given order (0: no fit)
        velocityFit(const int dim, const int order);


    // Member functions

        //- Add a sample at s (= r/h) of velocity difference dv, weight wt
        void add(const vec3& s, const vec3& dv, const double wt);

        //- Add the weight and point of a sample on wall wi
        void addWallPoint(const int wi, const double wt, const vec3& s);

        //- The fit's gradient and coefficients; false (G untouched) where
        //  the fit is singular
        bool gradient(const double invH, Eigen::Matrix3d& G, coefficients& X)
            const;

        //- The fit's shear rate midway to each wall seen (half the mean
        //  crossing point), into rate[wall*stride]
        void wallShearRates
        (
            const double invH,
            const coefficients& X,
            double* rate,
            const std::size_t stride
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#include "velocityFitI.H"

#endif

// ************************************************************************* //
