/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The checkpoint state, wall surfaces, loads and description of the SPH
    model.

\*---------------------------------------------------------------------------*/

#include "sph.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleModels::sph::saveState
(
    std::map<std::string, double>& s
) const
{
    s[set_.name() + ".sph.initialised"] = initialised_ ? 1 : 0;
    dummies_.saveLayouts(set_.name() + ".sph.wall.", s);
    if (flowScaleApplied_.isSet())
    {
        // The speed of sound that follows the run's flow scales
        const std::string key = set_.name() + ".sph.flowScale.";
        s[key + "c0"] = settings_.eos.c0;
        s[key + "pBackground"] = settings_.eos.pBackground;
        s[key + "velocity"] = flowScaleApplied_.velocity;
        s[key + "length"] = flowScaleApplied_.length;
        s[key + "mach"] = flowScaleApplied_.mach;
    }
}


void Foam::slurry::particleModels::sph::restoreState
(
    const std::map<std::string, double>& s
)
{
    const auto it = s.find(set_.name() + ".sph.initialised");
    initialised_ = (it != s.end() && it->second > 0);
    search_->invalidate();
    dummies_.restoreLayouts(set_.name() + ".sph.wall.", s);
    const std::string key = set_.name() + ".sph.flowScale.";
    if (s.count(key + "c0"))
    {
        settings_.eos.c0 = s.at(key + "c0");
        settings_.eos.pBackground = s.at(key + "pBackground");
        flowScaleApplied_.velocity = s.at(key + "velocity");
        flowScaleApplied_.length = s.at(key + "length");
        flowScaleApplied_.mach = s.at(key + "mach");
    }
}


void Foam::slurry::particleModels::sph::wallSurfaces
(
    std::vector<vec3>& points,
    std::vector<std::vector<label>>& faces,
    std::vector<label>& index
) const
{
    const PtrList<wall>& walls = dummies_.walls();
    forAll(walls, w)
    {
        walls[w].surface(points, faces);
        index.resize(faces.size(), label(w));
    }
}


void Foam::slurry::particleModels::sph::writeInfo(Ostream& os) const
{
    const sphSettings& s = settings_;
    const verletList& list = search_->list();
    os  << "    model               " << typeName << " (constant/sphProperties)" << nl
        << "    kernel              " << kernels::names()[int(s.kernel)].c_str()
        << ", support 2h = " << 2*s.h << " m" << nl
        << "    particleSpacing     " << s.dx << " m, h = " << s.h << " m" << nl
        << "    referenceDensity    " << s.eos.rho0 << nl
        << "    speedOfSound        " << s.eos.c0 << " m/s (Tait, gamma 7, B = "
        << s.eos.B() << " Pa)" << nl
        << "    backgroundPressure  " << s.eos.pBackground << nl
        << "    viscousTerm         " << s.viscousName()
        << ", prefactor " << s.xi
        << " (calibration " << s.calibrationName() << ")"
        << nl
        << "    viscousIntegration  " << s.integration.name();
    if (s.integration.implicit)
    {
        os  << " (backward Euler, Jacobi-preconditioned conjugate gradients"
            << " to a relative residual " << s.integration.tolerance
            << " in at most " << s.integration.maxIterations
            << " iterations, " << s.integration.picardIterations
            << " solve(s) per step; no viscous time-step limit)";
    }
    os  << nl
        << "    wallVelocity        "
        << (s.morrisWallVelocity() ? "morris (beta max 8)" : "adami") << nl
        << "    bodyForce           (" << s.bodyForce[0] << ' ' << s.bodyForce[1]
        << ' ' << s.bodyForce[2] << ") m/s^2" << nl
        << "    wallRepulsion       ";
    if (s.wallRepulsion())
    {
        os  << "distance " << s.repulsionDistance << " dx, strength "
            << s.repulsionStrength << " c0^2 (Monaghan 1994 form, powers 4-2)" << nl;
    }
    else
    {
        os  << "none" << nl;
    }
    os
        << "    shearRateCorrection " << s.shearRateDescription() << nl
        << "    densityDiffusion    " << s.delta << nl
        << "    maxDensityVariation " << s.maxDensityVariation << nl
        << "    timeStep            cfl " << s.cfl << ", viscous "
        << s.viscousNumber << ", force " << s.forceNumber << nl
        << "    neighbourSkin       " << list.skin()/s.h << " h";
    if (list.skin() < s.skinByH*s.h)
    {
        os  << " (" << s.skinByH << " h read, reduced to fit two cut-offs"
            << " in the periodic length)";
    }
    os  << ": Verlet list to 2h + skin = " << 2*s.h + list.skin() << " m, "
        << (
               list.skin() > 0
             ? "built again when a particle moved skin/2"
             : "built at every step"
           )
        << nl
        << "    rheology            ";
    rheology_->writeInfo(os);
    if (s.sector)
    {
        os  << nl << "    periodicity         ";
        s.sector->writeInfo(os);
    }
    os  << nl << "    walls               " << dummies_.walls().size()
        << ", dummy particles to " << s.wallDepth << " m behind each" << nl;
    dummies_.writeInfo(os, s.dx);
}


bool Foam::slurry::particleModels::sph::loadOnWall
(
    const word& wallName,
    vec3& force,
    vec3& torque
) const
{
    const PtrList<wall>& walls = dummies_.walls();
    for (label w = 0; w < walls.size(); ++w)
    {
        if (walls[w].name() == wallName)
        {
            const wallLoad& l = loads_[w];
            force = l.forcePressure + l.forceViscous;
            torque = l.torquePressure + l.torqueViscous;
            if (settings_.sector)
            {
                // (the whole wall)
                settings_.sector->wholeRingLoad(force, torque);
            }
            return true;
        }
    }
    return false;
}


bool Foam::slurry::particleModels::sph::loadPartOnWall
(
    const word& wallName,
    word& part,
    vec3& force,
    vec3& torque
) const
{
    if (!suspension_)
    {
        return false;
    }
    const PtrList<wall>& walls = dummies_.walls();
    for (label w = 0; w < walls.size(); ++w)
    {
        if (walls[w].name() == wallName)
        {
            part = "suspension";
            force = loads_[w].forceSuspension;
            torque = loads_[w].torqueSuspension;
            if (settings_.sector)
            {
                settings_.sector->wholeRingLoad(force, torque);
            }
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
