/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscometerGeometry.H"
#include "couplingKernel.H"
#include "inputChecks.H"
#include "IOdictionary.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- A dictionary of constant/ as written, its function entries (the
//  #include of the geometry and the like) kept unexpanded
dictionary readAsWritten
(
    const Time& runTime,
    const word& name,
    const IOobject::readOption r = IOobject::MUST_READ
)
{
    const int old = entry::disableFunctionEntries;
    entry::disableFunctionEntries = 1;
    IOdictionary dict
    (
        IOobject(name, runTime.constant(), runTime, r, IOobject::NO_WRITE)
    );
    entry::disableFunctionEntries = old;
    return dictionary(dict);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::viscometer::viscometerGeometry::readSolids
(
    const Time& runTime
)
{
    const dictionary sphDict(readAsWritten(runTime, "sphProperties"));
    const dictionary demDict(readAsWritten(runTime, "demProperties"));
    rhoL_ = input::readPositive
    (
        sphDict, "referenceDensity", "liquid density [kg/m^3]"
    );
    const dictionary& setDict = input::subDict(demDict, solidsSet_);
    const scalar R = input::readPositive
    (
        setDict, "radius", "solids radius [m]"
    );
    const word material = setDict.get<word>("material");
    const dictionary& mat = input::subDict
    (
        input::subDict(demDict, "materials"), material
    );
    rhoS_ = input::readPositive
    (
        mat, "density", "solids density [kg/m^3]"
    );
    d_ = 2*R;

    // slab3D: the coupling's search needs two supports (2 h_c each) in
    // the periodic length; sector3D: its images to a support beyond the
    // seams in the box
    if (threeD_)
    {
        scalar hc = 3*d_;
        if (isFile(runTime.path()/runTime.constant()/"couplingProperties"))
        {
            const dictionary couplingDict
            (
                readAsWritten(runTime, "couplingProperties")
            );
            if (const dictionary* ff = couplingDict.findDict("fluidFraction"))
            {
                hc = couplingKernel(*ff, 3, d_).h();
            }
        }
        minSlab_ = slab_ ? 4*hc*(1 + 1e-9) : 0;
        solidsReach_ = 2*hc + d_;
    }
    phi_ =
        (massFraction_/rhoS_)
       /(massFraction_/rhoS_ + (1 - massFraction_)/rhoL_);

    // The radii of the diameter (by default five across the gap)
    spec_ = readViscometerSpec(dict_, d_);
    if (!(spec_.gap() >= d_))
    {
        FatalIOErrorInFunction(demDict)
            << "The solids (diameter " << d_ << " m) do not fit in the"
            << " gap of " << spec_.gap() << " m" << nl << exit(FatalIOError);
    }
}


void Foam::slurry::viscometer::viscometerGeometry::packSolids()
{
    const scalar d = d_;
    gap_ = packAnnulusRings
    (
        Ri_, Ro_, d, phi_, slab_ ? depth_ : (cup_ ? fillLength_ : 0),
        sector_ ? int(S_) : 1
    );
    const ringPacking& p = gap_;
    if (cup_ && p.count > 0)
    {
        // Under the bob: clear of its end face and of the gap's first
        // layer (fillLength/(2 layers) above the end) by the clearance
        const scalar zFirstGap = 0.5*fillLength_/p.layers;
        const scalar zTop =
            -max(0.5*packingClearance*d, packingClearance*d - zFirstGap);
        bottom_ = packDiscRings
        (
            Ro_, -fillBottom_, fillBottom_, zTop, d, phi_,
            angle_*constant::mathematical::pi/180
        );
        const ringPacking& b = bottom_;
        if
        (
            b.count == 0 || b.closest < packingClearance*d
         || std::abs(b.volumeFraction/phi_ - 1) > 0.01
        )
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'solidsMassFraction " << massFraction_
                << "' in dictionary " << dict_.name() << ": a volume"
                << " fraction of " << phi_ << " does not fit in rings and"
                << " layers of spheres of " << d << " m under the bob"
                << " (bottom gap " << fillBottom_ << " m): the nearest"
                << " packing holds a fraction of " << b.volumeFraction
                << " with closest centres " << b.closest/d << " d (within"
                << " 1 % and at least " << packingClearance << " d needed)"
                << nl << exit(FatalIOError);
        }
    }
    if
    (
        p.count == 0
     || (!randomSolids_ && p.closest < packingClearance*d)
     || std::abs(p.volumeFraction/phi_ - 1) > 0.01
    )
    {
        // (random: the lattice's count, fillParticles says whether it fits
        // at random)
        FatalIOErrorInFunction(dict_)
            << "Entry 'solidsMassFraction " << massFraction_
            << "' in dictionary " << dict_.name() << ": a volume fraction"
            << " of " << phi_ << " does not fit in staggered rings"
            << (threeD_ ? " and layers" : "") << " of spheres of " << d
            << " m in the gap: the nearest packing holds "
            << p.volumeFraction << " with closest centres "
            << p.closest/d << " d (within 1 % and at least "
            << packingClearance << " d needed)"
            << nl << exit(FatalIOError);
    }
}


// ************************************************************************* //
