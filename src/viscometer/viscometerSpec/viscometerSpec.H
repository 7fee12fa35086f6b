/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscometer

Description
    The description of the virtual viscometer in
    constant/viscometerProperties as the set-up, the solver's speed
    schedule and the flow-curve analysis all see it: one reader, so that
    the defaults are the same everywhere.

    Geometry defaults follow the DIN 53019-1 / ISO 3219 proportions of a
    coaxial-cylinder measuring system: Ro/Ri = 1.0847, immersed length
    L = 3 Ri, bottom gap (bob end to cup bottom) Ri.  With solids
    (solidsMassFraction > 0) the gap must hold at least five particle
    diameters: the default bob radius is the larger of 13.33 mm (the DIN
    CC27 bob) and 5 d/(1.0847 - 1); given radii with a narrower gap get a
    warning.  Only what is missing is derived: outerRadius from
    innerRadius (or the reverse), length and bottomGap from innerRadius.

    Speeds default to the paper's eight (Chen et al. 2020): 3.5, 6.76,
    13.05, 25.2, 48.7, 94, 181.5 and 350 rpm.

    Bad values stop with a FatalIOError naming the file, the entry and
    what was expected.

Usage
    \verbatim
        scene        annulus2D;     // annulus2D slab3D sector3D cupAndBob3D
        innerRadius  0.01333;       // optional, bob [m]
        outerRadius  0.014459;      // optional, cup [m]
        length       0.04;          // optional, immersed bob length [m]
        bottomGap    0.01333;       // optional [m]
        speeds       (3.5 6.76 13.05 25.2 48.7 94 181.5 350);   // optional [rpm]
        resolution   10;            // optional, particles across the gap
        solidsMassFraction 0.3;     // optional, default 0
        solidsSet    solids;        // optional (the set in demProperties)
    \endverbatim
    The solids' diameter is read from constant/demProperties (the
    'radius' of the solidsSet) when solidsMassFraction > 0.

SourceFiles
    viscometerSpec.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscometer_viscometerSpec_H
#define slurry_viscometer_viscometerSpec_H

#include "dictionary.H"
#include "fileName.H"

#include <vector>

namespace Foam
{
namespace slurry
{
namespace viscometer
{

//- DIN 53019-1 / ISO 3219 proportions
struct dinProportions
{
    static constexpr double radiusRatio = 1.0847;    // Ro/Ri
    static constexpr double lengthRatio = 3;         // L/Ri
    static constexpr double bottomGapRatio = 1;      // bottom gap/Ri
    static constexpr double bobRadius = 0.01333;     // CC27 bob [m]
    static constexpr double gapInDiameters = 5;      // least gap / d
};


//- The viscometer as described (defaults filled in)
struct viscometerSpec
{
    word scene;
    double innerRadius = 0;
    double outerRadius = 0;
    double length = 0;
    double bottomGap = 0;
    std::vector<double> speeds;     // [rpm]
    label resolution = 10;
    double solidsMassFraction = 0;
    word solidsSet;

    //- Solids' diameter (0 without solids) [m]
    double solidsDiameter = 0;

    //- Which entries took their defaults
    bool radiiDefaulted = false;
    bool lengthDefaulted = false;
    bool speedsDefaulted = false;

    double gap() const { return outerRadius - innerRadius; }
};


//- The paper's eight bob speeds [rpm]
//- Every entry constant/viscometerProperties may hold
wordList validEntries();

std::vector<double> paperSpeeds();

//- The radii, length and bottom gap only (the flow-curve analysis);
//  solidsDiameter > 0 sets the least gap of the default radii
viscometerSpec readViscometerGeometry
(
    const dictionary& dict,
    const double solidsDiameter
);

//- Read the whole description (solids from the dictionary's
//  solidsMassFraction, with the given diameter)
viscometerSpec readViscometerSpec
(
    const dictionary& dict,
    const double solidsDiameter
);

//- Read constant/viscometerProperties of the case, and with solids the
//  solids' diameter from constant/demProperties
viscometerSpec readViscometerSpec(const fileName& caseDir);

//- The solids' diameter of the set in <case>/constant/demProperties [m]
double solidsDiameter(const fileName& caseDir, const word& solidsSet);

//- Print every effective value, defaults marked
void writeInfo(Ostream& os, const viscometerSpec& spec);

} // End namespace viscometer
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
