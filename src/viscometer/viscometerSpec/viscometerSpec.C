/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscometerSpec.H"
#include "inputChecks.H"
#include "IFstream.H"
#include "scalarList.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::vector<double> Foam::slurry::viscometer::paperSpeeds()
{
    return {3.5, 6.76, 13.05, 25.2, 48.7, 94.0, 181.5, 350.0};
}


Foam::slurry::viscometer::viscometerSpec
Foam::slurry::viscometer::readViscometerGeometry
(
    const dictionary& dict,
    const double solidsDiameter
)
{
    typedef dinProportions din;
    viscometerSpec s;
    s.solidsMassFraction = input::readInRangeOrDefault
    (
        dict, "solidsMassFraction", 0, 0.95, 0, "solids mass fraction [-]"
    );
    s.solidsSet = dict.getOrDefault<word>("solidsSet", "solids");
    s.solidsDiameter = s.solidsMassFraction > 0 ? solidsDiameter : 0;

    // Radii: what is given, the rest in DIN proportion
    const bool hasRi = dict.found("innerRadius");
    const bool hasRo = dict.found("outerRadius");
    if (hasRi)
    {
        s.innerRadius =
            input::readPositive(dict, "innerRadius", "bob radius [m]");
    }
    if (hasRo)
    {
        s.outerRadius =
            input::readPositive(dict, "outerRadius", "cup radius [m]");
    }
    if (!hasRi && !hasRo)
    {
        s.innerRadius = max
        (
            din::bobRadius,
            din::gapInDiameters*s.solidsDiameter/(din::radiusRatio - 1)
        );
    }
    if (!hasRi && hasRo)
    {
        s.innerRadius = s.outerRadius/din::radiusRatio;
    }
    if (!hasRo)
    {
        s.outerRadius = din::radiusRatio*s.innerRadius;
    }
    s.radiiDefaulted = !hasRi || !hasRo;
    if (!(s.outerRadius > s.innerRadius))
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'innerRadius' " << s.innerRadius
            << " and 'outerRadius' " << s.outerRadius << " in dictionary "
            << dict.name() << ": the cup radius outerRadius must be > the"
            << " bob radius innerRadius" << nl << exit(FatalIOError);
    }
    if
    (
        s.solidsDiameter > 0
     && s.gap() < din::gapInDiameters*s.solidsDiameter*(1 - 1e-9)
    )
    {
        WarningInFunction
            << "The gap of " << s.gap() << " m (" << dict.name()
            << ") holds " << s.gap()/s.solidsDiameter << " solids diameters"
            << " of " << s.solidsDiameter << " m, fewer than the "
            << din::gapInDiameters << " that a continuum flow curve needs"
            << endl;
    }

    s.lengthDefaulted = !dict.found("length");
    s.length =
        s.lengthDefaulted
      ? din::lengthRatio*s.innerRadius
      : input::readPositive(dict, "length", "immersed bob length [m]");
    s.bottomGap =
        dict.found("bottomGap")
      ? input::readPositive(dict, "bottomGap", "bottom gap [m]")
      : din::bottomGapRatio*s.innerRadius;

    return s;
}


Foam::wordList Foam::slurry::viscometer::validEntries()
{
    return
    {
        "scene", "innerRadius", "outerRadius", "length", "bottomGap",
        "speeds", "rampTime", "resolution", "bobWall", "steadyState",
        "solidsMassFraction", "solidsSet", "wallMaterial", "slabThickness",
        "sectorAngle", "solidsArrangement", "solidsSeed",
        "flowCurve", "speedOfSound", "mach", "warmStart"
    };
}


Foam::slurry::viscometer::viscometerSpec
Foam::slurry::viscometer::readViscometerSpec
(
    const dictionary& dict,
    const double solidsDiameter
)
{
    input::checkEntries(dict, validEntries());
    viscometerSpec s = readViscometerGeometry(dict, solidsDiameter);
    s.scene = input::readChoice
    (
        dict, "scene", {"annulus2D", "slab3D", "sector3D", "cupAndBob3D"}
    );

    s.speedsDefaulted = !dict.found("speeds");
    if (s.speedsDefaulted)
    {
        s.speeds = paperSpeeds();
    }
    else
    {
        const scalarList speeds(dict.get<scalarList>("speeds"));
        if (speeds.empty())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'speeds' in dictionary " << dict.name()
                << " is empty: give the bob speeds in rpm" << nl
                << exit(FatalIOError);
        }
        for (const scalar v : speeds)
        {
            if (!(v > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'speeds' in dictionary " << dict.name()
                    << " has the speed " << v << ": speeds must be > 0 rpm"
                    << nl << exit(FatalIOError);
            }
            s.speeds.push_back(v);
        }
    }

    s.resolution =
        dict.found("resolution")
      ? input::readLabelAtLeast
        (
            dict, "resolution", 4, "particles across the gap"
        )
      : 10;

    return s;
}


double Foam::slurry::viscometer::solidsDiameter
(
    const fileName& caseDir,
    const word& solidsSet
)
{
    const fileName file = caseDir/"constant"/"demProperties";
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot read " << file << ": with solidsMassFraction > 0 the"
            << " viscometer takes the solids' diameter (the radius of set '"
            << solidsSet << "') from it" << nl << exit(FatalError);
    }
    const dictionary demDict(is);
    const dictionary& setDict = input::subDict(demDict, solidsSet);
    return 2*input::readPositive(setDict, "radius", "solids radius [m]");
}


Foam::slurry::viscometer::viscometerSpec
Foam::slurry::viscometer::readViscometerSpec(const fileName& caseDir)
{
    const fileName file = caseDir/"constant"/"viscometerProperties";
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot read " << file << ": the description of the"
            << " viscometer (scene, radii, speeds, ...)" << nl
            << exit(FatalError);
    }
    const dictionary dict(is);
    const scalar c = input::readInRangeOrDefault
    (
        dict, "solidsMassFraction", 0, 0.95, 0, "solids mass fraction [-]"
    );
    const double d =
        c > 0
      ? solidsDiameter(caseDir, dict.getOrDefault<word>("solidsSet", "solids"))
      : 0;
    return readViscometerSpec(dict, d);
}


void Foam::slurry::viscometer::writeInfo
(
    Ostream& os,
    const viscometerSpec& s
)
{
    const char* dflt = " (DIN 53019 default)";
    os  << "    scene        " << s.scene << nl
        << "    innerRadius  " << s.innerRadius << " m"
        << (s.radiiDefaulted ? dflt : "") << nl
        << "    outerRadius  " << s.outerRadius << " m"
        << (s.radiiDefaulted ? dflt : "") << nl
        << "    length       " << s.length << " m"
        << (s.lengthDefaulted ? dflt : "") << nl
        << "    bottomGap    " << s.bottomGap << " m" << nl
        << "    speeds       " << label(s.speeds.size()) << " from "
        << s.speeds.front() << " to " << s.speeds.back() << " rpm"
        << (s.speedsDefaulted ? " (the paper's, default)" : "") << nl;
    if (s.solidsMassFraction > 0)
    {
        os  << "    solids       mass fraction " << s.solidsMassFraction
            << ", diameter " << s.solidsDiameter << " m: the gap holds "
            << s.gap()/s.solidsDiameter << " diameters" << nl;
    }
}


// ************************************************************************* //
