/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "steadyStateDetector.H"
#include "error.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::steadyStateDetector::steadyStateDetector
(
    const scalar window,
    const scalar tolerance
)
:
    window_(window),
    tolerance_(tolerance),
    sumW_(0),
    sumX_(0),
    sumXX_(0),
    lastStd_(0),
    lastLength_(0),
    drift_(GREAT),
    steady_(false),
    nWindows_(0),
    passes_(0)
{
    if (!(window > 0) || !(tolerance > 0))
    {
        FatalErrorInFunction
            << "Window " << window << " and tolerance " << tolerance
            << " must be positive" << nl << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::steadyStateDetector::reset()
{
    sumW_ = sumX_ = sumXX_ = 0;
    means_.clear();
    lastStd_ = 0;
    lastLength_ = 0;
    drift_ = GREAT;
    steady_ = false;
    nWindows_ = 0;
    passes_ = 0;
}


void Foam::slurry::steadyStateDetector::reset(const scalar window)
{
    if (!(window > 0))
    {
        FatalErrorInFunction
            << "Window " << window << " must be positive" << nl
            << exit(FatalError);
    }
    window_ = window;
    reset();
}


Foam::scalar Foam::slurry::steadyStateDetector::value() const
{
    return means_.empty() ? 0 : means_.back();
}


void Foam::slurry::steadyStateDetector::test()
{
    steady_ = false;
    drift_ = GREAT;
    const std::size_t k = means_.size();
    if (k < 3)
    {
        passes_ = 0;
        return;
    }
    const scalar m3 = means_[k - 1];
    const scalar d1 = means_[k - 2] - means_[k - 3];
    const scalar d2 = m3 - means_[k - 2];
    const scalar level = std::abs(m3);
    if (level <= 0)
    {
        return;
    }
    const scalar r = (d1 != 0) ? d2/d1 : 0;
    scalar tail;
    if (r <= 0)
    {
        tail = std::abs(d2);
    }
    else if (r < 1)
    {
        tail = std::abs(d2)*r/(1 - r);
    }
    else
    {
        tail = GREAT;
        if (std::abs(d1) <= 0.25*tolerance_*level && std::abs(d2) <= 0.25*tolerance_*level)
        {
            tail = std::abs(d2);
        }
    }
    drift_ = tail/level;
    const bool pass =
        std::abs(d2) <= tolerance_*level && tail <= tolerance_*level;
    passes_ = pass ? passes_ + 1 : 0;
    steady_ = (passes_ >= 2);
}


bool Foam::slurry::steadyStateDetector::add(const scalar x, const scalar dt)
{
    if (!(dt > 0))
    {
        return false;
    }
    sumW_ += dt;
    sumX_ += dt*x;
    sumXX_ += dt*x*x;
    if (sumW_ < window_*(1 - 1e-9))
    {
        return false;
    }
    const scalar mean = sumX_/sumW_;
    lastStd_ = std::sqrt(max(sumXX_/sumW_ - mean*mean, scalar(0)));
    lastLength_ = sumW_;
    means_.push_back(mean);
    if (means_.size() > 3)
    {
        means_.erase(means_.begin());
    }
    ++nWindows_;
    sumW_ = sumX_ = sumXX_ = 0;
    test();
    return steady_;
}


void Foam::slurry::steadyStateDetector::saveState
(
    const std::string& prefix,
    std::map<std::string, double>& s
) const
{
    s[prefix + ".sumW"] = sumW_;
    s[prefix + ".sumX"] = sumX_;
    s[prefix + ".sumXX"] = sumXX_;
    s[prefix + ".lastStd"] = lastStd_;
    s[prefix + ".lastLength"] = lastLength_;
    s[prefix + ".drift"] = drift_;
    s[prefix + ".steady"] = steady_;
    s[prefix + ".nWindows"] = nWindows_;
    s[prefix + ".passes"] = passes_;
    s[prefix + ".window"] = window_;
    s[prefix + ".nMeans"] = double(means_.size());
    for (std::size_t k = 0; k < means_.size(); ++k)
    {
        s[prefix + ".mean" + std::to_string(k)] = means_[k];
    }
}


void Foam::slurry::steadyStateDetector::restoreState
(
    const std::string& prefix,
    const std::map<std::string, double>& s
)
{
    if (s.find(prefix + ".sumW") == s.end())
    {
        return;
    }
    sumW_ = s.at(prefix + ".sumW");
    sumX_ = s.at(prefix + ".sumX");
    sumXX_ = s.at(prefix + ".sumXX");
    lastStd_ = s.at(prefix + ".lastStd");
    // Absent from the checkpoints of earlier versions
    const auto length = s.find(prefix + ".lastLength");
    lastLength_ = (length != s.end()) ? length->second : 0;
    drift_ = s.at(prefix + ".drift");
    steady_ = s.at(prefix + ".steady") != 0;
    nWindows_ = label(s.at(prefix + ".nWindows"));
    passes_ = label(s.at(prefix + ".passes"));
    window_ = s.at(prefix + ".window");
    means_.clear();
    const std::size_t n = std::size_t(s.at(prefix + ".nMeans"));
    for (std::size_t k = 0; k < n; ++k)
    {
        means_.push_back(s.at(prefix + ".mean" + std::to_string(k)));
    }
}


// ************************************************************************* //
