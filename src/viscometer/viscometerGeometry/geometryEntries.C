/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "geometryEntries.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::slurry::viscometer::writeVector
(
    Ostream& os,
    const scalar x,
    const scalar y,
    const scalar z
)
{
    os  << '(' << x << ' ' << y << ' ' << z << ')';
}


void Foam::slurry::viscometer::writeCylinder
(
    Ostream& os,
    const word& name,
    const scalar radius,
    const word& fluidSide,
    const word& drive,
    const word& material,
    const scalar a0,
    const scalar a1
)
{
    os  << "        " << name << nl
        << "        {" << nl
        << "            type        cylinder;" << nl
        << "            centre      (0 0 0);" << nl
        << "            axis        (0 0 1);" << nl
        << "            radius      " << radius << ";" << nl
        << "            fluidSide   " << fluidSide << ";" << nl;
    if (a1 > a0)
    {
        os  << "            extent      (" << a0 << ' ' << a1 << ");" << nl;
    }
    if (!material.empty())
    {
        os  << "            material    " << material << ";" << nl;
    }
    if (!drive.empty())
    {
        os  << "            motion" << nl
            << "            {" << nl
            << "                origin  (0 0 0);" << nl
            << "                axis    (0 0 1);" << nl
            << "                drive   " << drive << ";" << nl
            << "            }" << nl;
    }
    os  << "        }" << nl;
}


void Foam::slurry::viscometer::writeAnnulusFill
(
    Ostream& os,
    const word& name,
    const annulusFill& f
)
{
    const bool random = f.count > 0;
    os  << "        " << name << nl << "        {" << nl
        << "            type        annulus;" << nl
        << "            centre      (0 0 0);" << nl;
    if (random)
    {
        os  << "            arrangement random;" << nl;
    }
    os  << "            innerRadius " << f.innerRadius << ";" << nl
        << "            outerRadius " << f.outerRadius << ";" << nl;
    if (random)
    {
        os  << "            count       " << f.count << ";" << nl
            << "            minDistance " << f.minDistance << ";" << nl
            << "            seed        " << f.seed << ";" << nl;
    }
    else
    {
        os  << "            spacing     " << f.spacing << ";" << nl;
        if (f.rings > 0)
        {
            os  << "            rings       " << f.rings << ";" << nl;
        }
        if (f.perRing > 0)
        {
            os  << "            perRing     " << f.perRing << ";" << nl;
        }
    }
    if (f.angle > 0)
    {
        os  << "            angle       " << f.angle << ";" << nl;
    }
    if (f.hasZ)
    {
        os  << "            zMin        " << f.zMin << ";" << nl
            << "            zMax        " << f.zMax << ";" << nl;
        if (!random && f.layers > 0)
        {
            os  << "            layers      " << f.layers << ";" << nl;
        }
    }
    os  << "        }" << nl;
}


// ************************************************************************* //
