/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::lubricationSettings

Description
    The 'lubrication' entry of constant/demProperties: the near-field
    hydrodynamic forces between spheres, and between spheres and walls,
    in the liquid round them (lubricationResistance.H, lubricationSystem.H).

    The liquid's viscosity: a set coupled to an SPH liquid takes the
    liquid's rheology (constant/rheologyProperties) at the film's own
    shear rate, the slip of its surfaces over its gap |u_c|/(h + delta)
    at the start of the DEM step (a shear-thinning film between spheres
    that close in on each other is much thinner than the bulk; the
    Newtonian resistance with the film's apparent viscosity, an
    estimate); an uncoupled set (spheres in a liquid the run does not
    simulate) takes the constant 'viscosity'.

Usage
    constant/demProperties:
    \verbatim
        lubrication
        {
            hInner        1e-3;     // inner cut-off: gap over the smaller radius
            hOuter        0.2;      // outer cut-off (at most 1)
            viscosity     1e-3;     // [Pa s]: uncoupled sets only
            tolerance     1e-6;     // optional: the implicit solve's
            maxIterations 1000;     // optional
        }
    \endverbatim

SourceFiles
    lubricationSettings.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_lubricationSettings_H
#define slurry_granular_lubricationSettings_H

#include "lubricationResistance.H"
#include "rheologyModel.H"
#include "dictionary.H"

#include <memory>

namespace Foam
{
namespace slurry
{
namespace granular
{

/*---------------------------------------------------------------------------*\
                     Class lubricationSettings Declaration
\*---------------------------------------------------------------------------*/

struct lubricationSettings
{
    lubricationCutoffs cutoffs;

    //- The liquid's viscosity of an uncoupled set [Pa s] (NaN: the
    //  coupled liquid's rheology)
    double viscosity;

    //- The coupled liquid's rheology (constant/rheologyProperties), at
    //  the films' own shear rate (null: 'viscosity')
    std::shared_ptr<const rheologyModel> rheology;

    //- The films' viscosity at the shear rate gammaDot [Pa s]
    double filmViscosity(const double gammaDot) const
    {
        return rheology ? rheology->viscosity(gammaDot) : viscosity;
    }

    double tolerance = 1e-6;
    int maxIterations = 1000;

    //- From the dictionary's 'lubrication' entry; coupled: whether the
    //  set is a coupling's solids (then 'viscosity' is an error)
    lubricationSettings(const dictionary& lubricationDict, const bool coupled);

    //- The widest gap the forces reach for spheres of largest radius Rmax
    double reach(const double Rmax) const
    {
        return cutoffs.outer*Rmax;
    }

    void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
