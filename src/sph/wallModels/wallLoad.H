/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::wallLoad

Description
    Force and torque of the SPH fluid on one wall, pressure and viscous
    parts apart.

\*---------------------------------------------------------------------------*/

#ifndef slurry_wallLoad_H
#define slurry_wallLoad_H

#include "particleField.H"

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                          Class wallLoad Declaration
\*---------------------------------------------------------------------------*/

struct wallLoad
{
    vec3 forcePressure = vec3::Zero();
    vec3 forceViscous = vec3::Zero();
    vec3 torquePressure = vec3::Zero();
    vec3 torqueViscous = vec3::Zero();

    //- The part of the viscous load that the solids' suspension stress
    //  adds (mixtureViscosity; zero without it)
    vec3 forceSuspension = vec3::Zero();
    vec3 torqueSuspension = vec3::Zero();

    wallLoad& operator+=(const wallLoad& o)
    {
        forceSuspension += o.forceSuspension;
        torqueSuspension += o.torqueSuspension;
        forcePressure += o.forcePressure;
        forceViscous += o.forceViscous;
        torquePressure += o.torquePressure;
        torqueViscous += o.torqueViscous;
        return *this;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
