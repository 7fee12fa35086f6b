/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Failure detection of the SPH model: a density outside rho0 (1 +-
    maxDensityVariation), a particle faster than the speed of sound, or a
    particle beyond a wall; an implicit viscous solve short of its
    tolerance.

\*---------------------------------------------------------------------------*/

#include "sph.H"
#include "vectorString.H"

#include <sstream>



// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string Foam::slurry::particleModels::sph::densityCheck() const
{
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    const double* rho = set_.get<double>("density").begin();
    const double* eps = fluidFraction();
    const scalar rho0 = settings_.eos.rho0;
    const double lo = rho0*(1 - settings_.maxDensityVariation);
    const double hi = rho0*(1 + settings_.maxDensityVariation);

    std::size_t bad = n;
    #pragma omp parallel for reduction(min:bad) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        const double r = eps ? rho[i]/eps[i] : rho[i];
        if (!(r >= lo && r <= hi))
        {
            bad = std::min(bad, i);
        }
    }
    if (bad == n)
    {
        return std::string();
    }
    std::ostringstream os;
    os  << "density blow-up: particle " << set_.id()[bad] << " at "
        << vectorString(x[bad]) << " has density " << rho[bad]
        << " kg/m^3, outside rho0 (1 +- " << settings_.maxDensityVariation
        << ") = [" << lo << ", " << hi << "] (speed of sound "
        << settings_.eos.c0 << " m/s too low, or time step too large?)";
    return os.str();
}


std::string Foam::slurry::particleModels::sph::speedCheck() const
{
    // Faster than sound: the weakly compressible liquid (Mach < 0.1 by
    // its c0) has broken down locally, whatever its density says yet
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    const vec3* v = set_.velocity();
    const double c2 = settings_.eos.c0*settings_.eos.c0;
    std::size_t fast = n;
    #pragma omp parallel for reduction(min:fast) schedule(static) if(n >= parallelThreshold)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(v[i].squaredNorm() <= c2))
        {
            fast = std::min(fast, i);
        }
    }
    if (fast == n)
    {
        return std::string();
    }
    std::ostringstream os;
    os  << "particle " << set_.id()[fast] << " at " << vectorString(x[fast])
        << " moves at " << v[fast].norm() << " m/s, faster than the"
        << " speed of sound " << settings_.eos.c0 << " m/s (the weakly"
        << " compressible liquid has broken down there)";
    return os.str();
}


std::string Foam::slurry::particleModels::sph::wallCheck() const
{
    const std::size_t n = set_.size();
    const vec3* x = set_.position();
    const PtrList<wall>& walls = dummies_.walls();
    forAll(walls, w)
    {
        const wallMotion::pose p = walls[w].motion().at(time_);
        std::size_t crossed = n;
        #pragma omp parallel for reduction(min:crossed) schedule(static) if(n >= parallelThreshold)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (walls[w].signedDistance(x[i], p) < 0)
            {
                crossed = std::min(crossed, i);
            }
        }
        if (crossed < n)
        {
            const double dist = walls[w].signedDistance(x[crossed], p);
            std::ostringstream os;
            os  << "particle " << set_.id()[crossed] << " at "
                << vectorString(x[crossed]) << " crossed wall '"
                << walls[w].name() << "' (" << -dist
                << " m behind it)";
            return os.str();
        }
    }
    return std::string();
}


std::string Foam::slurry::particleModels::sph::check() const
{
    std::string failure = viscousFailure_;
    if (failure.empty())
    {
        failure = densityCheck();
    }
    if (failure.empty())
    {
        failure = speedCheck();
    }
    if (failure.empty())
    {
        failure = wallCheck();
    }
    return failure;
}


// ************************************************************************* //
