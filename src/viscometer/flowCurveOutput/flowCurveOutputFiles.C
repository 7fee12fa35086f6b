/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowCurveOutput.H"
#include "flowCurveFormat.H"
#include "OSspecific.H"
#include "error.H"

#include <algorithm>
#include <fstream>

using namespace Foam::slurry::viscometer::flowCurveFormat;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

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

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::viscometer::flowCurveOutput::writeFlowCurveHeader
(
    std::ostream& os
) const
{
    const flowCurveSettings& s = settings_;
    const couetteGeometry& g = s.geometry;
    os  << "# Flow curve of the coaxial-cylinder viscometer (flowCurve)\n"
        << "# case       " << casePath_.c_str() << "\n"
        << "# torque     " << torqueFile_.c_str() << "\n"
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
}


void Foam::slurry::viscometer::flowCurveOutput::writeFlowCurveDat
(
    const fileName& file
) const
{
    const flowCurveSettings& s = settings_;
    const std::vector<flowCurvePoint>& points = points_;
    const std::vector<bool>& steady = steady_;
    const std::vector<referencePoint>& ref = reference_;
    std::ofstream os(file);
    writeFlowCurveHeader(os);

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


void Foam::slurry::viscometer::flowCurveOutput::writeFitDat
(
    const fileName& file
) const
{
    const flowCurveSettings& s = settings_;
    const powerLawFitResult& fit = fit_;
    const double maxStressError = maxStressError_;
    const double maxTorqueError = maxTorqueError_;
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


void Foam::slurry::viscometer::flowCurveOutput::writePlotCommand
(
    std::ostream& os,
    const std::string& y,
    const std::string& fitY,
    const std::string& refY
) const
{
    // Points (steady / timed out), fit, reference
    const flowCurveSettings& s = settings_;
    const powerLawFitResult& fit = fit_;
    const bool anyTimedOut = nTimedOut_ > 0;
    const std::string fitTitle =
        "fit: K = " + num(fit.K, 4) + " Pa s^n, n = " + num(fit.n, 4);
    const std::string refTitle =
        s.hasReference
      ? "reference: K = " + num(s.referenceK, 4) + " Pa s^n, n = "
      + num(s.referenceN, 4)
      : "";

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
}


void Foam::slurry::viscometer::flowCurveOutput::writeGnuplotScript
(
    const fileName& file
) const
{
    const flowCurveSettings& s = settings_;
    const powerLawFitResult& fit = fit_;
    const std::vector<flowCurvePoint>& points = points_;
    double xMin = points.front().shearRate;
    double xMax = xMin;
    for (const flowCurvePoint& p : points)
    {
        xMin = std::min(xMin, p.shearRate);
        xMax = std::max(xMax, p.shearRate);
    }

    const std::string method = shearRateMethodName(s.shearRate);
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

    os  << "\nset output 'flowCurve.png'\n"
        << "set title 'Flow curve: shear stress at the bob'\n"
        << "set ylabel 'shear stress at the bob [Pa]'\n";
    writePlotCommand(os, "$5", "fit(x)", "ref(x)");

    os  << "\nset output 'viscosity.png'\n"
        << "set title 'Apparent viscosity'\n"
        << "set ylabel 'apparent viscosity [Pa s]'\n"
        << "set key top right\n";
    writePlotCommand(os, "$6", "fit(x)/x", "ref(x)/x");

    os  << "\nunset output\n";

    if (!os.good())
    {
        FatalErrorInFunction
            << "Could not write " << file << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::viscometer::flowCurveOutput::write() const
{
    const fileName outDir = outputDir();
    mkDir(outDir);
    for (const word png : {"flowCurve.png", "viscosity.png"})
    {
        // No stale plots of an earlier run if gnuplot is not run or fails
        Foam::rm(outDir/png);
    }
    writeFlowCurveDat(outDir/"flowCurve.dat");
    writeFitDat(outDir/"fit.dat");
    writeGnuplotScript(outDir/"flowCurve.gp");
    Info<< nl << "Written " << outDir/"flowCurve.dat" << nl
        << "        " << outDir/"fit.dat" << nl
        << "        " << outDir/"flowCurve.gp" << nl;
}


bool Foam::slurry::viscometer::flowCurveOutput::plot() const
{
    const fileName dir = outputDir();
    const word script = "flowCurve.gp";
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


// ************************************************************************* //
