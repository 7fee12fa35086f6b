/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    makeFormulaModel(Base, Shell, Model): the registration of a model that
    is a formula shell (formulaRheology, formulaDragModel) of the plain
    formula struct ModelFormula: defines the type name Model and the debug
    switch of Shell<ModelFormula> and adds it to the run-time selection
    table of Base.  Used at global scope, through makeFormulaRheology and
    makeFormulaDragModel.

SourceFiles
    makeFormulaModel.H (macro only)

\*---------------------------------------------------------------------------*/

#ifndef slurry_makeFormulaModel_H
#define slurry_makeFormulaModel_H

#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * Macros  * * * * * * * * * * * * * * * * //

#define makeFormulaModel(Base, Shell, Model)                                   \
                                                                               \
    defineTemplateTypeNameAndDebugWithName                                     \
    (                                                                          \
        Foam::slurry::Shell<Foam::slurry::Model##Formula>,                     \
        #Model,                                                                \
        0                                                                      \
    );                                                                         \
                                                                               \
    namespace Foam                                                             \
    {                                                                          \
    namespace slurry                                                           \
    {                                                                          \
        addTemplateToRunTimeSelectionTable                                     \
        (                                                                      \
            Base,                                                              \
            Shell,                                                             \
            Model##Formula,                                                    \
            dictionary                                                         \
        );                                                                     \
    }                                                                          \
    }

#endif

// ************************************************************************* //
