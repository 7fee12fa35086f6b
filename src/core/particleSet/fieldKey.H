/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::fieldKey

Description
    The name and value type of a particle field, declared once
    (particleFields.H) and used wherever the field is added, looked up or
    tested, so that a misspelt name or a wrong type is a compile error:
    \verbatim
        particleField<double>& r = set.add(fields::radius, outputAndRestart);
        const double* r = set.get(fields::radius).begin();
        if (set.found(fields::fluidFraction)) ...
    \endverbatim

SourceFiles
    fieldKey.H

\*---------------------------------------------------------------------------*/

#ifndef slurry_fieldKey_H
#define slurry_fieldKey_H

namespace Foam
{
namespace slurry
{

template<class T>
struct fieldKey
{
    typedef T valueType;

    //- The field's name in the set, the VTK files and the checkpoints
    const char* name;

    operator const char*() const { return name; }
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
