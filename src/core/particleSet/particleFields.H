/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::fields

Description
    The particle fields that more than one model, the coupling or a tool
    share, each declared once with its name and type (fieldKey).  A name
    here is what the VTK files and the HDF5 checkpoints call the field.

SourceFiles
    particleFields.H

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleFields_H
#define slurry_particleFields_H

#include "fieldKey.H"
#include "particleField.H"

#include <cstdint>

namespace Foam
{
namespace slurry
{
namespace fields
{

// Every set
inline constexpr fieldKey<vec3> position{"position"};          // [m]
inline constexpr fieldKey<vec3> velocity{"velocity"};          // [m/s]
inline constexpr fieldKey<std::int64_t> id{"id"};

// Mass and shape
inline constexpr fieldKey<double> mass{"mass"};                // [kg]
inline constexpr fieldKey<double> volume{"volume"};            // [m^3]
inline constexpr fieldKey<double> radius{"radius"};            // [m]
inline constexpr fieldKey<std::int64_t> material{"material"};

// Dynamics
inline constexpr fieldKey<vec3> acceleration{"acceleration"};  // [m/s^2]
inline constexpr fieldKey<vec3> force{"force"};                // [N]
inline constexpr fieldKey<vec3> torque{"torque"};              // [N m]
inline constexpr fieldKey<vec3> angularVelocity{"angularVelocity"}; // [1/s]

// The SPH liquid
inline constexpr fieldKey<double> density{"density"};          // [kg/m^3]
inline constexpr fieldKey<double> densityRate{"densityRate"};  // [kg/m^3/s]
inline constexpr fieldKey<double> pressure{"pressure"};        // [Pa]
inline constexpr fieldKey<double> viscosity{"viscosity"};      // [Pa s]
inline constexpr fieldKey<double> shearRate{"shearRate"};      // [1/s]

// The coupling: on the liquid
inline constexpr fieldKey<double> fluidFraction{"fluidFraction"};  // [-]
inline constexpr fieldKey<vec3> couplingForce{"couplingForce"};    // [N]

// The coupling's suspension stress: on the liquid (suspensionViscosity)
inline constexpr fieldKey<double> relativeViscosity{"relativeViscosity"}; // [-]
inline constexpr fieldKey<double> shearRateFactor{"shearRateFactor"};     // [-]
inline constexpr fieldKey<double> carrierViscosity{"carrierViscosity"};   // [Pa s]
inline constexpr fieldKey<double> kernelFill{"couplingKernelFill"};       // [-]

// The coupling: on the solids
inline constexpr fieldKey<vec3> fluidVelocity{"fluidVelocity"};    // [m/s]
inline constexpr fieldKey<double> fluidDensity{"fluidDensity"};    // [kg/m^3]
inline constexpr fieldKey<double> dragCoefficient{"dragCoefficient"}; // [kg/s]
inline constexpr fieldKey<vec3> dragForce{"dragForce"};            // [N]
inline constexpr fieldKey<vec3> fluidForce{"fluidForce"};          // [N]
inline constexpr fieldKey<vec3> fluidForceLast{"fluidForceLast"};  // [N]


} // End namespace fields
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
