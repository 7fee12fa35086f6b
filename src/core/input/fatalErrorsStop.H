/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::fatalErrorsStop

Description
    While it lives, FatalError and FatalIOError stop the program with their
    message, as they do by default, even where the caller asked for them to
    be thrown as exceptions (OpenFOAM's function-object list does so while
    it constructs an object, and turns a FatalError into a warning).  The
    previous behaviour is restored when it goes out of scope.

SourceFiles
    fatalErrorsStop.H

\*---------------------------------------------------------------------------*/

#ifndef slurry_fatalErrorsStop_H
#define slurry_fatalErrorsStop_H

#include "error.H"

namespace Foam
{
namespace slurry
{

class fatalErrorsStop
{
    const bool errorThrew_;
    const bool ioErrorThrew_;

public:

    fatalErrorsStop()
    :
        errorThrew_(FatalError.dontThrowExceptions()),
        ioErrorThrew_(FatalIOError.dontThrowExceptions())
    {}

    fatalErrorsStop(const fatalErrorsStop&) = delete;
    void operator=(const fatalErrorsStop&) = delete;

    ~fatalErrorsStop()
    {
        FatalError.throwExceptions(errorThrew_);
        FatalIOError.throwExceptions(ioErrorThrew_);
    }
};


} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
