/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphSettings.H"
#include "viscousCalibration.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::sphSettings::readPeriodicity
(
    const dictionary& d,
    const solverContext& context
)
{
    sector = context.sector;
    if (sector && d.found("rotationalPeriodicity"))
    {
        FatalIOErrorInFunction(d)
            << "Entry 'rotationalPeriodicity' in " << d.name()
            << ": the domain of sphDemProperties has one already (give it"
            << " once, there, so that every set shares it)" << nl
            << exit(FatalIOError);
    }
    const dictionary* own = d.findDict("rotationalPeriodicity");
    if (!sector && own)
    {
        sector = std::make_shared<const sectorPeriodicity>(*own);
    }
    else if (d.found("rotationalPeriodicity"))
    {
        FatalIOErrorInFunction(d)
            << "Entry 'rotationalPeriodicity' in " << d.name()
            << " must be a sub-dictionary {axis; angle; origin;}" << nl
            << exit(FatalIOError);
    }
}


void Foam::slurry::sphSettings::readForces(const dictionary& d)
{
    if (const dictionary* r = d.findDict("wallRepulsion"))
    {
        input::checkEntries(*r, {"distance", "strength"});
        repulsionDistance = input::readInRangeOrDefault
        (
            *r, "distance", 1e-3, 1, 0.25,
            "repulsion range over the particle spacing [-]"
        );
        repulsionStrength = input::readPositiveOrDefault
        (
            *r, "strength", 1, "repulsion strength D over c0^2 [-]"
        );
    }
    if (d.found("bodyForce"))
    {
        const vector b = input::readVector
        (
            d, "bodyForce", "body force per unit mass of the liquid [m/s^2]"
        );
        bodyForce = vec3(b.x(), b.y(), b.z());
    }
    hydrostatic = d.found("hydrostaticSurface");
    if (hydrostatic)
    {
        const vector xs = input::readVector
        (
            d, "hydrostaticSurface", "a point of the free surface [m]"
        );
        surface = vec3(xs.x(), xs.y(), xs.z());
    }
}


void Foam::slurry::sphSettings::readResolution(const dictionary& d)
{
    wordList kernelNames;
    for (const std::string& n : kernels::names())
    {
        kernelNames.append(word(n));
    }
    const word k = input::readChoice(d, "kernel", kernelNames);
    kernel = kernels::kernelType(kernelNames.find(k));

    dx = input::readPositive(d, "particleSpacing", "particle spacing [m]");
    h = dx*input::readInRange
    (
        d, "hByDx", 1.0, 3.0, "smoothing length ratio h/dx"
    );
}


void Foam::slurry::sphSettings::readEquationOfState(const dictionary& d)
{
    eos.rho0 = input::readPositive(d, "referenceDensity", "density [kg/m^3]");
    eos.gamma = 7;
    eos.pBackground = d.getOrDefault<scalar>("backgroundPressure", 0);
    const bool hasC = d.found("speedOfSound");
    const bool hasV = d.found("referenceVelocity");
    if (hasC == hasV)
    {
        FatalIOErrorInFunction(d)
            << "Dictionary " << d.name() << " must give exactly one of"
            << " 'speedOfSound' [m/s] and 'referenceVelocity' [m/s]"
            << " (c0 = 10 V, paper eq 18)" << nl << exit(FatalIOError);
    }
    eos.c0 =
        hasC
      ? input::readPositive(d, "speedOfSound", "speed of sound [m/s]")
      : 10*input::readPositive
        (
            d, "referenceVelocity", "reference velocity [m/s]"
        );
}


void Foam::slurry::sphSettings::readViscousTerm(const dictionary& d)
{
    const word v = input::readChoice
    (
        d, "viscousTerm", {"monaghanCleary", "morris"}
    );
    viscous =
        (v == "morris") ? viscousForm::morris : viscousForm::monaghanCleary;

    const word c =
        d.found("viscousCalibration")
      ? input::readChoice
        (
            d, "viscousCalibration", {"continuum", "squareLattice", "none"}
        )
      : word("continuum");
    calibration =
        c == "continuum" ? calibrationForm::continuum
      : c == "squareLattice" ? calibrationForm::squareLattice
      : calibrationForm::none;

    wallVelocity =
        (
            d.found("wallVelocity")
          ? input::readChoice(d, "wallVelocity", {"morris", "adami"})
          : word("morris")
        ) == "morris"
      ? wallVelocityForm::morris
      : wallVelocityForm::adami;

    // Morris et al. (1997) capped beta at 1.5; fluid particles stay about
    // dx/2 from a wall, where beta = 1 + d_w/d_a is at most 1 + 2 nLayers:
    // the cap of 1.5 left a slip of 4 % of u_max in the Poiseuille test,
    // a cap of 8 keeps the linear extrapolation exact for the inner layers
    betaMax = 8;

    // Prefactor of the viscous sum: exact for a shear flow on the lattice
    // of the fill, or the continuum value (d + 2 for monaghanCleary, 1
    // for morris)
    const bool morris = (viscous == viscousForm::morris);
    xi = morris ? 1 : dim + 2;
    if (calibration == calibrationForm::continuum)
    {
        xi /= viscousCalibration::etaResponse(kernel, dim, h);
    }
    else if (calibration == calibrationForm::squareLattice)
    {
        const std::pair<scalar, scalar> r =
            viscousCalibration::latticeShearResponse(kernel, dim, h, dx);
        xi = 1/(morris ? r.second : r.first);
    }
}


void Foam::slurry::sphSettings::readShearRateCorrection(const dictionary& d)
{
    shearRate = shearRateForm::none;
    if (!d.found("shearRateCorrection"))
    {
        return;
    }
    // (the switch words false | true stand for none | kernelGradient)
    const word c = d.get<word>("shearRateCorrection", keyType::LITERAL);
    if (c == "none" || c == "false" || c == "off" || c == "no")
    {
        shearRate = shearRateForm::none;
    }
    else if
    (
        c == "kernelGradient" || c == "true" || c == "on" || c == "yes"
    )
    {
        shearRate = shearRateForm::kernelGradient;
    }
    else if (c == "quadraticFit")
    {
        shearRate = shearRateForm::quadraticFit;
    }
    else if (c == "cubicFit")
    {
        shearRate = shearRateForm::cubicFit;
    }
    else
    {
        FatalIOErrorInFunction(d)
            << "Entry 'shearRateCorrection' in dictionary " << d.name()
            << " is '" << c << "'" << nl
            << "Valid choices are: (none kernelGradient quadraticFit cubicFit)"
            << " (or false | true for none | kernelGradient)" << nl
            << exit(FatalIOError);
    }
}


void Foam::slurry::sphSettings::readTimeStep(const dictionary& d)
{
    cfl = 0.25;
    viscousNumber = 0.125;
    forceNumber = 0.25;
    if (const dictionary* ts = d.findDict("timeStep"))
    {
        input::checkEntries(*ts, {"cfl", "viscous", "force"});
        cfl = input::readInRangeOrDefault
        (
            *ts, "cfl", 1e-6, 2, cfl, "CFL number"
        );
        viscousNumber = input::readInRangeOrDefault
        (
            *ts, "viscous", 1e-6, 2, viscousNumber, "viscous number"
        );
        forceNumber = input::readInRangeOrDefault
        (
            *ts, "force", 1e-6, 2, forceNumber, "force number"
        );
    }
}


void Foam::slurry::sphSettings::readWallsAndSearch(const dictionary& d)
{
    wallDepth = 2*h;
    if (d.found("wallLayers"))
    {
        wallDepth =
            dx*input::readLabelAtLeast(d, "wallLayers", 1, "wall layers");
    }
    skinByH = input::readInRangeOrDefault
    (
        d, "neighbourSkin", 0, 2, 0.3,
        "Verlet skin of the neighbour list over h"
    );

    loadInterval = 1;
    if (const dictionary* wl = d.findDict("wallLoads"))
    {
        input::checkEntries(*wl, {"writeInterval"});
        loadInterval = input::readLabelAtLeast
        (
            *wl, "writeInterval", 1, "wall-load write interval [steps]"
        );
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::sphSettings::sphSettings
(
    const dictionary& d,
    const solverContext& context
)
:
    dim(context.domain.dimension()),
    repulsionDistance(0),
    repulsionStrength(0),
    bodyForce(vec3::Zero()),
    hydrostatic(false),
    surface(vec3::Zero()),
    skinByH(0)
{
    input::checkEntries
    (
        d,
        {
            "kernel", "particleSpacing", "hByDx", "referenceDensity",
            "speedOfSound", "referenceVelocity", "backgroundPressure",
            "viscousTerm", "shearRateCorrection", "densityDiffusion",
            "maxDensityVariation", "timeStep", "wallLayers", "wallLoads",
            "walls", "viscousCalibration", "wallVelocity",
            "hydrostaticSurface", "wallRepulsion", "bodyForce",
            "rotationalPeriodicity", "neighbourSkin", "viscousIntegration",
            "implicitCoeffs"
        }
    );
    readPeriodicity(d, context);
    readForces(d);
    readResolution(d);
    readEquationOfState(d);
    readViscousTerm(d);
    integration.read(d);
    readShearRateCorrection(d);
    delta = input::readInRangeOrDefault
    (
        d, "densityDiffusion", 0, 1, 0, "density diffusion coefficient delta"
    );
    maxDensityVariation = input::readInRangeOrDefault
    (
        d, "maxDensityVariation", 1e-3, 10, 0.3, "relative density variation"
    );
    readTimeStep(d);
    readWallsAndSearch(d);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const char* Foam::slurry::sphSettings::viscousName() const
{
    return viscous == viscousForm::morris ? "morris" : "monaghanCleary";
}


const char* Foam::slurry::sphSettings::calibrationName() const
{
    return
        calibration == calibrationForm::continuum ? "continuum"
      : calibration == calibrationForm::squareLattice ? "squareLattice"
      : "none";
}


const char* Foam::slurry::sphSettings::shearRateDescription() const
{
    return
        shearRate == shearRateForm::kernelGradient
      ? "kernelGradient (Bonet & Lok)"
      : shearRate == shearRateForm::quadraticFit
      ? "quadraticFit (least squares, wall no-slip points)"
      : shearRate == shearRateForm::cubicFit
      ? "cubicFit (least squares, wall no-slip points)"
      : "none";
}


// ************************************************************************* //
