/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "materialTable.H"
#include "restitutionCalibration.H"
#include "inputChecks.H"
#include "error.H"
#include "IOstreams.H"
#include "ITstream.H"
#include "token.H"
#include "FlatOutput.H"
#include "Switch.H"

#include <cmath>

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::wordList Foam::slurry::granular::materialTable::normalModelNames
{
    "hertz"
};

const Foam::wordList Foam::slurry::granular::materialTable::tangentialModelNames
{
    "mindlin", "none"
};

const Foam::wordList Foam::slurry::granular::materialTable::dampingModelNames
{
    "viscoelastic", "none"
};

const Foam::wordList Foam::slurry::granular::materialTable::rollingModelNames
{
    "epsd", "constantTorque", "none"
};

const Foam::wordList Foam::slurry::granular::materialTable::entryNames
{
    "normalModel", "tangentialModel", "dampingModel", "rollingModel",
    "allowAttraction", "calibrateRestitution", "materials", "interactions"
};


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * //

std::string Foam::slurry::granular::materialTable::pairText
(
    const word& a,
    const word& b
)
{
    return "(" + a + " " + b + ")";
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::word& Foam::slurry::granular::modelName(normalModel)
{
    return materialTable::normalModelNames[0];
}


const Foam::word& Foam::slurry::granular::modelName(tangentialModel m)
{
    return materialTable::tangentialModelNames
    [
        m == tangentialModel::mindlin ? 0 : 1
    ];
}


const Foam::word& Foam::slurry::granular::modelName(dampingModel m)
{
    return materialTable::dampingModelNames
    [
        m == dampingModel::viscoelastic ? 0 : 1
    ];
}


const Foam::word& Foam::slurry::granular::modelName(rollingModel m)
{
    const label i =
        m == rollingModel::epsd ? 0
      : m == rollingModel::constantTorque ? 1
      : 2;
    return materialTable::rollingModelNames[i];
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::granular::materialTable::readModels(const dictionary& dict)
{
    input::readChoice(dict, "normalModel", normalModelNames);
    law_.normal = normalModel::hertz;

    const word t = input::readChoice
    (
        dict, "tangentialModel", tangentialModelNames
    );
    law_.tangential =
        t == "mindlin" ? tangentialModel::mindlin : tangentialModel::none;

    const word d = input::readChoice(dict, "dampingModel", dampingModelNames);
    law_.damping =
        d == "viscoelastic" ? dampingModel::viscoelastic : dampingModel::none;

    const word r = input::readChoice(dict, "rollingModel", rollingModelNames);
    law_.rolling =
        r == "epsd" ? rollingModel::epsd
      : r == "constantTorque" ? rollingModel::constantTorque
      : rollingModel::none;

    law_.allowAttraction = dict.getOrDefault<Switch>
    (
        "allowAttraction", Switch(false), keyType::LITERAL
    );
    calibrateRestitution_ = dict.getOrDefault<Switch>
    (
        "calibrateRestitution", Switch(false), keyType::LITERAL
    );
}


void Foam::slurry::granular::materialTable::readMaterials(const dictionary& dict)
{
    const dictionary& mats = input::subDict(dict, "materials");

    for (const entry& e : mats)
    {
        const word& name = e.keyword();
        if (!e.isDict())
        {
            FatalIOErrorInFunction(mats)
                << "Entry '" << name << "' in dictionary " << mats.name()
                << " is not a dictionary: each material is" << nl
                << "    name { density ...; youngsModulus ...;"
                << " poissonsRatio ...; }" << nl
                << exit(FatalIOError);
        }
        if (name == "default")
        {
            FatalIOErrorInFunction(mats)
                << "Material name 'default' in dictionary " << mats.name()
                << " is reserved for the default interaction" << nl
                << exit(FatalIOError);
        }

        const dictionary& m = e.dict();
        input::checkEntries
        (
            m, {"density", "youngsModulus", "poissonsRatio", "rigid"}
        );

        materialProperties p;
        if (m.found("density", keyType::LITERAL))
        {
            p.density = input::readPositive(m, "density", "density [kg/m^3]");
        }

        const bool isRigid =
            m.getOrDefault<Switch>("rigid", Switch(false), keyType::LITERAL);
        if (isRigid)
        {
            for (const word key : {"youngsModulus", "poissonsRatio"})
            {
                if (m.found(key, keyType::LITERAL))
                {
                    FatalIOErrorInFunction(m)
                        << "Entry '" << key << "' in dictionary " << m.name()
                        << ": a rigid material has no elastic moduli"
                        << " (remove it or set rigid false)" << nl
                        << exit(FatalIOError);
                }
            }
            p.youngsModulus = granular::rigid;
            p.poissonsRatio = 0;
        }
        else
        {
            p.youngsModulus = input::readPositive
            (
                m, "youngsModulus", "Young's modulus [Pa]"
            );
            p.poissonsRatio = input::readInRange
            (
                m, "poissonsRatio", 0, 0.5, "Poisson's ratio [-]"
            );
        }

        names_.append(name);
        materials_.push_back(p);
    }

    if (names_.empty())
    {
        FatalIOErrorInFunction(mats)
            << "No materials in dictionary " << mats.name() << nl
            << exit(FatalIOError);
    }
}


Foam::slurry::granular::pairCoeffs
Foam::slurry::granular::materialTable::readInteraction(const dictionary& d) const
{
    input::checkEntries(d, {"restitution", "friction", "rollingFriction"});

    pairCoeffs c;

    const bool damped = law_.damping == dampingModel::viscoelastic;
    if (damped || d.found("restitution", keyType::LITERAL))
    {
        c.restitution =
            input::readPositive(d, "restitution", "restitution [-]");
        if (c.restitution > 1)
        {
            FatalIOErrorInFunction(d)
                << "Entry 'restitution' in dictionary " << d.name()
                << " is " << c.restitution
                << ": the restitution [-] must be in (0, 1]" << nl
                << exit(FatalIOError);
        }
    }
    if (!damped)
    {
        // Without damping every contact is elastic
        c.restitution = 1;
    }
    // (with the attractive force clipped: the beta that returns e)
    c.beta =
        (!law_.allowAttraction && calibrateRestitution_)
      ? clippedDampingBeta(c.restitution)
      : dampingBeta(c.restitution);

    const bool frictional = law_.tangential == tangentialModel::mindlin;
    if (frictional || d.found("friction", keyType::LITERAL))
    {
        c.friction =
            input::readNonNegative(d, "friction", "sliding friction [-]");
    }
    if (!frictional)
    {
        c.friction = 0;
    }

    const bool rolling = law_.rolling != rollingModel::none;
    if (rolling || d.found("rollingFriction", keyType::LITERAL))
    {
        c.rollingFriction = input::readNonNegative
        (
            d, "rollingFriction", "rolling friction [-]"
        );
    }
    if (!rolling)
    {
        c.rollingFriction = 0;
    }

    return c;
}


Foam::label Foam::slurry::granular::materialTable::findMaterial
(
    const word& name
) const
{
    forAll(names_, i)
    {
        if (names_[i] == name)
        {
            return i;
        }
    }
    return -1;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::granular::materialTable::materialTable(const dictionary& dict)
{
    readModels(dict);
    readMaterials(dict);
    readInteractions(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::slurry::granular::materialTable::index(const word& name) const
{
    const label i = findMaterial(name);
    if (i < 0)
    {
        FatalErrorInFunction
            << "Unknown DEM material '" << name << "'" << nl
            << "Valid materials are: " << flatOutput(names_) << nl
            << exit(FatalError);
    }
    return i;
}


Foam::scalar Foam::slurry::granular::materialTable::rayleighTimeStep
(
    const label i,
    const scalar R
) const
{
    const materialProperties& m = materials_[i];
    if (!(m.density > 0) || !std::isfinite(m.youngsModulus))
    {
        FatalErrorInFunction
            << "Material '" << names_[i] << "' has no Rayleigh time step:"
            << " it needs a density and finite elastic moduli" << nl
            << exit(FatalError);
    }
    return granular::rayleighTimeStep
    (
        R,
        m.density,
        shearModulus(m.youngsModulus, m.poissonsRatio),
        m.poissonsRatio
    );
}


Foam::scalar Foam::slurry::granular::materialTable::contactTime
(
    const label i, const scalar Ri, const scalar mi,
    const label j, const scalar Rj, const scalar mj,
    const scalar v
) const
{
    return hertzContactTime
    (
        effectiveMass(mi, mj),
        effectiveRadius(Ri, Rj),
        pair(i, j).Ystar,
        v
    );
}


void Foam::slurry::granular::materialTable::writeInfo(Ostream& os) const
{
    os  << "    normalModel     " << modelName(law_.normal) << nl
        << "    tangentialModel " << modelName(law_.tangential) << nl
        << "    dampingModel    " << modelName(law_.damping) << nl
        << "    rollingModel    " << modelName(law_.rolling) << nl
        << "    allowAttraction " << Switch(law_.allowAttraction) << nl
        << "    calibrateRestitution "
        << Switch(!law_.allowAttraction && calibrateRestitution_)
        << " (restitution " << (law_.allowAttraction || calibrateRestitution_
               ? "as input" : "of the unclipped damping, higher") << ")" << nl
        << "    materials" << nl;

    forAll(names_, i)
    {
        const materialProperties& m = materials_[i];
        os  << "        " << names_[i] << ": density ";
        if (m.density > 0)
        {
            os  << m.density;
        }
        else
        {
            os  << "- (wall only)";
        }
        if (std::isfinite(m.youngsModulus))
        {
            os  << ", youngsModulus " << m.youngsModulus
                << ", poissonsRatio " << m.poissonsRatio << nl;
        }
        else
        {
            os  << ", rigid" << nl;
        }
    }

    os  << "    interactions (Y* [Pa], G* [Pa], e, beta, mu_s, mu_r)" << nl;
    const label n = names_.size();
    for (label i = 0; i < n; ++i)
    {
        for (label j = i; j < n; ++j)
        {
            if (!hasInteraction(i, j))
            {
                continue;
            }
            const pairCoeffs& c = pair(i, j);
            os  << "        " << pairText(names_[i], names_[j]).c_str()
                << ": "
                << c.Ystar << ", " << c.Gstar << ", " << c.restitution
                << ", " << c.beta << ", " << c.friction << ", "
                << c.rollingFriction << nl;
        }
    }
}


// ************************************************************************* //
