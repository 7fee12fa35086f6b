/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::viscousTerms::inviscid

Description
    No viscous term: the force pass of 'viscousIntegration implicit', whose
    viscous part is solved after the kicks (implicitViscousTerm).  The
    pressure, continuity and wall pressure loads are those of the other
    terms; the compiler drops the viscous arithmetic.

    Free of OpenFOAM.

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscousTerms_inviscid_H
#define slurry_viscousTerms_inviscid_H

#include "particleField.H"

namespace Foam
{
namespace slurry
{
namespace viscousTerms
{

/*---------------------------------------------------------------------------*\
                          Class inviscid Declaration
\*---------------------------------------------------------------------------*/

struct inviscid
{
    static inline double coefficient
    (
        const double, const double, const double, const double,
        const double, const double, const double, const double, const double
    )
    {
        return 0;
    }

    static inline vec3 acceleration(const double, const vec3&, const vec3&)
    {
        return vec3::Zero();
    }

    static inline void accumulate
    (
        const double sP,
        const double,
        const double gx, const double gy, const double gz,
        const double, const double, const double,
        double& ax, double& ay, double& az
    )
    {
        ax += sP*gx;
        ay += sP*gy;
        az += sP*gz;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscousTerms
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
