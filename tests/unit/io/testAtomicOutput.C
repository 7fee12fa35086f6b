/*---------------------------------------------------------------------------*\
  slurryFoam: unit tests of atomic output (temporary names renamed into
  place) and of the restart's handling of incomplete time directories
\*---------------------------------------------------------------------------*/

#include "slurryTestTools.H"
#include "atomicOutput.H"
#include "incompleteTimes.H"
#include "hdf5Checkpoint.H"

#include <fstream>

using namespace Foam;
using namespace Foam::slurry;

TEST(atomicOutput, aDirectoryReplacesTheOldOneWhole)
{
    const fileName dir = slurryTest::scratchDir("atomicDir");
    const fileName target = dir/"0.5";
    mkDir(target);
    std::ofstream(target/"old") << "old";

    const fileName tmp = atomicOutput::temporary(target);
    EXPECT_EQ(tmp.name(), word(".0.5.writing"));
    mkDir(tmp);
    std::ofstream(tmp/"new") << "new";
    atomicOutput::commit(tmp, target);

    EXPECT_TRUE(isFile(target/"new"));
    EXPECT_FALSE(isFile(target/"old"));
    EXPECT_FALSE(exists(tmp));
    EXPECT_TRUE(atomicOutput::removeStale(dir).empty());
}


TEST(atomicOutput, staleTemporariesAreRemovedAndNothingElse)
{
    const fileName dir = slurryTest::scratchDir("atomicStale");
    mkDir(dir/".0.3.writing");
    std::ofstream(dir/".0.3.writing"/"particles.h5") << "partial";
    std::ofstream(dir/".grains.vtp.series.writing") << "partial";
    std::ofstream(dir/"keep.writing") << "not hidden: not ours";
    mkDir(dir/"0.2");

    const fileNameList removed = atomicOutput::removeStale(dir);
    EXPECT_EQ(removed.size(), 2);
    EXPECT_FALSE(exists(dir/".0.3.writing"));
    EXPECT_FALSE(exists(dir/".grains.vtp.series.writing"));
    EXPECT_TRUE(isFile(dir/"keep.writing"));
    EXPECT_TRUE(isDir(dir/"0.2"));
}


TEST(incompleteTimes, newerDirectoriesWithoutACheckpointAreSetAside)
{
    const fileName dir = slurryTest::scratchDir("incompleteTimes");
    mkDir(dir/"system");
    std::ofstream(dir/"system"/"controlDict") << "startFrom latestTime;\n";
    particleSet s("fluid", 1);
    for (const char* t : {"0", "0.1"})
    {
        hdf5Checkpoint::write(dir/t/hdf5Checkpoint::fileName_, {&s}, {});
    }
    mkDir(dir/"0.2");
    std::ofstream(dir/"0.2"/"particles.h5.tmp") << "an older build's leftover";
    mkDir(dir/"0.3");
    // (only OpenFOAM's function-object state: removed, not set aside)
    mkDir(dir/"0.35"/"uniform"/"functionObjects");
    std::ofstream(dir/"0.35"/"uniform"/"functionObjects"/"functionObjectProperties")
        << "FoamFile {}";

    EXPECT_EQ(incompleteTimes::setAside(dir), 2);
    EXPECT_FALSE(exists(dir/"0.35"));
    EXPECT_FALSE(exists(dir/".0.35.incomplete"));
    EXPECT_FALSE(exists(dir/"0.2"));
    EXPECT_FALSE(exists(dir/"0.3"));
    EXPECT_TRUE(isFile(dir/".0.2.incomplete"/"particles.h5.tmp"));
    EXPECT_TRUE(isDir(dir/".0.3.incomplete"));
    EXPECT_TRUE(isFile(dir/"0.1"/hdf5Checkpoint::fileName_));

    // Nothing to do once the newest is complete, nor without latestTime
    EXPECT_EQ(incompleteTimes::setAside(dir), 0);
    mkDir(dir/"0.4");
    std::ofstream(dir/"system"/"controlDict") << "startFrom startTime;\n";
    EXPECT_EQ(incompleteTimes::setAside(dir), 0);
    EXPECT_TRUE(isDir(dir/"0.4"));
}

// ************************************************************************* //
