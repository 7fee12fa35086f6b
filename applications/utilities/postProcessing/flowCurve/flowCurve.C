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
    Foam::slurry::viscometer::flowCurveOutput
    Foam::slurry::viscometer::flowCurveSettings
    Foam::slurry::viscometer::analyseFlowCurve
    Foam::slurry::viscometer::fitPowerLaw

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "flowCurveSettings.H"
#include "viscometerSpec.H"
#include "flowCurveOutput.H"
#include "duplicateEntries.H"

using namespace Foam;
using namespace Foam::slurry::viscometer;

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

    // A keyword given twice in a dictionary of the case is an error
    slurry::input::refuseDuplicateEntriesInCase(args.path());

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

    const flowCurveOutput curve(s, casePath);
    curve.writeLog(Info);
    curve.write();
    if (!args.found("noPlot") && curve.plot())
    {
        Info<< "        " << curve.outputDir()/"flowCurve.png" << nl
            << "        " << curve.outputDir()/"viscosity.png" << nl;
    }
    curve.writeSummary(Info);

    Info<< nl << "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
