/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    flowCurve

Group
    grpSlurryPostProcessing

Description
    Flow curve of the virtual coaxial-cylinder viscometer: from the steady
    bob torque M at each bob speed that the solver recorded, the shear
    stress and shear rate at the bob, the apparent viscosity, and a
    power-law fit \f$ \tau = K \dot\gamma^n \f$ with 95 % confidence
    intervals; optionally compared with the power law the fluid was given.

    Per speed (infinite cylinders, no end correction):
    \f[
        \tau_i = \frac{M}{2 \pi L R_i^2}, \qquad
        \dot\gamma_i = \frac{2 \Omega}{n (1 - \delta^{-2/n})}
        \;\;\mathrm{(krieger)} \quad \mathrm{or} \quad
        \dot\gamma_i = \frac{2 \Omega \delta^2}{\delta^2 - 1}
        \;\;\mathrm{(newtonian)}, \qquad
        \eta = \tau_i/\dot\gamma_i
    \f]
    with \f$ \delta = R_o/R_i \f$ and, for krieger, n the local slope
    d ln M/d ln Omega of the measured curve (exact for a power-law fluid).
    The fit is least squares of ln tau on ln gammaDot over all speeds;
    K's interval is the intercept's, exp-transformed; Student-t quantiles
    for N - 2 degrees of freedom (2 speeds: a fit without interval).
    Speeds the solver marked as timed out (steady 0) are used, with a
    warning.

    With a reference power law (K_ref, n_ref) it also gives, per speed,
    the reference stress K_ref gammaDot^n_ref at the computed shear rate
    and the exact reference torque of the speed (couetteRelations.H), with
    their relative errors (value - reference)/reference, and the relative
    errors of the fitted K and n.

    Input
      - constant/viscometerProperties (only these entries are read; the
        viscometer's other entries are left alone), see Usage;
      - postProcessing/viscometer/<t0>/steadyTorque.dat written by the
        solver, in the numerically largest <t0> (the latest run):
    \verbatim
    # rpm  omega[rad/s]  torque[N m]  torqueStd[N m]  tStart[s]  tEnd[s]  steady
    3.5  0.366519  1.234e-5  2.1e-8  0.01  0.05  1
    \endverbatim
        (torque on the whole bob, > 0; steady 1 or 0 = timed out).

    Output, in postProcessing/flowCurve/
      - flowCurve.dat: one row per speed, ascending: rpm, Omega [rad/s],
        torque [N m], shear rate [1/s] and shear stress [Pa] at the bob,
        apparent viscosity [Pa s], local slope d ln M/d ln Omega, steady
        flag; with a reference also: reference stress [Pa], its relative
        error, exact reference torque [N m], its relative error;
      - fit.dat: 'name value unit' lines: points, K, KLow, KHigh, n, nLow,
        nHigh, R2, seN, seLnK, tQuantile; with a reference also
        referenceK, referenceN, KError, nError, maxStressError,
        maxTorqueError (relative errors as fractions);
      - flowCurve.png (log-log shear stress against shear rate: points,
        fit, reference) and viscosity.png (apparent viscosity, same
        overlays), plotted by gnuplot from flowCurve.gp; without gnuplot
        on the PATH, or if it fails, a warning and the .dat files only.
    The log ends with a block of 'name: value' lines for scripts:
    \verbatim
        fitted K: 1.49 Pa s^n
        fitted n: 0.3
        ...
        K error: 1.1e-12 %
        n error: -3.2e-13 %
        max torque error: 4.4e-13 %
    \endverbatim

Usage
    \b flowCurve [OPTION]

    Options:
      - \par -case \<dir\>
        The case directory (default: the current one)

      - \par -noPlot
        Write flowCurve.gp but do not run gnuplot

    constant/viscometerProperties:
    \verbatim
        innerRadius     0.01333;    // bob radius Ri [m]
        outerRadius     0.014459;   // cup radius Ro [m]
        length          0.04;       // immersed bob length L [m]

        flowCurve                   // optional
        {
            shearRate   krieger;    // optional: krieger (default), newtonian
            reference               // optional: the fluid's power law
            {
                K       1.49;       // [Pa s^n]
                n       0.3;        // [-]
            }
        }
    \endverbatim

    \table
        Property    | Description                       | Required | Default
        innerRadius | bob radius [m], > 0               | yes      |
        outerRadius | cup radius [m], > innerRadius     | yes      |
        length      | immersed bob length [m], > 0      | yes      |
        shearRate   | krieger or newtonian              | no       | krieger
        reference   | power law to compare with: K, n   | no       | none
    \endtable

See also
    Foam::slurry::viscometer::flowCurveSettings
    Foam::slurry::viscometer::analyseFlowCurve
    Foam::slurry::viscometer::fitPowerLaw

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "flowCurveSettings.H"
#include "viscometerSpec.H"
#include "flowCurveAnalysis.H"
#include "powerLawFit.H"
#include "steadyTorqueFile.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

using namespace Foam;
using namespace Foam::slurry::viscometer;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

//- A number with 10 significant digits
std::string num(const double v, const int digits = 10)
{
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}


//- s left-aligned in a field of the given width
std::string pad(const std::string& s, const std::size_t width)
{
    return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}


//- A relative error (a fraction) in percent
std::string percent(const double fraction)
{
    return num(100*fraction, 6) + " %";
}


//- The comparison of one speed with the reference power law
struct referencePoint
{
    double stress;
    double stressError;
    double torque;
    double torqueError;
};


void writeFlowCurveDat
(
    const fileName& file,
    const fileName& casePath,
    const fileName& torqueFile,
    const flowCurveSettings& s,
    const std::vector<flowCurvePoint>& points,
    const std::vector<bool>& steady,
    const std::vector<referencePoint>& ref
)
{
    const couetteGeometry& g = s.geometry;
    std::ofstream os(file);

    os  << "# Flow curve of the coaxial-cylinder viscometer (flowCurve)\n"
        << "# case       " << casePath.c_str() << "\n"
        << "# torque     " << torqueFile.c_str() << "\n"
        << "# geometry   innerRadius " << num(g.innerRadius) << " m,"
        << " outerRadius " << num(g.outerRadius) << " m (delta = Ro/Ri = "
        << num(g.delta(), 6) << "), length " << num(g.length) << " m\n"
        << "# stress     at the bob, tau = M/(2 pi L Ri^2)"
        << " (infinite cylinders, no end correction)\n"
        << "# shearRate  " << shearRateMethodName(s.shearRate).c_str();
    if (s.shearRate == shearRateMethod::krieger)
    {
        os  << ": gammaDot = 2 Omega/(n (1 - delta^(-2/n))),"
            << " n = d ln M/d ln Omega (local slope, column 7)\n";
    }
    else
    {
        os  << " (Margules): gammaDot = 2 Omega delta^2/(delta^2 - 1)\n";
    }
    if (s.hasReference)
    {
        os  << "# reference  tau = K gammaDot^n, K " << num(s.referenceK)
            << " Pa s^n, n " << num(s.referenceN)
            << "; relative errors (value - reference)/reference [-]\n";
    }
    os  << "# rows sorted by ascending speed\n"
        << "# columns:\n"
        << "#  1 rpm          bob speed [1/min]\n"
        << "#  2 omega        bob angular speed [rad/s]\n"
        << "#  3 torque       bob torque [N m]\n"
        << "#  4 gammaDot     shear rate at the bob [1/s]\n"
        << "#  5 tau          shear stress at the bob [Pa]\n"
        << "#  6 eta          apparent viscosity tau/gammaDot [Pa s]\n"
        << "#  7 nLocal       local slope d ln M/d ln Omega [-]\n"
        << "#  8 steady       1 steady, 0 timed out in the solver\n";
    if (s.hasReference)
    {
        os  << "#  9 tauRef       reference stress K gammaDot^n [Pa]\n"
            << "# 10 tauError     relative error of tau [-]\n"
            << "# 11 torqueRef    exact reference torque [N m]\n"
            << "# 12 torqueError  relative error of torque [-]\n";
    }

    const std::size_t w = 18;
    os  << "# " << pad("rpm", w - 2) << pad("omega", w) << pad("torque", w)
        << pad("gammaDot", w) << pad("tau", w) << pad("eta", w)
        << pad("nLocal", w) << pad("steady", 8);
    if (s.hasReference)
    {
        os  << pad("tauRef", w) << pad("tauError", w)
            << pad("torqueRef", w) << "torqueError";
    }
    os  << "\n";

    for (std::size_t k = 0; k < points.size(); ++k)
    {
        const flowCurvePoint& p = points[k];
        os  << pad(num(p.rpm), w) << pad(num(p.omega), w)
            << pad(num(p.torque), w) << pad(num(p.shearRate), w)
            << pad(num(p.shearStress), w) << pad(num(p.viscosity), w)
            << pad(num(p.flowIndex), w)
            << pad(steady[p.row] ? "1" : "0", 8);
        if (s.hasReference)
        {
            os  << pad(num(ref[k].stress), w)
                << pad(num(ref[k].stressError), w)
                << pad(num(ref[k].torque), w)
                << num(ref[k].torqueError);
        }
        os  << "\n";
    }

    if (!os.good())
    {
        FatalErrorInFunction
            << "Could not write " << file << exit(FatalError);
    }
}


void writeFitDat
(
    const fileName& file,
    const flowCurveSettings& s,
    const powerLawFitResult& fit,
    const double maxStressError,
    const double maxTorqueError
)
{
    std::ofstream os(file);
    const std::size_t w = 16;

    auto line = [&os, w](const char* name, const std::string& value,
                         const char* unit)
    {
        os  << pad(name, w) << pad(value, 20) << unit << "\n";
    };

    os  << "# Power-law fit tau = K gammaDot^n of the flow curve"
        << " (flowCurve)\n"
        << "# least squares of ln tau on ln gammaDot over the speeds of"
        << " flowCurve.dat, shear rate "
        << shearRateMethodName(s.shearRate).c_str() << "\n";
    if (fit.hasInterval)
    {
        os  << "# " << num(100*fit.confidence, 3) << " % confidence"
            << " intervals [low, high]: n +- t se(n), K exp(+- t se(ln K)),"
            << " t = Student-t quantile for N - 2 = "
            << label(fit.nPoints - 2) << " degrees of freedom\n";
    }
    else
    {
        os  << "# no confidence intervals: " << label(fit.nPoints)
            << " points leave no degree of freedom (N - 2 = 0);"
            << " the interval entries are 'none'\n";
    }
    if (s.hasReference)
    {
        os  << "# relative errors (value - reference)/reference [-];"
            << " max: largest magnitude over the speeds\n";
    }
    os  << "# " << pad("name", w - 2) << pad("value", 20) << "unit\n";

    const auto interval = [&fit](const double v)
    {
        return fit.hasInterval ? num(v) : std::string("none");
    };

    line("points", std::to_string(fit.nPoints), "-");
    line("K", num(fit.K), "Pa s^n");
    line("KLow", interval(fit.KLow), "Pa s^n");
    line("KHigh", interval(fit.KHigh), "Pa s^n");
    line("n", num(fit.n), "-");
    line("nLow", interval(fit.nLow), "-");
    line("nHigh", interval(fit.nHigh), "-");
    line("R2", num(fit.rSquared, 15), "-");
    line("seN", interval(fit.seN), "-");
    line("seLnK", interval(fit.seLnK), "-");
    line("tQuantile", interval(fit.tQuantile), "-");
    if (s.hasReference)
    {
        line("referenceK", num(s.referenceK), "Pa s^n");
        line("referenceN", num(s.referenceN), "-");
        line("KError", num(fit.K/s.referenceK - 1), "-");
        line("nError", num(fit.n/s.referenceN - 1), "-");
        line("maxStressError", num(maxStressError), "-");
        line("maxTorqueError", num(maxTorqueError), "-");
    }

    if (!os.good())
    {
        FatalErrorInFunction
            << "Could not write " << file << exit(FatalError);
    }
}


void writeGnuplotScript
(
    const fileName& file,
    const flowCurveSettings& s,
    const powerLawFitResult& fit,
    const std::vector<flowCurvePoint>& points,
    const bool anyTimedOut
)
{
    double xMin = points.front().shearRate;
    double xMax = xMin;
    for (const flowCurvePoint& p : points)
    {
        xMin = std::min(xMin, p.shearRate);
        xMax = std::max(xMax, p.shearRate);
    }

    const std::string method = shearRateMethodName(s.shearRate);
    const std::string fitTitle =
        "fit: K = " + num(fit.K, 4) + " Pa s^n, n = " + num(fit.n, 4);
    const std::string refTitle =
        s.hasReference
      ? "reference: K = " + num(s.referenceK, 4) + " Pa s^n, n = "
      + num(s.referenceN, 4)
      : "";

    std::ofstream os(file);
    os  << "# Plots of flowCurve.dat, written by flowCurve;"
        << " run in its folder: gnuplot flowCurve.gp\n"
        << "set terminal pngcairo size 900,650 noenhanced\n"
        << "set logscale xy\n"
        << "set grid xtics ytics mxtics mytics\n"
        << "set key top left box opaque\n"
        << "set format x '%g'\n"
        << "set format y '%g'\n"
        << "set xlabel 'shear rate at the bob [1/s] (" << method << ")'\n"
        << "set xrange [" << num(xMin/1.5) << ":" << num(xMax*1.5) << "]\n"
        << "K = " << num(fit.K, 15) << "\n"
        << "n = " << num(fit.n, 15) << "\n"
        << "fit(x) = K*x**n\n";
    if (s.hasReference)
    {
        os  << "Kref = " << num(s.referenceK, 15) << "\n"
            << "nref = " << num(s.referenceN, 15) << "\n"
            << "ref(x) = Kref*x**nref\n";
    }

    // points (steady / timed out), fit, reference; column c of the data
    const auto plot = [&](const std::string& y, const std::string& fitY,
                          const std::string& refY)
    {
        os  << "plot 'flowCurve.dat' using 4:($8 == 1 ? " << y
            << " : 1/0) with points pt 7 ps 1.5 lc rgb '#1f4e9c'"
            << " title 'simulation'";
        if (anyTimedOut)
        {
            os  << ", \\\n     '' using 4:($8 == 0 ? " << y
                << " : 1/0) with points pt 6 ps 1.5 lc rgb '#c0392b'"
                << " title 'simulation, timed out'";
        }
        os  << ", \\\n     " << fitY << " with lines lw 2 lc rgb '#1f4e9c'"
            << " title '" << fitTitle << "'";
        if (s.hasReference)
        {
            os  << ", \\\n     " << refY
                << " with lines lw 2 dt 2 lc rgb '#333333'"
                << " title '" << refTitle << "'";
        }
        os  << "\n";
    };

    os  << "\nset output 'flowCurve.png'\n"
        << "set title 'Flow curve: shear stress at the bob'\n"
        << "set ylabel 'shear stress at the bob [Pa]'\n";
    plot("$5", "fit(x)", "ref(x)");

    os  << "\nset output 'viscosity.png'\n"
        << "set title 'Apparent viscosity'\n"
        << "set ylabel 'apparent viscosity [Pa s]'\n"
        << "set key top right\n";
    plot("$6", "fit(x)/x", "ref(x)/x");

    os  << "\nunset output\n";

    if (!os.good())
    {
        FatalErrorInFunction
            << "Could not write " << file << exit(FatalError);
    }
}


//- Whether a program is on the PATH
bool onPath(const std::string& program)
{
    std::istringstream path(getEnv("PATH"));
    std::string dir;
    while (std::getline(path, dir, ':'))
    {
        if (!dir.empty() && isFile(fileName(dir)/program, false))
        {
            return true;
        }
    }
    return false;
}


//- s in single quotes for /bin/sh
std::string shellQuote(const std::string& s)
{
    std::string q = "'";
    for (const char c : s)
    {
        q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}


//- Run gnuplot on the script in dir; a warning (not fatal) on failure
bool runGnuplot(const fileName& dir, const word& script)
{
    if (!onPath("gnuplot"))
    {
        WarningInFunction
            << "gnuplot is not on the PATH: no plots. The data are in "
            << dir << "; plot them later with: cd " << dir
            << " && gnuplot " << script << nl << endl;
        return false;
    }

    const fileName log = dir/"gnuplot.log";
    const int status = Foam::system
    (
        "cd " + shellQuote(dir) + " && gnuplot " + shellQuote(script)
      + " > gnuplot.log 2>&1"
    );
    if (status != 0)
    {
        WarningInFunction
            << "gnuplot failed (exit status " << status << ") on "
            << dir/script << ": no plots, see " << log << nl << endl;
        return false;
    }
    Foam::rm(log);
    return true;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Flow curve of the coaxial-cylinder viscometer from the steady bob"
        " torques in postProcessing/viscometer/<t0>/steadyTorque.dat and"
        " the geometry in constant/viscometerProperties: shear stress and"
        " rate at the bob, apparent viscosity, power-law fit with 95%"
        " confidence intervals; writes postProcessing/flowCurve/"
    );
    argList::noParallel();
    argList::addBoolOption
    (
        "noPlot",
        "Write the gnuplot script flowCurve.gp but do not run gnuplot"
    );

    #include "setRootCase.H"

    const fileName casePath = args.path();

    // Settings
    const fileName propsFile = casePath/"constant"/"viscometerProperties";
    if (!isFile(propsFile))
    {
        FatalErrorInFunction
            << "Cannot find " << propsFile << nl
            << "flowCurve reads the viscometer geometry from it:"
            << " innerRadius, outerRadius, length [m] (and an optional"
            << " flowCurve { shearRate ...; reference { K ...; n ...; } })"
            << nl << exit(FatalError);
    }
    Info<< "Reading " << propsFile << nl;
    IFstream propsStream(propsFile);
    const dictionary props(propsStream);
    const scalar solidsFraction =
        props.getOrDefault<scalar>("solidsMassFraction", 0);
    const flowCurveSettings s = readFlowCurveSettings
    (
        props,
        solidsFraction > 0
      ? solidsDiameter
        (
            casePath, props.getOrDefault<word>("solidsSet", "solids")
        )
      : 0
    );
    writeInfo(Info, s);

    // Steady torques
    const fileName torqueFile = findSteadyTorqueFile(casePath);
    Info<< nl << "Reading " << torqueFile << nl;
    const std::vector<steadyTorqueRow> rows = readSteadyTorque(torqueFile);
    Info<< "    " << label(rows.size()) << " speeds" << nl;

    std::vector<double> rpm;
    std::vector<double> torque;
    std::vector<bool> steady;
    label nTimedOut = 0;
    for (const steadyTorqueRow& r : rows)
    {
        rpm.push_back(r.rpm);
        torque.push_back(r.torque);
        steady.push_back(r.steady);
        if (!r.steady)
        {
            ++nTimedOut;
            WarningInFunction
                << torqueFile << ", line " << r.line << ": the speed "
                << r.rpm << " rpm timed out before its torque was steady"
                << " (steady 0); its torque is used as it is" << nl << endl;
        }
        const double omega = omegaFromRpm(r.rpm);
        if (std::abs(r.omega - omega) > 1e-4*omega)
        {
            WarningInFunction
                << torqueFile << ", line " << r.line << ": omega "
                << r.omega << " rad/s does not match " << r.rpm
                << " rpm (" << omega << " rad/s); the rpm column is used"
                << nl << endl;
        }
    }

    // Flow curve and fit
    const std::vector<flowCurvePoint> points =
        analyseFlowCurve(s.geometry, rpm, torque, s.shearRate);

    std::vector<double> gammaDot;
    std::vector<double> tau;
    for (const flowCurvePoint& p : points)
    {
        gammaDot.push_back(p.shearRate);
        tau.push_back(p.shearStress);
    }
    const powerLawFitResult fit = fitPowerLaw(gammaDot, tau);

    // Comparison with the reference power law
    std::vector<referencePoint> ref;
    double maxStressError = 0;
    double maxTorqueError = 0;
    if (s.hasReference)
    {
        for (const flowCurvePoint& p : points)
        {
            referencePoint r;
            r.stress = s.referenceK*std::pow(p.shearRate, s.referenceN);
            r.stressError = p.shearStress/r.stress - 1;
            r.torque =
                powerLawTorque(s.geometry, s.referenceK, s.referenceN, p.omega);
            r.torqueError = p.torque/r.torque - 1;
            maxStressError = std::max(maxStressError, std::abs(r.stressError));
            maxTorqueError = std::max(maxTorqueError, std::abs(r.torqueError));
            ref.push_back(r);
        }
    }

    // Log the flow curve
    Info<< nl << "Flow curve (shear rate "
        << shearRateMethodName(s.shearRate).c_str() << ")" << nl;
    {
        std::ostringstream os;
        const std::size_t w = 14;
        os  << "    " << pad("rpm", w) << pad("torque[N m]", w)
            << pad("gammaDot[1/s]", w) << pad("tau[Pa]", w)
            << pad("eta[Pa s]", w) << pad("nLocal", 9);
        if (s.hasReference)
        {
            os  << pad("tau err", 12) << "torque err";
        }
        os  << "\n";
        for (std::size_t k = 0; k < points.size(); ++k)
        {
            const flowCurvePoint& p = points[k];
            os  << "    " << pad(num(p.rpm, 6), w) << pad(num(p.torque, 6), w)
                << pad(num(p.shearRate, 6), w) << pad(num(p.shearStress, 6), w)
                << pad(num(p.viscosity, 6), w) << pad(num(p.flowIndex, 4), 9);
            if (s.hasReference)
            {
                os  << pad(percent(ref[k].stressError), 12)
                    << percent(ref[k].torqueError);
            }
            os  << (steady[p.row] ? "" : "  (timed out)") << "\n";
        }
        Info<< os.str().c_str();
    }

    Info<< nl << "Power-law fit tau = K gammaDot^n, " << label(fit.nPoints)
        << " points" << nl
        << "    K   = " << num(fit.K, 8).c_str() << " Pa s^n" << nl
        << "    n   = " << num(fit.n, 8).c_str() << nl
        << "    R^2 = " << num(fit.rSquared, 12).c_str() << " (log-log)" << nl;
    if (fit.hasInterval)
    {
        Info<< "    95% confidence intervals (t = "
            << num(fit.tQuantile, 6).c_str() << ", "
            << label(fit.nPoints - 2) << " degrees of freedom):" << nl
            << "        K in [" << num(fit.KLow, 8).c_str() << ", "
            << num(fit.KHigh, 8).c_str() << "] Pa s^n" << nl
            << "        n in [" << num(fit.nLow, 8).c_str() << ", "
            << num(fit.nHigh, 8).c_str() << "]" << nl;
    }
    else
    {
        Info<< "    no confidence interval: 2 points leave no degree of"
            << " freedom (3 or more speeds are needed)" << nl;
    }

    // Write
    const fileName outDir = casePath/"postProcessing"/"flowCurve";
    mkDir(outDir);
    for (const word png : {"flowCurve.png", "viscosity.png"})
    {
        // No stale plots of an earlier run if gnuplot is not run or fails
        Foam::rm(outDir/png);
    }
    writeFlowCurveDat
    (
        outDir/"flowCurve.dat", casePath, torqueFile, s, points, steady, ref
    );
    writeFitDat(outDir/"fit.dat", s, fit, maxStressError, maxTorqueError);
    writeGnuplotScript
    (
        outDir/"flowCurve.gp", s, fit, points, nTimedOut > 0
    );
    Info<< nl << "Written " << outDir/"flowCurve.dat" << nl
        << "        " << outDir/"fit.dat" << nl
        << "        " << outDir/"flowCurve.gp" << nl;

    if (!args.found("noPlot") && runGnuplot(outDir, "flowCurve.gp"))
    {
        Info<< "        " << outDir/"flowCurve.png" << nl
            << "        " << outDir/"viscosity.png" << nl;
    }

    // Summary for scripts: 'name: value [unit]'
    Info<< nl << "Summary" << nl
        << "shear rate: " << shearRateMethodName(s.shearRate).c_str() << nl
        << "points: " << label(fit.nPoints) << nl
        << "timed-out speeds: " << nTimedOut << nl
        << "fitted K: " << num(fit.K).c_str() << " Pa s^n" << nl
        << "fitted n: " << num(fit.n).c_str() << nl
        << "R2: " << num(fit.rSquared, 15).c_str() << nl;
    if (fit.hasInterval)
    {
        Info<< "K 95% interval: " << num(fit.KLow).c_str() << " "
            << num(fit.KHigh).c_str() << " Pa s^n" << nl
            << "n 95% interval: " << num(fit.nLow).c_str() << " "
            << num(fit.nHigh).c_str() << nl;
    }
    else
    {
        Info<< "K 95% interval: none (2 points)" << nl
            << "n 95% interval: none (2 points)" << nl;
    }
    if (s.hasReference)
    {
        Info<< "K error: " << percent(fit.K/s.referenceK - 1).c_str() << nl
            << "n error: " << percent(fit.n/s.referenceN - 1).c_str() << nl
            << "max stress error: " << percent(maxStressError).c_str() << nl
            << "max torque error: " << percent(maxTorqueError).c_str() << nl;
    }

    Info<< nl << "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
