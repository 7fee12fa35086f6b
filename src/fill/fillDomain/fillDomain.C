/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fillDomain.H"
#include "domainInput.H"
#include "Time.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::fillDomain::fillDomain(const Time& runTime)
{
    IOdictionary props
    (
        IOobject
        (
            "sphDemProperties",
            runTime.constant(),
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE
        )
    );
    dimension = props.getOrDefault<label>("dimension", 3);
    if (props.found("domain"))
    {
        const domainBox box = readDomain(props);
        periodicZ = box.periodic(2);
        zMin = box.min().z();
        zMax = box.max().z();
        sector = readSector(props);
    }
}


// ************************************************************************* //
