/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "flowCurveSettings.H"
#include "viscometerSpec.H"
#include "inputChecks.H"
#include "IOstreams.H"

#include <limits>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::slurry::viscometer::flowCurveSettings
Foam::slurry::viscometer::readFlowCurveSettings
(
    const dictionary& dict,
    const double solidsDiameter
)
{
    flowCurveSettings s;

    // (the viscometer's one reader: DIN proportions for what is missing)
    const viscometerSpec spec = readViscometerGeometry(dict, solidsDiameter);
    couetteGeometry& g = s.geometry;
    g.innerRadius = spec.innerRadius;
    g.outerRadius = spec.outerRadius;
    g.length = spec.length;

    s.endCorrection = 1;
    s.shearRate = shearRateMethod::krieger;
    s.shearRateDefaulted = true;
    s.hasReference = false;
    s.referenceK = std::numeric_limits<double>::quiet_NaN();
    s.referenceN = std::numeric_limits<double>::quiet_NaN();

    const entry* fcEntry = dict.findEntry("flowCurve", keyType::LITERAL);
    if (!fcEntry)
    {
        return s;
    }
    if (!fcEntry->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'flowCurve' in dictionary " << dict.name()
            << " must be a sub-dictionary { shearRate ...; reference"
            << " { K ...; n ...; } }" << nl << exit(FatalIOError);
    }
    const dictionary& fc = fcEntry->dict();
    input::checkEntries(fc, {"shearRate", "reference", "endCorrection"});

    // End effects (cupAndBob3D): the bob acts as one of length c_L L
    s.endCorrection = input::readInRangeOrDefault
    (
        fc, "endCorrection", 1, 2, 1,
        "end correction c_L (torque over the end-free bob's) [-]"
    );
    g.length = s.endCorrection*spec.length;

    if (fc.found("shearRate", keyType::LITERAL))
    {
        const word method =
            input::readChoice(fc, "shearRate", {"krieger", "newtonian"});
        s.shearRate =
            method == "newtonian"
          ? shearRateMethod::newtonian
          : shearRateMethod::krieger;
        s.shearRateDefaulted = false;
    }

    if (fc.found("reference", keyType::LITERAL))
    {
        const dictionary* ref = fc.findDict("reference", keyType::LITERAL);
        if (!ref)
        {
            FatalIOErrorInFunction(fc)
                << "Entry 'reference' in dictionary " << fc.name()
                << " must be a sub-dictionary { K ...; n ...; }" << nl
                << exit(FatalIOError);
        }
        input::checkEntries(*ref, {"K", "n"});
        s.referenceK = input::readPositive
        (
            *ref, "K", "reference consistency index [Pa s^n]"
        );
        s.referenceN = input::readPositive
        (
            *ref, "n", "reference flow behaviour index [-]"
        );
        s.hasReference = true;
    }

    return s;
}


void Foam::slurry::viscometer::writeInfo
(
    Ostream& os,
    const flowCurveSettings& s
)
{
    const couetteGeometry& g = s.geometry;
    os  << "    innerRadius  " << g.innerRadius << " m" << nl
        << "    outerRadius  " << g.outerRadius << " m"
        << " (delta = Ro/Ri = " << g.delta() << ")" << nl
        << "    length       " << g.length/s.endCorrection << " m";
    if (s.endCorrection != 1)
    {
        os  << " (end correction c_L " << s.endCorrection << ")";
    }
    os  << nl
        << "    shearRate    " << shearRateMethodName(s.shearRate).c_str()
        << (s.shearRateDefaulted ? " (default)" : "") << nl;
    if (s.hasReference)
    {
        os  << "    reference    K " << s.referenceK << " Pa s^n, n "
            << s.referenceN << nl;
    }
    else
    {
        os  << "    reference    none" << nl;
    }
}


// ************************************************************************* //
