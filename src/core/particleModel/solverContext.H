/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::solverContext

Description
    What every particle model and function object may see of the solver:
    the run's Time, the domain, gravity, the rotational periodicity every
    set shares, and which sets a coupling joins (the models are told, they
    do not find it out from their fields).

SourceFiles
    solverContext.H

\*---------------------------------------------------------------------------*/

#ifndef slurry_solverContext_H
#define slurry_solverContext_H

#include "particleSet.H"
#include "domainBox.H"
#include "scalar.H"

#include <memory>

namespace Foam
{

class Time;

namespace slurry
{

class sectorPeriodicity;

//- The sets a coupling joins (null: none), in 2D the thickness of the
//  layer the solids stand for (1 in 3D), whether the liquid sees the
//  solids (twoWay: the fields fields::fluidFraction and
//  fields::couplingForce on the fluid, fields::fluidDensity on the
//  solids), and whether the coupling gives the liquid the solids'
//  suspension stress (fields::relativeViscosity and
//  fields::shearRateFactor on the fluid).  The solids of any coupling
//  carry fields::fluidForce, dragCoefficient, fluidVelocity, dragForce
//  and fluidForceLast.
struct couplingRoles
{
    const particleSet* fluid = nullptr;
    const particleSet* solids = nullptr;
    scalar depth = 1;
    bool twoWay = false;
    bool suspensionStress = false;

    bool coupled(const particleSet& set) const
    {
        return &set == fluid || &set == solids;
    }
};


struct solverContext
{
    const Time& runTime;
    const domainBox& domain;
    vec3 gravity;

    //- Rotational periodicity of the domain that every set shares (the
    //  domain's 'rotationalPeriodicity' entry; null: none)
    std::shared_ptr<const sectorPeriodicity> sector;

    //- Set by the solver once the coupling is read, before any model
    //  starts
    couplingRoles coupling;
};


} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
