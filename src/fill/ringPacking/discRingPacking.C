/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ringPacking.H"

#include <algorithm>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

int Foam::slurry::spheresOnRing
(
    const double r,
    const double s,
    const double angle
)
{
    return std::max(1, int(std::lround(angle*r/s)));
}


namespace
{

//- Distance of neighbours along a ring: the chord of a step, or of the
//  sector's angle to its own image; none for a lone sphere of the whole
//  ring
double ringChord(const double r, const int n, const double angle)
{
    const double twoPi = 6.283185307179586;
    if (n == 1 && angle >= twoPi*(1 - 1e-12))
    {
        return std::numeric_limits<double>::max();
    }
    return 2*r*std::sin(0.5*angle/n);
}


//- Rings s apart inwards from rOut whose spheres clear each other (and
//  their images) by the clearance; closest lowered to their chords
int clearRings
(
    const double rOut,
    const double s,
    const double angle,
    const double clearance,
    double& closest
)
{
    int nr = 0;
    for (int k = 0; ; ++k)
    {
        const double r = rOut - k*s;
        if (r < 0.5*s)
        {
            break;
        }
        const double c =
            ringChord(r, Foam::slurry::spheresOnRing(r, s, angle), angle);
        if (c < clearance)
        {
            break;
        }
        closest = std::min(closest, c);
        nr = k + 1;
    }
    return nr;
}

} // End anonymous namespace


Foam::slurry::ringPacking
Foam::slurry::packDiscRings
(
    const double Ro,
    const double zBottom,
    const double H,
    const double zTop,
    const double d,
    const double phi,
    const double angle
)
{
    ringPacking none;
    const double R = 0.5*d;
    const double rOut = Ro - R;
    const double zLo = zBottom + R;
    if (!(phi > 0) || !(d > 0) || !(rOut > 0) || !(zTop >= zLo))
    {
        return none;
    }
    const double clearance = packingClearance*d;
    const double target = phi*0.5*angle*Ro*Ro*H/(3.14159265358979323846/6*d*d*d);

    // Of the layer counts the band allows and the ring spacings s (the
    // spacing along a ring too) from the packing's clearance up, the
    // arrangements whose count is within 1 % of the fraction's, the one
    // with the widest closest spacing (or the nearest count)
    ringPacking best = none;
    double bestDeviation = std::numeric_limits<double>::max();
    const double band = zTop - zLo;
    const int layersMax = 1 + int(std::floor(band/clearance + 1e-9));
    const double s0 = d*std::cbrt(3.14159265358979323846/(6*phi));
    for (int nz = 1; nz <= layersMax; ++nz)
    {
        const double dz = nz > 1 ? band/(nz - 1) : 0;
        for (double s = clearance; s < 3*s0; s *= 1.002)
        {
            ringPacking p;
            p.spacing = s;
            p.layers = nz;
            p.zFirst = zLo;
            p.zLast = nz > 1 ? zTop : zLo;

            // Rings s apart inwards from the cup, down to the innermost
            // whose spheres clear each other (and their images)
            p.lastRing = rOut;
            double closest = std::numeric_limits<double>::max();
            const int nr = clearRings(rOut, s, angle, clearance, closest);
            if (nr == 0)
            {
                continue;
            }
            p.rings = nr;
            p.firstRing = rOut - (nr - 1)*s;
            long perLayer = 0;
            for (int k = 0; k < nr; ++k)
            {
                perLayer += spheresOnRing(p.firstRing + k*s, s, angle);
            }
            p.count = perLayer*nz;
            p.volumeFraction = phi*p.count/target;
            if (nr > 1)
            {
                closest = std::min(closest, s);
            }
            if (nz > 1)
            {
                closest = std::min(closest, dz);
            }
            p.closest = closest;

            keepIfBetter(p, target, best, bestDeviation);
        }
    }
    return best;
}


// ************************************************************************* //
