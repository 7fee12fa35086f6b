/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::dummyWalls

Description
    The walls of the SPH liquid ('walls' of constant/sphProperties) and
    their dummy particles (Adami, Hu & Adams 2012), a structure of arrays:
    layers behind each wall continuing the fluid's packing, moving with
    the wall, and, with rotational periodicity, their images after them.

    Each evaluation places the dummies at the time of the state
    (placeDummies), gives them the pressure extrapolated from the fluid,
    \f$ P_w = [\sum_f P_f W_{wf} + (g - a_w)\cdot\sum_f \rho_f r_{wf}
    W_{wf}] / \sum_f W_{wf} \f$, the density of the equation of state and
    Adami's no-slip velocity \f$ 2 v_w - \hat v_f \f$ (extrapolate), and
    pushes fluid particles too close to a wall back (repel, the optional
    'wallRepulsion' of Monaghan 1994).

    The dummies are not a particle set of the run: they are made again
    from the walls at every start, so neither the output nor the
    checkpoint holds them (the layouts alone are kept, see saveLayouts).

SourceFiles
    dummyWalls.C
    dummyWallsTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_dummyWalls_H
#define slurry_dummyWalls_H

#include "wall.H"
#include "wallLoad.H"
#include "sphSettings.H"
#include "sphSectorImages.H"
#include "verletList.H"
#include "minimumImage.H"
#include "particleSet.H"
#include "PtrList.H"

#include <map>
#include <string>
#include <vector>

namespace Foam
{
namespace slurry
{

//- The dummies' data the pair sweeps read (dummies then their images)
struct dummyFields
{
    const vec3* v;              //- prescribed velocities
    const vec3* vGhost;         //- Adami's no-slip velocity 2 v_w - v_f
    const scalar* p;
    const scalar* rho;
    const scalar* mass;
    const int* wall;            //- index of the wall
    const scalar* depth;        //- distance behind the wall (> 0)

    //- Rigid motion of each wall at the evaluation time
    const wallMotion::pose* poses;

    //- Distance of fluid particle a to wall w: fluidDistance[w*nFluid + a]
    const scalar* fluidDistance;
    std::size_t nFluid;
};


//- The fluid data of the wall extrapolation, with the images
struct fluidSample
{
    std::size_t nFluidAll;      //- fluid and fluid images
    const vec3* x;              //- positions of every particle searched
    const vec3* v;
    const scalar* rho;
    const scalar* p;
};


/*---------------------------------------------------------------------------*\
                         Class dummyWalls Declaration
\*---------------------------------------------------------------------------*/

class dummyWalls
{
    // Private data

        PtrList<wall> walls_;

        //- The packing of each wall's dummies
        std::vector<wall::dummyLayout> layouts_;

        std::vector<vec3> x0_;         //- reference positions
        std::vector<vec3> x_;          //- current positions
        std::vector<vec3> v_;          //- prescribed velocities
        std::vector<vec3> a_;          //- prescribed accelerations
        std::vector<vec3> vGhost_;     //- no-slip velocity 2 v_w - v_f
        std::vector<scalar> p_;
        std::vector<scalar> rho_;
        std::vector<scalar> mass_;
        std::vector<int> wall_;        //- index of the wall
        std::vector<scalar> depth_;    //- distance behind the wall (> 0)

        //- Turn of each dummy of a moving wall into the sector
        std::vector<int> turn_;

        //- Rigid motion of each wall at the evaluation time (the no-slip
        //  extrapolation works on the velocity relative to it)
        std::vector<wallMotion::pose> poses_;

        //- Distance of every fluid particle to every wall [w*nF + a] (for
        //  the Morris wall velocity and the wall repulsion)
        std::vector<scalar> fluidDistance_;


    // Private member functions

        //- Keep the dummies from index 'from' on that lie in the sector
        void keepSector
        (
            const sectorPeriodicity& sector,
            const std::size_t from,
            std::vector<scalar>& volume
        );

        //- Wrap the dummies of wall w from index 'from' on into the
        //  domain; stop if one lies outside it
        void wrapIntoDomain
        (
            const label w,
            const std::size_t from,
            const domainBox& domain,
            const scalar wallDepth,
            const dictionary& sphDict
        );


public:

    // Constructors

        dummyWalls() = default;


    // Member functions

        //- Read the walls of the 'walls' sub-dictionary of sphDict
        void read(const dictionary& sphDict, const domainBox& domain);

        const PtrList<wall>& walls() const { return walls_; }

        //- Dummies, without their images
        std::size_t size() const { return x0_.size(); }

        //- Positions of the dummies and their images
        const std::vector<vec3>& positions() const { return x_; }

        //- Fit the layouts again at the next make()
        void clearLayouts() { layouts_.clear(); }

        //- Dummy particles of every wall, continuing the packing of set
        void make
        (
            const particleSet& set,
            const sphSettings& settings,
            const domainBox& domain,
            const dictionary& sphDict
        );

        //- Dummy positions, velocities and accelerations at time t; true
        //  if a dummy came into the sector through a seam
        bool place
        (
            const scalar t,
            const domainBox& domain,
            const sectorPeriodicity* sector
        );

        //- Distances of the n fluid particles x to every wall at time t
        void measureFluidDistances
        (
            const scalar t,
            const vec3* x,
            const std::size_t n
        );

        //- Room for the images chosen, with their sources' mass, depth
        //  and wall
        void resizeForImages(const sphSectorImages& images);

        //- Positions and prescribed motion of the images from their
        //  sources
        void placeImages(const sphSectorImages& images);

        //- The pressure, density and no-slip velocity of the images from
        //  their sources
        void updateImages(const sphSectorImages& images);

        //- Pressure, density and Adami velocity of every dummy from its
        //  fluid neighbours (row nFluidAll + w of the list)
        template<class Kernel>
        void extrapolate
        (
            const Kernel& K,
            const verletList& list,
            const minimumImage& separation,
            const fluidSample& fluid,
            const vec3& g,
            const taitEquation& eos
        );

        //- Monaghan's wall repulsion on the n fluid particles, and its
        //  reaction in the wall loads
        void repel
        (
            const scalar t,
            const vec3* x,
            const double* m,
            vec3* acc,
            const std::size_t n,
            const sphSettings& settings,
            std::vector<wallLoad>& loads
        ) const;

        //- The data of the pair sweeps, for nFluid fluid particles
        dummyFields fields(const std::size_t nFluid) const;

        //- Largest squared speed of a dummy
        scalar maxSpeedSqr() const;

        //- Layouts in the checkpoint's map, under the key prefix
        void saveLayouts
        (
            const std::string& prefix,
            std::map<std::string, double>& s
        ) const;

        //- Layouts from the checkpoint (none if a wall has none)
        void restoreLayouts
        (
            const std::string& prefix,
            const std::map<std::string, double>& s
        );

        //- One description per wall, with its layout in units of dx
        void writeInfo(Ostream& os, const scalar dx) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#ifdef NoRepository
    #include "dummyWallsTemplates.C"
#endif

#endif

// ************************************************************************* //
