/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "noSlipVelocity.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline Foam::slurry::vec3 Foam::slurry::shearRateEstimate::dummyVelocity
(
    const std::size_t a,
    const std::size_t w,
    const sphPairFields& fluid,
    const dummyFields& dummies
) const
{
    if (!settings_.morrisWallVelocity())
    {
        return dummies.vGhost[w];
    }
    const vec3* v = fluid.v;
    const int wi = dummies.wall[w];
    const scalar beta = morrisBeta
    (
        dummies.fluidDistance[wi*fluid.nFluid + a], dummies.depth[w],
        0.01*settings_.dx, settings_.betaMax
    );
    const vec3 vWa = dummies.poses[wi].velocityAt(fluid.x[a]);
    return v[a] - beta*(v[a] - vWa) - (vWa - dummies.v[w]);
}


// ************************************************************************* //
