/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Description
    The forcing of step 2 (immersedBoundary.H): the target velocity imposed
    on the solid cells, the implicit Brinkman penalty in the momentum
    predictor, the explicit direct forcing and its flux in the pressure
    equation.

\*---------------------------------------------------------------------------*/

#include "immersedBoundary.H"
#include "fvmSup.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedBoundary::imposeTargetVelocity(volVectorField& U)
{
    if (!innerMomentum0Valid_ || innerMomentum0_.size() != particles_.size())
    {
        innerMomenta(U, innerMomentum0_, innerAngularMomentum0_);
        innerMomentum0Valid_ = true;
    }

    // Make sure u^n is kept as the old-time field before U changes (the
    // old-time copy is otherwise created lazily, from the changed field,
    // by the first ddt(U))
    (void)U.oldTime();
    U.storeOldTimes();
    vectorField& Ui = U.primitiveFieldRef();
    for (const label celli : solidCells_)
    {
        Ui[celli] += alphaForcing_[celli]*(Utarget_[celli] - Ui[celli]);
    }
    U.correctBoundaryConditions();
}


void Foam::immersedBoundary::addPenalty
(
    fvVectorMatrix& UEqn,
    const volScalarField& A
)
{
    // fvm::Sp(beta, U) - beta u_t written into the solid cells only: the
    // same diagonal and source entries, without two whole-mesh fields and
    // a diagonal-only matrix per predictor
    const scalarField& V = mesh_.V();
    scalarField& diag = UEqn.diag();
    vectorField& source = UEqn.source();
    for (const label celli : solidCells_)
    {
        const scalar r = brinkmanRatio(alphaS_[celli], A[celli]);
        alphaForcing_[celli] = r/(1 + r);
        beta_[celli] = A[celli]*r;
        diag[celli] += V[celli]*beta_[celli];
        source[celli] += V[celli]*(beta_[celli]*Utarget_[celli]);
    }
    beta_.correctBoundaryConditions();
}


void Foam::immersedBoundary::solvePenalisedPredictor
(
    fvVectorMatrix& UEqn,
    const volScalarField& A,
    const volVectorField& gradp
)
{
    // fvMatrix::solve restores its diagonal and does not touch the source,
    // so these copies are all that the solve leaves changed
    vectorField source0(UEqn.source());
    scalarField diag0(solidCells_.size());
    {
        const scalarField& diag = UEqn.diag();
        forAll(solidCells_, k)
        {
            diag0[k] = diag[solidCells_[k]];
        }
    }

    addPenalty(UEqn, A);

    // '== -gradp' as fvMatrix's operator== adds it: source += V (-grad p)
    {
        const scalarField& V = mesh_.V();
        const vectorField& g = gradp.primitiveField();
        vectorField& source = UEqn.source();
        forAll(source, celli)
        {
            source[celli] += V[celli]*(-g[celli]);
        }
    }

    UEqn.solve();

    UEqn.source().transfer(source0);   // (the penalised source is not needed)
    scalarField& diag = UEqn.diag();
    forAll(solidCells_, k)
    {
        diag[solidCells_[k]] = diag0[k];
    }
}


void Foam::immersedBoundary::computeForcing
(
    const fvVectorMatrix& UEqn,
    const volScalarField& A,
    const volVectorField& H,
    const volVectorField& gradp
)
{
    for (const label celli : solidCells_)
    {
        forcing_[celli] =
            alphaForcing_[celli]
           *(A[celli]*Utarget_[celli] - H[celli] + gradp[celli]);
    }
    // Coupled (processor, cyclic) patch values carry the forcing across
    forcing_.correctBoundaryConditions();

    if (lineariseLoads_)
    {
        couplingCoefficients(UEqn, A);
    }
    else
    {
        couplingCoeffs_.clear();
    }
}


void Foam::immersedBoundary::addForcingFlux
(
    volVectorField& HbyA,
    const volScalarField& rAU
) const
{
    vectorField& H = HbyA.primitiveFieldRef();
    for (const label celli : solidCells_)
    {
        H[celli] += rAU[celli]*forcing_[celli];
    }
    HbyA.correctBoundaryConditions();
}


// ************************************************************************* //
