/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphDemSolver.H"

#include <unordered_set>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::sphDemSolver::checkInitialState() const
{
    const double domainSize = (domain_.max() - domain_.min()).norm();
    const double stepLength =
        adjustTimeStep_
      ? min(maxDeltaT_, runTime_.deltaTValue()) : runTime_.deltaTValue();
    for (const auto& setPtr : sets_)
    {
        const particleSet& set = *setPtr;
        const vec3* x = set.position();
        const vec3* v = set.velocity();
        const std::int64_t* id = set.id();
        std::unordered_set<std::int64_t> seen;
        seen.reserve(set.size());

        for (std::size_t i = 0; i < set.size(); ++i)
        {
            const bool finite = x[i].allFinite() && v[i].allFinite();
            if (!finite || !domain_.contains(x[i]))
            {
                FatalErrorInFunction
                    << "Particle " << id[i] << " of set '"
                    << set.name().c_str() << "' in " << startFile_
                    << " is at " << str(x[i]).c_str() << " with velocity "
                    << str(v[i]).c_str() << ": "
                    << (finite ? "outside the domain" : "not finite")
                    << " min " << str(domain_.min()).c_str()
                    << " max " << str(domain_.max()).c_str()
                    << " of constant/sphDemProperties." << nl
                    << "Fill only inside the domain (system/fillDict) or"
                    << " enlarge the domain." << nl << exit(FatalError);
            }
            if (v[i].norm()*stepLength > domainSize)
            {
                FatalErrorInFunction
                    << "Particle " << id[i] << " of set '"
                    << set.name().c_str() << "' in " << startFile_
                    << " has velocity " << str(v[i]).c_str() << ": at "
                    << v[i].norm() << " m/s it would cross the whole domain ("
                    << domainSize << " m) in one step of " << stepLength
                    << " s; the state is corrupt or the set-up wrong" << nl
                    << exit(FatalError);
            }
            if
            (
                domain_.dimension() == 2
             && (x[i][2] != domain_.min()[2] || v[i][2] != 0)
            )
            {
                FatalErrorInFunction
                    << "Particle " << id[i] << " of set '"
                    << set.name().c_str() << "' in " << startFile_
                    << " has position " << str(x[i]).c_str()
                    << " and velocity " << str(v[i]).c_str()
                    << ": in a 2D case z must be " << domain_.min()[2]
                    << " and the z velocity zero" << nl << exit(FatalError);
            }
            if (!seen.insert(id[i]).second)
            {
                FatalErrorInFunction
                    << "Particle id " << id[i] << " appears twice in set '"
                    << set.name().c_str() << "' of " << startFile_ << nl
                    << exit(FatalError);
            }
        }
    }
}


void Foam::slurry::sphDemSolver::checkStartedModels() const
{
    // The models' own checks (overlaps beyond maxOverlap, grains or
    // liquid beyond a wall, speeds at or above the speed of sound,
    // densities out of range) on the start state, before the first step
    for (label s = 0; s < nSets(); ++s)
    {
        const std::string why = models_[s].check();
        if (!why.empty())
        {
            FatalErrorInFunction
                << "The start state " << startFile_ << " is not valid: set '"
                << sets_[s]->name().c_str() << "': " << why.c_str() << nl
                << "Fix the initial state (system/fillDict, then"
                << " fillParticles) or the model's inputs." << nl
                << exit(FatalError);
        }
    }
}


std::string Foam::slurry::sphDemSolver::findInstability() const
{
    for (label s = 0; s < nSets(); ++s)
    {
        const particleSet& set = *sets_[s];
        const vec3* x = set.position();
        const vec3* v = set.velocity();
        const std::size_t n = set.size();

        std::size_t bad = n;
        #pragma omp parallel for reduction(min:bad) schedule(static) if(n >= parallelThreshold)
        for (std::size_t i = 0; i < n; ++i)
        {
            if
            (
                !x[i].allFinite() || !v[i].allFinite()
             || !domain_.contains(x[i])
            )
            {
                bad = std::min(bad, i);
            }
        }
        if (bad < n)
        {
            const bool finite = x[bad].allFinite() && v[bad].allFinite();
            return
                "particle " + std::to_string(set.id()[bad]) + " of set '"
              + set.name() + "' "
              + (finite ? "escaped the domain" : "has a non-finite state")
              + ": position " + str(x[bad]) + ", velocity " + str(v[bad]);
        }

        const std::string own = models_[s].check();
        if (!own.empty())
        {
            return "set '" + set.name() + "': " + own;
        }
    }
    return std::string();
}

// ************************************************************************* //
