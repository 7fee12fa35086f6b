/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the input guards that run before any work:
  sizes against the machine's memory (sizeGuard) and keywords given twice
  (duplicateEntries)
\*---------------------------------------------------------------------------*/

#include "slurryTestTools.H"
#include "sizeGuard.H"
#include "duplicateEntries.H"
#include "OFstream.H"

#include <fstream>

using namespace Foam;
using namespace Foam::slurry;

namespace
{

fileName writeFile(const fileName& dir, const word& name, const std::string& text)
{
    mkDir(dir);
    std::ofstream(dir/name) << text;
    return dir/name;
}

} // End anonymous namespace


TEST(sizeGuard, refusesACountNoIndexCanHoldNamingTheEntry)
{
    const dictionary d = slurryTest::dictionaryFromString("spacing 1e-9;");
    const std::string msg = slurryTest::errorMessage
    (
        [&]{ input::checkSize(d, "spacing", 1e21, 200, "particles"); }
    );
    EXPECT_NE(msg.find("'spacing'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("1e+21 particles"), std::string::npos) << msg;
}


TEST(sizeGuard, refusesMoreThanTheAvailableMemoryAndAcceptsLess)
{
    const double have = input::availableMemory();
    ASSERT_GT(have, 0) << "no /proc/meminfo and no sysconf page count";
    const dictionary d = slurryTest::dictionaryFromString("resolution 4000;");

    // Twice the memory, in a count an index can hold
    const double bytesEach = 4*have/1e9;
    const std::string msg = slurryTest::errorMessage
    (
        [&]{ input::checkSize(d, "resolution", 5e8, bytesEach, "particles"); }
    );
    EXPECT_NE(msg.find("'resolution'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("available"), std::string::npos) << msg;

    // A hundredth of it passes
    EXPECT_NO_THROW
    (
        input::checkSize(d, "resolution", 1e6, have/1e8, "particles")
    );
}


TEST(duplicateEntries, aRepeatedSubDictionaryIsRefusedWithItsLine)
{
    const fileName dir = slurryTest::scratchDir("duplicates");
    const fileName f = writeFile
    (
        dir, "demProperties",
        "walls\n{\n    bob { type plane; }\n    cup { type plane; }\n"
        "    bob { type cylinder; }\n}\n"
    );
    const std::string msg = slurryTest::errorMessage
    (
        [&]{ input::refuseDuplicateEntries(f); }
    );
    EXPECT_NE(msg.find("duplicate entry: bob"), std::string::npos) << msg;
    EXPECT_NE(msg.find("demProperties"), std::string::npos) << msg;
    EXPECT_NE(msg.find("line 5"), std::string::npos) << msg;
}


TEST(duplicateEntries, overwriteMissingIncludesAndSyntaxAreLeftToTheReader)
{
    const fileName dir = slurryTest::scratchDir("duplicatesAllowed");
    writeFile(dir, "defaults", "density 1000;\nviscosity 1e-3;\n");
    const fileName ok = writeFile
    (
        dir, "sphProperties",
        "#include \"defaults\"\n#overwrite density 2800;\n"
        "walls { a { x 1; } b { x 2; } }\n"
    );
    EXPECT_NO_THROW(input::refuseDuplicateEntries(ok));

    // An include a later tool writes, and a syntax error: the reader
    // of the file reports these, with their context
    const fileName later = writeFile
    (
        dir, "sphDemProperties", "#include \"viscometerGeometry\"\na 1;\n"
    );
    EXPECT_NO_THROW(input::refuseDuplicateEntries(later));
    const fileName broken = writeFile(dir, "fillDict", "a { b 1;\n");
    EXPECT_NO_THROW(input::refuseDuplicateEntries(broken));

    // and the global input mode is OpenFOAM's default afterwards
    EXPECT_EQ(int(entry::globalInputMode), int(entry::inputMode::MERGE));
}

// ************************************************************************* //
