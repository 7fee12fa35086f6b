/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::suspensionViscosity

Description
    The suspension stress that an unresolved coupling cannot see: the
    disturbance flow of the liquid round the solids, carried by the
    liquid as an apparent viscosity of the mixture.  At a point where the
    solids take the volume fraction phi (1 - eps of the coupling kernel),
    the liquid's viscosity is
    \f[
        \eta = \mu_r(\phi)\, \mu_{carrier}(X \dot\gamma), \qquad
        X = \sqrt{\mu_r(\phi)/(1 - \phi)}
    \f]
    with mu_r the relative viscosity law of a Newtonian carrier
    (relativeViscosityModel) and mu_carrier the liquid's own
    generalised-Newtonian law at the shear rate of the liquid between the
    solids: Chateau, Ovarlez & Trung (2008, J. Rheol. 52, 489) estimate
    that mean local shear rate as X times the macroscopic one, so that a
    power-law carrier (K, n) gives a power-law suspension of the same n and
    K(phi)/K = (1 - phi)^((1-n)/2) mu_r(phi)^((1+n)/2), and a yield stress
    tau_y(phi)/tau_y = sqrt((1 - phi) mu_r(phi)).  'carrierShearRate bulk'
    takes X = 1 (K(phi)/K = mu_r(phi) whatever n).  For a Newtonian carrier
    both give mu_r(phi) mu.

    The law is capped at maxRelativeViscosity (and phi at the law's
    divergence phiMax): locally the coupling kernel's phi can pass the
    jamming fraction, where the contacts of the solids carry the stress.

    phi is the solids' share of the occupied part of the coupling kernel's
    support (wallCorrection, default): (1 - eps_a)/S_a with S_a the kernel's
    fill by the fluid particles' volumes, which is 1 in the bulk and falls
    to about 1/2 at a wall, where 1 - eps_a alone would halve phi over a
    support's width; S is refreshed every wallCorrectionInterval steps.

    The default law is BoyerHydrodynamic: the hydrodynamic part of the
    stress, the contact part being the DEM contacts' own.

Usage
    In constant/couplingProperties:
    \verbatim
        suspensionStress
        {
            relativeViscosity    BoyerHydrodynamic;  // none Einstein
                                                     // KriegerDougherty
            BoyerHydrodynamicCoeffs { phiMax 0.585; } // optional
            carrierShearRate     amplified;          // optional: bulk
            maxRelativeViscosity 100;                // optional
            wallCorrection       yes;                // optional
            wallCorrectionInterval 10;               // optional [steps]
        }
    \endverbatim

    \table
        Property             | Description                  | Required | Default
        relativeViscosity    | law, or none                 | no | BoyerHydrodynamic
        carrierShearRate     | amplified (Chateau et al.) or bulk | no | amplified
        maxRelativeViscosity | cap of mu_r, > 1             | no       | 100
        wallCorrection       | phi over the kernel's fill   | no       | yes
        wallCorrectionInterval | steps between fills, >= 1  | no       | 10
    \endtable

SourceFiles
    suspensionViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_suspensionViscosity_H
#define slurry_suspensionViscosity_H

#include "relativeViscosityModel.H"

#include <cstddef>

namespace Foam
{
namespace slurry
{

/*---------------------------------------------------------------------------*\
                     Class suspensionViscosity Declaration
\*---------------------------------------------------------------------------*/

class suspensionViscosity
{
    // Private data

        //- The law (null: none, the solids add no stress of their own)
        autoPtr<relativeViscosityModel> law_;

        //- Carrier at the amplified local shear rate (else the bulk one)
        bool amplified_;

        double maxRatio_;

        //- The largest phi at which the law is evaluated
        double phiCap_;

        bool wallCorrection_;
        label wallCorrectionInterval_;


public:

    // Constructors

        //- From the suspensionStress dictionary (absent: the defaults)
        explicit suspensionViscosity(const dictionary& dict);


    // Member functions

        //- The law's name ('none': no law)
        word lawName() const
        {
            return law_.valid() ? law_->type() : word("none");
        }

        //- True unless 'relativeViscosity none'
        bool active() const
        {
            return law_.valid();
        }

        //- phi over the kernel's fill (else 1 - eps alone)
        bool wallCorrection() const
        {
            return wallCorrection_;
        }

        //- Steps between two evaluations of the kernel's fill
        label wallCorrectionInterval() const
        {
            return wallCorrectionInterval_;
        }

        //- mu_r at the volume fraction phi, capped
        double ratio(const double phi) const;

        //- X: the carrier's shear rate over the bulk one at phi
        double shearRateFactor(const double phi) const;

        //- mu_r and X of n points from their solids fractions phi
        void factors
        (
            const double* phi,
            const std::size_t n,
            double* ratio,
            double* shearRateFactor
        ) const;

        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
