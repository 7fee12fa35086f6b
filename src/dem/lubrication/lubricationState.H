/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::lubricationState

Description
    What the DEM model keeps of its lubrication (demLubrication.C): the
    settings (null: no lubrication) and the outcome of the last step, the
    films' forces on the walls among it.

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_lubricationState_H
#define slurry_granular_lubricationState_H

#include "lubricationSettings.H"
#include "lubricationSystem.H"
#include "demRecords.H"

#include "messageStream.H"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace slurry
{
namespace granular
{

struct lubricationState
{
    std::unique_ptr<lubricationSettings> settings;

    //- The implicit step's system (its storage kept between steps)
    lubricationSystem system;

    //- Sums over the DEM steps of the solver step of the films' force and
    //  torque on every wall, and their number
    std::vector<wallLoad> wallLoads;
    int samples = 0;

    //- Of the last DEM step
    std::size_t pairs = 0;
    std::size_t wallLinks = 0;
    int iterations = 0;

    //- Why a DEM step of the solver step failed (empty: none did)
    std::string failure;

    //- Of the run: the set's name, solves, their iterations and pairs,
    //  and the wall-clock seconds of the lubrication
    std::string setName;
    std::uint64_t solves = 0;
    std::uint64_t totalIterations = 0;
    std::uint64_t totalPairs = 0;
    double seconds = 0;

    lubricationState() = default;
    lubricationState(const lubricationState&) = delete;

    //- The run's totals in the log
    ~lubricationState()
    {
        if (solves > 0)
        {
            Info<< "dem (" << setName.c_str() << "): lubrication, " << solves
                << " implicit steps, " << double(totalIterations)/solves
                << " conjugate-gradient iterations and "
                << double(totalPairs)/solves << " pairs per step, "
                << seconds << " s" << endl;
        }
    }

    bool active() const { return bool(settings); }

    //- At a solver step's start: no loads, no failure
    void beginStep(const std::size_t nWalls)
    {
        wallLoads.assign(nWalls, wallLoad());
        samples = 0;
        failure.clear();
    }

    //- The mean force and torque of the films on wall w over the step
    vec3 meanForce(const std::size_t w) const
    {
        return samples > 0 ? vec3(wallLoads[w].force/samples) : vec3::Zero();
    }
    vec3 meanTorque(const std::size_t w) const
    {
        return samples > 0 ? vec3(wallLoads[w].torque/samples) : vec3::Zero();
    }

    //- The widest gap the forces reach (0: none)
    double reach(const double Rmax) const
    {
        return settings ? settings->reach(Rmax) : 0;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
