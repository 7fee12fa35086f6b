/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscometerControl.H"
#include "viscometerSpec.H"
#include "couetteRelations.H"
#include "inputChecks.H"
#include "Time.H"
#include "IOdictionary.H"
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
    windowSet_ = false;
    detector_.reset(minWindow_);
    if (!finished())
    {
        // (a warm start goes to the next speed at once, the solver scaling
        // the motion of every set to it)
        drive_->rampTo
        (
            t, radPerSecond(rpm_[stage_]),
            warmStart_ && stage_ > 0 ? 0 : rampTime_
        );
        Info<< "viscometer: t = " << t << ", speed " << stage_ + 1 << '/'
            << rpm_.size() << ": ramp to " << rpm_[stage_] << " rpm ("
            << radPerSecond(rpm_[stage_]) << " rad/s)" << endl;
        setFlowScale(t);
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
        << "  tEnd[s]  steady  windowStart[s]" << nl
        << "# tStart: the end of the ramp to the speed; torque and torqueStd:"
        << " the mean and deviation over [windowStart, tEnd]" << nl;
    for (const record& r : records_)
    {
        os  << r.rpm << ' ' << r.omega << ' ' << r.torque << ' '
            << r.torqueStd << ' ' << r.tStart << ' ' << r.tEnd << ' '
            << (r.steady ? 1 : 0) << ' ' << r.windowStart << nl;
    }
}


Foam::scalar Foam::slurry::viscometerControl::apparentViscosity
(
    const scalar torque,
    scalar& n
) const
{
    // The flow index from the last two speeds; before them 0.3, the low
    // end of the slurries' range (a longer wait, never a short one)
    n = 0.3;
    const std::size_t k = records_.size();
    if (k >= 2 && records_[k - 1].torque > 0 && records_[k - 2].torque > 0)
    {
        n = std::log(records_[k - 1].torque/records_[k - 2].torque)
           /std::log(records_[k - 1].omega/records_[k - 2].omega);
        n = min(max(n, scalar(0.1)), scalar(1));
    }
    // Apparent viscosity at the bob with the power-law (Krieger) rate
    const viscometer::couetteGeometry g{innerRadius_, outerRadius_, length_};
    return viscometer::bobShearStress(g, torque)
       /viscometer::powerLawBobShearRate(g, n, radPerSecond(rpm_[stage_]));
}


Foam::scalar Foam::slurry::viscometerControl::meanLiquidDensity
(
    const std::vector<const particleSet*>& sets
)
{
    double rhoSum = 0, n = 0;
    for (const particleSet* set : sets)
    {
        if (set->found("density") && set->found("pressure"))
        {
            const double* rho = set->get<double>("density").begin();
            for (std::size_t i = 0; i < set->size(); ++i)
            {
                rhoSum += rho[i];
            }
            n += set->size();
        }
    }
    return n > 0 ? rhoSum/n : 0;
}


Foam::scalar Foam::slurry::viscometerControl::relaxationTime
(
    const scalar torque,
    const scalar rho
) const
{
    scalar n;
    const scalar mu = apparentViscosity(torque, n);
    if (!(mu > 0) || !(rho > 0))
    {
        return 0;
    }
    const scalar pi = constant::mathematical::pi;
    return rho*sqr(relaxationLength_)/(sqr(pi)*n*mu);
}


void Foam::slurry::viscometerControl::checkLaminar
(
    const scalar torque,
    const scalar rho
) const
{
    scalar n;
    const scalar mu = apparentViscosity(torque, n);
    if (!(mu > 0) || !(rho > 0))
    {
        return;
    }
    const viscometer::couetteGeometry g{innerRadius_, outerRadius_, length_};
    const scalar omega = radPerSecond(rpm_[stage_]);
    const scalar Re = viscometer::gapReynoldsNumber(g, rho, mu, omega);
    const scalar ReTaylor = viscometer::taylorReynoldsNumber(g);
    Info<< "viscometer: gap Reynolds number " << Re << " (apparent viscosity "
        << mu << " Pa s), Taylor's limit " << ReTaylor << endl;
    if (Re > ReTaylor)
    {
        WarningInFunction
            << "viscometer: at " << rpm_[stage_] << " rpm the gap Reynolds"
            << " number " << Re << " is above Taylor's limit " << ReTaylor
            << " (narrow gap, Newtonian): a real viscometer's flow forms"
            << " Taylor vortices here, and its torque is above the laminar"
            << " one; "
            << (scene_ == "annulus2D"
                ? "annulus2D has no axial motion and stays laminar"
                : "this 3D scene can form them too, and then flowCurve's"
                  " laminar shear rate and viscosity do not apply")
            << endl;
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
    innerRadius_(0),
    outerRadius_(0),
    length_(0),
    relaxationLength_(0),
    solids_(nullptr),
    layerDepth_(1),
    rampTime_
    (
        input::readNonNegative(dict_, "rampTime", "ramp time [s]")
    ),
    bobWall_(dict_.getOrDefault<word>("bobWall", "bob")),
    maxTime_(GREAT),
    minWindow_(0.002),
    windowFactor_(0.5),
    windowSet_(false),
    torqueScale_(1),
    drive_(wallDrive::named(dict_.db(), bobWall_)),
    detector_
    (
        input::readPositiveOrDefault
        (
            input::subDict(dict_, "steadyState"), "window", 0.002,
            "shortest averaging window [s]"
        ),
        input::readPositiveOrDefault
        (
            input::subDict(dict_, "steadyState"), "tolerance", 0.005,
            "relative tolerance of the remaining drift"
        )
    ),
    stage_(0),
    stageStart_(0),
    mach_(0),
    warmStart_(false)
{
    // The description with its defaults (the reader viscometerSetup and
    // flowCurve use as well)
    const viscometer::viscometerSpec spec =
        viscometer::readViscometerSpec(runTime.path());
    scene_ = spec.scene;
    innerRadius_ = spec.innerRadius;
    outerRadius_ = spec.outerRadius;
    length_ = spec.length;
    relaxationLength_ = outerRadius_ - innerRadius_;
    rpm_ = spec.speeds;

    input::checkEntries(dict_, viscometer::validEntries());
    readSoundSpeed();
    const dictionary& steady = input::subDict(dict_, "steadyState");
    input::checkEntries
    (
        steady, {"window", "windowFactor", "tolerance", "maxTime"}
    );
    maxTime_ = input::readPositiveOrDefault
    (
        steady, "maxTime", 1.0, "longest wait per speed [s]"
    );
    minWindow_ = detector_.window();
    windowFactor_ = input::readPositiveOrDefault
    (
        steady, "windowFactor", 0.5,
        "averaging window over the viscous relaxation time [-]"
    );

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
    else if (scene_ == "sector3D")
    {
        // (the models give the whole ring's torque of a sector)
        if (domain.dimension() != 3 || !domain.periodic(2))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'scene sector3D' in dictionary " << dict_.name()
                << " needs a 3D case periodic along z" << nl
                << exit(FatalIOError);
        }
        torqueScale_ = length_/domain.length()[2];
    }
    else
    {
        // cupAndBob3D: the whole bob, its end included; the liquid under
        // the bob end relaxes over the bottom gap
        if (domain.dimension() != 3 || domain.periodic(2))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'scene cupAndBob3D' in dictionary " << dict_.name()
                << " needs a 3D case not periodic along z" << nl
                << exit(FatalIOError);
        }
        torqueScale_ = 1;
        relaxationLength_ =
            max(outerRadius_ - innerRadius_, spec.bottomGap);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::slurry::viscometerControl::present(const Time& runTime)
{
    return isFile(runTime.path()/runTime.constant()/"viscometerProperties");
}


void Foam::slurry::viscometerControl::setSolids
(
    const particleSet* solids,
    const scalar layerDepth
)
{
    solids_ = solids;
    layerDepth_ = layerDepth;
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
        setFlowScale(t);
    }
}


void Foam::slurry::viscometerControl::update
(
    const scalar t,
    const scalar dt,
    const PtrList<particleModel>& models,
    const std::vector<const particleSet*>& sets
)
{
    // Torque about z that turns the bob: minus that of the particles
    const vec3 axis = vec3::UnitZ();
    std::vector<scalar> parts(models.size(), 0);
    scalar total = 0;
    // The parts of a set's torque that the solids' suspension stress
    // gives (the liquid's mixture viscosity, the solids' lubrication: a
    // share of the set's column, not added to the total again)
    std::vector<scalar> shares;
    std::vector<std::string> shareNames;
    forAll(models, m)
    {
        // (annulus2D: the coupled solids stand for a layer layerDepth_
        // thick)
        const scalar scale =
            torqueScale_/(sets[m] == solids_ ? layerDepth_ : 1);
        vec3 F = vec3::Zero(), T = vec3::Zero();
        if (models[m].loadOnWall(bobWall_, F, T))
        {
            parts[m] = -scale*T.dot(axis);
            total += parts[m];
        }
        word part;
        if (models[m].loadPartOnWall(bobWall_, part, F, T))
        {
            shares.push_back(-scale*T.dot(axis));
            shareNames.push_back(sets[m]->name() + "." + part);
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
        for (const particleSet* set : sets)
        {
            os  << ' ' << set->name().c_str();
        }
        for (const std::string& name : shareNames)
        {
            os  << ' ' << name.c_str();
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
    setFlowScale(t);
    OFstream& os = *torqueFile_;
    os  << t << ' ' << stage_ + 1 << ' ' << rpm_[stage_] << ' '
        << drive_->omega(t) << ' ' << total;
    for (const scalar p : parts)
    {
        os  << ' ' << p;
    }
    for (const scalar p : shares)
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
    const label windowsBefore = detector_.nWindows();
    const bool steady = detector_.add(total, dt);
    const bool windowEnded = detector_.nWindows() > windowsBefore;
    if (!windowSet_ && detector_.nWindows() == 1)
    {
        // The window from the gap's relaxation time at this torque
        const scalar tau =
            relaxationTime(detector_.value(), meanLiquidDensity(sets));
        windowSet_ = true;
        const scalar window = max(minWindow_, windowFactor_*tau);
        if (window > 1.01*detector_.window())
        {
            detector_.reset(window);
        }
        Info<< "viscometer: relaxation time " << tau << " s, window "
            << detector_.window() << " s" << endl;
        return;
    }
    // Past maxTime: recorded at the end of the window under way, so the
    // value is the latest window's mean (not one window older)
    const bool timedOut = (t - rampEnd >= maxTime_) && windowEnded;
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
        r.windowStart = t - detector_.lastLength();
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
            OSstream& warn = WarningInFunction;
            warn<< "viscometer: " << r.rpm << " rpm not steady after maxTime "
                << maxTime_ << " s (";
            if (detector_.drift() < 1)
            {
                warn<< "remaining drift " << 100*detector_.drift() << " %";
            }
            else
            {
                warn<< "the window means do not yet approach a level";
            }
            warn<< ", tolerance " << 100*detector_.tolerance()
                << " %): recorded with steady = 0" << endl;
        }
        checkLaminar(r.torque, meanLiquidDensity(sets));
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
    s["viscometer.windowSet"] = windowSet_;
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
        s[p + ".windowStart"] = r.windowStart;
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
    windowSet_ = s.at("viscometer.windowSet") != 0;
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
        // Absent from the checkpoints of earlier versions: from the ramp end
        const auto w = s.find(p + ".windowStart");
        r.windowStart = (w != s.end()) ? w->second : r.tStart;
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
        << "    ramp " << rampTime_ << " s; steady when the drift of"
        << " window means (" << windowFactor_ << " of the viscous"
        << " relaxation time, at least " << minWindow_ << " s) is below "
        << 100*detector_.tolerance() << " %, at most " << maxTime_
        << " s per speed; torque scale to the whole bob " << torqueScale_
        << nl;
}


// ************************************************************************* //
