/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
\*---------------------------------------------------------------------------*/

#include "levelSetSolidFraction.H"
#include "mathematicalConstants.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

Foam::scalar Foam::levelSetSolidFraction::meanVolumeError
(
    const scalar R,
    const scalar Rls,
    const scalar h,
    const label nSamples
)
{
    // Lattice of corners i*h around the sphere; cells are the unit cubes.
    const label n = label(std::ceil(Rls/h)) + 2;
    const label m = 2*n + 1;

    scalar sumVolume = 0;
    for (label s = 0; s < nSamples; ++s)
    {
        // Deterministic low-discrepancy offsets within one cell
        // (golden-ratio sequence), so the calibration is reproducible
        const scalar g1 = 0.7548776662466927, g2 = 0.5698402909980532;
        const point c
        (
            h*std::fmod(0.5 + s*g1, 1.0),
            h*std::fmod(0.5 + s*g2, 1.0),
            h*std::fmod(0.5 + s*(g1 + g2), 1.0)
        );

        // Signed distance at every corner of the lattice
        List<scalar> phi(m*m*m);
        for (label i = 0; i < m; ++i)
        for (label j = 0; j < m; ++j)
        for (label k = 0; k < m; ++k)
        {
            const point x((i - n)*h, (j - n)*h, (k - n)*h);
            phi[(i*m + j)*m + k] = mag(x - c) - Rls;
        }

        scalar alphaSum = 0;
        for (label i = 0; i < m - 1; ++i)
        for (label j = 0; j < m - 1; ++j)
        for (label k = 0; k < m - 1; ++k)
        {
            // corner c = (a, b, d) in binary
            alphaSum += cornerFraction
            (
                8,
                [&](const label c)
                {
                    const label a = c >> 2, b = (c >> 1) & 1, d = c & 1;
                    return phi[((i + a)*m + (j + b))*m + (k + d)];
                }
            );
        }
        sumVolume += alphaSum*h*h*h;
    }

    const scalar exact = 4.0/3.0*constant::mathematical::pi*R*R*R;
    return sumVolume/nSamples/exact - 1;
}


Foam::scalar Foam::levelSetSolidFraction::calibrate
(
    const scalar R,
    const scalar h
)
{
    // Secant iteration on the level-set radius (in units of h)
    const scalar r = R/h;
    scalar x0 = r, x1 = r*1.02;
    scalar f0 = meanVolumeError(r, x0, 1.0);
    scalar f1 = meanVolumeError(r, x1, 1.0);
    for (label iter = 0; iter < 20 && mag(f1) > 1e-6; ++iter)
    {
        const scalar x2 = x1 - f1*(x1 - x0)/(f1 - f0);
        x0 = x1; f0 = f1;
        x1 = x2; f1 = meanVolumeError(r, x1, 1.0);
    }
    return x1;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::levelSetSolidFraction::levelSetRadius
(
    const scalar R,
    const scalar h
) const
{
    // Cache per R/h to 1e-6 (polydisperse packings have many radii, but
    // the calibration is cheap and computed once per particle at most)
    const label k = key(R, h);
    const auto iter = calibration_.cfind(k);
    if (iter.found())
    {
        return iter()*h;
    }
    const scalar ratio = calibrate(R, h);
    calibration_.set(k, ratio);
    return ratio*h;
}


bool Foam::levelSetSolidFraction::calibrated
(
    const scalar R,
    const scalar h
) const
{
    return calibration_.found(key(R, h));
}


void Foam::levelSetSolidFraction::setCalibration
(
    const scalar R,
    const scalar h,
    const scalar ratio
)
{
    calibration_.set(key(R, h), ratio);
}


// ************************************************************************* //
