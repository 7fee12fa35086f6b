/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallDrive.H"
#include "regIOobject.H"
#include "Time.H"
#include "error.H"

#include <algorithm>

// * * * * * * * * * * * * * * * Local Classes * * * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{

//- The drives of a run by name, registered on its Time as 'wallDrives'
class wallDriveTable
:
    public regIOobject
{
public:

    TypeName("wallDriveTable");

    std::map<word, std::shared_ptr<wallDrive>> drives;

    explicit wallDriveTable(const objectRegistry& db)
    :
        regIOobject
        (
            IOobject
            (
                "wallDrives",
                db.time().constant(),
                db,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                true
            )
        )
    {}

    bool writeData(Ostream&) const override
    {
        return true;
    }
};

defineTypeNameAndDebug(wallDriveTable, 0);

} // End namespace slurry
} // End namespace Foam

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::wallDrive::wallDrive()
:
    knots_(1, {0.0, 0.0})
{}


std::shared_ptr<Foam::slurry::wallDrive> Foam::slurry::wallDrive::named
(
    const objectRegistry& db,
    const word& name
)
{
    if (!db.foundObject<wallDriveTable>("wallDrives"))
    {
        // (the registry owns the table; lookups do not change it)
        const_cast<objectRegistry&>(db).store(new wallDriveTable(db));
    }
    wallDriveTable& table = const_cast<wallDriveTable&>
    (
        db.lookupObject<wallDriveTable>("wallDrives")
    );
    std::shared_ptr<wallDrive>& d = table.drives[name];
    if (!d)
    {
        d = std::make_shared<wallDrive>();
    }
    return d;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::slurry::wallDrive::omega(const scalar t) const
{
    if (t <= knots_.front().first)
    {
        return knots_.front().second;
    }
    if (t >= knots_.back().first)
    {
        return knots_.back().second;
    }
    const auto it = std::upper_bound
    (
        knots_.begin(), knots_.end(), t,
        [](const double x, const std::pair<double, double>& k)
        {
            return x < k.first;
        }
    );
    const auto& b = *it;
    const auto& a = *(it - 1);
    return a.second + (b.second - a.second)*(t - a.first)/(b.first - a.first);
}


Foam::scalar Foam::slurry::wallDrive::alpha(const scalar t) const
{
    for (std::size_t k = 1; k < knots_.size(); ++k)
    {
        if (t >= knots_[k - 1].first && t < knots_[k].first)
        {
            return (knots_[k].second - knots_[k - 1].second)
               /(knots_[k].first - knots_[k - 1].first);
        }
    }
    return 0;
}


Foam::scalar Foam::slurry::wallDrive::integral
(
    const scalar t0,
    const scalar t1
) const
{
    if (t1 <= t0)
    {
        return 0;
    }
    // Trapezoids between t0, the knots inside (t0, t1), and t1: exact for
    // a piecewise linear function
    scalar sum = 0;
    scalar ta = t0, wa = omega(t0);
    for (const auto& k : knots_)
    {
        if (k.first > t0 && k.first < t1)
        {
            sum += 0.5*(wa + k.second)*(k.first - ta);
            ta = k.first;
            wa = k.second;
        }
    }
    return sum + 0.5*(wa + omega(t1))*(t1 - ta);
}


void Foam::slurry::wallDrive::rampTo
(
    const scalar t0,
    const scalar omega1,
    const scalar rampTime
)
{
    if (rampTime < 0)
    {
        FatalErrorInFunction
            << "Negative ramp time " << rampTime << nl << exit(FatalError);
    }
    const scalar w0 = omega(t0);
    while (knots_.size() > 1 && knots_.back().first >= t0)
    {
        knots_.pop_back();
    }
    if (knots_.back().first < t0)
    {
        knots_.push_back({t0, w0});
    }
    else
    {
        knots_.back().second = w0;
    }
    knots_.push_back({t0 + max(rampTime, SMALL), omega1});
}


void Foam::slurry::wallDrive::saveState
(
    const std::string& prefix,
    std::map<std::string, double>& s
) const
{
    s[prefix + ".nKnots"] = double(knots_.size());
    for (std::size_t k = 0; k < knots_.size(); ++k)
    {
        const std::string p = prefix + ".knot" + std::to_string(k);
        s[p + ".t"] = knots_[k].first;
        s[p + ".omega"] = knots_[k].second;
    }
}


void Foam::slurry::wallDrive::restoreState
(
    const std::string& prefix,
    const std::map<std::string, double>& s
)
{
    const auto n = s.find(prefix + ".nKnots");
    if (n == s.end())
    {
        return;
    }
    knots_.clear();
    for (std::size_t k = 0; k < std::size_t(n->second); ++k)
    {
        const std::string p = prefix + ".knot" + std::to_string(k);
        knots_.push_back({s.at(p + ".t"), s.at(p + ".omega")});
    }
}


// ************************************************************************* //
