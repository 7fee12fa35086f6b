/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ringPacking.H"

#include <algorithm>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Ring k's centre radius
double ringRadius(const Foam::slurry::ringPacking& p, const int k)
{
    return p.firstRing + k*p.ringSpacing();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::slurry::keepIfBetter
(
    const ringPacking& p,
    const double target,
    ringPacking& best,
    double& bestDeviation
)
{
    // Within 1 % of the count: the widest spacing; otherwise the nearest
    // count
    const double deviation = std::max(std::abs(p.count/target - 1), 0.01);
    if
    (
        deviation < bestDeviation
     || (deviation == bestDeviation && p.closest > best.closest)
    )
    {
        best = p;
        bestDeviation = deviation;
    }
}


double Foam::slurry::closestCentres
(
    const ringPacking& p,
    const double depth
)
{
    const double pi = 3.14159265358979323846;
    const double alpha = 2*pi/p.perRing;
    const bool threeD = depth > 0;
    const double sz = threeD ? depth/p.layers : 0;

    // Every other sphere relative to one of ring k, layer 0: ring k + dk,
    // layer dl at dl sz or, across the periodic seam, (layers - dl) sz
    // away (its own image a depth away), turned by half a step when
    // dk + dl is odd
    const int nLayers = threeD ? p.layers : 1;
    double best = std::numeric_limits<double>::max();
    for (int k = 0; k < p.rings; ++k)
    {
        const double r1 = ringRadius(p, k);
        for (int dk = 0; k + dk < p.rings; ++dk)
        {
            const double r2 = ringRadius(p, k + dk);
            for (int dl = 0; dl < nLayers; ++dl)
            {
                const int half = (dk + dl) % 2;
                const double dzs[2] =
                    {dl*sz, threeD ? (nLayers - dl)*sz : 0.0};
                for (const double dz : dzs)
                {
                    for (int j = -2; j <= 2; ++j)
                    {
                        if (dk == 0 && dz == 0 && half == 0 && j == 0)
                        {
                            continue;   // itself
                        }
                        const double dTheta = (j + 0.5*half)*alpha;
                        const double d2 =
                            r1*r1 + r2*r2 - 2*r1*r2*std::cos(dTheta) + dz*dz;
                        best = std::min(best, std::sqrt(std::max(d2, 0.0)));
                    }
                }
            }
        }
    }
    return best;
}


Foam::slurry::ringPacking Foam::slurry::packAnnulusRings
(
    const double Ri,
    const double Ro,
    const double d,
    const double phi,
    const double depth,
    const int sectors
)
{
    ringPacking none;
    const long S = std::max(1, sectors);
    const double R = 0.5*d;
    const double w = (Ro - Ri) - d;
    if (!(w >= 0) || !(phi > 0) || !(d > 0))
    {
        return none;
    }
    const bool threeD = depth > 0;

    // The count of the volume fraction
    const double gapArea = Ro*Ro - Ri*Ri;    // over pi
    const double target =
        threeD
      ? phi*gapArea*depth/(4.0/3.0*R*R*R)
      : phi*gapArea/(R*R);

    const int ringsMax = 1 + int(std::floor(w/(0.5*d) + 1e-9));
    const int layersMax =
        threeD ? std::max(1, int(std::floor(depth/(0.5*d) + 1e-9))) : 1;

    ringPacking best = none;
    double bestDeviation = std::numeric_limits<double>::max();
    for (int nr = 1; nr <= ringsMax; ++nr)
    {
        for (int nz = 1; nz <= layersMax; ++nz)
        {
            const long N = S*std::lround(target/(double(nr)*nz*S));
            if (N < 3 || N < S)
            {
                continue;
            }
            ringPacking p;
            p.rings = nr;
            p.perRing = int(N);
            p.layers = nz;
            p.count = long(nr)*p.perRing*nz;
            p.firstRing = nr > 1 ? Ri + R : 0.5*(Ri + Ro);
            p.lastRing = nr > 1 ? Ro - R : p.firstRing;
            p.volumeFraction = phi*p.count/target;
            p.closest = closestCentres(p, depth);

            keepIfBetter(p, target, best, bestDeviation);
        }
    }
    return best;
}


// ************************************************************************* //
