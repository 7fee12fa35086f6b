/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowCurveOutput.H"
#include "flowCurveFormat.H"
#include "couetteRelations.H"
#include "steadyTorqueFile.H"
#include "error.H"

#include <algorithm>
#include <cmath>

using namespace Foam::slurry::viscometer::flowCurveFormat;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::viscometer::flowCurveOutput::flowCurveOutput
(
    const flowCurveSettings& settings,
    const fileName& casePath
)
:
    settings_(settings),
    casePath_(casePath),
    torqueFile_(findSteadyTorqueFile(casePath)),
    nTimedOut_(0),
    fit_(),
    maxStressError_(0),
    maxTorqueError_(0)
{
    const flowCurveSettings& s = settings_;
    Info<< nl << "Reading " << torqueFile_ << nl;
    const std::vector<steadyTorqueRow> rows = readSteadyTorque(torqueFile_);
    Info<< "    " << label(rows.size()) << " speeds" << nl;

    std::vector<double> rpm;
    std::vector<double> torque;
    for (const steadyTorqueRow& r : rows)
    {
        rpm.push_back(r.rpm);
        torque.push_back(r.torque);
        steady_.push_back(r.steady);
        if (!r.steady)
        {
            ++nTimedOut_;
            WarningInFunction
                << torqueFile_ << ", line " << r.line << ": the speed "
                << r.rpm << " rpm timed out before its torque was steady"
                << " (steady 0); its torque is used as it is" << nl << endl;
        }
        const double omega = omegaFromRpm(r.rpm);
        if (std::abs(r.omega - omega) > 1e-4*omega)
        {
            WarningInFunction
                << torqueFile_ << ", line " << r.line << ": omega "
                << r.omega << " rad/s does not match " << r.rpm
                << " rpm (" << omega << " rad/s); the rpm column is used"
                << nl << endl;
        }
    }

    // Flow curve and fit
    points_ = analyseFlowCurve(s.geometry, rpm, torque, s.shearRate);

    std::vector<double> gammaDot;
    std::vector<double> tau;
    for (const flowCurvePoint& p : points_)
    {
        gammaDot.push_back(p.shearRate);
        tau.push_back(p.shearStress);
    }
    fit_ = fitPowerLaw(gammaDot, tau);
    compare();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::viscometer::flowCurveOutput::compare()
{
    // Comparison with the reference power law
    const flowCurveSettings& s = settings_;
    if (!s.hasReference)
    {
        return;
    }
    for (const flowCurvePoint& p : points_)
    {
        referencePoint r;
        r.stress = s.referenceK*std::pow(p.shearRate, s.referenceN);
        r.stressError = p.shearStress/r.stress - 1;
        r.torque =
            powerLawTorque(s.geometry, s.referenceK, s.referenceN, p.omega);
        r.torqueError = p.torque/r.torque - 1;
        maxStressError_ = std::max(maxStressError_, std::abs(r.stressError));
        maxTorqueError_ = std::max(maxTorqueError_, std::abs(r.torqueError));
        reference_.push_back(r);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::slurry::viscometer::flowCurveOutput::outputDir() const
{
    return casePath_/"postProcessing"/"flowCurve";
}


void Foam::slurry::viscometer::flowCurveOutput::writeLog(Ostream& os) const
{
    const flowCurveSettings& s = settings_;
    const powerLawFitResult& fit = fit_;
    os  << nl << "Flow curve (shear rate "
        << shearRateMethodName(s.shearRate).c_str() << ")" << nl;
    {
        std::ostringstream table;
        const std::size_t w = 14;
        table << "    " << pad("rpm", w) << pad("torque[N m]", w)
            << pad("gammaDot[1/s]", w) << pad("tau[Pa]", w)
            << pad("eta[Pa s]", w) << pad("nLocal", 9);
        if (s.hasReference)
        {
            table << pad("tau err", 12) << "torque err";
        }
        table << "\n";
        for (std::size_t k = 0; k < points_.size(); ++k)
        {
            const flowCurvePoint& p = points_[k];
            table << "    " << pad(num(p.rpm, 6), w) << pad(num(p.torque, 6), w)
                << pad(num(p.shearRate, 6), w) << pad(num(p.shearStress, 6), w)
                << pad(num(p.viscosity, 6), w) << pad(num(p.flowIndex, 4), 9);
            if (s.hasReference)
            {
                table << pad(percent(reference_[k].stressError), 12)
                    << percent(reference_[k].torqueError);
            }
            table << (steady_[p.row] ? "" : "  (timed out)") << "\n";
        }
        os  << table.str().c_str();
    }

    os  << nl << "Power-law fit tau = K gammaDot^n, " << label(fit.nPoints)
        << " points" << nl
        << "    K   = " << num(fit.K, 8).c_str() << " Pa s^n" << nl
        << "    n   = " << num(fit.n, 8).c_str() << nl
        << "    R^2 = " << num(fit.rSquared, 12).c_str() << " (log-log)" << nl;
    if (fit.hasInterval)
    {
        os  << "    95% confidence intervals (t = "
            << num(fit.tQuantile, 6).c_str() << ", "
            << label(fit.nPoints - 2) << " degrees of freedom):" << nl
            << "        K in [" << num(fit.KLow, 8).c_str() << ", "
            << num(fit.KHigh, 8).c_str() << "] Pa s^n" << nl
            << "        n in [" << num(fit.nLow, 8).c_str() << ", "
            << num(fit.nHigh, 8).c_str() << "]" << nl;
    }
    else
    {
        os  << "    no confidence interval: 2 points leave no degree of"
            << " freedom (3 or more speeds are needed)" << nl;
    }
}


void Foam::slurry::viscometer::flowCurveOutput::writeSummary
(
    Ostream& os
) const
{
    const flowCurveSettings& s = settings_;
    const powerLawFitResult& fit = fit_;
    os  << nl << "Summary" << nl
        << "shear rate: " << shearRateMethodName(s.shearRate).c_str() << nl
        << "points: " << label(fit.nPoints) << nl
        << "timed-out speeds: " << nTimedOut_ << nl
        << "fitted K: " << num(fit.K).c_str() << " Pa s^n" << nl
        << "fitted n: " << num(fit.n).c_str() << nl
        << "R2: " << num(fit.rSquared, 15).c_str() << nl;
    if (fit.hasInterval)
    {
        os  << "K 95% interval: " << num(fit.KLow).c_str() << " "
            << num(fit.KHigh).c_str() << " Pa s^n" << nl
            << "n 95% interval: " << num(fit.nLow).c_str() << " "
            << num(fit.nHigh).c_str() << nl;
    }
    else
    {
        os  << "K 95% interval: none (2 points)" << nl
            << "n 95% interval: none (2 points)" << nl;
    }
    if (s.hasReference)
    {
        os  << "K error: " << percent(fit.K/s.referenceK - 1).c_str() << nl
            << "n error: " << percent(fit.n/s.referenceN - 1).c_str() << nl
            << "max stress error: " << percent(maxStressError_).c_str() << nl
            << "max torque error: " << percent(maxTorqueError_).c_str() << nl;
    }}


// ************************************************************************* //
