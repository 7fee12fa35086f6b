/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::viscometer::flowCurveOutput

Description
    The flow curve of a viscometer run and what flowCurve writes of it:
    from the steady bob torques of postProcessing/viscometer/<t0>/
    steadyTorque.dat (the latest run) the shear stress and rate at the
    bob per speed (analyseFlowCurve), the power-law fit (fitPowerLaw) and,
    with a reference power law, the comparison per speed; written as
    postProcessing/flowCurve/flowCurve.dat, fit.dat and the gnuplot script
    flowCurve.gp (plotted to flowCurve.png and viscosity.png), logged as
    a table, the fit and a 'name: value' summary for scripts.

    Speeds the solver marked as timed out (steady 0) are used, with a
    warning; an omega that does not match its rpm gets a warning and the
    rpm is used.

See also
    Foam::slurry::viscometer::flowCurveSettings
    Foam::slurry::viscometer::analyseFlowCurve
    Foam::slurry::viscometer::fitPowerLaw

SourceFiles
    flowCurveOutput.C
    flowCurveOutputFiles.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_flowCurveOutput_H
#define slurry_viscometer_flowCurveOutput_H

#include "flowCurveSettings.H"
#include "flowCurveAnalysis.H"
#include "powerLawFit.H"
#include "fileName.H"

#include <ostream>
#include <string>
#include <vector>

namespace Foam
{
namespace slurry
{
namespace viscometer
{

/*---------------------------------------------------------------------------*\
                      Class flowCurveOutput Declaration
\*---------------------------------------------------------------------------*/

class flowCurveOutput
{
public:

    //- The comparison of one speed with the reference power law
    struct referencePoint
    {
        double stress;
        double stressError;
        double torque;
        double torqueError;
    };


private:

    // Private data

        const flowCurveSettings& settings_;
        fileName casePath_;
        fileName torqueFile_;

        //- Per speed, ascending
        std::vector<flowCurvePoint> points_;

        //- Per row of the torque file
        std::vector<bool> steady_;
        label nTimedOut_;

        powerLawFitResult fit_;

        //- Per point, with a reference
        std::vector<referencePoint> reference_;
        double maxStressError_;
        double maxTorqueError_;


    // Private member functions

        //- Compare every point with the reference power law
        void compare();

        //- The comment lines of flowCurve.dat: case, geometry, columns
        void writeFlowCurveHeader(std::ostream& os) const;

        void writeFlowCurveDat(const fileName& file) const;
        void writeFitDat(const fileName& file) const;
        void writeGnuplotScript(const fileName& file) const;

        //- One gnuplot 'plot' of column y against the shear rate, with
        //  the fit's and the reference's curves fitY and refY
        void writePlotCommand
        (
            std::ostream& os,
            const std::string& y,
            const std::string& fitY,
            const std::string& refY
        ) const;


public:

    // Constructors

        //- Analyse the latest steady torques of the case
        flowCurveOutput
        (
            const flowCurveSettings& settings,
            const fileName& casePath
        );


    // Member functions

        //- postProcessing/flowCurve of the case
        fileName outputDir() const;

        //- Log the flow curve and the fit
        void writeLog(Ostream& os) const;

        //- Write flowCurve.dat, fit.dat and flowCurve.gp (stale plots
        //  removed)
        void write() const;

        //- Run gnuplot on flowCurve.gp; a warning and false on failure
        bool plot() const;

        //- Log the summary, 'name: value [unit]' lines for scripts
        void writeSummary(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
