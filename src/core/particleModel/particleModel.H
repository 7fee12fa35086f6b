/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleModel

Description
    Abstract base of the physics that moves one particle set (the SPH liquid,
    the DEM solids, ...), selected at run time by the keyword 'model' of the
    set's entry in constant/sphDemProperties:
    \verbatim
        particleSets
        {
            grains
            {
                model       ballistic;
                ballisticCoeffs { ... }
            }
        }
    \endverbatim

    A model registers the fields it needs on its set when constructed, is
    told when the initial state is loaded (start), advances the set by one
    step (evolve), may limit the time step (maxDeltaT) and may report an
    instability of its own (check; NaN and escapes are checked by the
    solver for every set).  One virtual call per sweep: the per-particle
    work stays in plain loops inside the model.

SourceFiles
    particleModel.C
    particleModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleModel_H
#define slurry_particleModel_H

#include "solverContext.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "label.H"

#include <map>
#include <memory>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class particleModel Declaration
\*---------------------------------------------------------------------------*/

class particleModel
{
protected:

    // Protected data

        //- The set this model moves
        particleSet& set_;

        //- The set's entry in sphDemProperties
        const dictionary& dict_;

        const solverContext& context_;


public:

    //- Runtime type information
    TypeName("particleModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            particleModel,
            dictionary,
            (
                particleSet& set,
                const dictionary& dict,
                const solverContext& context
            ),
            (set, dict, context)
        );


    // Constructors

        particleModel
        (
            particleSet& set,
            const dictionary& dict,
            const solverContext& context
        );

        particleModel(const particleModel&) = delete;
        void operator=(const particleModel&) = delete;


    //- Selector: reads 'model' from dict
    static autoPtr<particleModel> New
    (
        particleSet& set,
        const dictionary& dict,
        const solverContext& context
    );


    //- Destructor
    virtual ~particleModel() = default;


    // Member functions

        const particleSet& set() const { return set_; }

        //- The model's coefficients: the '<model>Coeffs' sub-dictionary
        const dictionary& coeffs() const;

        //- Neighbour search radius used for sorting (0: no sorting)
        virtual scalar cutoff() const { return 0; }

        //- The state is loaded (fresh start or restart): check it and
        //  prepare what is derived from it
        virtual void start() {}

        //- Largest stable time step for the current state
        virtual scalar maxDeltaT() const { return VGREAT; }

        //- Advance the set from t to t + dt
        virtual void evolve(const scalar t, const scalar dt) = 0;

        //- Describe a model-specific instability (empty: none)
        virtual std::string check() const { return std::string(); }

        //- Scale the set's motion by f (a warm start to a new driving
        //  speed): its velocities and angular velocities; a model with
        //  more state linear in the velocities scales that too
        virtual void scaleMotion(const scalar f);

        //- Internal state of the model held in particleSet form (e.g. DEM
        //  contact histories: one 'particle' per contact), saved in the
        //  checkpoint beside the particle sets and restored before
        //  start().  Names must be unique: prefix them with the set name.
        //  Absent from the checkpoint of a fresh start: left empty.
        virtual std::vector<particleSet*> stateSets() { return {}; }

        //- Named scalars that a restart must restore (step counters ...)
        virtual void saveState(std::map<std::string, double>&) const {}
        virtual void restoreState(const std::map<std::string, double>&) {}

        //- Force [N] and torque [N m] of the set on its wall of this name,
        //  averaged over the last step (torque about the wall's moving
        //  rotation origin); false if the model has no such wall.  In 2D
        //  both are per unit depth.
        virtual bool loadOnWall
        (
            const word& wallName,
            vec3& force,
            vec3& torque
        ) const
        {
            return false;
        }

        //- A named part of loadOnWall that the solids' suspension stress
        //  gives (the liquid's: 'suspension', of the mixture's viscosity;
        //  the solids': 'lubrication', of their films); false if none
        virtual bool loadPartOnWall
        (
            const word& wallName,
            word& part,
            vec3& force,
            vec3& torque
        ) const
        {
            return false;
        }

        //- Surfaces of the model's walls (reference frame) for VTK output;
        //  index labels the wall of each face
        virtual void wallSurfaces
        (
            std::vector<vec3>& points,
            std::vector<std::vector<label>>& faces,
            std::vector<label>& index
        ) const
        {}

        //- Print the effective set-up (every coefficient, defaults too)
        virtual void writeInfo(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
