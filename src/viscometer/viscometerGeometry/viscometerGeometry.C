/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscometerGeometry.H"
#include "inputChecks.H"
#include "sizeGuard.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::viscometer::viscometerGeometry::viscometerGeometry
(
    const dictionary& dict,
    const Time& runTime
)
:
    dict_(dict),
    spec_(readViscometerSpec(dict, 0)),
    scene_(spec_.scene),
    bobWall_(dict.getOrDefault<word>("bobWall", "bob")),
    cup_(scene_ == "cupAndBob3D"),
    sector_((scene_ == "sector3D") || (cup_ && dict.found("sectorAngle"))),
    slab_((scene_ == "slab3D") || (scene_ == "sector3D")),
    threeD_(slab_ || cup_),
    massFraction_
    (
        input::readInRangeOrDefault
        (
            dict, "solidsMassFraction", 0, 0.95, 0, "solids mass fraction [-]"
        )
    ),
    solidsSet_(dict.getOrDefault<word>("solidsSet", "solids")),
    wallMaterial_(dict.getOrDefault<word>("wallMaterial", "steel")),
    randomSolids_
    (
        dict.found("solidsArrangement")
     && input::readChoice
        (
            dict, "solidsArrangement", {"lattice", "random"}
        ) == "random"
    ),
    solidsSeed_(dict.getOrDefault<label>("solidsSeed", 1)),
    d_(0),
    rhoL_(0),
    rhoS_(0),
    phi_(0),
    minSlab_(0),
    solidsReach_(0),
    Ri_(0),
    Ro_(0),
    resolution_(0),
    maxRpm_(0),
    dx_(0),
    margin_(0),
    V_(0),
    vRim_(0),
    depth_(0),
    angle_(360),
    S_(1),
    xMin_(0),
    xMax_(0),
    yMin_(0),
    yMax_(0),
    zMin_(0),
    zMax_(0),
    fillLength_(0),
    fillBottom_(0)
{
    // With solids the default radii keep five diameters across the gap
    if (solids())
    {
        readSolids(runTime);
    }
    deriveSizes();
    deriveSlab();
    deriveSector();
    deriveDomain();
    if (solids())
    {
        packSolids();
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::viscometer::viscometerGeometry::deriveSizes()
{
    Ri_ = spec_.innerRadius;
    Ro_ = spec_.outerRadius;
    resolution_ = spec_.resolution;
    maxRpm_ = 0;
    for (const scalar v : spec_.speeds)
    {
        maxRpm_ = max(maxRpm_, v);
    }
    dx_ = (Ro_ - Ri_)/resolution_;
    checkParticleCount();
    // (a sector's box holds the images of the coupling's search too)
    margin_ = max(8*dx_, sector_ ? solidsReach_ : 0.0);
    V_ = maxRpm_*constant::mathematical::twoPi/60*Ri_;
    vRim_ = V_;

    if (cup_)
    {
        // The liquid from the cup's bottom (z = -bottomGap) to the free
        // surface (z = length), the bob's end at z = 0; both heights whole
        // numbers of spacings; headroom above
        fillLength_ =
            max(label(1), label(std::round(spec_.length/dx_)))*dx_;
        fillBottom_ =
            max(label(1), label(std::round(spec_.bottomGap/dx_)))*dx_;
        zMin_ = -fillBottom_ - margin_;
        zMax_ = fillLength_ + margin_ + 0.1*fillLength_;
        // c0 = 10 V must also hold the hydrostatic head: density varies
        // by g H/c0^2 < 0.5 %
        V_ = max(V_, std::sqrt(2*g*(fillLength_ + fillBottom_)));
    }
}


void Foam::slurry::viscometer::viscometerGeometry::checkParticleCount() const
{
    // A lower bound of the liquid particles of the scene, before any
    // size is derived from the spacing: the annulus, or the sector (by
    // default its arc at the bob spans three gaps), times the layers (a
    // slab has ten by default, the cup its filled height)
    const scalar pi = constant::mathematical::pi;
    const double gap = Ro_ - Ri_;
    const double annulus = pi*(Ro_*Ro_ - Ri_*Ri_)/(dx_*dx_);
    double perLayer = annulus;
    if (sector_)
    {
        perLayer =
            dict_.found("sectorAngle")
          ? annulus*dict_.get<scalar>("sectorAngle")/360
          : std::min(annulus, 3*gap*gap/(dx_*dx_));
    }
    double layers = 1;
    if (cup_)
    {
        layers = (spec_.length + spec_.bottomGap)/dx_;
    }
    else if (slab_)
    {
        layers =
            dict_.found("slabThickness")
          ? dict_.get<scalar>("slabThickness")/dx_
          : 10;
    }
    input::checkSize
    (
        dict_, "resolution", perLayer*std::max(layers, 1.0),
        input::bytesPerParticle, "liquid particles"
    );
}


void Foam::slurry::viscometer::viscometerGeometry::deriveSlab()
{
    if (!slab_)
    {
        return;
    }
    depth_ = input::readPositiveOrDefault
    (
        dict_, "slabThickness", max(10*dx_, minSlab_), "slab thickness [m]"
    );
    // A whole number of layers (by default at least minSlab)
    label nLayers = max(label(1), label(std::round(depth_/dx_)));
    if (!dict_.found("slabThickness") && nLayers*dx_ < minSlab_)
    {
        nLayers = label(std::ceil(minSlab_/dx_ - 1e-9));
    }
    depth_ = nLayers*dx_;
    if (solids() && depth_ < minSlab_*(1 - 1e-6))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'slabThickness' in dictionary " << dict_.name()
            << ": a slab of " << depth_ << " m is thinner than the two"
            << " coupling supports (4 h_c = " << minSlab_ << " m) the"
            << " coupling's periodic search needs; give at least that"
            << " or leave the entry out" << nl << exit(FatalIOError);
    }
}


void Foam::slurry::viscometer::viscometerGeometry::deriveSector()
{
    // 360/angle a whole number; by default the narrowest sector of a
    // divisor of 360 whose arc at the bob spans three gaps (the flow does
    // not vary round the axis, the seams are periodic)
    const scalar pi = constant::mathematical::pi;
    angle_ = 360;
    S_ = 1;
    if (!sector_)
    {
        return;
    }
    S_ = 2;
    for (label k = 2; k <= 360; ++k)
    {
        if (360 % k == 0 && 2*pi*Ri_/k >= 3*(Ro_ - Ri_))
        {
            S_ = k;
        }
    }
    angle_ = 360.0/S_;
    if (dict_.found("sectorAngle"))
    {
        angle_ = input::readInRange
        (
            dict_, "sectorAngle", SMALL, 180, "sector angle [deg]"
        );
        S_ = label(std::round(360/angle_));
    }
}


void Foam::slurry::viscometer::viscometerGeometry::deriveDomain()
{
    // Round the annulus (margin for the dummies), or a box round the
    // sector and its images beyond the seams
    const scalar half = Ro_ + margin_;
    xMin_ = yMin_ = -half;
    xMax_ = yMax_ = half;
    if (!sector_)
    {
        return;
    }
    // (the cup's bottom reaches the axis)
    const scalar pi = constant::mathematical::pi;
    const scalar rIn = cup_ ? 0.0 : max(Ri_ - margin_, 0.0);
    const scalar spread = margin_/max(rIn, margin_);  // [rad] past a seam
    const scalar a0 = -spread, a1 = angle_*pi/180 + spread;
    xMin_ = yMin_ = GREAT;
    xMax_ = yMax_ = -GREAT;
    const label n = 720;
    for (label k = 0; k <= n; ++k)
    {
        const scalar a = a0 + (a1 - a0)*k/n;
        for (const scalar r : {rIn, half})
        {
            xMin_ = min(xMin_, r*std::cos(a));
            xMax_ = max(xMax_, r*std::cos(a));
            yMin_ = min(yMin_, r*std::sin(a));
            yMax_ = max(yMax_, r*std::sin(a));
        }
    }
    xMin_ -= margin_;
    xMax_ += margin_;
    yMin_ -= margin_;
    yMax_ += margin_;
}


// ************************************************************************* //
