/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::viscometer::viscometerGeometry

Description
    The geometry of the virtual coaxial-cylinder viscometer described by
    constant/viscometerProperties, as viscometerSetup writes it into
    constant/viscometerGeometry: the domain, the particle spacing and the
    reference velocity, the walls of the liquid and of the solids, the
    fill regions of the liquid and of the solids (the solids' rings and
    layers packed by ringPacking, or at random), the scene options of the
    liquid and of the coupling.

    With solids (solidsMassFraction > 0) it reads the liquid's density
    (referenceDensity of sphProperties), the solids' diameter and density
    (the solids set of demProperties and its material) and the coupling's
    smoothing length (couplingKernel of couplingProperties' fluidFraction,
    default 3 d) from the case's dictionaries as written, their function
    entries not run: they include the geometry that this computes.  The
    geometry is computed once and written once.

    See viscometerSetup for the scenes and the entries written.

SourceFiles
    viscometerGeometry.C
    viscometerGeometrySolids.C
    viscometerGeometryIO.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_viscometerGeometry_H
#define slurry_viscometer_viscometerGeometry_H

#include "viscometerSpec.H"
#include "ringPacking.H"
#include "geometryEntries.H"
#include "Time.H"

namespace Foam
{
namespace slurry
{
namespace viscometer
{

/*---------------------------------------------------------------------------*\
                     Class viscometerGeometry Declaration
\*---------------------------------------------------------------------------*/

class viscometerGeometry
{
    // Private data

        //- constant/viscometerProperties
        const dictionary& dict_;

        //- The description, defaults filled in
        viscometerSpec spec_;

        word scene_;
        word bobWall_;
        bool cup_;
        bool sector_;
        bool slab_;
        bool threeD_;

        // Solids

            scalar massFraction_;
            word solidsSet_;
            word wallMaterial_;
            bool randomSolids_;
            label solidsSeed_;

            //- Diameter [m] (0: no solids)
            scalar d_;

            //- Densities of the liquid and of the solids [kg/m^3]
            scalar rhoL_;
            scalar rhoS_;

            //- Volume fraction [-]
            scalar phi_;

            //- slab3D: the least slab of two coupling supports [m]
            scalar minSlab_;

            //- The coupling's support and a diameter [m]
            scalar solidsReach_;

            //- The gap's packing and, cupAndBob3D, the one under the bob
            ringPacking gap_;
            ringPacking bottom_;

        // Derived sizes

            scalar Ri_;
            scalar Ro_;
            label resolution_;
            scalar maxRpm_;
            scalar dx_;
            scalar margin_;
            scalar V_;
            scalar vRim_;
            scalar depth_;
            scalar angle_;

            //- Sectors round the axis
            label S_;

            scalar xMin_, xMax_, yMin_, yMax_, zMin_, zMax_;

            //- cupAndBob3D: the liquid column above and below the bob's end
            scalar fillLength_;
            scalar fillBottom_;


    // Private member functions

        //- Radii, spacing, margin, reference velocity; cupAndBob3D heights
        void deriveSizes();

        //- Stop, naming 'resolution', when the scene's liquid particles
        //  could not fit in the machine's memory
        void checkParticleCount() const;

        //- slab3D, sector3D: the slab depth, a whole number of layers
        void deriveSlab();

        //- The sector angle and the number of sectors
        void deriveSector();

        //- The domain box round the annulus or the sector and its images
        void deriveDomain();

        //- The solids' entries of the case's dictionaries
        void readSolids(const Time& runTime);

        //- The gap's (and under the bob the) packing, checked
        void packSolids();

        //- The entries of the domain, spacing, velocity, scene options
        void writeDomain(Ostream& os) const;

        //- The liquid's walls and fill regions, the coupling's options
        void writeLiquid(Ostream& os) const;

        //- The solids' volume fraction, walls and fill regions
        void writeSolids(Ostream& os) const;

        //- cupAndBob3D: the solids' region under the bob, the gap's
        //  region (its arrangement) given
        annulusFill bottomFill(const annulusFill& gap) const;

        //- Log the solids' packing
        void writeSolidsInfo(Ostream& os) const;


public:

    //- Gravity of cupAndBob3D [m/s^2]
    static constexpr scalar g = 9.81;


    // Constructors

        //- Compute the geometry of viscometerProperties of the case
        viscometerGeometry(const dictionary& dict, const Time& runTime);


    // Member functions

        //- With solids
        bool solids() const
        {
            return massFraction_ > 0;
        }

        const viscometerSpec& spec() const
        {
            return spec_;
        }

        //- Write the dictionary 'viscometer' to the file
        void write(const fileName& file) const;

        //- Log the solids' packing and the geometry
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
