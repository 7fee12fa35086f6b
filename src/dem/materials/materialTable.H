/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::granular::materialTable

Description
    The DEM contact model of a case (constant/demProperties): which parts
    of the composed contact law are active (contactLaw.H), the materials by
    name, and the interaction properties of every pair of materials.

    It produces flat tables for the hot loops: materials are numbered in
    the order in which they are listed; pair(i, j) is the pairCoeffs of
    materials i and j (effective Y* and G*, restitution e and its damping
    ratio beta, sliding and rolling friction), found by one index
    calculation in an n x n row-major table (pairTable()), with no check.

    Effective moduli (hertzMindlin.H):
    \f[
        \frac{1}{Y^*} = \frac{1-\nu_i^2}{Y_i} + \frac{1-\nu_j^2}{Y_j}, \qquad
        \frac{1}{G^*} = \frac{2(2-\nu_i)(1+\nu_i)}{Y_i}
                      + \frac{2(2-\nu_j)(1+\nu_j)}{Y_j}
    \f]
    A material marked rigid has infinite Y (its terms vanish).

    Materials without a density can only be walls.  Every pair of
    materials needs an interaction, either its own entry or the default;
    pairs of two wall-only materials never touch and need none.  A pair
    entry replaces the default entirely (no merging of single entries).

    Time scales for choosing the DEM step: the Rayleigh time step of a
    particle material at a radius, and the duration of an elastic Hertz
    impact of two bodies at a normal approach speed (hertzMindlin.H).

Usage
    In constant/demProperties:
    \verbatim
        normalModel      hertz;         // hertz
        tangentialModel  mindlin;       // mindlin | none
        dampingModel     viscoelastic;  // viscoelastic | none
        rollingModel     epsd;          // epsd | constantTorque | none
        allowAttraction  false;         // optional, default false
        calibrateRestitution yes;       // optional, default no

        materials
        {
            quartz { density 2800; youngsModulus 1e7; poissonsRatio 0.3; }
            steel  { youngsModulus 2e11; poissonsRatio 0.3; }  // a wall
            glass  { density 2500; youngsModulus 6e10; poissonsRatio 0.23; }
            plate  { rigid true; }                             // a wall
        }

        interactions
        (
            default
            {
                restitution 0.3; friction 0.5; rollingFriction 0.1;
            }
            (quartz steel)
            {
                restitution 0.3; friction 0.3; rollingFriction 0.1;
            }
            (glass glass)
            {
                restitution 0.9; friction 0.1; rollingFriction 0.01;
            }
        );
    \endverbatim

    Models:
    \table
        Property        | Description                     | Required | Default
        normalModel     | hertz                           | yes      |
        tangentialModel | mindlin or none (frictionless)  | yes      |
        dampingModel    | viscoelastic or none (elastic)  | yes      |
        rollingModel    | epsd, constantTorque or none    | yes      |
        allowAttraction | attractive normal force kept    | no       | false
        calibrateRestitution | damping set for the clipped force | no | no
        materials       | dictionary of materials by name | yes      |
        interactions    | list of pair or default entries | yes      |
    \endtable

    allowAttraction: with damping the total normal force can become
    attractive near the end of a contact; true keeps it, and the input
    restitution is recovered with beta = ln e/sqrt(ln^2 e + pi^2).  false
    clips it at zero.  With calibrateRestitution yes beta is then the one
    for which the clipped contact returns the input restitution
    (restitutionCalibration.H: e 0.3 takes |beta| 0.4972 instead of
    0.3579), so the input e is the measured e.  With calibrateRestitution
    no (the default, the form of EDEM and LIGGGHTS, in which the studies
    of doc/ were computed) beta stays the unclipped one and the input is
    a different quantity: the restitution obtained is higher (input 0.3
    gives 0.397, see contactLaw.H); the run's log says which.

    Material entries:
    \table
        Property      | Description                   | Required     | Default
        density       | [kg/m^3], > 0; absent: a wall | no           |
        youngsModulus | Y [Pa], > 0                   | unless rigid |
        poissonsRatio | nu [-], in [0, 0.5]           | unless rigid |
        rigid         | infinitely stiff (a wall)     | no           | false
    \endtable

    Interaction entries, 'default' or '(materialA materialB)' (either
    order) followed by a dictionary:
    \table
        Property        | Description            | Required         | Default
        restitution     | e [-], in (0, 1]       | if damping on    | 1
        friction        | sliding mu_s [-], >= 0 | if tangential on | 0
        rollingFriction | rolling mu_r [-], >= 0 | if rolling on    | 0
    \endtable
    An entry of a model that is off is still range-checked and then unused.

SourceFiles
    materialTable.C
    materialTableInteractions.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_granular_materialTable_H
#define slurry_granular_materialTable_H

#include "contactLaw.H"
#include "dictionary.H"
#include "wordList.H"

#include <vector>

namespace Foam
{
namespace slurry
{
namespace granular
{

//- Bulk properties of one material
struct materialProperties
{
    double density = 0;         //!< [kg/m^3]; 0: not given (walls only)
    double youngsModulus = 0;   //!< [Pa]; granular::rigid if rigid
    double poissonsRatio = 0;   //!< [-]
};


/*---------------------------------------------------------------------------*\
                        Class materialTable Declaration
\*---------------------------------------------------------------------------*/

class materialTable
{
    // Private data

        contactLaw law_;

        //- beta calibrated to the clipped normal force
        bool calibrateRestitution_ = false;

        wordList names_;
        std::vector<materialProperties> materials_;

        //- n x n row-major, symmetric
        std::vector<pairCoeffs> pairs_;

        //- Whether the pair has an interaction (own entry or default)
        std::vector<char> defined_;


    // Private member functions

        void readModels(const dictionary& dict);
        void readMaterials(const dictionary& dict);
        void readInteractions(const dictionary& dict);

        //- The list 'interactions' of dict, checked to be a list
        ITstream& interactionsStream(const dictionary& dict) const;

        //- The material pair of an interaction's key (default: -1 -1)
        //  and its name for messages
        void readPairKey
        (
            ITstream& is,
            const token& key,
            const char* where,
            label& ia,
            label& ib,
            std::string& pairName
        ) const;

        //- The interactions read: the default and the pairs' own (both
        //  orders of a pair), with the names they were given as
        struct givenInteractions
        {
            bool haveDefault = false;
            pairCoeffs deflt;
            std::vector<pairCoeffs> own;
            std::vector<char> given;
            std::vector<std::string> givenAs;
        };

        //- Store the interaction c of the pair (ia, ib) (-1: default)
        void storeInteraction
        (
            ITstream& is,
            const char* where,
            const label ia,
            const label ib,
            const std::string& pairName,
            const pairCoeffs& c,
            givenInteractions& g
        ) const;

        //- The table from the interactions given
        void fillPairs
        (
            const dictionary& dict,
            const char* where,
            const givenInteractions& g
        );

        //- The interaction properties of one entry
        pairCoeffs readInteraction(const dictionary& d) const;

        //- Index of a material named in dictionary/stream context
        label findMaterial(const word& name) const;

        //- Text of the pair as it is written in the interactions list
        //  (streamed as const char*, so without quotes)
        static std::string pairText(const word& a, const word& b);


public:

    // Static data

        //- Valid keywords of the models
        static const wordList normalModelNames;
        static const wordList tangentialModelNames;
        static const wordList dampingModelNames;
        static const wordList rollingModelNames;

        //- The top-level entries this class reads
        static const wordList entryNames;


    // Constructors

        //- Construct from the dictionary holding the entries of Usage
        explicit materialTable(const dictionary& dict);


    // Access

        const contactLaw& law() const { return law_; }

        //- Number of materials
        label size() const { return names_.size(); }

        const wordList& names() const { return names_; }

        //- Index of a material by name (fatal error listing the names)
        label index(const word& name) const;

        const materialProperties& material(const label i) const
        {
            return materials_[i];
        }

        //- Whether a material can be a particle (has a density)
        bool hasDensity(const label i) const
        {
            return materials_[i].density > 0;
        }

        //- Coefficients of the pair (i, j): unchecked table lookup
        const pairCoeffs& pair(const label i, const label j) const
        {
            return pairs_[i*names_.size() + j];
        }

        //- The n x n row-major table (for hot loops)
        const pairCoeffs* pairTable() const { return pairs_.data(); }

        //- Whether the pair has interaction properties (false only for
        //  two wall-only materials)
        bool hasInteraction(const label i, const label j) const
        {
            return defined_[i*names_.size() + j] != 0;
        }


    // Time scales

        //- Rayleigh time step of particles of material i and radius R
        scalar rayleighTimeStep(const label i, const scalar R) const;

        //- Duration of an elastic Hertz impact between body i (radius Ri,
        //  mass mi) and body j (use granular::rigid for a plane's radius and a
        //  wall's mass) at normal approach speed v
        scalar contactTime
        (
            const label i, const scalar Ri, const scalar mi,
            const label j, const scalar Rj, const scalar mj,
            const scalar v
        ) const;


    // Output

        //- Log every effective value (defaults included)
        void writeInfo(Ostream& os) const;
};


//- Keyword of each model part (the inverse of reading)
const word& modelName(normalModel m);
const word& modelName(tangentialModel m);
const word& modelName(dampingModel m);
const word& modelName(rollingModel m);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granular
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
