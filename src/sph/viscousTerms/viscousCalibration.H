/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::slurry::viscousCalibration

Description
    The responses of the viscous sums from which 'viscousCalibration'
    takes the prefactor xi (see sph.H):
      - etaResponse: the isotropic (continuum) response of both sums
        relative to the Laplacian, below 1 by the eta^2 term,
        int F r^(d+3)/(r^2 + eta^2) dr / int F r^(d+1) dr;
      - latticeShearResponse: the lattice sums for a shear flow along the
        axes of a square lattice of spacing dx, first monaghanCleary with
        xi = 1, then morris.

SourceFiles
    viscousCalibration.C

\*---------------------------------------------------------------------------*/

#ifndef slurry_viscousCalibration_H
#define slurry_viscousCalibration_H

#include "sphKernels.H"
#include "scalar.H"

#include <utility>

namespace Foam
{
namespace slurry
{
namespace viscousCalibration
{

//- Isotropic response of the viscous sums of kernel k, dimension dim,
//  smoothing length h
scalar etaResponse(const kernels::kernelType k, const int dim, const scalar h);

//- Lattice sums of the viscous operators for a pure shear field on a
//  square lattice of spacing dx, relative to the exact Laplacian:
//  monaghanCleary (xi = 1), morris
std::pair<scalar, scalar> latticeShearResponse
(
    const kernels::kernelType k,
    const int dim,
    const scalar h,
    const scalar dx
);

} // End namespace viscousCalibration
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
