/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of the HDF5 checkpoint
\*---------------------------------------------------------------------------*/

#include "slurryTestTools.H"
#include "hdf5Checkpoint.H"
#include "OFstream.H"

#include <cstring>
#include <fstream>
#include <random>

using namespace Foam;
using namespace Foam::slurry;

namespace
{

particleSet makeSet(const std::string& name, std::size_t n, int seed)
{
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    particleSet s(name, n);
    auto& rho = s.add<double>("density", outputAndRestart, 1000);
    auto& type = s.add<std::int64_t>("type", outputAndRestart, 0);
    s.add<double>("scratch", output, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        s.position()[i] = vec3(u(gen), u(gen), u(gen));
        s.velocity()[i] = vec3(u(gen), u(gen), u(gen))*1e-7;
        s.id()[i] = std::int64_t(1000 + i);
        rho[i] = 1000 + u(gen);
        type[i] = std::int64_t(i % 3);
    }
    return s;
}


void truncateFile(const fileName& file, double fraction)
{
    std::ifstream in(file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    in.close();
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()*fraction));
}

} // End anonymous namespace


TEST(hdf5Checkpoint, roundTripIsBitExact)
{
    const fileName dir = slurryTest::scratchDir("checkpointRoundTrip");
    const fileName file = dir/"particles.h5";

    particleSet fluid = makeSet("fluid", 257, 1);
    particleSet solids = makeSet("solids", 3, 2);
    particleSet empty("empty", 0);

    hdf5Checkpoint::runState state;
    state.time = 0.1 + 0.2;              // not representable exactly in text
    state.timeIndex = 12345;
    state.deltaT = 1.0/3.0;
    state.deltaT0 = 2.0/7.0;
    state.values["viscometer.stage"] = 3;
    hdf5Checkpoint::write(file, {&fluid, &solids, &empty}, state);
    EXPECT_FALSE(isFile(file + ".tmp"));

    particleSet fluid2("fluid"), solids2("solids"), empty2("empty");
    std::vector<hdf5Checkpoint::setReport> reports;
    const hdf5Checkpoint::runState got =
        hdf5Checkpoint::read(file, {&fluid2, &solids2, &empty2}, reports);

    EXPECT_EQ(std::memcmp(&got.time, &state.time, sizeof(double)), 0);
    EXPECT_EQ(got.timeIndex, state.timeIndex);
    EXPECT_EQ(got.deltaT, state.deltaT);
    EXPECT_EQ(got.deltaT0, state.deltaT0);
    EXPECT_EQ(got.values.at("viscometer.stage"), 3);

    ASSERT_EQ(fluid2.size(), fluid.size());
    ASSERT_EQ(empty2.size(), 0u);
    for (const auto& f : fluid.fields())
    {
        if (!f->isRestart())
        {
            EXPECT_FALSE(fluid2.found(f->name())) << f->name();
            continue;
        }
        ASSERT_TRUE(fluid2.found(f->name())) << f->name();
        const std::size_t bytes = f->size()*f->nComponents()*8;
        const void* other = nullptr;
        for (const auto& g : fluid2.fields())
        {
            if (g->name() == f->name()) other = g->data();
        }
        EXPECT_EQ(std::memcmp(f->data(), other, bytes), 0) << f->name();
    }
    EXPECT_TRUE(reports[0].missing.empty());
}


TEST(hdf5Checkpoint, reportsFieldsTheFileLacks)
{
    const fileName dir = slurryTest::scratchDir("checkpointMissing");
    particleSet s = makeSet("fluid", 5, 3);
    hdf5Checkpoint::write(dir/"particles.h5", {&s}, {});

    particleSet r("fluid");
    r.add<double>("pressure", outputAndRestart, 7);
    std::vector<hdf5Checkpoint::setReport> reports;
    hdf5Checkpoint::read(dir/"particles.h5", {&r}, reports);
    ASSERT_EQ(reports[0].missing.size(), 1u);
    EXPECT_EQ(reports[0].missing[0], "pressure");
    EXPECT_DOUBLE_EQ(r.get<double>("pressure")[4], 7);
}


TEST(hdf5Checkpoint, missingSetIsAnError)
{
    const fileName dir = slurryTest::scratchDir("checkpointNoSet");
    particleSet s = makeSet("fluid", 5, 3);
    hdf5Checkpoint::write(dir/"particles.h5", {&s}, {});
    particleSet r("solids");
    std::vector<hdf5Checkpoint::setReport> reports;
    const std::string msg = slurryTest::errorMessage
    (
        [&]{ hdf5Checkpoint::read(dir/"particles.h5", {&r}, reports); }
    );
    EXPECT_NE(msg.find("particles.h5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("solids"), std::string::npos) << msg;
}


TEST(hdf5Checkpoint, corruptFileNamesTheFile)
{
    const fileName dir = slurryTest::scratchDir("checkpointCorrupt");
    {
        std::ofstream os(dir/"particles.h5");
        os << "this is not an HDF5 file\n";
    }
    particleSet r("fluid");
    std::vector<hdf5Checkpoint::setReport> reports;
    const std::string msg = slurryTest::errorMessage
    (
        [&]{ hdf5Checkpoint::read(dir/"particles.h5", {&r}, reports); }
    );
    EXPECT_NE(msg.find(dir/"particles.h5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
}


TEST(hdf5Checkpoint, truncatedFileNamesTheFile)
{
    const fileName dir = slurryTest::scratchDir("checkpointTruncated");
    particleSet s = makeSet("fluid", 5000, 4);
    for (const double fraction : {0.9, 0.5, 0.05})
    {
        hdf5Checkpoint::write(dir/"particles.h5", {&s}, {});
        truncateFile(dir/"particles.h5", fraction);
        particleSet r("fluid");
        std::vector<hdf5Checkpoint::setReport> reports;
        const std::string msg = slurryTest::errorMessage
        (
            [&]{ hdf5Checkpoint::read(dir/"particles.h5", {&r}, reports); }
        );
        EXPECT_NE(msg.find("particles.h5"), std::string::npos)
            << "fraction " << fraction << ": " << msg;
    }
}


TEST(hdf5Checkpoint, flippedBitsAreFoundNotRead)
{
    // One flipped exponent byte in a stored velocity (1e-7 m/s becomes
    // about 1e38 m/s) must be refused, not restarted from; and a flipped
    // byte anywhere in the file must either be refused with the file
    // named or leave every value read exactly as written
    const fileName dir = slurryTest::scratchDir("checkpointBitFlip");
    const fileName file = dir/"particles.h5";
    particleSet s = makeSet("fluid", 300, 5);
    hdf5Checkpoint::runState state;
    state.time = 0.25;
    state.timeIndex = 250;
    state.deltaT = 1e-3;
    hdf5Checkpoint::write(file, {&s}, state);

    std::ifstream in(file, std::ios::binary);
    const std::string clean((std::istreambuf_iterator<char>(in)), {});
    in.close();

    auto readsBack = [&](const std::string& bytes, std::string& msg)
    {
        {
            std::ofstream out(file, std::ios::binary | std::ios::trunc);
            out.write(bytes.data(), std::streamsize(bytes.size()));
        }
        msg.clear();
        particleSet r("fluid");
        r.add<double>("density", outputAndRestart, 0);
        r.add<std::int64_t>("type", outputAndRestart, 0);
        std::vector<hdf5Checkpoint::setReport> reports;
        hdf5Checkpoint::runState got;
        try
        {
            got = hdf5Checkpoint::read(file, {&r}, reports);
        }
        catch (const Foam::error& e)
        {
            msg = std::string(e.message()) + " | " + e.what();
            return false;
        }
        bool same =
            r.size() == s.size() && got.time == state.time
         && got.timeIndex == state.timeIndex && got.deltaT == state.deltaT;
        for (std::size_t i = 0; same && i < s.size(); ++i)
        {
            same =
                r.position()[i] == s.position()[i]
             && r.velocity()[i] == s.velocity()[i]
             && r.id()[i] == s.id()[i]
             && r.get<double>("density")[i] == s.get<double>("density")[i]
             && r.get<std::int64_t>("type")[i] == s.get<std::int64_t>("type")[i];
        }
        EXPECT_TRUE(same) << "a corrupted file was read as valid data";
        return same;
    };

    // The exponent byte of one velocity component
    const double v = s.velocity()[17][1];
    const std::size_t at =
        clean.find(std::string(reinterpret_cast<const char*>(&v), sizeof v));
    ASSERT_NE(at, std::string::npos);
    std::string flipped = clean;
    flipped[at + 7] = char(flipped[at + 7] ^ 0x08);
    std::string msg;
    EXPECT_FALSE(readsBack(flipped, msg));
    EXPECT_NE(msg.find("particles.h5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("checksum"), std::string::npos) << msg;

    // A byte in every 13 over the whole file
    label refused = 0;
    for (std::size_t b = 0; b < clean.size(); b += 13)
    {
        std::string bad = clean;
        bad[b] = char(bad[b] ^ 0x10);
        if (!readsBack(bad, msg))
        {
            if (msg.empty())
            {
                ADD_FAILURE() << "byte " << b << " of " << clean.size()
                    << " was read as other data: "
                    << clean.substr(b > 24 ? b - 24 : 0, 48);
                continue;
            }
            ++refused;
            EXPECT_NE(msg.find("particles.h5"), std::string::npos)
                << "byte " << b << ": " << msg;
        }
    }
    EXPECT_GT(refused, 0);
}


TEST(hdf5Checkpoint, missingFile)
{
    particleSet r("fluid");
    std::vector<hdf5Checkpoint::setReport> reports;
    const std::string msg = slurryTest::errorMessage
    (
        [&]{ hdf5Checkpoint::read("/nonexistent/particles.h5", {&r}, reports); }
    );
    EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;
}

// ************************************************************************* //
