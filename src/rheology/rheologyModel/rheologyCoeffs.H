/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::rheologyCoeff

Description
    The coefficients several rheology laws share, as formulaCoeff entries
    (keyword, range, description, unit), each written once; a law's
    formula lists them with the member of its coefficient struct they
    fill, e.g. rheologyCoeff::yieldStress(&CassonCoeffs::tauY).

SourceFiles
    rheologyCoeffs.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_rheologyCoeffs_H
#define slurry_rheologyCoeffs_H

#include "formulaCoeff.H"

namespace Foam
{
namespace slurry
{
namespace rheologyCoeff
{

// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

//- K [Pa s^n], > 0
template<class C>
constexpr formulaCoeff<C> consistencyIndex(double C::* K)
{
    return
    {
        "K", K, coeffRange::positive,
        "flow consistency index [Pa s^n]", "[Pa s^n]"
    };
}


//- n [-], > 0
template<class C>
constexpr formulaCoeff<C> behaviourIndex(double C::* n)
{
    return {"n", n, coeffRange::positive, "flow behaviour index [-]", "[-]"};
}


//- tauY [Pa], >= 0
template<class C>
constexpr formulaCoeff<C> yieldStress(double C::* tauY)
{
    return {"tauY", tauY, coeffRange::nonNegative, "yield stress [Pa]", "[Pa]"};
}


//- m [s], > 0, of the Papanastasiou factor
template<class C>
constexpr formulaCoeff<C> papanastasiouExponent(double C::* m)
{
    return
    {
        "m", m, coeffRange::positive,
        "Papanastasiou regularisation exponent [s]", "[s]"
    };
}


//- mu0 [Pa s], > 0
template<class C>
constexpr formulaCoeff<C> zeroShearViscosity(double C::* mu0)
{
    return
    {
        "mu0", mu0, coeffRange::positive,
        "zero-shear viscosity [Pa s]", "[Pa s]"
    };
}


//- muInf [Pa s], >= 0, not above mu0
template<class C>
constexpr formulaCoeff<C> infiniteShearViscosity(double C::* muInf)
{
    return
    {
        "muInf", muInf, coeffRange::nonNegative,
        "infinite-shear viscosity [Pa s]", "[Pa s]", "mu0"
    };
}


//- lambda [s], > 0
template<class C>
constexpr formulaCoeff<C> timeConstant(double C::* lambda)
{
    return {"lambda", lambda, coeffRange::positive, "time constant [s]", "[s]"};
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace rheologyCoeff
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
