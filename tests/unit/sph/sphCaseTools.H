/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Helpers of the SPH model tests: a small case directory written into a
    scratch folder (system/controlDict, constant/sphDemProperties,
    constant/sphProperties, constant/rheologyProperties, 0/particles.h5),
    and the sph model built in the test process on such a case.

\*---------------------------------------------------------------------------*/

#ifndef sphCaseTools_H
#define sphCaseTools_H

#include "slurryTestTools.H"
#include "sphTestTools.H"
#include "sph.H"
#include "hdf5Checkpoint.H"
#include "Time.H"
#include "OFstream.H"

#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace sphTest
{

using Foam::fileName;
using Foam::slurry::domainBox;
using Foam::slurry::particleSet;
using Foam::slurry::solverContext;


inline void writeText(const fileName& file, const std::string& text)
{
    Foam::mkDir(file.path());
    std::ofstream os(file);
    os << text;
}


inline std::string foamHeader(const std::string& object)
{
    return
        "FoamFile { version 2.0; format ascii; class dictionary; object "
      + object + "; }\n";
}


inline std::string str(const vec3& v)
{
    std::ostringstream os;
    os.precision(17);
    os << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
    return os.str();
}


//- Everything of a case but the particles
struct caseSetup
{
    int dim = 2;
    vec3 min = vec3::Zero();
    vec3 max = vec3::Zero();
    std::string periodic = "x y";   // axes, as in sphDemProperties
    vec3 gravity = vec3::Zero();
    double mu = 1e-3;               // Newtonian viscosity [Pa s]
    std::string rheologyProperties; // body, or empty: Newtonian mu
    std::string sphProperties;      // body of constant/sphProperties

    void write(const fileName& dir) const
    {
        writeText
        (
            dir/"system"/"controlDict",
            foamHeader("controlDict")
          + "application sphDemFoam;\nstartFrom startTime;\nstartTime 0;\n"
            "stopAt endTime;\nendTime 1e-3;\ndeltaT 1e-5;\n"
            "adjustTimeStep no;\nwriteControl timeStep;\n"
            "writeInterval 100000;\nwriteFormat ascii;\n"
            "writePrecision 8;\nrunTimeModifiable false;\n"
        );
        writeText
        (
            dir/"constant"/"sphDemProperties",
            foamHeader("sphDemProperties")
          + "dimension " + std::to_string(dim) + ";\n"
          + "domain { min " + str(min) + "; max " + str(max)
          + "; periodic (" + periodic + "); }\n"
          + "gravity " + str(gravity) + ";\n"
          + "particleSets { water { model sph; } }\n"
        );
        std::ostringstream muText;
        muText.precision(17);
        muText << mu;
        writeText
        (
            dir/"constant"/"rheologyProperties",
            foamHeader("rheologyProperties")
          + (
                rheologyProperties.empty()
              ? "rheologyModel Newtonian;\nNewtonianCoeffs { mu "
              + muText.str() + "; }\n"
              : rheologyProperties
            )
        );
        writeText
        (
            dir/"constant"/"sphProperties",
            foamHeader("sphProperties") + sphProperties
        );
    }

    domainBox box() const
    {
        std::array<bool, 3> p{false, false, false};
        for (int a = 0; a < 3; ++a)
        {
            p[a] = periodic.find("xyz"[a]) != std::string::npos;
        }
        return domainBox(min, max, p, dim);
    }
};


//- Cell-centred lattice points of spacing dx filling [lo, hi] (a zero
//  extent, z in 2D, gets the single layer lo)
inline std::vector<vec3> fillBox
(
    const vec3& lo,
    const vec3& hi,
    const double dx
)
{
    int n[3];
    for (int a = 0; a < 3; ++a)
    {
        const double L = hi[a] - lo[a];
        n[a] = (L == 0) ? 1 : int(std::floor(L/dx + 1e-9));
    }
    std::vector<vec3> x;
    for (int k = 0; k < n[2]; ++k)
    {
        for (int j = 0; j < n[1]; ++j)
        {
            for (int i = 0; i < n[0]; ++i)
            {
                const int ijk[3] = {i, j, k};
                vec3 p;
                for (int a = 0; a < 3; ++a)
                {
                    p[a] = (hi[a] == lo[a]) ? lo[a] : lo[a] + (ijk[a] + 0.5)*dx;
                }
                x.push_back(p);
            }
        }
    }
    return x;
}


//- The start state 0/particles.h5 of one set 'water'
inline void writeParticles
(
    const fileName& dir,
    const std::vector<vec3>& x,
    const std::vector<vec3>& v = std::vector<vec3>()
)
{
    particleSet set("water", x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        set.position()[i] = x[i];
        set.velocity()[i] = v.empty() ? vec3::Zero() : v[i];
        set.id()[i] = std::int64_t(i);
    }
    Foam::mkDir(dir/"0");
    Foam::slurry::hdf5Checkpoint::runState state;
    Foam::slurry::hdf5Checkpoint::write(dir/"0"/"particles.h5", {&set}, state);
}


//- The sph model on a case written to a scratch folder, built in-process
//  (as sphDemSolver does) on the given particles
class modelCase
{
    caseSetup setup_;
    fileName dir_;
    std::unique_ptr<Foam::Time> runTime_;
    domainBox box_;
    std::unique_ptr<solverContext> context_;
    particleSet set_;
    Foam::dictionary setDict_;
    std::unique_ptr<Foam::slurry::particleModels::sph> model_;

public:

    modelCase
    (
        const std::string& name,
        const caseSetup& setup,
        const std::vector<vec3>& x,
        const std::vector<vec3>& v
    )
    :
        setup_(setup),
        dir_(slurryTest::scratchDir(name)),
        box_(setup.box()),
        set_("water", x.size()),
        setDict_(slurryTest::dictionaryFromString("model sph;"))
    {
        setup_.write(dir_);
        runTime_.reset
        (
            new Foam::Time
            (
                Foam::Time::controlDictName, dir_.path(), dir_.name(),
                "system", "constant", false, false
            )
        );
        context_.reset(new solverContext{*runTime_, box_, setup.gravity});
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            set_.position()[i] = x[i];
            set_.velocity()[i] = v[i];
            set_.id()[i] = std::int64_t(i);
        }
        try
        {
            model_.reset
            (
                new Foam::slurry::particleModels::sph
                (
                    set_, setDict_, *context_
                )
            );
        }
        catch (const Foam::error& e)
        {
            // gtest shows only what(): pass the OpenFOAM message on
            throw std::runtime_error
            (
                "the sph model stopped: " + std::string(e.message())
            );
        }
    }

    //- start() of the model, with the OpenFOAM message of a failure
    void start()
    {
        try
        {
            model_->start();
        }
        catch (const Foam::error& e)
        {
            throw std::runtime_error
            (
                "sph::start() stopped: " + std::string(e.message())
            );
        }
    }

    //- Give every particle its volume (field 'volume', as fillParticles
    //  writes it), from which start() sets the masses
    void setVolumes(const std::vector<double>& V)
    {
        auto& f = set_.add<double>
        (
            "volume", Foam::slurry::outputAndRestart, 0.0
        );
        std::copy(V.begin(), V.end(), f.begin());
    }

    Foam::slurry::particleModels::sph& model() { return *model_; }
    particleSet& set() { return set_; }
    const domainBox& box() const { return box_; }

    const vec3* acceleration()
    {
        return set_.get<vec3>("acceleration").begin();
    }
    const double* densityRate()
    {
        return set_.get<double>("densityRate").begin();
    }
};

} // End namespace sphTest

#endif

// ************************************************************************* //
