/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscometerGeometry.H"
#include "geometryEntries.H"
#include "OFstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::viscometer::viscometerGeometry::writeDomain
(
    Ostream& os
) const
{
    os  << "    scene           " << scene_ << ";" << nl
        << "    dimension       " << (threeD_ ? 3 : 2) << ";" << nl
        << "    domain" << nl << "    {" << nl
        << "        min         ";
    writeVector(os, xMin_, yMin_, cup_ ? zMin_ : 0);
    os  << ";" << nl << "        max         ";
    writeVector(os, xMax_, yMax_, cup_ ? zMax_ : depth_);
    os  << ";" << nl
        << "        periodic    (" << (slab_ ? "z" : "") << ");" << nl;
    if (sector_)
    {
        // (the domain's: the liquid, the solids and the coupling share it)
        os  << "        rotationalPeriodicity { axis (0 0 1); angle "
            << angle_ << "; }" << nl;
    }
    os  << "    }" << nl
        << "    particleSpacing " << dx_ << ";    // gap / " << resolution_
        << nl
        << "    referenceVelocity " << V_ << ";   // ";
    if (V_ > vRim_)
    {
        os  << "sqrt(2 g H), above the bob rim speed at " << maxRpm_
            << " rpm (" << vRim_ << ")" << nl;
    }
    else
    {
        os  << "bob rim speed at " << maxRpm_ << " rpm" << nl;
    }
    os  << "    solidsMassFraction " << massFraction_ << ";" << nl
        << "    sphOptions" << nl << "    {" << nl << "    }" << nl;
    if (cup_)
    {
        os  << "    gravity         (0 0 " << -g << ");" << nl
            << "    immersedLength  " << fillLength_ << ";   // "
            << label(std::round(fillLength_/dx_)) << " spacings" << nl
            << "    bottomGap       " << fillBottom_ << ";" << nl;
    }
}


void Foam::slurry::viscometer::viscometerGeometry::writeLiquid
(
    Ostream& os
) const
{
    os  << "    sphWalls" << nl << "    {" << nl;
    // (cupAndBob3D: the bob closed at its end z = 0, the cup at its
    // bottom; both open above the domain)
    const scalar top = cup_ ? zMax_ + 1 : 0;
    writeCylinder
    (
        os, bobWall_, Ri_, "outside", bobWall_, word::null, 0.0, top
    );
    writeCylinder
    (
        os, "cup", Ro_, "inside", word::null, word::null,
        cup_ ? -fillBottom_ : 0.0, top
    );
    os  << "    }" << nl
        << "    fill" << nl << "    {" << nl;
    annulusFill gap;
    gap.innerRadius = Ri_;
    gap.outerRadius = Ro_;
    gap.spacing = dx_;
    gap.angle = sector_ ? angle_ : 0;
    gap.hasZ = slab_ || cup_;
    gap.zMax = cup_ ? fillLength_ : depth_;
    writeAnnulusFill(os, "gap", gap);
    if (cup_)
    {
        // Under the bob: the gap's rings continued towards the axis
        const label nGap = max
        (
            label(1),
            label(std::round((Ro_ - Ri_)/(dx_*std::sqrt(3.0)/2)))
        );
        const scalar dr = (Ro_ - Ri_)/nGap;
        const label nIn = label(std::floor(Ri_/dr + 1e-9));
        annulusFill bottom = gap;
        bottom.innerRadius = Ri_ - nIn*dr;
        bottom.rings = nIn + nGap;
        bottom.zMin = -fillBottom_;
        bottom.zMax = 0;
        writeAnnulusFill(os, "bottom", bottom);
    }
    os  << "    }" << nl;
    // (couplingProperties includes it: present also without solids)
    os  << "    couplingOptions" << nl << "    {" << nl;
    if (solids() && !threeD_)
    {
        os  << "        depth       " << 2*d_/3
            << ";   // 2 d/3: eps is the discs' area fraction" << nl;
    }
    os  << "    }" << nl;
}


void Foam::slurry::viscometer::viscometerGeometry::writeSolids
(
    Ostream& os
) const
{
    const ringPacking& p = gap_;
    const scalar dr = p.rings > 1 ? p.ringSpacing() : p.lastRing - Ri_;
    os  << "    solidsVolumeFraction " << p.volumeFraction << ";   // "
        << p.count/S_ << " spheres of " << d_ << " m, "
        << p.rings << " rings x " << p.perRing/S_ << " x " << p.layers
        << " layers" << (sector_ ? " in the sector" : "")
        << (cup_ ? " in the gap" : "") << nl
        << "    demWalls" << nl << "    {" << nl;
    // (cupAndBob3D: the bob closed at its end, the cup at its bottom, as
    // the liquid's walls)
    const scalar top = cup_ ? zMax_ + 1 : 0;
    writeCylinder
    (
        os, bobWall_, Ri_, "outside", bobWall_, wallMaterial_, 0.0, top
    );
    writeCylinder
    (
        os, "cup", Ro_, "inside", word::null, wallMaterial_,
        cup_ ? -fillBottom_ : 0.0, top
    );
    os  << "    }" << nl
        << "    fillSolids" << nl << "    {" << nl;
    // At random: the centres from touching the bob to touching the cup;
    // in the cup from the lattice's first to its last layer, clear of the
    // packing under the bob
    annulusFill gap;
    gap.angle = sector_ ? angle_ : 0;
    gap.hasZ = slab_ || cup_;
    gap.zMax = cup_ ? fillLength_ : depth_;
    if (randomSolids_)
    {
        const scalar R = 0.5*d_;
        const scalar zEdge = cup_ ? 0.5*fillLength_/p.layers : 0;
        gap.innerRadius = Ri_ + R;
        gap.outerRadius = Ro_ - R;
        gap.count = p.count/S_;
        gap.minDistance = packingClearance*d_;
        gap.seed = solidsSeed_;
        gap.zMin = zEdge;
        gap.zMax -= zEdge;
    }
    else
    {
        gap.innerRadius = p.firstRing - 0.5*dr;
        gap.outerRadius = p.lastRing + 0.5*dr;
        gap.spacing = d_;
        gap.rings = p.rings;
        gap.perRing = p.perRing/S_;
        gap.layers = p.layers;
    }
    writeAnnulusFill(os, "gap", gap);
    if (cup_)
    {
        writeAnnulusFill(os, "bottom", bottomFill(gap));
    }
    os  << "    }" << nl;
}


Foam::slurry::viscometer::annulusFill
Foam::slurry::viscometer::viscometerGeometry::bottomFill
(
    const annulusFill& gap
) const
{
    // Under the bob at random: the lattice's count over its span of radii
    // and heights
    const ringPacking& b = bottom_;
    annulusFill bottom = gap;
    if (randomSolids_)
    {
        bottom.innerRadius = b.firstRing;
        bottom.outerRadius = b.lastRing;
        bottom.count = b.count;
        bottom.seed = solidsSeed_ + 1;
        bottom.zMin = b.zFirst;
        bottom.zMax = b.zLast;
    }
    else
    {
        const scalar dz = b.layers > 1 ? b.layerSpacing() : b.spacing;
        bottom.innerRadius = b.firstRing - 0.5*b.spacing;
        bottom.outerRadius = b.lastRing + 0.5*b.spacing;
        bottom.spacing = b.spacing;
        bottom.rings = b.rings;
        bottom.perRing = 0;
        bottom.layers = b.layers;
        bottom.zMin = b.zFirst - 0.5*dz;
        bottom.zMax = b.zLast + 0.5*dz;
    }
    return bottom;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::viscometer::viscometerGeometry::write
(
    const fileName& file
) const
{
    OFstream os(file);
    os.precision(10);
    os  << "/*--------------------------------*- C++ -*----------------------------------*\\" << nl
        << "  Written by viscometerSetup from constant/viscometerProperties:" << nl
        << "  do not edit, run viscometerSetup again" << nl
        << "\\*---------------------------------------------------------------------------*/" << nl
        << "FoamFile { version 2.0; format ascii; class dictionary;"
        << " object viscometerGeometry; }" << nl << nl
        << "viscometer" << nl << "{" << nl;
    writeDomain(os);
    writeLiquid(os);
    if (solids())
    {
        writeSolids(os);
    }
    os  << "}" << nl;
}


void Foam::slurry::viscometer::viscometerGeometry::writeInfo
(
    Ostream& os
) const
{
    viscometer::writeInfo(os, spec_);
    if (solids())
    {
        writeSolidsInfo(os);
    }
    os  << "Viscometer " << scene_ << ": bob " << Ri_ << " m, cup " << Ro_
        << " m, " << resolution_ << " particles across the gap (spacing "
        << dx_ << " m)";
    if (slab_)
    {
        os  << ", slab " << depth_ << " m deep";
    }
    if (cup_)
    {
        os  << ", liquid from " << -fillBottom_ << " to " << fillLength_
            << " m (bob end at 0, free surface at " << fillLength_ << " m)";
    }
    if (sector_)
    {
        os  << ", sector of " << angle_ << " deg";
    }
    os  << nl << "Reference velocity " << V_ << " m/s (" << maxRpm_
        << " rpm)" << nl;
}


void Foam::slurry::viscometer::viscometerGeometry::writeSolidsInfo
(
    Ostream& os
) const
{
    const ringPacking& p = gap_;
    const scalar d = d_;
    os  << "Solids: mass fraction " << massFraction_ << " with densities "
        << rhoS_ << " and " << rhoL_ << " kg/m^3: volume fraction " << phi_
        << " (target " << std::round(p.count*phi_/p.volumeFraction/S_)
        << " spheres of " << d << " m); " << p.count/S_ << " spheres in "
        << p.rings << " rings (" << p.perRing/S_ << " per ring, "
        << p.layers << (p.layers == 1 ? " layer" : " layers")
        << (sector_ ? ", in the sector" : "")
        << "), volume fraction " << p.volumeFraction
        << ", closest centres " << p.closest/d << " d" << nl;
    if (randomSolids_)
    {
        os  << "Solids of the gap: that count at random (seed "
            << solidsSeed_ << "), centres at least "
            << packingClearance << " d apart (fillParticles)" << nl;
    }
    if (cup_)
    {
        const ringPacking& b = bottom_;
        os  << "Solids under the bob: " << b.count << " spheres in "
            << b.rings << " rings (from r = " << b.firstRing << " m) x "
            << b.layers << " layers, volume fraction "
            << b.volumeFraction << ", closest centres at least "
            << b.closest/d << " d" << nl;
    }
}


// ************************************************************************* //
