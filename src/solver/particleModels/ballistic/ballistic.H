/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleModels::ballistic

Description
    Non-interacting point particles under gravity, reflected by the bounded
    faces of the domain with a coefficient of restitution: the simplest
    complete use of the particle machinery (fields, neighbour search,
    output, restart), and a check of the integrator.

    Between wall contacts the update
    \f[
        x^{n+1} = x^n + v^n \Delta t + \tfrac{1}{2} g \Delta t^2, \qquad
        v^{n+1} = v^n + g \Delta t
    \f]
    is exact for constant gravity.  A particle that crosses a bounded face
    is mirrored back into the box and its normal velocity becomes
    \f$ -e\,v_n \f$.

    Each step the model also counts, for every particle, the neighbours
    within neighbourRadius (field neighbourCount), through the cell-linked
    neighbour search: a measure of local crowding, and a run-time
    exercise of the search across periodic seams.

    The time step is limited so that no particle travels more than
    maxTravel neighbour radii in one step.

Usage
    \verbatim
        grains
        {
            model           ballistic;
            ballisticCoeffs
            {
                wallRestitution 0.9;    // e at the domain walls [-]
                neighbourRadius 0.02;   // [m]
                maxTravel       0.25;   // optional, default 0.25
            }
        }
    \endverbatim

    \table
        Property        | Description                       | Required | Default
        wallRestitution | restitution at walls, in [0, 1]   | yes      |
        neighbourRadius | radius of neighbourCount [m]      | yes      |
        maxTravel       | step limit, radii per step        | no       | 0.25
    \endtable

SourceFiles
    ballistic.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_particleModels_ballistic_H
#define slurry_particleModels_ballistic_H

#include "particleModel.H"
#include "cellLinkedList.H"

#include <memory>

namespace Foam
{
namespace slurry
{
namespace particleModels
{

/*---------------------------------------------------------------------------*\
                          Class ballistic Declaration
\*---------------------------------------------------------------------------*/

class ballistic
:
    public particleModel
{
    // Private data

        scalar wallRestitution_;
        scalar neighbourRadius_;
        scalar maxTravel_;

        std::unique_ptr<cellLinkedList> cells_;


    // Private member functions

        //- Mirror particles that crossed a bounded face
        void reflect();

        //- Recount neighbours
        void countNeighbours();


public:

    //- Runtime type information
    TypeName("ballistic");


    // Constructors

        ballistic
        (
            particleSet& set,
            const dictionary& dict,
            const solverContext& context
        );


    // Member functions

        scalar cutoff() const override { return neighbourRadius_; }
        void start() override;
        scalar maxDeltaT() const override;
        void evolve(const scalar t, const scalar dt) override;
        void writeInfo(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleModels
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
