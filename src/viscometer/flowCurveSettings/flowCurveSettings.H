/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscometer

Description
    What the flow-curve analysis reads from constant/viscometerProperties.

    That dictionary belongs to the viscometer as a whole (setup, solver
    control, post-processing): only the entries below are read here, and
    other top-level entries are left alone (no 'unknown entry' check at
    the top level).  The optional 'flowCurve' sub-dictionary belongs to
    the flow-curve analysis alone, and an unknown entry in it (or in its
    'reference') stops with the list of valid ones.

    Bad values stop with a FatalIOError naming the file, the entry and
    what was expected: radii and length > 0, outerRadius > innerRadius,
    shearRate one of newtonian, krieger; K, n > 0.  Missing radii and
    length take the DIN 53019 proportions (viscometerSpec, the reader
    the set-up and the solver use as well).

Usage
    In constant/viscometerProperties:
    \verbatim
        innerRadius     0.01333;    // bob radius Ri [m]
        outerRadius     0.014459;   // cup radius Ro [m]
        length          0.04;       // immersed bob length L [m]

        flowCurve                   // optional
        {
            shearRate   krieger;    // or newtonian
            endCorrection 1.0;      // optional c_L: tau = M/(2 pi c_L L Ri^2)
            reference               // optional: the fluid's power law
            {
                K       1.49;       // [Pa s^n]
                n       0.3;        // [-]
            }
        }
    \endverbatim

    \table
        Property    | Description                       | Required | Default
        innerRadius | bob radius [m], > 0               | no       | (2)
        outerRadius | cup radius [m], > innerRadius     | no       | 1.0847 Ri
        length      | immersed bob length [m], > 0      | no       | 3 Ri
        flowCurve   | sub-dictionary of the analysis    | no       |
        shearRate   | krieger or newtonian              | no       | krieger
        endCorrection | end correction c_L, 1 to 2       | no       | 1
        reference   | power law to compare with: K, n   | no       | none
        K           | consistency index [Pa s^n], > 0   | (1)      |
        n           | flow behaviour index [-], > 0     | (1)      |
    \endtable
    (1) Required in reference.
    (2) outerRadius/1.0847, or without either radius 13.33 mm (at least
        5 solids diameters across the gap).

SourceFiles
    flowCurveSettings.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_flowCurveSettings_H
#define slurry_viscometer_flowCurveSettings_H

#include "flowCurveAnalysis.H"
#include "dictionary.H"

namespace Foam
{
namespace slurry
{
namespace viscometer
{

//- The settings of the flow-curve analysis
struct flowCurveSettings
{
    //- Bob, cup and bob length (the immersed length times endCorrection)
    couetteGeometry geometry;

    //- End correction c_L: the whole bob's torque (end face and the flow
    //  round it included) over that of length L of an end-free bob
    double endCorrection;

    //- Shear rate at the bob
    shearRateMethod shearRate;

    //- Whether shearRate took its default
    bool shearRateDefaulted;

    //- Whether a reference power law is given
    bool hasReference;

    //- Reference consistency index [Pa s^n]
    double referenceK;

    //- Reference flow behaviour index [-]
    double referenceN;
};


//- Read from the contents of constant/viscometerProperties; the solids'
//  diameter (0: none) sets the default radii as in viscometerSpec
flowCurveSettings readFlowCurveSettings
(
    const dictionary& dict,
    const double solidsDiameter = 0
);

//- Print every effective value, defaults marked
void writeInfo(Ostream& os, const flowCurveSettings& settings);

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
