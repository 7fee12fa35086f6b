/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::fillRegions::boxRegion

Description
    A regular lattice of the given spacing in a box (cell-centred: the
    first layer sits half a spacing inside the region; an axis of zero
    extent, as z in 2D, gets one layer); 'packing hexagonal' (2D) puts
    rows about dx sqrt(3)/2 apart, alternate rows shifted by dx/2.  Each
    point stands for dx^dimension (hexagonal: dx dy).

Usage
    \verbatim
        block
        {
            type    box;
            min     (0.01 0.01 0.01);    // [m]
            max     (0.09 0.05 0.09);    // [m]
            spacing 0.01;                // [m]
            packing square;              // optional: square, hexagonal (2D)
        }
    \endverbatim

SourceFiles
    boxRegion.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_fillRegions_boxRegion_H
#define slurry_fillRegions_boxRegion_H

#include "fillRegion.H"

namespace Foam
{
namespace slurry
{
namespace fillRegions
{

/*---------------------------------------------------------------------------*\
                            Class boxRegion Declaration
\*---------------------------------------------------------------------------*/

class boxRegion
:
    public fillRegion
{
public:

    //- Runtime type information
    TypeName("box");


    // Constructors

        //- Construct from the region's sub-dictionary and the domain
        using fillRegion::fillRegion;


    //- Destructor
    virtual ~boxRegion() = default;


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
