/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleFill

Description
    The initial particles of a case from system/fillDict: each particle
    set filled region by region (fillRegion, selected by the region's
    'type'), written as the start state <startTime>/particles.h5 that
    sphDemFoam reads.

    Each particle gets its volume (field 'volume'), from which SPH sets
    its mass.  Velocities are uniform, optionally with a uniform random
    perturbation of amplitude velocityJitter per component (reproducible
    by seed).  In a 2D case (dimension 2 in constant/sphDemProperties) the
    z components of positions and velocities are zero.  Further uniform
    initial fields can be given by name; those named density, mass,
    radius, diameter, volume or viscosity must be > 0.

Usage
    system/fillDict holds one sub-dictionary per particle set in
    'particleSets': its 'regions', 'velocity', optional 'velocityJitter',
    'seed' and 'scalarFields' (the example in fillParticles).

See also
    Foam::slurry::fillRegion

SourceFiles
    particleFill.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleFill_H
#define slurry_particleFill_H

#include "fillDomain.H"
#include "particleSet.H"
#include "dictionary.H"
#include "fileName.H"

#include <vector>

namespace Foam
{

class Time;

namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class particleFill Declaration
\*---------------------------------------------------------------------------*/

class particleFill
{
    // Private data

        //- The filled particle sets, in the order of fillDict
        std::vector<particleSet> sets_;


public:

    // Constructors

        //- Fill every set of fillDict's 'particleSets' in the domain
        particleFill(const dictionary& fillDict, const fillDomain& domain);


    // Static member functions

        //- One particle set from its sub-dictionary
        static particleSet fillSet
        (
            const word& name,
            const dictionary& dict,
            const fillDomain& domain
        );


    // Member functions

        const std::vector<particleSet>& sets() const
        {
            return sets_;
        }

        //- Write the sets as the start state <time>/particles.h5 of the
        //  run; return the file's name
        fileName write(const Time& runTime) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
