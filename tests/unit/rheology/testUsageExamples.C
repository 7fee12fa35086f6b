/*---------------------------------------------------------------------------*\
  slurryFoam: every model is built from the example dictionary in its own
  header's Usage section, and from etc/caseDicts/rheologyProperties, so the
  documentation cannot rot
\*---------------------------------------------------------------------------*/

#include "rheologyTestTools.H"
#include "rheologyModel.H"
#include "IFstream.H"
#include "OStringStream.H"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace Foam::slurry;
using slurryTest::buildRheology;
using slurryTest::shearRates;

namespace
{

//- The project's top folder (set by etc/bashrc), or empty
std::string projectDir()
{
    const char* root = std::getenv("SLURRY_PROJECT_DIR");
    return root ? std::string(root) : std::string();
}


//- The first \verbatim block after the Usage tag of a header, or empty
std::string usageExample(const std::string& header)
{
    std::ifstream is(header);
    std::stringstream buf;
    buf << is.rdbuf();
    const std::string text = buf.str();

    const std::size_t usage = text.find("\nUsage\n");
    if (usage == std::string::npos)
    {
        return std::string();
    }
    const std::string open = "\\verbatim";
    const std::size_t begin = text.find(open, usage);
    const std::size_t end = text.find("\\endverbatim", begin);
    if (begin == std::string::npos || end == std::string::npos)
    {
        return std::string();
    }
    return text.substr(begin + open.size(), end - begin - open.size());
}


//- Model keyword and header, relative to src/rheology
const struct { const char* model; const char* header; } headers[] =
{
    {"Newtonian", "Newtonian/NewtonianRheology.H"},
    {"powerLaw", "powerLaw/powerLawRheology.H"},
    {"BinghamPapanastasiou",
        "BinghamPapanastasiou/BinghamPapanastasiouRheology.H"},
    {"HerschelBulkley", "HerschelBulkley/HerschelBulkleyRheology.H"},
    {"Cross", "Cross/CrossRheology.H"},
    {"CarreauYasuda", "CarreauYasuda/CarreauYasudaRheology.H"},
    {"Casson", "Casson/CassonRheology.H"},
    {"concentrationTable", "concentrationTable/concentrationTableRheology.H"}
};


//- A working model: right type, finite positive values within the bound
void checkModel(const rheologyModel& model, const std::string& where)
{
    const double muMax = model.maxViscosity();
    EXPECT_TRUE(std::isfinite(muMax) && muMax > 0) << where;
    for (const double g : shearRates())
    {
        const double mu = model.viscosity(g);
        EXPECT_TRUE(std::isfinite(mu) && mu > 0) << where << " at " << g;
        EXPECT_LE(mu, muMax) << where << " at " << g;
    }
    Foam::OStringStream os;
    model.writeInfo(os);
    EXPECT_NE(os.str().find(model.type()), std::string::npos) << where;
}

} // End anonymous namespace


TEST(rheologyUsage, everyModelHasAHeaderExample)
{
    // The list above covers the run-time table exactly
    const Foam::wordList registered =
        rheologyModel::dictionaryConstructorTablePtr_->sortedToc();
    EXPECT_EQ(registered.size(), Foam::label(std::size(headers)));
    for (const auto& h : headers)
    {
        EXPECT_TRUE(registered.found(h.model)) << h.model;
    }
}


TEST(rheologyUsage, buildFromHeaderExamples)
{
    const std::string root = projectDir();
    ASSERT_FALSE(root.empty())
        << "SLURRY_PROJECT_DIR not set: source etc/bashrc";

    for (const auto& h : headers)
    {
        const std::string file = root + "/src/rheology/" + h.header;
        const std::string example = usageExample(file);
        ASSERT_FALSE(example.empty()) << "no Usage example in " << file;
        ASSERT_NE(example.find("rheologyModel"), std::string::npos) << file;

        auto model = buildRheology(example);
        EXPECT_EQ(model->type(), h.model) << file;
        checkModel(*model, file);
    }
}


TEST(rheologyUsage, buildEveryModelFromTheCaseDict)
{
    const std::string root = projectDir();
    ASSERT_FALSE(root.empty())
        << "SLURRY_PROJECT_DIR not set: source etc/bashrc";

    const Foam::fileName file =
        Foam::fileName(root)/"etc/caseDicts/rheologyProperties";
    Foam::IFstream is(file);
    ASSERT_TRUE(is.good()) << file;
    Foam::dictionary dict(is);

    // As shipped
    auto shipped = rheologyModel::New(dict);
    checkModel(*shipped, file);

    // Every registered model from its Coeffs in the same file
    const Foam::wordList registered =
        rheologyModel::dictionaryConstructorTablePtr_->sortedToc();
    for (const Foam::word& model : registered)
    {
        dict.set("rheologyModel", model);
        auto m = rheologyModel::New(dict);
        EXPECT_EQ(m->type(), model);
        checkModel(*m, file + " with " + model);
    }
}
