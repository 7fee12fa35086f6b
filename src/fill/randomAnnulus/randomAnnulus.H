/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::fillRegions::randomAnnulus

Description
    'count' centres at random in an annulus about the z axis between
    innerRadius and outerRadius (and zMin and zMax in 3D), at least
    'minDistance' apart, reproducible by 'seed': a start packing of
    solids without rings and layers to lock into, packed by
    packAnnulusRandomly (randomAnnulusPacking.H).  The sector and z are
    periodic as the domain of constant/sphDemProperties is, and the range
    must then be the domain's.  Each centre stands for the region's
    volume over the count.

Usage
    \verbatim
        gap
        {
            type        annulus;
            arrangement random;
            centre      (0 0 0);
            innerRadius 0.00705;    // smallest radius of the centres [m]
            outerRadius 0.00754;    // largest radius of the centres [m]
            count       2000;
            minDistance 1.02e-4;    // [m]
            seed        1;          // optional, default 1
            angle       30;         // optional [deg], the domain's sector
            zMin        0;          // 3D [m]
            zMax        0.001;      // 3D [m]
        }
    \endverbatim

SourceFiles
    randomAnnulus.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_fillRegions_randomAnnulus_H
#define slurry_fillRegions_randomAnnulus_H

#include "fillRegion.H"

namespace Foam
{
namespace slurry
{
namespace fillRegions
{

/*---------------------------------------------------------------------------*\
                        Class randomAnnulus Declaration
\*---------------------------------------------------------------------------*/

class randomAnnulus
:
    public fillRegion
{
public:

    //- Runtime type information
    TypeName("randomAnnulus");


    // Constructors

        //- Construct from the region's sub-dictionary and the domain
        using fillRegion::fillRegion;


    //- Destructor
    virtual ~randomAnnulus() = default;


    // Member functions

        //- Append the region's points and the volume of each
        virtual void fill
        (
            std::vector<vec3>& points,
            std::vector<scalar>& volumes
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fillRegions
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
