/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::couplingKernel

Description
    The kernel of the unresolved coupling: which SPH kernel (sphKernels.H,
    reused as is), its dimension (2 or 3, the normalisation), the coupling
    smoothing length h_c and the lower bound epsMin of the fluid fraction,
    read from the 'fluidFraction' sub-dictionary of couplingProperties.

    h_c is independent of the SPH smoothing length: the fluid fraction
    eps_a = max(1 - sum_i V_i W(r_ai, h_c), epsMin) is a kernel estimate of
    the DEM volume, smooth only if the kernel support 2 h_c spans several
    DEM particles (Robinson et al. 2014: a fluid resolution coarser than
    about 2 particle diameters).  A uniform lattice of DEM particles of
    spacing s gives the bulk value 1 - phi with a relative error in phi
    (worst point, Wendland C2, unit tests) of
        h_c/s      1.0     1.3     1.5     2.0
        3D         2.9 %   0.83 %  0.27 %  0.05 %
        2D         3.7 %   1.0 %   0.50 %  0.12 %
    so keep h_c >= 1.5 s.  For spheres of diameter d at solids fraction
    phi the spacing is s = d (pi/(6 phi))^(1/3): h_c >= 1.5 s means
    hByD >= 2.4 at phi = 0.133 and >= 1.45 at phi = 0.588 (the paper's
    30 % and 80 % slurries).

    Not virtual: the solver dispatches once per sweep with
    \verbatim
        kernel.withKernel([&](const auto& W) { fluidFractionSweep(W, ...); });
    \endverbatim
    so W(r) is inlined in the pair loop (fluidFractionSweeps.H).

Usage
    In constant/couplingProperties:
    \verbatim
        fluidFraction
        {
            kernel      wendlandC2; // optional: wendlandC2, wendlandC4,
                                    // cubicSpline
            hByD        2;          // h_c = hByD d_ref (or 'h' in metres)
            epsMin      0.3;        // optional lower bound of eps [-]
        }
    \endverbatim

    \table
        Property | Description                           | Required | Default
        kernel   | kernel of sphKernels.H                | no   | wendlandC2
        h        | coupling smoothing length h_c [m], > 0 | (1)     |
        hByD     | h_c / d_ref [-], > 0                  | (1)      |
        epsMin   | lower bound of the fluid fraction, (0, 1) | no   | 0.3
    \endtable
    (1) Exactly one of h and hByD.  d_ref (the reference DEM diameter, e.g.
    the largest one) is given by the caller.  The kernel support is 2 h_c.

SourceFiles
    couplingKernel.C
    fluidFractionSweeps.H

\*---------------------------------------------------------------------------*/

#ifndef slurry_couplingKernel_H
#define slurry_couplingKernel_H

#include "sphKernels.H"
#include "fluidFractionSweeps.H"
#include "dictionary.H"
#include "wordList.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                       Class couplingKernel Declaration
\*---------------------------------------------------------------------------*/

class couplingKernel
{
    // Private data

        kernels::kernelType kernel_;
        int dimension_;
        double h_;
        double epsMin_;

        //- Which entries took their default (for writeInfo)
        bool kernelDefault_;
        bool epsMinDefault_;


    // Private member functions

        //- Stop unless dimension is 2 or 3, h > 0 and epsMin in (0, 1)
        void check() const;


public:

    //- Default lower bound of the fluid fraction
    static constexpr double defaultEpsMin = 0.3;


    // Constructors

        //- Construct from the contents of the 'fluidFraction'
        //  sub-dictionary, the problem dimension (2 or 3) and the
        //  reference DEM diameter (used by hByD only)
        couplingKernel
        (
            const dictionary& dict,
            const int dimension,
            const double dRef = 0
        );

        //- Construct from values (checked)
        couplingKernel
        (
            const kernels::kernelType kernel,
            const int dimension,
            const double h,
            const double epsMin = defaultEpsMin
        );


    // Member functions

        //- The kernel keyword
        word kernelName() const;

        kernels::kernelType kernel() const
        {
            return kernel_;
        }

        int dimension() const
        {
            return dimension_;
        }

        //- The coupling smoothing length h_c [m]
        double h() const
        {
            return h_;
        }

        //- The kernel support radius 2 h_c [m] (the search cut-off)
        double support() const
        {
            return 2*h_;
        }

        //- Lower bound of the fluid fraction [-]
        double epsMin() const
        {
            return epsMin_;
        }

        //- Call v(W) with the kernel struct W (of sphKernels.H, dimension
        //  and h_c set), returning what v returns
        template<class Visitor>
        auto withKernel(Visitor&& v) const
        {
            using kernels::kernelType;
            if (kernel_ == kernelType::wendlandC2)
            {
                return dimension_ == 2
                    ? v(kernels::wendlandC2<2>(h_))
                    : v(kernels::wendlandC2<3>(h_));
            }
            if (kernel_ == kernelType::wendlandC4)
            {
                return dimension_ == 2
                    ? v(kernels::wendlandC4<2>(h_))
                    : v(kernels::wendlandC4<3>(h_));
            }
            return dimension_ == 2
                ? v(kernels::cubicSpline<2>(h_))
                : v(kernels::cubicSpline<3>(h_));
        }

        //- Print the effective set-up, defaults marked
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
