/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Plausibility of the SPH model's start state, before anything is
    derived from it: a particle volume or mass that is not positive and
    finite, or two liquid particles at (almost) the same place, which the
    kernel's gradient would push apart at any speed.  Each stops with the
    particle named.  (The speed, density and wall checks of sphCheck.C run
    on the started state too, from the solver.)

\*---------------------------------------------------------------------------*/

#include "sph.H"
#include "cellLinkedList.H"
#include "vectorString.H"

#include <cmath>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::checkStartState() const
{
    const std::size_t n = set_.size();
    const std::int64_t* id = set_.id();
    const vec3* x = set_.position();
    const word file = context_.runTime.timeName()/"particles.h5";

    for (const char* name : {"volume", "mass"})
    {
        const double* q = optionalField<double>(name);
        if (!q)
        {
            continue;
        }
        // (a mass of 0 is 'not given': set from the volume)
        const bool zeroAllowed = std::string(name) == "mass";
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!std::isfinite(q[i]) || q[i] < 0 || (q[i] == 0 && !zeroAllowed))
            {
                FatalErrorInFunction
                    << "Particle " << id[i] << " of set '"
                    << set_.name().c_str() << "' at "
                    << vectorString(x[i], 10).c_str() << " has " << name
                    << " " << q[i] << " in the start state " << file
                    << ": it must be > 0 and finite" << nl << exit(FatalError);
            }
        }
    }

    // Coincident particles: closer than 1 % of the particle spacing
    const double tooClose = 0.01*settings_.dx;
    cellLinkedList cells(context_.domain, std::max(settings_.dx, 1e-300));
    cells.build(x, n);
    for (std::size_t i = 0; i < n; ++i)
    {
        std::size_t partner = n;
        double r2Min = tooClose*tooClose;
        cells.forNeighbours
        (
            i, x,
            [&](const std::size_t j, const vec3&, const double r2)
            {
                if (r2 < r2Min)
                {
                    r2Min = r2;
                    partner = j;
                }
            }
        );
        if (partner < n)
        {
            FatalErrorInFunction
                << "Particles " << id[i] << " at "
                << vectorString(x[i], 10).c_str() << " and " << id[partner]
                << " at " << vectorString(x[partner], 10).c_str()
                << " of set '" << set_.name().c_str() << "' in the start state "
                << file << " are " << std::sqrt(r2Min) << " m apart, less"
                << " than 1 % of the particle spacing " << settings_.dx
                << " m of constant/sphProperties: two fills overlap?" << nl
                << exit(FatalError);
        }
    }
}

// ************************************************************************* //
