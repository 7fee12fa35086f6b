/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sphForcePass

Description
    The continuity and momentum sums of the SPH liquid (sph.H, eqs 14-15)
    for the kernel Kernel and the viscous term Viscous (viscousTerms/):
    the accelerations and density rates of the fluid particles and the
    loads of the fluid on each wall.  Each particle gathers from its
    neighbours within the support (full neighbour lists, no atomics): the
    fluid ones in the vector loop of fluidSums, the dummies (and, coupled,
    the fluid too) in a scalar loop; both take the pair physics of the
    same inline functions.

    The Verlet list holds the pairs to 2h + skin of its build, each row in
    ascending order: the sums skip the pairs now beyond the support 2h
    (their kernel terms are zero), so a sum visits the same pairs in the
    same order whenever the list was built.

SourceFiles
    sphForcePassTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphForcePass_H
#define slurry_sphForcePass_H

#include "sphForceFields.H"
#include "sphPairFields.H"
#include "dummyWalls.H"
#include "verletList.H"
#include "minimumImage.H"

#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class sphForcePass Declaration
\*---------------------------------------------------------------------------*/

template<class Kernel, class Viscous>
class sphForcePass
{
public:

    //- The neighbours of one particle within the support, per thread:
    //  fluid (with images) as structure of arrays for the vector loop,
    //  dummies apart; and the separations of the whole row
    struct rowScratch
    {
        std::vector<std::uint32_t> fB;
        std::vector<double> fDx, fDy, fDz, fR2;
        std::vector<std::uint32_t> nearB;
        std::vector<vec3> nearD;
        std::vector<double> nearR2;
        std::vector<double> tDx, tDy, tDz, tR2;

        //- Room for a row of the given length
        void reserve(const std::size_t rowLength);
    };


private:

    // Private data

        const Kernel& K_;
        const verletList& list_;
        const minimumImage& separation_;
        const sphPairFields& fluid_;
        const dummyFields& dummies_;
        const forceFields& fields_;
        const forceConstants& c_;


    // Private member functions

        //- Split the row of a into its fluid and other neighbours within
        //  the support; the counts in nFluid, nNear
        void splitRow
        (
            const std::size_t a,
            rowScratch& s,
            std::size_t& nFluid,
            std::size_t& nNear
        ) const;

        //- v_a - v_b of dummy w for particle a (the no-slip velocity of
        //  'wallVelocity')
        inline vec3 dummyRelativeVelocity
        (
            const std::size_t a,
            const std::size_t w,
            const vec3& vA
        ) const;

        //- Add the force of a on the dummy b (pressure and viscous parts
        //  of its acceleration) to the loads of the dummy's wall
        inline void addWallLoad
        (
            const std::size_t a,
            const std::size_t b,
            const vec3& aP,
            const vec3& aV,
            std::vector<wallLoad>& loads
        ) const;

        //- The sums over the neighbours of the scalar loop, and the wall
        //  loads of the dummies among them
        void nearSums
        (
            const std::size_t a,
            const pairParticle& A,
            const rowScratch& s,
            const std::size_t nNear,
            vec3& accA,
            double& drhoA,
            std::vector<wallLoad>& loads
        ) const;


public:

    // Constructors

        sphForcePass
        (
            const Kernel& K,
            const verletList& list,
            const minimumImage& separation,
            const sphPairFields& fluid,
            const dummyFields& dummies,
            const forceFields& fields,
            const forceConstants& c
        );


    // Member functions

        //- Acceleration and density rate of fluid particle a, its loads
        //  on the walls added to loads
        void particle
        (
            const std::size_t a,
            rowScratch& s,
            vec3* acc,
            double* drho,
            std::vector<wallLoad>& loads
        ) const;

        //- Every fluid particle; the loads of each of the nWalls walls
        void evaluate
        (
            vec3* acc,
            double* drho,
            const label nWalls,
            std::vector<wallLoad>& loads
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#ifdef NoRepository
    #include "sphForcePassTemplates.C"
#endif

#endif

// ************************************************************************* //
