/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "domainInput.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::slurry::domainBox Foam::slurry::readDomain
(
    const dictionary& dict
)
{
    const label dim = input::readLabelAtLeast(dict, "dimension", 2, "dimension");
    if (dim != 2 && dim != 3)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dimension' in dictionary " << dict.name()
            << " is " << dim << ": expected 2 or 3" << nl
            << exit(FatalIOError);
    }

    const dictionary& d = input::subDict(dict, "domain");
    input::checkEntries(d, {"min", "max", "periodic", "rotationalPeriodicity"});
    const vector lo = input::readVector(d, "min", "domain corner [m]");
    const vector hi = input::readVector(d, "max", "domain corner [m]");

    const wordList periodicAxes(d.getOrDefault<wordList>("periodic", wordList()));
    std::array<bool, 3> periodic{false, false, false};
    for (const word& axis : periodicAxes)
    {
        if (axis == "x") periodic[0] = true;
        else if (axis == "y") periodic[1] = true;
        else if (axis == "z" && dim == 3) periodic[2] = true;
        else
        {
            FatalIOErrorInFunction(d)
                << "Entry 'periodic' in dictionary " << d.name()
                << " names axis '" << axis << "': expected a list of x, y"
                << (dim == 3 ? ", z" : " (2D: no z)") << nl
                << exit(FatalIOError);
        }
    }

    for (label a = 0; a < dim; ++a)
    {
        if (!(hi[a] > lo[a]))
        {
            FatalIOErrorInFunction(d)
                << "Entries 'min' " << lo << " and 'max' " << hi
                << " in dictionary " << d.name()
                << ": max must exceed min along every axis of a "
                << dim << "D domain" << nl << exit(FatalIOError);
        }
    }

    return domainBox
    (
        vec3(lo.x(), lo.y(), lo.z()),
        vec3(hi.x(), hi.y(), hi.z()),
        periodic,
        int(dim)
    );
}


std::shared_ptr<const Foam::slurry::sectorPeriodicity>
Foam::slurry::readSector(const dictionary& dict)
{
    const dictionary& d = input::subDict(dict, "domain");
    if (!d.found("rotationalPeriodicity"))
    {
        return nullptr;
    }
    const dictionary* r = d.findDict("rotationalPeriodicity");
    if (!r)
    {
        FatalIOErrorInFunction(d)
            << "Entry 'rotationalPeriodicity' in dictionary " << d.name()
            << " must be a sub-dictionary {axis; angle; origin;}" << nl
            << exit(FatalIOError);
    }
    return std::make_shared<const sectorPeriodicity>(*r);
}


// ************************************************************************* //
