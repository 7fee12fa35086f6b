/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "randomAnnulusPacking.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::slurry::annulusRegion;
using Foam::slurry::vec3;

constexpr double twoPi = 6.28318530717958647692;

//- Angle of a sector within which the whole ring counts as one
bool wholeRing(const annulusRegion& g)
{
    return g.angle > twoPi*(1 - 1e-12);
}

bool planar(const annulusRegion& g)
{
    return !(g.zMax > g.zMin);
}

//- Angular width of a cell whose chord at rMin is 'width'
double cellAngle(const annulusRegion& g, const double width)
{
    return 2*std::asin(std::min(1.0, 0.5*width/g.rMin));
}


//- (r, theta, z) cells at least 'width' wide over the region, periodic
//  in theta and in a periodic z
class annulusCells
{
    const annulusRegion& g_;
    int nr_, nt_, nz_;
    double dr_, dt_, dz_;
    double cosTurn_, sinTurn_;

    //- First item of each cell (and the end), the items cell by cell
    std::vector<int> start_;
    std::vector<int> items_;
    std::vector<int> cellOf_;

    int cell(const int ir, const int it, const int iz) const
    {
        return (ir*nt_ + it)*nz_ + iz;
    }

    static int index(const double s, const double ds, const int n)
    {
        const int k = ds > 0 ? int(std::floor(s/ds)) : 0;
        return std::min(std::max(k, 0), n - 1);
    }

public:

    annulusCells(const annulusRegion& g, const double width)
    :
        g_(g),
        nr_(std::max(1, int(std::floor((g.rMax - g.rMin)/width)))),
        nt_(std::max(1, int(std::floor(g.angle/cellAngle(g, width))))),
        nz_(planar(g) ? 1 : std::max(1, int(std::floor((g.zMax - g.zMin)/width)))),
        dr_((g.rMax - g.rMin)/nr_),
        dt_(g.angle/nt_),
        dz_((g.zMax - g.zMin)/nz_),
        cosTurn_(std::cos(g.angle)),
        sinTurn_(std::sin(g.angle))
    {}

    void build(const std::vector<vec3>& x)
    {
        const int nCells = nr_*nt_*nz_;
        cellOf_.resize(x.size());
        start_.assign(nCells + 1, 0);
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            const double r = std::hypot(x[i].x(), x[i].y());
            double theta = std::atan2(x[i].y(), x[i].x());
            theta -= std::floor(theta/g_.angle)*g_.angle;
            cellOf_[i] = cell
            (
                index(r - g_.rMin, dr_, nr_),
                index(theta, dt_, nt_),
                index(x[i].z() - g_.zMin, dz_, nz_)
            );
            ++start_[cellOf_[i] + 1];
        }
        for (int c = 0; c < nCells; ++c)
        {
            start_[c + 1] += start_[c];
        }
        items_.resize(x.size());
        std::vector<int> fill(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            items_[fill[cellOf_[i]]++] = int(i);
        }
    }

    //- f(j, position of j's image) for every other centre (and image of
    //  itself) in the cells next to i's
    template<class F>
    void visit(const std::vector<vec3>& x, const int i, F f) const
    {
        const int c = cellOf_[i];
        const int iz = c % nz_;
        const int it = (c/nz_) % nt_;
        const int ir = c/(nz_*nt_);
        const double L = g_.zMax - g_.zMin;
        const bool ring = wholeRing(g_);
        for (int jr = std::max(0, ir - 1); jr <= std::min(nr_ - 1, ir + 1); ++jr)
        {
            for (int dt = -1; dt <= 1; ++dt)
            {
                int jt = it + dt;
                int turn = 0;
                if (jt < 0) { jt += nt_; turn = -1; }
                if (jt >= nt_) { jt -= nt_; turn = 1; }
                if (ring) { turn = 0; }
                for (int dz = (planar(g_) ? 0 : -1); dz <= (planar(g_) ? 0 : 1); ++dz)
                {
                    int jz = iz + dz;
                    int shift = 0;
                    if (jz < 0 || jz >= nz_)
                    {
                        if (!g_.periodicZ) { continue; }
                        shift = jz < 0 ? -1 : 1;
                        jz -= shift*nz_;
                    }
                    const int cj = cell(jr, jt, jz);
                    for (int k = start_[cj]; k < start_[cj + 1]; ++k)
                    {
                        const int j = items_[k];
                        if (j == i && turn == 0 && shift == 0)
                        {
                            continue;
                        }
                        vec3 p = x[j];
                        if (turn != 0)
                        {
                            const double s = turn*sinTurn_;
                            p = vec3
                            (
                                cosTurn_*x[j].x() - s*x[j].y(),
                                s*x[j].x() + cosTurn_*x[j].y(),
                                x[j].z()
                            );
                        }
                        p.z() += shift*L;
                        f(j, p);
                    }
                }
            }
        }
    }
};


//- Put a centre back into the region
void putBack(const annulusRegion& g, vec3& p)
{
    const double r =
        std::min(std::max(std::hypot(p.x(), p.y()), g.rMin), g.rMax);
    double theta = std::atan2(p.y(), p.x());
    theta -= std::floor(theta/g.angle)*g.angle;
    double z = p.z();
    if (planar(g))
    {
        z = g.zMin;
    }
    else if (g.periodicZ)
    {
        const double L = g.zMax - g.zMin;
        z -= std::floor((z - g.zMin)/L)*L;
    }
    else
    {
        z = std::min(std::max(z, g.zMin), g.zMax);
    }
    p = vec3(r*std::cos(theta), r*std::sin(theta), z);
}


//- Uniform on [0, 1) from the raw 64 bits
double uniform01(std::mt19937_64& gen)
{
    return double(gen() >> 11)*(1.0/9007199254740992.0);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string Foam::slurry::annulusRegion::check(const double minDistance) const
{
    std::ostringstream os;
    if (!(minDistance > 0))
    {
        os << "the distance " << minDistance << " must be positive";
    }
    else if (!(rMin >= minDistance) || !(rMax >= rMin))
    {
        os << "the radii " << rMin << " to " << rMax
           << " must rise from at least the distance " << minDistance
           << " (no packing at the axis)";
    }
    else if (!(angle > 0) || angle > twoPi*(1 + 1e-12))
    {
        os << "the sector angle " << angle << " rad must be in (0, 2 pi]";
    }
    else if (angle < cellAngle(*this, minDistance*(1 + 1e-3)))
    {
        os << "the sector " << angle << " rad is narrower than the distance "
           << minDistance << " at the radius " << rMin;
    }
    else if (zMax < zMin || (periodicZ && zMax - zMin < minDistance*(1 + 1e-3)))
    {
        os << "the z range " << zMin << " to " << zMax << " must rise"
           << (periodicZ ? " by at least the distance when periodic" : "");
    }
    return os.str();
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::slurry::randomPacking Foam::slurry::packAnnulusRandomly
(
    const annulusRegion& g,
    const long count,
    const double minDistance,
    const std::uint64_t seed,
    const int maxSweeps
)
{
    randomPacking result;
    std::vector<vec3>& x = result.centres;
    std::mt19937_64 gen(seed);
    x.reserve(std::max(0L, count));
    for (long i = 0; i < count; ++i)
    {
        const double u = uniform01(gen);
        const double theta = g.angle*uniform01(gen);
        const double w = uniform01(gen);
        const double r =
            std::sqrt(g.rMin*g.rMin + u*(g.rMax*g.rMax - g.rMin*g.rMin));
        const double z = planar(g) ? g.zMin : g.zMin + w*(g.zMax - g.zMin);
        x.emplace_back(r*std::cos(theta), r*std::sin(theta), z);
    }

    const double push = minDistance*(1 + 1e-3);
    annulusCells cells(g, push);
    std::vector<vec3> shift(x.size());
    std::vector<double> nearest(x.size());
    std::vector<double> overlap(x.size());
    const int n = int(x.size());
    double overlapBefore = std::numeric_limits<double>::max();
    for (int sweep = 0; sweep <= maxSweeps; ++sweep)
    {
        cells.build(x);

        #pragma omp parallel for schedule(static) if (n >= int(neighbourThreshold))
        for (int i = 0; i < n; ++i)
        {
            vec3 s = vec3::Zero();
            double closest = push;
            double sum = 0;
            cells.visit
            (
                x, i,
                [&](const int j, const vec3& p)
                {
                    vec3 d = x[i] - p;
                    const double dist = d.norm();
                    if (dist < push)
                    {
                        closest = std::min(closest, dist);
                        sum += push - dist;
                        // (coincident: apart along x, the lower index
                        // first)
                        const vec3 e =
                            dist > 0 ? vec3(d/dist)
                          : vec3(i < j ? -1.0 : 1.0, 0.0, 0.0);
                        s += 0.5*(push - dist)*e;
                    }
                }
            );
            shift[i] = s;
            nearest[i] = closest;
            overlap[i] = sum;
        }

        result.closest = n > 0
            ? *std::min_element(nearest.begin(), nearest.end())
            : push;
        result.sweeps = sweep;
        if (result.closest >= minDistance)
        {
            result.converged = true;
            break;
        }
        if (sweep == maxSweeps)
        {
            break;
        }
        if (sweep > 0 && sweep % stallSweeps == 0)
        {
            // Jammed: the overlaps no longer shrink
            double total = 0;
            for (const double o : overlap)
            {
                total += o;
            }
            if (total > (1 - stallReduction)*overlapBefore)
            {
                result.stalled = true;
                break;
            }
            overlapBefore = total;
        }
        for (int i = 0; i < n; ++i)
        {
            x[i] += shift[i];
            putBack(g, x[i]);
        }
    }
    return result;
}


double Foam::slurry::closestCentres
(
    const annulusRegion& g,
    const std::vector<vec3>& x,
    const double cutoff
)
{
    annulusCells cells(g, cutoff);
    cells.build(x);
    double closest = cutoff;
    for (int i = 0; i < int(x.size()); ++i)
    {
        cells.visit
        (
            x, i,
            [&](const int, const vec3& p)
            {
                closest = std::min(closest, (x[i] - p).norm());
            }
        );
    }
    return closest;
}


// ************************************************************************* //
