/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscometerControl.H"
#include "inputChecks.H"
#include "Time.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::slurry::viscometerControl::radPerSecond(const scalar rpm)
{
    return rpm*constant::mathematical::twoPi/60;
}


void Foam::slurry::viscometerControl::beginStage(const scalar t)
{
    stageStart_ = t;
    detector_.reset();
    if (!finished())
    {
        drive_->rampTo(t, radPerSecond(rpm_[stage_]), rampTime_);
        Info<< "viscometer: t = " << t << ", speed " << stage_ + 1 << '/'
            << rpm_.size() << ": ramp to " << rpm_[stage_] << " rpm ("
            << radPerSecond(rpm_[stage_]) << " rad/s)" << endl;
    }
}


Foam::fileName Foam::slurry::viscometerControl::outputDir() const
{
    return
        runTime_.path()/"postProcessing"/"viscometer"
       /runTime_.timeName(runTime_.startTime().value());
}


void Foam::slurry::viscometerControl::writeRecords() const
{
    mkDir(outputDir());
    OFstream os(outputDir()/"steadyTorque.dat");
    os.precision(10);
    os  << "# Steady bob torque per speed (viscometerControl)" << nl
        << "# scene " << scene_ << ", innerRadius " << innerRadius_
        << " m, outerRadius " << outerRadius_ << " m, length " << length_
        << " m; torque of the whole bob, the torque that turns it" << nl
        << "# rpm  omega[rad/s]  torque[N m]  torqueStd[N m]  tStart[s]"
        << "  tEnd[s]  steady" << nl;
    for (const record& r : records_)
    {
        os  << r.rpm << ' ' << r.omega << ' ' << r.torque << ' '
            << r.torqueStd << ' ' << r.tStart << ' ' << r.tEnd << ' '
            << (r.steady ? 1 : 0) << nl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::viscometerControl::viscometerControl
(
    const Time& runTime,
    const domainBox& domain
)
:
    runTime_(runTime),
    dict_
    (
        IOobject
        (
            "viscometerProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    scene_
    (
        input::readChoice
        (
            dict_, "scene", {"annulus2D", "slab3D", "sector3D", "cupAndBob3D"}
        )
    ),
    innerRadius_(input::readPositive(dict_, "innerRadius", "bob radius [m]")),
    outerRadius_(input::readPositive(dict_, "outerRadius", "cup radius [m]")),
    length_(input::readPositive(dict_, "length", "immersed bob length [m]")),
    rampTime_
    (
        input::readNonNegative(dict_, "rampTime", "ramp time [s]")
    ),
    bobWall_(dict_.getOrDefault<word>("bobWall", "bob")),
    maxTime_(GREAT),
    torqueScale_(1),
    drive_(wallDrive::named(bobWall_)),
    detector_
    (
        input::readPositiveOrDefault
        (
            input::subDict(dict_, "steadyState"), "window", 0.005,
            "averaging window [s]"
        ),
        input::readPositiveOrDefault
        (
            input::subDict(dict_, "steadyState"), "tolerance", 0.005,
            "relative tolerance of the remaining drift"
        )
    ),
    stage_(0),
    stageStart_(0)
{
    input::checkEntries
    (
        dict_,
        {
            "scene", "innerRadius", "outerRadius", "length", "bottomGap",
            "speeds", "rampTime", "resolution", "bobWall", "steadyState",
            "solidsMassFraction", "slabThickness", "flowCurve"
        }
    );
    const dictionary& steady = input::subDict(dict_, "steadyState");
    input::checkEntries(steady, {"window", "tolerance", "maxTime"});
    maxTime_ = input::readPositiveOrDefault
    (
        steady, "maxTime", 1.0, "longest wait per speed [s]"
    );

    if (!(outerRadius_ > innerRadius_))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'outerRadius' " << outerRadius_ << " in dictionary "
            << dict_.name() << " must exceed 'innerRadius' " << innerRadius_
            << nl << exit(FatalIOError);
    }

    const scalarList speeds(dict_.get<scalarList>("speeds"));
    if (speeds.empty())
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'speeds' in dictionary " << dict_.name()
            << " is empty: give the bob speeds in rpm" << nl
            << exit(FatalIOError);
    }
    for (const scalar s : speeds)
    {
        if (!(s > 0))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'speeds' in dictionary " << dict_.name()
                << " has the speed " << s << ": speeds must be > 0 rpm"
                << nl << exit(FatalIOError);
        }
        rpm_.push_back(s);
    }

    if (scene_ == "annulus2D")
    {
        if (domain.dimension() != 2)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'scene annulus2D' in dictionary " << dict_.name()
                << " needs a 2D case (dimension 2 in sphDemProperties)"
                << nl << exit(FatalIOError);
        }
        torqueScale_ = length_;
    }
    else if (scene_ == "slab3D")
    {
        if (domain.dimension() != 3 || !domain.periodic(2))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'scene slab3D' in dictionary " << dict_.name()
                << " needs a 3D case periodic along z" << nl
                << exit(FatalIOError);
        }
        torqueScale_ = length_/domain.length()[2];
    }
    else if (scene_ == "cupAndBob3D")
    {
        torqueScale_ = 1;
    }
    else
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'scene " << scene_ << "' in dictionary " << dict_.name()
            << ": the sector scene needs rotational periodicity, which the"
            << " solver does not have yet; use annulus2D or slab3D" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::slurry::viscometerControl::present(const Time& runTime)
{
    return isFile(runTime.path()/runTime.constant()/"viscometerProperties");
}


void Foam::slurry::viscometerControl::start
(
    const scalar t,
    const bool freshStart
)
{
    if (freshStart)
    {
        stage_ = 0;
        records_.clear();
        beginStage(t);
    }
    else if (!finished())
    {
        Info<< "viscometer: continuing speed " << stage_ + 1 << '/'
            << rpm_.size() << " (" << rpm_[stage_] << " rpm), "
            << records_.size() << " recorded" << endl;
    }
}


void Foam::slurry::viscometerControl::update
(
    const scalar t,
    const scalar dt,
    const PtrList<particleModel>& models,
    const std::vector<word>& setNames
)
{
    // Torque about z that turns the bob: minus that of the particles
    const vec3 axis = vec3::UnitZ();
    std::vector<scalar> parts(models.size(), 0);
    scalar total = 0;
    forAll(models, m)
    {
        vec3 F = vec3::Zero(), T = vec3::Zero();
        if (models[m].loadOnWall(bobWall_, F, T))
        {
            parts[m] = -torqueScale_*T.dot(axis);
            total += parts[m];
        }
    }

    if (!torqueFile_)
    {
        mkDir(outputDir());
        torqueFile_.reset(new OFstream(outputDir()/"torque.dat"));
        OFstream& os = *torqueFile_;
        os  << "# Bob torque [N m] of the whole bob (scene " << scene_
            << ", length " << length_ << " m), the torque that turns it"
            << nl << "# Time speed rpm omega[rad/s] torque";
        for (const word& n : setNames)
        {
            os  << ' ' << n;
        }
        os  << endl;
        os.precision(10);
        // The speeds recorded before a restart, in this run's directory
        writeRecords();
    }
    if (finished())
    {
        return;
    }
    OFstream& os = *torqueFile_;
    os  << t << ' ' << stage_ + 1 << ' ' << rpm_[stage_] << ' '
        << drive_->omega(t) << ' ' << total;
    for (const scalar p : parts)
    {
        os  << ' ' << p;
    }
    os  << nl;

    // Only steps wholly after the ramp are measured
    const scalar rampEnd = stageStart_ + rampTime_;
    if (t - dt < rampEnd - 1e-12*max(scalar(1), t))
    {
        return;
    }
    const bool steady = detector_.add(total, dt);
    const bool timedOut = (t - rampEnd >= maxTime_) && detector_.nWindows() > 0;
    if (steady || timedOut)
    {
        record r;
        r.rpm = rpm_[stage_];
        r.omega = radPerSecond(r.rpm);
        r.torque = detector_.value();
        r.torqueStd = detector_.spread();
        r.tStart = rampEnd;
        r.tEnd = t;
        r.steady = steady;
        records_.push_back(r);
        writeRecords();
        os.flush();
        if (steady)
        {
            Info<< "viscometer: t = " << t << ", " << r.rpm
                << " rpm steady after " << t - rampEnd << " s: torque "
                << r.torque << " N m (spread " << r.torqueStd
                << ", remaining drift " << 100*detector_.drift() << " %)"
                << endl;
        }
        else
        {
            WarningInFunction
                << "viscometer: " << r.rpm << " rpm not steady after maxTime "
                << maxTime_ << " s (remaining drift "
                << 100*detector_.drift() << " %, tolerance "
                << 100*detector_.tolerance() << " %): recorded with"
                << " steady = 0" << endl;
        }
        ++stage_;
        beginStage(t);
        if (finished())
        {
            Info<< "viscometer: all " << rpm_.size() << " speeds recorded in "
                << outputDir()/"steadyTorque.dat" << "; run flowCurve" << endl;
        }
    }
}


void Foam::slurry::viscometerControl::saveState
(
    std::map<std::string, double>& s
) const
{
    s["viscometer.stage"] = stage_;
    s["viscometer.stageStart"] = stageStart_;
    s["viscometer.nRecords"] = double(records_.size());
    for (std::size_t k = 0; k < records_.size(); ++k)
    {
        const record& r = records_[k];
        const std::string p = "viscometer.record" + std::to_string(k);
        s[p + ".rpm"] = r.rpm;
        s[p + ".omega"] = r.omega;
        s[p + ".torque"] = r.torque;
        s[p + ".torqueStd"] = r.torqueStd;
        s[p + ".tStart"] = r.tStart;
        s[p + ".tEnd"] = r.tEnd;
        s[p + ".steady"] = r.steady;
    }
    detector_.saveState("viscometer.detector", s);
    drive_->saveState("viscometer.drive", s);
}


void Foam::slurry::viscometerControl::restoreState
(
    const std::map<std::string, double>& s
)
{
    const auto it = s.find("viscometer.stage");
    if (it == s.end())
    {
        return;
    }
    stage_ = label(it->second);
    stageStart_ = s.at("viscometer.stageStart");
    records_.clear();
    const std::size_t n = std::size_t(s.at("viscometer.nRecords"));
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::string p = "viscometer.record" + std::to_string(k);
        record r;
        r.rpm = s.at(p + ".rpm");
        r.omega = s.at(p + ".omega");
        r.torque = s.at(p + ".torque");
        r.torqueStd = s.at(p + ".torqueStd");
        r.tStart = s.at(p + ".tStart");
        r.tEnd = s.at(p + ".tEnd");
        r.steady = s.at(p + ".steady") != 0;
        records_.push_back(r);
    }
    detector_.restoreState("viscometer.detector", s);
    drive_->restoreState("viscometer.drive", s);
}


void Foam::slurry::viscometerControl::writeInfo(Ostream& os) const
{
    os  << "Viscometer (" << dict_.name() << "): scene " << scene_
        << ", bob " << innerRadius_ << " m, cup " << outerRadius_
        << " m, length " << length_ << " m, bob wall '" << bobWall_ << "'"
        << nl << "    speeds [rpm]:";
    for (const scalar r : rpm_)
    {
        os  << ' ' << r;
    }
    os  << nl
        << "    ramp " << rampTime_ << " s; steady when the drift of "
        << detector_.window() << " s window means is below "
        << 100*detector_.tolerance() << " %, at most " << maxTime_
        << " s per speed; torque scale to the whole bob " << torqueScale_
        << nl;
}


// ************************************************************************* //
