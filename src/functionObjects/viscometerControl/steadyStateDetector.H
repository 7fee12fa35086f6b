/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::steadyStateDetector

Description
    Decides when a signal sampled step by step (the viscometer's bob
    torque) has become steady, and gives its steady value.

    The samples are averaged over consecutive windows of length W
    (weighted by the step lengths).  With the last three window means
    m1, m2, m3 and their differences d1 = m2 - m1, d2 = m3 - m2, a signal
    relaxing exponentially, m(t) = m_inf + A exp(-t/tau), has
    d2/d1 = r = exp(-W/tau) and is still r/(1 - r) d2 away from m_inf
    (the geometric tail).  The signal is steady when

    \f[
        |d_2| \le \epsilon |m_3|
        \quad\textrm{and}\quad
        |d_2| \frac{r}{1 - r} \le \epsilon |m_3|,
    \f]

    where epsilon is the tolerance.  When r <= 0 (the differences change
    sign: fluctuation about a level) the tail is taken as |d2|; when
    r >= 1 (no sign of convergence) the signal is steady only if both
    differences are below epsilon/4 (a noise floor).  The test must pass
    at two windows in a row, so one sign change of the differences by
    noise does not end the wait; the window should not be much shorter
    than the relaxation time (viscometerControl sets it from the gap's
    viscous time), or noise can hide a slow drift.  The steady value is
    m3, the mean of the last window; the spread is the standard deviation
    of the samples in that window, whose length (W, or up to one step
    more) is lastLength().

SourceFiles
    steadyStateDetector.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_steadyStateDetector_H
#define slurry_steadyStateDetector_H

#include "scalar.H"

#include <map>
#include <string>
#include <vector>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                     Class steadyStateDetector Declaration
\*---------------------------------------------------------------------------*/

class steadyStateDetector
{
    // Private data

        scalar window_;
        scalar tolerance_;

        // Current window: sums of w, w x, w x^2
        scalar sumW_;
        scalar sumX_;
        scalar sumXX_;

        //- Means of the completed windows (the last three are kept)
        std::vector<scalar> means_;

        //- Standard deviation of the last completed window
        scalar lastStd_;

        //- Length of the last completed window (W or up to one step more)
        scalar lastLength_;

        //- Estimated remaining drift relative to the level (last test)
        scalar drift_;

        bool steady_;

        label nWindows_;

        //- Consecutive windows that passed the test
        label passes_;


    // Private member functions

        //- Apply the criterion to the last three means
        void test();


public:

    // Constructors

        steadyStateDetector(const scalar window, const scalar tolerance);


    // Member functions

        //- Start over (a new speed)
        void reset();

        //- Start over with another window length
        void reset(const scalar window);

        //- Add the value x held over a step of length dt; true when a
        //  window closes and the signal is steady
        bool add(const scalar x, const scalar dt);

        bool steady() const { return steady_; }

        //- Mean of the last completed window (0 before the first)
        scalar value() const;

        scalar spread() const { return lastStd_; }

        //- Length of the last completed window, the time value() and
        //  spread() are over (0 before the first)
        scalar lastLength() const { return lastLength_; }

        //- Remaining drift estimated at the last window, relative
        scalar drift() const { return drift_; }

        //- Number of windows completed since the reset
        label nWindows() const { return label(nWindows_); }

        scalar window() const { return window_; }
        scalar tolerance() const { return tolerance_; }

        //- Save/restore the partial sums as named scalars
        void saveState
        (
            const std::string& prefix,
            std::map<std::string, double>& s
        ) const;
        void restoreState
        (
            const std::string& prefix,
            const std::map<std::string, double>& s
        );

};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
