/*---------------------------------------------------------------------------*\
  slurryFoam: every drag model is built from the example dictionary in its
  own header's Usage section, and so is the coupling kernel, so the
  documentation cannot rot; the embedded reference data are the files in
  tests/unit/coupling/data/
\*---------------------------------------------------------------------------*/

#include "couplingTestTools.H"
#include "couplingReferenceData.H"
#include "dragModel.H"
#include "couplingKernel.H"
#include "OStringStream.H"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

using namespace Foam::slurry;
using slurryTest::buildDrag;

namespace
{

std::string projectDir()
{
    const char* root = std::getenv("SLURRY_PROJECT_DIR");
    return root ? std::string(root) : std::string();
}


std::string readFile(const std::string& file)
{
    std::ifstream is(file);
    std::stringstream buf;
    buf << is.rdbuf();
    return buf.str();
}


//- The first \verbatim block after the Usage tag of a header, or empty
std::string usageExample(const std::string& header)
{
    const std::string text = readFile(header);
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


//- Model keyword and header, relative to src/coupling
const struct { const char* model; const char* header; } headers[] =
{
    {"DiFelice", "dragModels/DiFelice/DiFeliceDrag.H"},
    {"ErgunWenYu", "dragModels/ErgunWenYu/ErgunWenYuDrag.H"},
    {"Beetstra", "dragModels/Beetstra/BeetstraDrag.H"},
    {"Stokes", "dragModels/Stokes/StokesDrag.H"}
};

} // End anonymous namespace


TEST(couplingUsage, everyDragModelHasAHeaderExample)
{
    const Foam::wordList registered =
        dragModel::dictionaryConstructorTablePtr_->sortedToc();
    EXPECT_EQ(registered.size(), Foam::label(std::size(headers)));
    for (const auto& h : headers)
    {
        EXPECT_TRUE(registered.found(h.model)) << h.model;
    }
}


TEST(couplingUsage, buildFromHeaderExamples)
{
    const std::string root = projectDir();
    ASSERT_FALSE(root.empty())
        << "SLURRY_PROJECT_DIR not set: source etc/bashrc";

    for (const auto& h : headers)
    {
        const std::string file = root + "/src/coupling/" + h.header;
        const std::string example = usageExample(file);
        ASSERT_FALSE(example.empty()) << "no Usage example in " << file;

        auto drag = buildDrag(example);
        EXPECT_EQ(drag->type(), h.model) << file;
        const double b = drag->beta(1e-3, 0.6, 1000, 1e-3, 0.01);
        EXPECT_TRUE(std::isfinite(b) && b > 0) << file;

        Foam::OStringStream os;
        drag->writeInfo(os);
        EXPECT_TRUE(slurryTest::has(os.str(), h.model)) << os.str();
    }

    // The base class example
    auto drag = buildDrag
    (
        usageExample(root + "/src/coupling/dragModels/dragModel/dragModel.H")
    );
    EXPECT_EQ(drag->type(), "DiFelice");
}


TEST(couplingUsage, couplingKernelFromHeaderExample)
{
    const std::string root = projectDir();
    ASSERT_FALSE(root.empty())
        << "SLURRY_PROJECT_DIR not set: source etc/bashrc";

    const std::string file =
        root + "/src/coupling/fluidFraction/couplingKernel.H";

    // The Usage example is the 'fluidFraction' sub-dictionary
    const Foam::dictionary dict =
        slurryTest::dictionaryFromString(usageExample(file));
    const couplingKernel k(dict.subDict("fluidFraction"), 3, 4e-4);
    EXPECT_EQ(k.kernelName(), "wendlandC2");
    EXPECT_REL(k.h(), 8e-4, 1e-15);
    EXPECT_EQ(k.epsMin(), 0.3);

    Foam::OStringStream os;
    k.writeInfo(os);
    EXPECT_TRUE(slurryTest::has(os.str(), "wendlandC2")) << os.str();

    // Defaults are marked
    const couplingKernel kd
    (
        slurryTest::dictionaryFromString("h 1e-3;"), 2
    );
    Foam::OStringStream osd;
    kd.writeInfo(osd);
    EXPECT_TRUE(slurryTest::has(osd.str(), "(default)")) << osd.str();
    EXPECT_EQ(kd.dimension(), 2);
}


TEST(couplingUsage, embeddedReferenceDataMatchTheFiles)
{
    const std::string root = projectDir();
    ASSERT_FALSE(root.empty())
        << "SLURRY_PROJECT_DIR not set: source etc/bashrc";
    const std::string dir = root + "/tests/unit/coupling/data/";

    EXPECT_EQ
    (
        readFile(dir + "difelice_chi_richardson_zaki.csv"),
        std::string(slurryTest::chiRichardsonZakiCsv())
    );
    EXPECT_EQ
    (
        readFile(dir + "terminal_velocity_examples.csv"),
        std::string(slurryTest::terminalVelocityCsv())
    );
}


// ************************************************************************* //
