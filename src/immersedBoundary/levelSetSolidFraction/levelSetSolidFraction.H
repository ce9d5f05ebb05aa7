/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Class
    Foam::levelSetSolidFraction

Description
    Solid volume fraction of a cell cut by a sphere, from the signed
    distance at the cell's corners (Kempe & Froehlich 2012, J. Comput. Phys.
    231, eq. 32):

        alpha = sum_m( -phi_m H(-phi_m) ) / sum_m |phi_m|,
        phi_m = |x_m - c| - R_ls

    The formula is smooth in the particle position (no jumps when a corner
    crosses the surface), which keeps the hydrodynamic force smooth, but it
    under-estimates the sphere volume by O(h/R): about 2.1 % at d/h = 8 on
    cubic cells. The level-set radius R_ls is therefore calibrated once per
    radius: R_ls is the radius for which the mean volume sum(alpha V), over
    random sphere positions on a cubic lattice of spacing h, equals the true
    volume 4/3 pi R^3 (secant iteration, done on a local lattice, no mesh).
    The remaining position-dependent scatter is about +-0.1 % at d/h = 8
    (doc/immersedBoundary.md).

SourceFiles
    levelSetSolidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef levelSetSolidFraction_H
#define levelSetSolidFraction_H

#include "point.H"
#include "pointField.H"
#include "labelList.H"
#include "Map.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class levelSetSolidFraction
{
    // Private data

        //- Calibrated level-set radius per (radius/h), cached
        mutable Map<scalar> calibration_;

public:

    // Static functions

        //- Corner level-set solid fraction of a cell from the signed
        //  distances phi(k) of its n corners (Kempe & Froehlich 2012,
        //  eq. 32): sum of the negative parts over the sum of magnitudes
        template<class CornerPhi>
        static scalar cornerFraction(const label n, const CornerPhi& phi)
        {
            scalar inside = 0;
            scalar total = 0;
            for (label k = 0; k < n; ++k)
            {
                const scalar p = phi(k);
                total += mag(p);
                if (p < 0)
                {
                    inside -= p;
                }
            }
            return total > VSMALL ? inside/total : 0;
        }


        //- Mean sphere volume fraction error of the corner formula for a
        //  sphere of radius R on a cubic lattice of spacing h, over
        //  nSamples pseudo-random positions: mean(sum alpha h^3)/V - 1,
        //  with the level set drawn at radius Rls.
        static scalar meanVolumeError
        (
            const scalar R,
            const scalar Rls,
            const scalar h,
            const label nSamples = 16
        );


        //- The cache key of R/h: R/h to 1e-6 (radii with one key share a
        //  calibration)
        static label key(const scalar R, const scalar h)
        {
            return label(std::round(R/h*1e6));
        }

        //- The calibration itself (secant iteration on meanVolumeError):
        //  R_ls/h for a sphere of radius R on cubic cells of size h
        static scalar calibrate(const scalar R, const scalar h);


    // Member functions

        //- Level-set radius that gives the exact mean sphere volume for a
        //  sphere of radius R on cubic cells of size h (calibrated here on
        //  the first call for its R/h)
        scalar levelSetRadius(const scalar R, const scalar h) const;

        //- Whether R/h has a cached calibration
        bool calibrated(const scalar R, const scalar h) const;

        //- Cache the calibration ratio = R_ls/h of R/h, computed elsewhere
        //  (immersedBoundary::calibrateLevelSets shares the work of many
        //  radii between the ranks)
        void setCalibration(const scalar R, const scalar h, const scalar ratio);
};

} // End namespace Foam

#endif

// ************************************************************************* //
