/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
\*---------------------------------------------------------------------------*/

#include "immersedBoundary.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<Foam::immersedBoundary::load>
Foam::immersedBoundary::hydrodynamicLoads
(
    const volVectorField& U,
    const scalar rhoFluid
)
{
    const label n = particles_.size();
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();

    // Per particle, packed for ONE reduction:
    //   [4p+0] -sum w f V            (forcing force / rho)
    //   [4p+1] -sum w r x f V        (forcing torque / rho)
    //   [4p+2]  sum alpha u V        (inner fluid momentum / rho)
    //   [4p+3]  sum alpha r x u V    (inner fluid angular momentum / rho)
    //   [4p+4] (K_t, K_r, 0)/rho      (semi-implicit coupling coefficients)
    // (the same sums as innerMomenta(), packed into this one reduction)
    const label m = 5;
    vectorField sums(m*n, Zero);

    forAll(particles_, p)
    {
        vector& Ff = sums[m*p];
        vector& Tf = sums[m*p + 1];
        vector& M = sums[m*p + 2];
        vector& L = sums[m*p + 3];
        if (couplingCoeffs_.size() == n)
        {
            sums[m*p + 4] = couplingCoeffs_[p];
        }
        const vectorField& Ui = U.primitiveField();
        const vectorField& fi = forcing_.primitiveField();
        forEachCover
        (
            covers_[p],
            [&](const cover& cv)
            {
                const label celli = cv.cell;
                const vector r = C[celli] - imageCentres_[p][cv.image];
                const scalar w = cv.alpha/alphaSum_[celli];
                const vector f = fi[celli];
                Ff -= w*V[celli]*f;
                Tf -= w*V[celli]*(r ^ f);
                M += cv.alpha*V[celli]*Ui[celli];
                L += cv.alpha*V[celli]*(r ^ Ui[celli]);
            },
            C, V, Ui, fi, alphaSum_
        );
    }

    reduce(sums, sumOp<vectorField>());

    const scalar dt = mesh_.time().deltaTValue();
    const bool haveHistory = innerMomentum0Valid_ && innerMomentum0_.size() == n;

    List<load> loads(n);
    innerMomentumNew_.setSize(n);
    innerAngularMomentumNew_.setSize(n);
    forAll(loads, p)
    {
        // Kempe & Froehlich 2012, eqs. 11-12
        loads[p].force = rhoFluid*sums[m*p];
        loads[p].torque = rhoFluid*sums[m*p + 1];
        if (haveHistory)
        {
            loads[p].force +=
                rhoFluid*(sums[m*p + 2] - innerMomentum0_[p])/dt;
            loads[p].torque +=
                rhoFluid*(sums[m*p + 3] - innerAngularMomentum0_[p])/dt;
        }
        loads[p].dragCoeff = rhoFluid*sums[m*p + 4].x();
        loads[p].spinDragCoeff = rhoFluid*sums[m*p + 4].y();
        innerMomentumNew_[p] = sums[m*p + 2];
        innerAngularMomentumNew_[p] = sums[m*p + 3];
    }

    return loads;
}


void Foam::immersedBoundary::acceptLoads()
{
    innerMomentum0_ = innerMomentumNew_;
    innerAngularMomentum0_ = innerAngularMomentumNew_;
    innerMomentum0Valid_ = true;
}


// ************************************************************************* //
