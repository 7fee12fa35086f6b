/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    main() of every GoogleTest binary of slurryFoam: OpenFOAM's fatal
    errors throw (Foam::error / Foam::IOerror) instead of aborting, so
    tests can check that bad input stops with the right message.

    Include once in a file of the test binary:
    \verbatim
        #include "slurryTestMain.H"
    \endverbatim

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "error.H"

int main(int argc, char** argv)
{
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

// ************************************************************************* //
