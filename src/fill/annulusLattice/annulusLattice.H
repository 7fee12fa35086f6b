/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::fillRegions::annulusLattice

Description
    Rings about the z axis between innerRadius and outerRadius: a whole
    number of rings about dx sqrt(3)/2 apart, or 'rings' of them evenly,
    each with round(angle r/dx) particles, or 'perRing' on every ring (the
    stagger then exact round the ring; 'spacing' is then not used round
    the ring), over the sector 0 <= theta < 'angle' [deg] only or the
    whole ring, alternate rings staggered by half an angle step: locally
    hexagonal.  In 3D the rings repeat along z between centre.z + zMin and
    centre.z + zMax, a spacing apart or in 'layers' layers evenly,
    alternate layers then staggered by half a step too (a start packing
    of solids, see ringPacking).  Each point stands for r dTheta dr dz
    (dz = 1 in 2D).

Usage
    \verbatim
        gap
        {
            type        annulus;
            centre      (0 0 0);
            innerRadius 0.00700;    // [m]
            outerRadius 0.00759;    // [m]
            spacing     1e-4;       // [m]
            rings       5;          // optional
            perRing     400;        // optional
            angle       30;         // optional [deg], default 360
            zMin        0;          // 3D [m]
            zMax        0.001;      // 3D [m]
            layers      10;         // optional, 3D
        }
    \endverbatim

SourceFiles
    annulusLattice.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_fillRegions_annulusLattice_H
#define slurry_fillRegions_annulusLattice_H

#include "fillRegion.H"

namespace Foam
{
namespace slurry
{
namespace fillRegions
{

/*---------------------------------------------------------------------------*\
                       Class annulusLattice Declaration
\*---------------------------------------------------------------------------*/

class annulusLattice
:
    public fillRegion
{
public:

    //- Runtime type information
    TypeName("annulus");


    // Constructors

        //- Construct from the region's sub-dictionary and the domain
        using fillRegion::fillRegion;


    //- Destructor
    virtual ~annulusLattice() = default;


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
