/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowCurveAnalysis.H"
#include "error.H"

#include <algorithm>
#include <cmath>
#include <numeric>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Indices that sort x ascending (stable: equal x keep their order)
std::vector<std::size_t> sortedOrder(const std::vector<double>& x)
{
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort
    (
        order.begin(),
        order.end(),
        [&x](std::size_t a, std::size_t b) { return x[a] < x[b]; }
    );
    return order;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::string Foam::slurry::viscometer::shearRateMethodName
(
    const shearRateMethod method
)
{
    return method == shearRateMethod::krieger ? "krieger" : "newtonian";
}


std::vector<double> Foam::slurry::viscometer::localLogSlopes
(
    const std::vector<double>& x,
    const std::vector<double>& y
)
{
    const std::size_t N = x.size();
    if (y.size() != N)
    {
        FatalErrorInFunction
            << "Local slope: " << label(N) << " abscissae but "
            << label(y.size()) << " ordinates" << nl << exit(FatalError);
    }
    for (std::size_t i = 0; i < N; ++i)
    {
        if
        (
            !(x[i] > 0) || !std::isfinite(x[i])
         || !(y[i] > 0) || !std::isfinite(y[i])
        )
        {
            FatalErrorInFunction
                << "Local slope d ln y/d ln x: point " << label(i + 1)
                << " has x = " << x[i] << ", y = " << y[i]
                << ": both must be finite and > 0" << nl
                << exit(FatalError);
        }
    }

    // Distinct abscissae (groups of equal x) with the mean ln y of each
    const std::vector<std::size_t> order = sortedOrder(x);
    std::vector<double> lx;
    std::vector<double> ly;
    std::vector<std::size_t> group(N);
    std::size_t count = 0;
    for (std::size_t k = 0; k < N; ++k)
    {
        const std::size_t i = order[k];
        if (lx.empty() || std::log(x[i]) - lx.back() > 1e-9)
        {
            if (!lx.empty())
            {
                ly.back() /= double(count);
            }
            lx.push_back(std::log(x[i]));
            ly.push_back(0);
            count = 0;
        }
        ly.back() += std::log(y[i]);
        ++count;
        group[i] = lx.size() - 1;
    }
    if (!ly.empty())
    {
        ly.back() /= double(count);
    }

    const std::size_t G = lx.size();
    if (G < 2)
    {
        FatalErrorInFunction
            << "Local slope d ln y/d ln x with " << label(G)
            << " distinct abscissa(e): at least 2 are needed" << nl
            << exit(FatalError);
    }

    std::vector<double> groupSlope(G);
    groupSlope[0] = (ly[1] - ly[0])/(lx[1] - lx[0]);
    groupSlope[G - 1] = (ly[G - 1] - ly[G - 2])/(lx[G - 1] - lx[G - 2]);
    for (std::size_t j = 1; j + 1 < G; ++j)
    {
        // Three-point derivative on unequal steps h1 (below), h2 (above)
        const double h1 = lx[j] - lx[j - 1];
        const double h2 = lx[j + 1] - lx[j];
        groupSlope[j] =
            (
                -h2*h2*ly[j - 1]
              + (h2*h2 - h1*h1)*ly[j]
              + h1*h1*ly[j + 1]
            )
           /(h1*h2*(h1 + h2));
    }

    std::vector<double> slope(N);
    for (std::size_t i = 0; i < N; ++i)
    {
        slope[i] = groupSlope[group[i]];
    }
    return slope;
}


std::vector<Foam::slurry::viscometer::flowCurvePoint>
Foam::slurry::viscometer::analyseFlowCurve
(
    const couetteGeometry& geometry,
    const std::vector<double>& rpm,
    const std::vector<double>& torque,
    const shearRateMethod method
)
{
    checkGeometry(geometry);

    const std::size_t N = rpm.size();
    if (torque.size() != N)
    {
        FatalErrorInFunction
            << "Flow curve: " << label(N) << " speeds but "
            << label(torque.size()) << " torques" << nl << exit(FatalError);
    }
    if (N < 2)
    {
        FatalErrorInFunction
            << "Flow curve from " << label(N) << " speed(s): at least 2"
            << " are needed" << nl << exit(FatalError);
    }
    for (std::size_t i = 0; i < N; ++i)
    {
        if (!(rpm[i] > 0) || !std::isfinite(rpm[i]))
        {
            FatalErrorInFunction
                << "Flow curve row " << label(i + 1) << ": bob speed "
                << rpm[i] << " rpm, expected a finite speed > 0" << nl
                << exit(FatalError);
        }
        if (!(torque[i] > 0) || !std::isfinite(torque[i]))
        {
            FatalErrorInFunction
                << "Flow curve row " << label(i + 1) << " (" << rpm[i]
                << " rpm): bob torque " << torque[i] << " N m, expected a"
                << " finite torque > 0 (the torque needed to turn the bob)"
                << nl << exit(FatalError);
        }
    }

    std::vector<double> omega(N);
    for (std::size_t i = 0; i < N; ++i)
    {
        omega[i] = omegaFromRpm(rpm[i]);
    }
    const std::vector<double> slope = localLogSlopes(omega, torque);

    std::vector<flowCurvePoint> points;
    points.reserve(N);
    for (const std::size_t i : sortedOrder(omega))
    {
        flowCurvePoint p;
        p.row = i;
        p.rpm = rpm[i];
        p.omega = omega[i];
        p.torque = torque[i];
        p.flowIndex = slope[i];
        p.shearStress = bobShearStress(geometry, torque[i]);

        if (method == shearRateMethod::krieger)
        {
            if (!(p.flowIndex > 0) || !std::isfinite(p.flowIndex))
            {
                FatalErrorInFunction
                    << "Flow curve at " << p.rpm << " rpm: the local slope"
                    << " d ln M/d ln Omega is " << p.flowIndex
                    << ", the Krieger shear rate needs a slope > 0 (a"
                    << " torque that rises with the speed); check the"
                    << " torques or use shearRate newtonian" << nl
                    << exit(FatalError);
            }
            p.shearRate = powerLawBobShearRate(geometry, p.flowIndex, p.omega);
        }
        else
        {
            p.shearRate = newtonianBobShearRate(geometry, p.omega);
        }
        p.viscosity = p.shearStress/p.shearRate;
        points.push_back(p);
    }
    return points;
}


// ************************************************************************* //
