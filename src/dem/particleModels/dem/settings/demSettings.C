/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSettings.H"
#include "inputChecks.H"
#include "FlatOutput.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::granular::demSettings::readSubSteps(const dictionary& d)
{
    subSteps = 0;
    if (const entry* e = d.findEntry("subSteps", keyType::LITERAL))
    {
        ITstream& is = e->stream();
        const token t(is);
        if (t.isWord())
        {
            if (t.wordToken() != "auto")
            {
                FatalIOErrorInFunction(d)
                    << "Entry 'subSteps' in dictionary " << d.name()
                    << " is '" << t.wordToken() << "': expected a number"
                    << " of DEM steps per solver step (>= 1) or 'auto'"
                    << nl << exit(FatalIOError);
            }
        }
        else
        {
            subSteps = input::readLabelAtLeast
            (
                d, "subSteps", 1, "number of DEM steps per solver step"
            );
        }
    }
}


void Foam::slurry::granular::demSettings::readTimeStep(const dictionary& d)
{
    rayleighFraction = 0.3;
    stepsPerContact = 20;
    impactVelocity = -1;
    if (!d.found("timeStep", keyType::LITERAL))
    {
        return;
    }
    const dictionary& ts = input::subDict(d, "timeStep");
    input::checkEntries
    (
        ts, {"rayleighFraction", "stepsPerContact", "impactVelocity"}
    );
    rayleighFraction = input::readInRangeOrDefault
    (
        ts, "rayleighFraction", 1e-6, 10, rayleighFraction,
        "largest DEM step as a fraction of the Rayleigh step"
    );
    stepsPerContact = input::readInRangeOrDefault
    (
        ts, "stepsPerContact", 1, 1e9, stepsPerContact,
        "number of DEM steps per Hertz contact"
    );
    if (ts.found("impactVelocity", keyType::LITERAL))
    {
        impactVelocity = input::readPositive
        (
            ts, "impactVelocity", "impact velocity [m/s]"
        );
    }
}


void Foam::slurry::granular::demSettings::readSearchAndOutput
(
    const dictionary& d
)
{
    skin = -1;
    if (d.found("skin", keyType::LITERAL))
    {
        skin = input::readPositive(d, "skin", "neighbour-list skin [m]");
    }
    reorderInterval = 0;
    if (d.found("reorderInterval", keyType::LITERAL))
    {
        reorderInterval = input::readLabelAtLeast
        (
            d, "reorderInterval", 0,
            "number of DEM steps between reorderings of the particles"
        );
    }
    reorderHilbert = false;
    if (d.found("reorderOrder", keyType::LITERAL))
    {
        reorderHilbert =
            input::readChoice(d, "reorderOrder", {"cell", "hilbert"})
         == "hilbert";
    }
    maxOverlap = input::readInRangeOrDefault
    (
        d, "maxOverlap", 1e-6, 1, 0.1, "largest overlap/radius ratio"
    );

    loadInterval = 1;
    if (d.found("wallLoads", keyType::LITERAL))
    {
        const dictionary& wl = input::subDict(d, "wallLoads");
        input::checkEntries(wl, {"writeInterval"});
        loadInterval = input::readLabelAtLeast
        (
            wl, "writeInterval", 1, "post-processing write interval [steps]"
        );
    }
}


void Foam::slurry::granular::demSettings::readSetDefaults
(
    const dictionary& d,
    const word& setName,
    const materialTable& table
)
{
    defaultRadius = 0;
    defaultMaterial = -1;
    word materialName;
    if (d.found(setName, keyType::LITERAL))
    {
        const dictionary& sd = input::subDict(d, setName);
        input::checkEntries(sd, {"material", "radius"});
        if (sd.found("radius", keyType::LITERAL))
        {
            defaultRadius =
                input::readPositive(sd, "radius", "particle radius [m]");
        }
        if (sd.found("material", keyType::LITERAL))
        {
            materialName = sd.get<word>("material", keyType::LITERAL);
            forAll(table.names(), i)
            {
                if (table.names()[i] == materialName)
                {
                    defaultMaterial = i;
                }
            }
            if (defaultMaterial < 0)
            {
                FatalIOErrorInFunction(sd)
                    << "Entry 'material' in dictionary " << sd.name()
                    << " names the unknown material '" << materialName
                    << "'" << nl << "Valid materials (the 'materials'"
                    << " dictionary) are: " << flatOutput(table.names())
                    << nl << exit(FatalIOError);
            }
            if (!table.hasDensity(defaultMaterial))
            {
                FatalIOErrorInFunction(sd)
                    << "Entry 'material' in dictionary " << sd.name()
                    << " names material '" << materialName << "', which"
                    << " has no density: it can only be a wall material"
                    << nl << exit(FatalIOError);
            }
        }
    }
    if (defaultMaterial < 0)
    {
        for (label i = 0; i < table.size(); ++i)
        {
            if (table.hasDensity(i))
            {
                defaultMaterial = i;
                break;
            }
        }
        if (defaultMaterial < 0)
        {
            FatalIOErrorInFunction(d)
                << "No material of dictionary " << d.name()
                << "/materials has a density: the particles need one"
                << nl << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::granular::demSettings::demSettings
(
    const dictionary& d,
    const word& setName,
    const materialTable& table
)
{
    wordList valid(materialTable::entryNames);
    for
    (
        const word w :
        {
            "subSteps", "timeStep", "skin", "reorderInterval", "reorderOrder",
            "maxOverlap", "wallLoads", "walls", "lubrication"
        }
    )
    {
        valid.append(w);
    }
    valid.append(setName);

    // Defaults of a set that constant/sphDemProperties does not move by
    // this model (a misspelt set name there or here)
    for (const entry& e : d)
    {
        if
        (
            e.isDict() && !valid.found(e.keyword())
         && (e.dict().found("radius") || e.dict().found("material"))
        )
        {
            FatalIOErrorInFunction(d)
                << "Dictionary " << d.name() << " gives the defaults of a set '"
                << e.keyword() << "', but the DEM set of"
                << " constant/sphDemProperties (particleSets) is '" << setName
                << "': rename one of them so that they match" << nl
                << exit(FatalIOError);
        }
    }
    input::checkEntries(d, valid);

    readSubSteps(d);
    readTimeStep(d);
    readSearchAndOutput(d);
    readSetDefaults(d, setName, table);
}


// ************************************************************************* //
