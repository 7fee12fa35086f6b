/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Output of the DEM model: the post-processing files (wall loads and
    contacts, see dem.H), the description of the model at the start and
    the check of the deepest overlap after a step.

    Post-processing (every writeInterval solver steps):
      - postProcessing/<set>WallLoads/<startTime>/wallLoads.dat: force and
        torque of the particles on each wall (torque about the wall's
        centre, demWall.H, and its component along the motion axis) and
        the number of contacts, averaged over the DEM steps since the
        previous line;
      - postProcessing/<set>Contacts/<startTime>/contacts.dat: at the
        line's time, the number of particle-particle and particle-wall
        contacts, the mean contact numbers, the largest overlap [m] and
        overlap ratio, the kinetic energies and the number of list
        builds.

\*---------------------------------------------------------------------------*/

#include "dem.H"
#include "vectorString.H"
#include "Time.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

std::string str(const Foam::slurry::vec3& v)
{
    return Foam::slurry::vectorString(v, 8);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

double Foam::slurry::particleModels::dem::deepestContact
(
    std::string& where
) const
{
    const vec3* x = set_.position();
    const double* R = set_.get<double>("radius").begin();
    const std::int64_t* id = set_.id();
    const domainBox& box = context_.domain;
    std::ostringstream os;
    os.precision(6);

    double worst = 0;
    std::size_t kw = 0;
    // (with rotational periodicity, second partners may be images)
    const vec3* xAll = images_ ? images_->x() : x;
    const double* Rall = images_ ? imageR_.data() : R;
    const std::size_t n = set_.size();
    const auto source = [&](const std::uint32_t j)
    {
        return j < n ? j : images_->source(j - n);
    };
    for (std::size_t k = 0; k < pairs_.size(); ++k)
    {
        const std::uint32_t i = pairs_.first()[k];
        const std::uint32_t j = pairs_.second()[k];
        const double d = box.separation(xAll[i], xAll[j]).norm();
        const double ratio = (Rall[i] + Rall[j] - d)/min(Rall[i], Rall[j]);
        if (ratio > worst)
        {
            worst = ratio;
            kw = k;
        }
    }
    if (worst > 0)
    {
        const std::uint32_t i = pairs_.first()[kw];
        const std::uint32_t j = pairs_.second()[kw];
        os  << "particles " << id[i] << " at " << str(x[i]) << " and "
            << id[source(j)] << " at " << str(x[source(j)])
            << (j < n ? "" : " (its image across the seam)")
            << " overlap by " << worst << " of the smaller radius";
    }

    double worstWall = 0;
    for (std::size_t k = 0; k < wallContacts_.size(); ++k)
    {
        const double ratio =
            wallContacts_.overlap(k)/R[wallContacts_.particle(k)];
        if (ratio > worstWall)
        {
            worstWall = ratio;
            kw = k;
        }
    }
    if (worstWall > worst)
    {
        worst = worstWall;
        os.str("");
        const std::uint32_t p = wallContacts_.particle(kw);
        os  << "particle " << id[p] << " at " << str(x[p])
            << " overlaps wall '"
            << walls_[wallContacts_.wall()[kw]]->name() << "' by " << worst
            << " of its radius";
    }
    where = os.str();
    return worst;
}

std::string Foam::slurry::particleModels::dem::check() const
{
    if (!lubrication_.failure.empty())
    {
        return lubrication_.failure;
    }

    // The sweep's largest overlap over the smallest radius bounds every
    // ratio: only then search
    if (!(max(maxPairOverlap_/Rmin_, maxWallRatio_) > settings_.maxOverlap))
    {
        return std::string();
    }
    std::string where;
    if (!(deepestContact(where) > settings_.maxOverlap))
    {
        return std::string();
    }
    std::ostringstream os;
    os  << where << ", more than maxOverlap " << settings_.maxOverlap << " of "
        << demDict_.dictionary::name() << " (DEM step "
        << context_.runTime.deltaTValue()/max(lastSubSteps_, label(1))
        << " s; estimated limit " << stepLimit_ << " s: raise subSteps or"
        << " reduce deltaT, or check the stiffness and the set-up)";
    return os.str();
}

std::unique_ptr<Foam::OFstream>
Foam::slurry::particleModels::dem::postProcessingFile
(
    const word& kind,
    const word& file
) const
{
    const Time& runTime = context_.runTime;
    const fileName dir =
        runTime.path()/"postProcessing"/word(set_.name() + kind)
       /runTime.timeName(runTime.startTime().value());
    mkDir(dir);
    return std::unique_ptr<OFstream>(new OFstream(dir/file));
}


void Foam::slurry::particleModels::dem::writeWallLoads(const scalar t)
{
    if (!loadFile_)
    {
        loadFile_ = postProcessingFile("WallLoads", "wallLoads.dat");
        OFstream& os = *loadFile_;
        os  << "# Force [N] and torque [N m] of the particles of set '"
            << set_.name().c_str() << "' on each wall, mean over the"
            << " DEM steps since the previous line" << nl
            << "# torque about the wall's centre; axial: its component"
            << " along the motion axis; n: number of contacts" << nl
            << "# Time";
        for (const auto& W : walls_)
        {
            for
            (
                const char* c :
                {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz", "Taxial", "n"}
            )
            {
                os  << ' ' << W->name() << ':' << c;
            }
        }
        os  << endl;
        os.precision(10);
    }
    OFstream& os = *loadFile_;
    os  << t;
    const double s = loadSamples_ > 0 ? 1.0/loadSamples_ : 0;
    for (label w = 0; w < label(walls_.size()); ++w)
    {
        const wallLoad& l = loadSum_[w];
        const vec3 axis =
            walls_[w]->moving()
          ? vec3(pose_[w].rotation*walls_[w]->motion().axis())
          : walls_[w]->motion().axis();
        const vec3 F = s*l.force;
        const vec3 T = s*l.torque;
        os  << ' ' << F[0] << ' ' << F[1] << ' ' << F[2]
            << ' ' << T[0] << ' ' << T[1] << ' ' << T[2]
            << ' ' << T.dot(axis) << ' ' << s*l.nContacts;
    }
    os  << endl;
}

void Foam::slurry::particleModels::dem::writeContacts(const scalar t)
{
    const std::size_t n = set_.size();

    if (!contactFile_)
    {
        contactFile_ = postProcessingFile("Contacts", "contacts.dat");
        OFstream& os = *contactFile_;
        os  << "# Contacts of the particles of set '" << set_.name().c_str()
            << "' at the time of the line" << nl
            << "# nPair, nWall: particle-particle and particle-wall"
            << " contacts; Zpp = 2 nPair/N, Z = (2 nPair + nWall)/N;"
            << " maxOverlap [m], maxOverlapRatio (overlap/radius);"
            << " Ekin, Erot [J]; builds: neighbour-list builds so far;"
            << " subSteps: DEM steps in the last solver step" << nl
            << "# Time nPair nWall Zpp Z maxOverlap maxOverlapRatio Ekin"
            << " Erot builds subSteps" << endl;
        os.precision(10);
    }

    const vec3* v = set_.velocity();
    const vec3* w = set_.get<vec3>("angularVelocity").begin();
    const double* R = set_.get<double>("radius").begin();
    double Ek = 0, Er = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        Ek += 0.5*mass_[i]*v[i].squaredNorm();
        Er += 0.5*0.4*mass_[i]*R[i]*R[i]*w[i].squaredNorm();
    }
    const double N = max(double(n), 1.0);
    OFstream& os = *contactFile_;
    os  << t << ' ' << nPairContacts_ << ' ' << wallContacts_.size()
        << ' ' << 2*nPairContacts_/N
        << ' ' << (2*nPairContacts_ + wallContacts_.size())/N
        << ' ' << max(maxPairOverlap_, maxWallOverlap_)
        << ' ' << max(maxPairOverlap_/Rmin_, maxWallRatio_)
        << ' ' << Ek << ' ' << Er << ' ' << pairs_.nBuilds()
        << ' ' << lastSubSteps_ << endl;
}

void Foam::slurry::particleModels::dem::writePostProcessing(const scalar t)
{
    if (!walls_.empty())
    {
        writeWallLoads(t);
    }
    loadSum_.assign(walls_.size(), wallLoad());
    loadSamples_ = 0;
    writeContacts(t);
}

void Foam::slurry::particleModels::dem::writeSearchInfo(Ostream& os) const
{
    os  << "    neighbour search    skin " << skin_ << " m"
        << (settings_.skin > 0 ? "" : " (default 0.1 largest diameter)")
        << ", cells " << cellSize_ << " m; " << pairs_.size()
        << " pairs listed, " << pairs_.nCarried()
        << " contact histories carried at the start" << nl;
    if (images_)
    {
        os  << "    rotational periodicity  sector of "
            << sector_->angle()*180/constant::mathematical::pi << " deg ("
            << sector_->sectors() << " round the axis), "
            << images_->nImages() << " images across the seams" << nl;
    }
    os  << "    memory order        ";
    if (reorderSelf_)
    {
        const std::uint64_t k = std::uint64_t(settings_.reorderInterval);
        os  << (settings_.reorderHilbert ? "Hilbert" : "row-major")
            << " order of the search cells every "
            << settings_.reorderInterval << " DEM steps (next at step "
            << std::to_string((nDemSteps_ + k - 1)/k*k).c_str()
            << " of the run, now "
            << std::to_string(nDemSteps_).c_str() << ")" << nl;
    }
    else if (settings_.reorderInterval > 0)
    {
        os  << "by the solver's sortInterval (the set is coupled)" << nl;
    }
    else
    {
        os  << "by the solver's sortInterval (reorderInterval 0)" << nl;
    }
}

void Foam::slurry::particleModels::dem::writeTimeStepInfo(Ostream& os) const
{
    os  << "    time step           Rayleigh " << rayleighStep_ << " s"
        << " (material " << rayleighMaterial_ << ", R " << Rmin_ << " m)"
        << ", Hertz contact " << contactTime_ << " s at "
        << impactVelocity_ << " m/s"
        << (settings_.impactVelocity > 0 ? "" : " (default)")
        << " (" << contactPair_.c_str() << ")" << nl
        << "                        limit min(" << settings_.rayleighFraction
        << " Rayleigh, contact/" << settings_.stepsPerContact << ") = "
        << stepLimit_ << " s" << nl;
    const scalar dt = context_.runTime.deltaTValue();
    if (settings_.subSteps > 0)
    {
        os  << "    subSteps            " << settings_.subSteps << ": DEM step "
            << dt/settings_.subSteps << " s = " << dt/settings_.subSteps/stepLimit_
            << " of the limit" << (dt/settings_.subSteps > stepLimit_ ? " (TOO LARGE)" : "")
            << nl;
    }
    else
    {
        const label n = max(label(1), label(std::ceil(dt/stepLimit_ - 1e-9)));
        os  << "    subSteps            auto: " << n << " DEM steps of "
            << dt/n << " s per solver step of " << dt << " s" << nl;
    }
}

void Foam::slurry::particleModels::dem::writeInfo(Ostream& os) const
{
    os  << "    model               " << typeName
        << " (" << demDict_.dictionary::name() << ")" << nl;
    table_.writeInfo(os);
    os  << "    particles           radius " << Rmin_ << " .. " << Rmax_
        << " m; default material "
        << table_.names()[settings_.defaultMaterial]
        << ", default radius ";
    if (settings_.defaultRadius > 0)
    {
        os  << settings_.defaultRadius << " m" << nl;
    }
    else
    {
        os  << "none" << nl;
    }
    writeSearchInfo(os);
    writeTimeStepInfo(os);
    if (lubrication_.active())
    {
        lubrication_.settings->writeInfo(os);
    }
    os  << "    maxOverlap          " << settings_.maxOverlap << nl
        << "    post-processing     every " << settings_.loadInterval << " steps"
        << nl
        << "    walls               " << walls_.size() << nl;
    for (const auto& W : walls_)
    {
        os  << "      " << W->name() << ": ";
        W->writeInfo(os, table_);
        os  << nl;
    }
}


// ************************************************************************* //
