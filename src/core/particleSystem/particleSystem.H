/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleSystem

Description
    The particle sets of a run and the models that move them, registered on
    the run's Time (an objectRegistry) under the name "particleSystem", so
    that function objects (constant/controlDict 'functions') find what they
    measure without knowing the solver:
    \verbatim
        const particleSystem& system = particleSystem::lookup(runTime);
        for (const particleModel& m : system.models()) { ... }
    \endverbatim

    The solver owns it and fills it as it reads the case.  It also carries
    the named scalars of the run state: those restored from the start
    time's checkpoint (for objects created after the state is loaded) and
    the holders asked to save theirs at every checkpoint.

SourceFiles
    particleSystem.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleSystem_H
#define slurry_particleSystem_H

#include "particleModel.H"
#include "regIOobject.H"
#include "PtrList.H"

#include <map>
#include <string>
#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                        Class runStateHolder Declaration
\*---------------------------------------------------------------------------*/

//- Something outside the models whose state a restart must restore
class runStateHolder
{
public:

    virtual ~runStateHolder() = default;

    //- Add the named scalars that a restart needs
    virtual void saveState(std::map<std::string, double>& state) const = 0;
};


/*---------------------------------------------------------------------------*\
                        Class particleSystem Declaration
\*---------------------------------------------------------------------------*/

class particleSystem
:
    public regIOobject
{
    // Private data

        const solverContext& context_;

        const PtrList<particleModel>& models_;

        std::vector<const particleSet*> sets_;

        //- Named scalars of the checkpoint the run started from
        std::map<std::string, double> restoredState_;

        mutable std::vector<const runStateHolder*> holders_;


public:

    //- Runtime type information
    TypeName("particleSystem");

    //- The name it is registered under
    static const word registeredName;


    // Constructors

        //- Register on context.runTime; the models are the solver's list,
        //  one per set, in the order of the sets
        particleSystem
        (
            const solverContext& context,
            const PtrList<particleModel>& models
        );

        particleSystem(const particleSystem&) = delete;
        void operator=(const particleSystem&) = delete;


    //- The system registered on this Time; a fatal error naming the
    //  caller if there is none (not run by sphDemFoam)
    static const particleSystem& lookup
    (
        const objectRegistry& runTime,
        const word& caller
    );


    // Member functions

        const solverContext& context() const { return context_; }

        const PtrList<particleModel>& models() const { return models_; }

        //- The particle sets, in the order of the models
        const std::vector<const particleSet*>& sets() const { return sets_; }

        void addSet(const particleSet& set) { sets_.push_back(&set); }

        const std::map<std::string, double>& restoredState() const
        {
            return restoredState_;
        }

        void setRestoredState(const std::map<std::string, double>& s)
        {
            restoredState_ = s;
        }

        //- Ask h to save its state at every checkpoint (h outlives the
        //  run or calls removeStateHolder)
        void addStateHolder(const runStateHolder& h) const;
        void removeStateHolder(const runStateHolder& h) const;

        //- The state of every holder
        void saveState(std::map<std::string, double>& state) const;

        //- Not written: the solver writes the checkpoint
        virtual bool writeData(Ostream&) const { return true; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
