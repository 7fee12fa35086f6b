/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleModels::sph

Description
    Weakly compressible SPH liquid with generalised-Newtonian viscosity
    (Chen, Glowinski & Wheeler 2020, eqs 14-18), selected as 'model sph;'
    for a particle set in constant/sphDemProperties.  Settings are read
    from constant/sphProperties, the viscosity model from
    constant/rheologyProperties (see rheologyModel).

    Continuity (eq 14), with optional density diffusion (Molteni &
    Colagrossi 2009, coefficient delta):
    \f[
        \frac{d\rho_a}{dt} = \sum_b m_b v_{ab}\cdot\nabla_a W_{ab}
          + 2\delta h c_0 \sum_b V_b (\rho_b - \rho_a)
            \frac{-r_{ab}\cdot\nabla_a W_{ab}}{r_{ab}^2 + \eta^2}
    \f]
    Momentum (eq 15), pressure part
    \f$ -\sum_b m_b (P_a/\rho_a^2 + P_b/\rho_b^2)\nabla_a W_{ab} + g \f$
    and viscous part either
      - monaghanCleary (the paper's harmonic-mean form):
        \f$ \sum_b m_b \xi \frac{4\mu_a\mu_b}{\rho_a\rho_b(\mu_a+\mu_b)}
            \frac{v_{ab}\cdot r_{ab}}{r_{ab}^2+\eta^2}\nabla_a W_{ab} \f$,
        with \f$ \xi = d + 2 \f$ (4 in 2D, 5 in 3D): for any normalised
        radial kernel the sum tends to
        \f$ \frac{1}{2(d+2)}[\nabla^2 v + 2\nabla(\nabla\cdot v)] \f$ times
        \f$ 2\mu/\rho \f$ for uniform viscosity, so this xi recovers
        \f$ \mu\nabla^2 v/\rho \f$ in incompressible flow (derivation in
        doc/sph.md; proved by the Poiseuille and Couette tests);
      - morris (Morris, Fox & Zhu 1997):
        \f$ \sum_b m_b \frac{\mu_a+\mu_b}{\rho_a\rho_b}
            \frac{r_{ab}\cdot\nabla_a W_{ab}}{r_{ab}^2+\eta^2} v_{ab} \f$.
    \f$ \eta^2 = 0.01 h^2 \f$.  Tait equation of state (taitEquation.H).

    Shear rate \f$ \dot\gamma = \sqrt{2 D:D} \f$ from a velocity
    gradient chosen by 'shearRateCorrection':
      - none (default): the SPH gradient
        \f$ \nabla v_a = \sum_b V_b (v_b - v_a)\otimes\nabla_a W_{ab} \f$,
        the dummies carrying the no-slip velocity of 'wallVelocity';
      - kernelGradient: the same, times the inverse of
        \f$ \sum_b V_b (x_b - x_a)\otimes\nabla_a W_{ab} \f$ (Bonet &
        Lok 1999): exact for linear fields;
      - quadraticFit, cubicFit: a kernel-weighted least-squares fit of a
        polynomial of degree 2 or 3 in r = x - x_a, through v_a, to the
        fluid neighbours and, for each dummy neighbour b, to the wall
        velocity at the point where the segment a-b crosses the wall (at
        \f$ d_a/(d_a + d_w) \f$ of it, as Morris's extrapolation), weights
        \f$ V_b W_{ab} \f$ (Taylor-series / moving-least-squares gradient):
        the gradient is the fit's linear part, exact for fields of that
        degree next to a wall too.  In the viscous term a dummy then
        carries the viscosity of the fit's shear rate midway between a and
        the wall (at half the weighted mean crossing point), instead of
        a's.  Falls back to the SPH gradient (and a's viscosity) where the
        fit is singular (fewer independent neighbours than the 5 / 9 (2D)
        or 9 / 19 (3D) monomials).  Costs one NxN solve per particle.
        Why: the dummies' extrapolated velocities are linear through the
        wall, so next to a wall the SPH sums see a kinked profile (6 %
        (n = 0.5) and 16 % (n = 0.3) too low a shear rate on the first row
        in tests/regression/powerLawPoiseuille), and inside a steep
        profile (gammaDot ~ |y|^(1/n)) the third derivative biases both
        the SPH sum and the quadratic fit by a few per cent, amplified
        (1-n)/n times in the velocity.  Measured there, L2 error of the
        profile at 20 particles across, n = 0.5 / 0.3: none 0.9 / 3.7 %,
        kernelGradient - / 3.3 %, quadraticFit - / 2.8 %,
        cubicFit 0.16 / 0.36 %.
    The viscosity of every particle then follows from the rheology model.
    Newtonian liquids skip this pass.

    Walls: dummy particles (Adami, Hu & Adams 2012) in wallLayers layers
    behind each wall of the 'walls' dictionary (plane, cylinder; see wall),
    moving with the wall.  Their pressure is extrapolated from the fluid,
    \f$ P_w = [\sum_f P_f W_{wf} + (g - a_w)\cdot\sum_f \rho_f r_{wf}
    W_{wf}] / \sum_f W_{wf} \f$, and their density follows from the EOS.
    No-slip, in the viscous term and the shear rate, by 'wallVelocity':
      - morris (default; Morris, Fox & Zhu 1997): pairwise linear
        extrapolation, \f$ v_{ab} = \beta (v_a - v_w) \f$,
        \f$ \beta = \min(\beta_{max}, 1 + d_w/d_a) \f$ with d the
        distances to the wall, \f$ \beta_{max} = 8 \f$ (Morris's 1.5
        leaves a slip of 4 % of u_max in the Poiseuille test);
      - adami: \f$ 2 v_w - \hat v_f \f$ (Shepard average of the fluid).

    Viscous prefactor ('viscousCalibration'):
      - continuum (default): xi = (d + 2)/c (monaghanCleary), 1/c (morris)
        with c = int F r^(d+3)/(r^2+eta^2) dr / int F r^(d+1) dr, which
        removes the bias of the eta^2 term (c = 0.984 for wendlandC2,
        h = 1.3 dx, 2D): exact for an isotropic (disordered or hexagonal)
        particle arrangement;
      - squareLattice: exact for a shear flow along the axes of a square
        lattice (monaghanCleary is anisotropic there: its response is 0.80
        along the axes and 1.04 at 30 degrees at h = 1.3 dx in 2D; morris
        is isotropic, 0.963);
      - none: xi = d + 2 and 1.

    Time integration: kick-drift-kick leapfrog, one force evaluation per
    step, accelerations and density rates kept in the checkpoint so that
    restarts are exact.  Time-step limits (adjustTimeStep yes):
    \f[
        \Delta t \le C_{cfl}\frac{h}{c_0 + |v|_{max}},\quad
        \Delta t \le C_{visc}\frac{\rho_0 h^2}{\mu_{max}},\quad
        \Delta t \le C_f \sqrt{h/|a|_{max}}
    \f]
    with \f$ \mu_{max} \f$ the current largest apparent viscosity (times 3
    for monaghanCleary, whose compressive modes diffuse at 3 nu).

    Neighbour search: a Verlet list (Verlet 1967) of the pairs closer than
    2h + skin (skin = neighbourSkin h), kept while no fluid or dummy
    particle has moved more than skin/2 since its build, and built again
    after the solver sorted the particles, a wrap into the sector, and on
    a restart; the sums skip the pairs now beyond 2h, and each particle's
    neighbours are in ascending order, so results do not depend on when
    the list was built (restarts stay bit-identical, any skin gives the
    same bits).

    Failure detection: a density outside
    \f$ \rho_0 (1 \pm \f$ maxDensityVariation\f$ ) \f$, a particle faster
    than the speed of sound c0, or a particle beyond a wall stops the run
    (the solver then writes the last good state).

Usage
    constant/sphProperties:
    \verbatim
        kernel              wendlandC2;     // wendlandC2 | wendlandC4 | cubicSpline
        particleSpacing     1e-4;           // dx [m], as in system/fillDict
        hByDx               1.3;            // smoothing length h = hByDx dx
        referenceDensity    1000;           // rho0 [kg/m^3]
        speedOfSound        1.0;            // c0 [m/s], or:
        // referenceVelocity 0.1;           // c0 = 10 V (paper eq 18)
        backgroundPressure  0;              // optional [Pa]
        viscousTerm         monaghanCleary; // monaghanCleary | morris
        viscousCalibration  continuum;      // optional: continuum | squareLattice | none
        wallVelocity        morris;         // optional: morris | adami
        shearRateCorrection none;           // optional: none | kernelGradient
                                            // | quadraticFit | cubicFit
                                            // (false | true: none | kernelGradient)
        densityDiffusion    0;              // optional delta (0.1 typical)
        maxDensityVariation 0.3;            // optional failure threshold
        timeStep            { cfl 0.25; viscous 0.125; force 0.25; }  // optional
        neighbourSkin       0.3;            // optional (4) [h]
        wallLayers          3;              // optional: depth of dummies in dx, default 2h
        wallLoads           { writeInterval 1; }   // optional [steps]
        wallRepulsion       { distance 0.25; strength 1; }  // optional (1)
        hydrostaticSurface  (0 0.04 0);     // optional (2)
        bodyForce           (0 0 0);        // optional [m/s^2], the liquid's,
                                            // added to gravity (e.g. -grad p/rho)
        rotationalPeriodicity { axis (0 0 1); angle 30; }  // optional (3)
        walls
        {
            floor { type plane; point (0 0 0); normal (0 1 0); }
        }
    \endverbatim
    (1) The paper's repulsive-force boundary, as a safety net beside the
        dummy particles: a fluid particle closer than distance*dx to a
        wall gets a force per mass of Monaghan's (1994) form
        D [(r0/s)^4 - (r0/s)^2]/s along the wall normal, D = strength
        c0^2; its reaction is in the wall's pressure load.
    (2) A fresh start in hydrostatic equilibrium below this point of the
        free surface: p = rho0 g.(x - x_s), the density from the Tait
        equation (times the fluid fraction with a coupling).
    (3) A sector of the geometry 0 <= theta < angle about the axis (see
        sectorPeriodicity) stands for the whole: particles leaving
        through a seam come back through the other, turned, and the
        neighbour search sees turned images across the seams.  Curved
        walls give the dummies of one sector (a whole number of spacings
        per ring); the wall loads written are those of the sector,
        loadOnWall gives those of the whole wall (the components along
        the axis times the number of sectors, the others cancel).  In 3D the domain
        is a box round the sector and the images (to 2h beyond the
        seams, plus the dummies' depth).  Given in the domain of
        sphDemProperties, every set shares the sector (the DEM solids and
        the coupling too, which needs it there); here, the liquid alone.
    (4) Skin of the Verlet neighbour list over h, default 0.3: the list
        holds the pairs within (2 + neighbourSkin) h and is built again
        once a particle (fluid or dummy) has moved neighbourSkin h/2; 0
        builds it at every step.  Speed, not results, depends on it: a
        larger skin means fewer builds but more pairs to test, and more
        memory ((1 + s/2)^3 times the pairs in 3D).  Measured: 0.1-0.7
        within 10 % of each other in a moving 3D box, 0.3-0.7 within 3 %
        in the 2D Couette viscometer (0.1: +15 %); 0 was 3 times slower
        than 0.3 in 3D.  Cut to fit where a periodic length is shorter
        than 2 (2h + skin) (writeInfo says so).

SourceFiles
    sph.C
    sphCheck.C
    sphIO.C
    sphSweeps.C

See also
    sphSettings, dummyWalls, sphNeighbourSearch, sphSectorImages,
    shearRateEstimate, sphForcePass, viscousTerms::monaghanCleary,
    viscousTerms::morris

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleModels_sph_H
#define slurry_particleModels_sph_H

#include "particleModel.H"
#include "sphSettings.H"
#include "dummyWalls.H"
#include "sphSectorImages.H"
#include "sphNeighbourSearch.H"
#include "shearRateEstimate.H"
#include "minimumImage.H"
#include "sphForceFields.H"
#include "conjugateGradientSolver.H"
#include "implicitViscousTerm.H"
#include "flowScale.H"
#include "rheologyModel.H"
#include "particleFields.H"
#include "IOdictionary.H"
#include "OFstream.H"

#include <memory>

namespace Foam
{
namespace slurry
{
namespace particleModels
{

/*---------------------------------------------------------------------------*\
                             Class sph Declaration
\*---------------------------------------------------------------------------*/

class sph
:
    public particleModel
{
public:

    typedef sphSettings::viscousForm viscousForm;
    typedef sphSettings::shearRateForm shearRateForm;

    //- Force and torque of the fluid on one wall
    typedef slurry::wallLoad wallLoad;


private:

    // Settings

        IOdictionary sphDict_;
        IOdictionary rheologyDict_;
        sphSettings settings_;
        autoPtr<rheologyModel> rheology_;


    // Walls, images, search

        //- The walls and their dummy particles
        dummyWalls dummies_;

        //- Images of the fluid and dummies across the sector's seams
        sphSectorImages images_;

        //- Verlet list over [fluid | fluid images | dummies | dummy images]
        std::unique_ptr<sphNeighbourSearch> search_;

        shearRateEstimate shearRate_;

        //- The liquid carries the solids' suspension stress (the
        //  coupling's relativeViscosity and shearRateFactor fields; set
        //  at start, mixtureViscosity.H)
        bool suspension_;


    // Scratch

        std::vector<vec3> vEval_;
        std::vector<scalar> rhoEval_;

        //- Fluid data with the images appended (rotational periodicity)
        std::vector<vec3> vAll_;
        std::vector<scalar> rhoAll_, massAll_, pAll_, muAll_;

        //- p/rho^2 and m/rho of the fluid (with images) and the dummies,
        //  per force evaluation
        std::vector<double> pOverRho2_;
        std::vector<double> mOverRho_;

        //- With the suspension stress: the carrier's shear rates, and
        //  the suspension's share of each particle's viscosity
        std::vector<double> mixtureScratch_;
        std::vector<double> suspensionShare_;

        //- The walls' torque centres of the force pass
        std::vector<vec3> wallCentres_;

        //- viscousIntegration implicit: the velocities after the kicks,
        //  the right-hand side and the solution of the viscous solve
        std::vector<vec3> vStar_, viscousRhs_, viscousSolution_;
        implicitViscousPairs viscousPairs_;


    // State

        bool initialised_;
        scalar time_;
        std::vector<wallLoad> loads_;
        label nEvaluations_;
        std::unique_ptr<OFstream> loadFile_;

        //- viscousIntegration implicit: the last step's solves (their
        //  iterations summed, the largest residual), the totals of the
        //  run, the log file, and a solve that did not converge
        conjugateGradientSolver::result lastSolve_;
        label nSolves_;
        label nSolveIterations_;
        std::unique_ptr<OFstream> solverFile_;
        std::string viscousFailure_;

        //- The run's flowScale that the speed of sound was last set for
        //  (sphSoundSpeed.C; unset: sphProperties' c0)
        flowScale::value flowScaleApplied_;


    // Private member functions

        //- Fluid particles and their images: the neighbour index below
        //  which a neighbour is fluid
        std::size_t nFluidAll() const
        {
            return set_.size() + images_.nFluid();
        }

        //- The values of field name of the set, or null if it has none
        template<class Type>
        Type* optionalField(const word& name) const
        {
            return set_.found(name) ? set_.get<Type>(name).begin() : nullptr;
        }

        //- True if the set is the liquid of a two-way coupling (the
        //  solver context's coupling roles)
        bool twoWayLiquid() const
        {
            return context_.coupling.fluid == &set_ && context_.coupling.twoWay;
        }

        //- The coupling's fluid fraction and the solids' reaction on the
        //  liquid (null: not the liquid of a two-way coupling)
        const double* fluidFraction() const
        {
            return twoWayLiquid() ? set_.get(fields::fluidFraction).begin() : nullptr;
        }

        const vec3* couplingForce() const
        {
            return twoWayLiquid() ? set_.get(fields::couplingForce).begin() : nullptr;
        }

        //- Gravity plus the liquid's body force (per unit mass)
        vec3 gravity() const { return context_.gravity + settings_.bodyForce; }

        //- With the suspension stress: the mixture's viscosity from the
        //  carrier's at the shear rate gammaDot (null: Newtonian)
        void mixViscosity(const scalar* gammaDot);

        //- Dummy positions, velocities and accelerations at time t
        void placeWalls(const scalar t);

        //- Particles on or beyond a seam come into the sector
        void wrapIntoSector();

        //- Masses of the particles without one, from their volumes
        void setMasses();

        //- Densities of a fresh start in hydrostatic equilibrium
        void setHydrostaticDensity();

        //- Accelerations and density rates of the state (x, v, rho) at t
        void computeDerivatives
        (
            const scalar t,
            const vec3* v,
            const scalar* rho
        );

        //- The sweeps for the selected kernel (sphSweeps.C)
        void evaluate(const vec3* v, const scalar* rho);

        template<template<int> class Kernel>
        void dispatch(const vec3* v, const scalar* rho);

        template<class Kernel>
        void sweeps(const Kernel& K, const vec3* v, const scalar* rho);

        //- Pressure of the fluid and the dummies' extrapolated state
        template<class Kernel>
        void wallPass
        (
            const Kernel& K,
            const minimumImage& separation,
            const vec3* v,
            const scalar* rho
        );

        template<class Kernel>
        void shearRatePass
        (
            const Kernel& K,
            const minimumImage& separation,
            const vec3* v,
            const scalar* rho
        );

        template<class Kernel>
        void forcePass
        (
            const Kernel& K,
            const minimumImage& separation,
            const vec3* v,
            const scalar* rho
        );

        //- p/rho^2 and m/rho of the nFA fluid particles (with images) and
        //  the dummies
        void pairTerms(const scalar* P, const scalar* rho, const scalar* m);

        //- The constants and fields of the force pass (and of the
        //  implicit viscous term), for pressures and viscosities with
        //  their images
        forceConstants forceConstantsOf(const scalar support) const;

        forceFields forceFieldsOf(const scalar* P, const scalar* mu);

        //- viscousIntegration implicit (sphViscousSolve.C): the viscous
        //  term of the step by backward Euler from the velocities after
        //  the kicks, on the state of the step's evaluation
        void solveViscosity(const scalar dt);

        template<template<int> class Kernel>
        void dispatchViscousSolve(const scalar dt);

        template<class Kernel, class Viscous>
        void viscousSolve(const Kernel& K, const scalar dt);

        //- Write the step's solves to postProcessing/viscousSolver
        void writeSolverRecord(const scalar t);

        //- The viscous time-step limit (explicit integration)
        scalar viscousTimeStep() const;

        //- The run's count of implicit solves and iterations, to the log
        void reportViscousSolves() const;

        //- The speed of sound for the flow scales s (sphSoundSpeed.C),
        //  and which bound sets it
        scalar flowSoundSpeedOf(const flowScale::value& s, std::string& why) const;

        //- The speed of sound of the next step: that of new flow scales
        //  of the run, else the current one
        scalar pendingSoundSpeed() const;

        //- New flow scales of the run: the speed of sound for them, the
        //  densities mapped to keep the pressures
        void followFlowScale();

        void writeLoads(const scalar t);

        //- The first failure of the density, speed or wall checks
        std::string densityCheck() const;
        std::string speedCheck() const;
        std::string wallCheck() const;

        //- Stop on a start state that is not plausible (sphStartChecks.C)
        void checkStartState() const;


public:

    //- Runtime type information
    TypeName("sph");


    // Constructors

        sph
        (
            particleSet& set,
            const dictionary& dict,
            const solverContext& context
        );


    //- Destructor: with 'DebugSwitches { sph 1; }' reports the searches
    virtual ~sph();


    // Member functions

        //- Smoothing length [m]
        scalar h() const { return settings_.h; }

        //- Loads of the last evaluation, one per wall
        const std::vector<wallLoad>& wallLoads() const { return loads_; }

        const PtrList<wall>& walls() const { return dummies_.walls(); }

        //- The neighbour list of the last evaluation (over fluid, fluid
        //  images, dummies, dummy images)
        const verletList& neighbours() const { return search_->list(); }

        bool loadOnWall
        (
            const word& wallName,
            vec3& force,
            vec3& torque
        ) const override;

        bool loadPartOnWall
        (
            const word& wallName,
            word& part,
            vec3& force,
            vec3& torque
        ) const override;

        scalar cutoff() const override { return 2*settings_.h; }
        void start() override;
        scalar maxDeltaT() const override;
        void evolve(const scalar t, const scalar dt) override;
        std::string check() const override;

        //- The velocities, and the viscous accelerations of implicit
        //  viscosity, times f
        void scaleMotion(const scalar f) override;
        void saveState(std::map<std::string, double>& s) const override;
        void restoreState(const std::map<std::string, double>& s) override;
        void wallSurfaces
        (
            std::vector<vec3>& points,
            std::vector<std::vector<label>>& faces,
            std::vector<label>& index
        ) const override;
        void writeInfo(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
