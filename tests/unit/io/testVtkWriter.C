/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the VTK particle writer (structure of the file;
  tests/Alltest reads the files back with ParaView itself)
\*---------------------------------------------------------------------------*/

#include "slurryTestTools.H"
#include "vtkParticleWriter.H"

#include <cstring>
#include <fstream>

using namespace Foam;
using namespace Foam::slurry;

namespace
{

std::string readAll(const fileName& f)
{
    std::ifstream in(f, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

} // End anonymous namespace


TEST(vtkParticleWriter, appendedLayoutAndValues)
{
    const fileName dir = slurryTest::scratchDir("vtkWriter");
    particleSet s("fluid", 3);
    s.add<double>("density", outputAndRestart, 998.5);
    s.add<double>("hidden", restart, 1);
    for (std::size_t i = 0; i < 3; ++i)
    {
        s.position()[i] = vec3(i, 0.5*i, 0.25);
        s.id()[i] = 40 + i;
    }

    vtkParticleWriter w(dir, "fluid", 0);
    const fileName f = w.write(s, 0.125, 7);
    EXPECT_EQ(f.name(), "fluid_7.vtp");

    const std::string text = readAll(f);
    EXPECT_NE(text.find("header_type='UInt64'"), std::string::npos);
    EXPECT_NE(text.find("NumberOfPoints='3'"), std::string::npos);
    EXPECT_NE(text.find("Name='density'"), std::string::npos);
    EXPECT_NE(text.find("Name='id'"), std::string::npos);
    EXPECT_EQ(text.find("Name='hidden'"), std::string::npos);
    EXPECT_NE(text.find("<AppendedData encoding='raw'>"), std::string::npos);

    // The first appended block is TimeValue: 8-byte size then a float
    const std::size_t start = text.find('_', text.find("<AppendedData"));
    ASSERT_NE(start, std::string::npos);
    std::uint64_t size = 0;
    float t = 0;
    std::memcpy(&size, text.data() + start + 1, 8);
    std::memcpy(&t, text.data() + start + 9, 4);
    EXPECT_EQ(size, 4u);
    EXPECT_FLOAT_EQ(t, 0.125f);

    // Points follow: 3 x 3 floats
    float p[9];
    std::memcpy(&size, text.data() + start + 13, 8);
    std::memcpy(p, text.data() + start + 21, sizeof(p));
    EXPECT_EQ(size, sizeof(p));
    EXPECT_FLOAT_EQ(p[3], 1.0f);
    EXPECT_FLOAT_EQ(p[4], 0.5f);
    EXPECT_FLOAT_EQ(p[8], 0.25f);

    const std::string series = readAll(w.seriesFile());
    EXPECT_NE(series.find("\"fluid_7.vtp\""), std::string::npos) << series;
}


TEST(vtkParticleWriter, restartDropsLaterSeriesEntries)
{
    const fileName dir = slurryTest::scratchDir("vtkSeries");
    particleSet s("fluid", 2);
    {
        vtkParticleWriter w(dir, "fluid", 0);
        for (label k = 0; k <= 4; ++k)
        {
            w.write(s, 0.1*k, k);
        }
    }
    vtkParticleWriter restarted(dir, "fluid", 2);
    restarted.write(s, 0.2, 2);
    const std::string series = readAll(restarted.seriesFile());
    EXPECT_NE(series.find("fluid_1.vtp"), std::string::npos) << series;
    EXPECT_NE(series.find("fluid_2.vtp"), std::string::npos) << series;
    EXPECT_EQ(series.find("fluid_3.vtp"), std::string::npos) << series;
}


TEST(vtkParticleWriter, restartRebuildsALostSeriesFromTheFiles)
{
    // A run killed while rewriting its series (or a series emptied by a
    // full disk): the restart lists every file written before the start
    // step, with the times in their headers, and no other set's files
    const fileName dir = slurryTest::scratchDir("vtkSeriesLost");
    particleSet s("fluid", 2);
    particleSet other("fluidB", 1);
    {
        vtkParticleWriter w(dir, "fluid", 0);
        vtkParticleWriter wb(dir, "fluidB", 0);
        for (label k = 0; k <= 3; ++k)
        {
            w.write(s, 0.125*k, 10*k);
            wb.write(other, 0.125*k, 10*k);
        }
    }
    {
        std::ofstream truncated(dir/"VTK"/"fluid.vtp.series");
    }
    std::ofstream(dir/"VTK"/".fluid_40.vtp.writing") << "partial";

    vtkParticleWriter restarted(dir, "fluid", 30);
    restarted.write(s, 0.375, 30);
    const std::string series = readAll(restarted.seriesFile());
    for (const char* f : {"fluid_0.vtp", "fluid_10.vtp", "fluid_20.vtp", "fluid_30.vtp"})
    {
        EXPECT_NE(series.find(std::string("\"") + f), std::string::npos)
            << f << " missing from " << series;
    }
    EXPECT_NE(series.find("0.125"), std::string::npos) << series;
    EXPECT_EQ(series.find("fluidB"), std::string::npos) << series;
    EXPECT_FALSE(isFile(dir/"VTK"/".fluid_40.vtp.writing"));

    scalar t = -1;
    ASSERT_TRUE(vtkParticleWriter::readTime(dir/"VTK"/"fluid_20.vtp", t));
    EXPECT_EQ(t, 0.25);
}

// ************************************************************************* //
