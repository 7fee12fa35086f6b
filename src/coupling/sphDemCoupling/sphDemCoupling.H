/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sphDemCoupling

Description
    Unresolved two-way coupling of an SPH liquid (particles a) and DEM
    solids (particles i), after Robinson, Ramaioli & Luding (2014) and
    Chen, Glowinski & Wheeler (2020, eqs 19-20), with the fluid-particle
    force split of Anderson & Jackson's model A:

      - fluid fraction at every fluid particle from the solids' volumes
        through the coupling kernel of width h_c (couplingKernel),
        eps_a = max(1 - sum_i V_i W(r_ai, h_c), epsMin);
      - the liquid is locally averaged: its SPH density is the superficial
        one, eps rho (continuity eq 14 unchanged), the equation of state
        takes rho = (eps rho)/eps; at a fresh start each fluid particle's
        mass and density are scaled by its eps, so the liquid starts at
        its own density rho0;
      - at every DEM particle, Shepard interpolation (weights w_ai =
        W_ai / sum_b W_bi) of the liquid's velocity u_f, fluid fraction,
        density and apparent viscosity (the rheology model's, at the SPH
        shear rate), and the pressure gradient
        grad p_i = sum_a V_a (p_a - p_i) grad W(r_ia, h_c);
      - the viscosity of the drag law: 'dragViscosity local' (default)
        takes the liquid's apparent viscosity interpolated to the particle
        (the rheology model at the SPH shear rate); 'slip' takes the
        rheology model at the particle's own shear rate |u_r|/d (the
        usual definition for a sphere settling in a power-law liquid,
        Chhabra 2006; the unresolved liquid cannot shear at the scale of
        a particle it does not resolve);
      - force on the particle: F_p = -V_i grad p (buoyancy included,
        never added again) held over the step, and drag beta (u_f - v)
        with beta from the drag model (dragModel: u_r = u_f - v is the
        interstitial slip; Re = eps rho_f d |u_r| / mu) held, evaluated by
        the DEM model with the particle's velocity at each of its substeps
        (whose length it keeps below m/(2 beta));
      - twoWay: the reaction of every particle, minus the impulse of its
        fluid forces in the solids' step (as the DEM kicks gave it) over
        the step's length, is spread to the fluid particles with the same
        weights, held over the fluid step and given half in each kick, so
        the momentum of liquid plus solids is conserved to round-off;
        oneWay: the liquid does not see the solids (eps = 1, no reaction).

    With the domain's rotational periodicity (a sector standing for the
    whole) the searches see the images of the liquid and of the solids
    across the seams (sectorImages): the liquid's velocity turned with
    its images, a solid image's reaction turned onto the liquid near it.

    In 2D the liquid is a slab of unit depth and the solids are spheres
    in a layer of thickness 'depth' (couplingProperties, 2D only): a
    sphere counts for V_i/depth in the 2D-normalised fluid fraction, gets
    the force -V_i grad p and its drag in newtons, and the liquid gets
    the reaction per unit depth, -(F_p + F_d)/depth.

    Order within a solver step: beforeStep() (fields from the state at the
    start of the step), the solids' step, afterSolids() (reaction), the
    liquid's step.

Usage
    constant/couplingProperties:
    \verbatim
        coupling        twoWay;     // none oneWay twoWay
        fluid           liquid;     // the SPH particle set
        solids          grains;     // the DEM particle set
        dragModel       DiFelice;   // DiFelice ErgunWenYu Beetstra Stokes
        dragViscosity   local;      // optional: local | slip
        depth           1e-3;       // 2D only: thickness of the solids' layer [m]
        fluidFraction
        {
            kernel      wendlandC2;
            hByD        2.5;        // h_c over the largest diameter (or h [m])
            epsMin      0.3;
        }
        suspensionStress            // optional (suspensionViscosity.H)
        {
            relativeViscosity   BoyerHydrodynamic;  // none: no stress
        }
    \endverbatim

    Suspension stress (twoWay; suspensionViscosity): the disturbance flow
    round the solids, which the unresolved liquid does not resolve, is
    given to the liquid as the mixture's viscosity, mu_r(phi) times the
    carrier's at the local shear rate, with phi = 1 - eps at every fluid
    particle.  The drag on the solids takes the carrier's own viscosity.
    By default the hydrodynamic part of Boyer et al. (2011); the DEM
    contacts carry the contact part.

SourceFiles
    sphDemCoupling.C
    sphDemCouplingSuspension.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_sphDemCoupling_H
#define slurry_sphDemCoupling_H

#include "particleSet.H"
#include "domainBox.H"
#include "cellLinkedList.H"
#include "couplingKernel.H"
#include "sectorImages.H"
#include "dragModel.H"
#include "rheologyModel.H"
#include "suspensionViscosity.H"
#include "IOdictionary.H"
#include "Time.H"

#include <memory>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                       Class sphDemCoupling Declaration
\*---------------------------------------------------------------------------*/

class sphDemCoupling
{
public:

    enum class mode { oneWay, twoWay };


private:

    // Private data

        IOdictionary dict_;
        const domainBox& domain_;
        mode mode_;
        particleSet& fluid_;
        particleSet& solids_;
        autoPtr<dragModel> drag_;

        //- The liquid's rheology at the particles' slip shear rate (null:
        //  the local apparent viscosity of the liquid)
        autoPtr<rheologyModel> slipRheology_;
        std::unique_ptr<couplingKernel> kernel_;

        //- The solids' suspension stress, carried by the liquid (twoWay),
        //  and the solids fraction it sees at the fluid particles
        suspensionViscosity suspension_;
        std::vector<double> phi_;
        std::vector<double> fluidVolumeAll_;
        const Time& runTime_;

        std::unique_ptr<cellLinkedList> fluidCells_;
        std::unique_ptr<cellLinkedList> solidCells_;

        //- Rotational periodicity of the domain (null: none), and the
        //  liquid and the solids with their images across its seams, as
        //  the cells above were built on
        std::shared_ptr<const sectorPeriodicity> sector_;
        sectorImages fluidImages_;
        sectorImages solidImages_;


    // Scratch and diagnostics (per DEM particle)

        std::vector<double> invNorm_;      //- 1/sum_b W_bi (0: orphan)
        std::vector<double> volume_;       //- V_i (3D), V_i/depth (2D)
        std::vector<double> sphereVolume_; //- V_i
        double depth_;                     //- 2D: layer depth (3D: 1)
        std::vector<vec3> reaction_;       //- impulse/dt spread to the liquid
        std::vector<vec3> reactionAll_;    //- of the solids and their images
        std::vector<double> invNormAll_;
        std::vector<double> volumeAll_;
        std::vector<vec3> fluidVelocityAll_;
        std::size_t nOrphans_;
        std::size_t nClipped_;
        double seconds_;


    // Private member functions

        static particleSet& findSet
        (
            std::vector<std::unique_ptr<particleSet>>& sets,
            const dictionary& dict,
            const word& key
        );

        void search();

        //- Sphere volumes, and the volumes per depth for eps (2D)
        void updateVolumes();

        //- eps at the fluid particles (twoWay), and from it the factors
        //  of the suspension stress
        void fluidFraction();

        //- The factors of the suspension stress at the fluid particles
        //  from eps and the kernel's fill (sphDemCouplingSuspension.C)
        void suspensionFactors();

        //- The kernel's fill at the fluid particles
        void kernelFill();

        //- A warning when the solids' lubrication and the liquid's law
        //  both hold the near field
        void warnDoubleCounting() const;


public:

    // Constructors

        //- The coupling of two of the sets, in the domain (and the
        //  domain's sector: null, none)
        sphDemCoupling
        (
            const Time& runTime,
            const domainBox& domain,
            std::vector<std::unique_ptr<particleSet>>& sets,
            const std::shared_ptr<const sectorPeriodicity>& sector = nullptr
        );


    // Member functions

        //- True if constant/couplingProperties asks for a coupling
        static bool present(const Time& runTime);

        const particleSet& fluid() const { return fluid_; }
        const particleSet& solids() const { return solids_; }

        //- 2D: the thickness of the layer the solids stand for [m]
        //  (3D: 1, the solids are what they are)
        double depth() const { return depth_; }

        //- True if the liquid sees the solids (fluid fraction, reaction)
        bool twoWay() const
        {
            return mode_ == mode::twoWay;
        }

        //- True if the liquid carries the solids' suspension stress (the
        //  fields relativeViscosity and shearRateFactor on the fluid)
        bool suspensionStress() const
        {
            return mode_ == mode::twoWay && suspension_.active();
        }

        //- After the state is loaded, before the models start: the fluid
        //  fraction, and on a fresh start the liquid's mass and density
        //  scaled by it
        void start(const bool freshStart);

        //- Fluid fraction and the fluid forces on the solids at the start
        //  of a step
        void beforeStep();

        //- The solids' reaction onto the liquid (after the solids' step)
        void afterSolids();

        //- Wall-clock seconds spent in the coupling
        double seconds() const { return seconds_; }

        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
