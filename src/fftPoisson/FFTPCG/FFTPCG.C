/*---------------------------------------------------------------------------*\
  suspensionFoam: src/fftPoisson/FFTPCG/FFTPCG.C

    The conjugate-gradient iteration as OpenFOAM's PCG (same residual
    norm, normFactor and convergence test, so tolerance and relTol mean
    what they mean for GAMG), with the FFT preconditioner built in.
\*---------------------------------------------------------------------------*/

#include "FFTPCG.H"
#include "FFTPreconditioner.H"
#include "fftPoissonMesh.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(FFTPCG, 0);

    lduMatrix::solver::addsymMatrixConstructorToTable<FFTPCG>
        addFFTPCGSymMatrixConstructorToTable_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::FFTPCG::FFTPCG
(
    const word& fieldName,
    const lduMatrix& matrix,
    const FieldField<Field, scalar>& interfaceBouCoeffs,
    const FieldField<Field, scalar>& interfaceIntCoeffs,
    const lduInterfaceFieldPtrsList& interfaces,
    const dictionary& solverControls
)
:
    lduMatrix::solver
    (
        fieldName,
        matrix,
        interfaceBouCoeffs,
        interfaceIntCoeffs,
        interfaces,
        solverControls
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::solverPerformance Foam::FFTPCG::solve
(
    scalarField& psiS,
    const scalarField& sourceS,
    const direction cmpt
) const
{
    solverPerformance solverPerf(typeName, fieldName_);

    // DP build: solveScalar == scalar
    solveScalarField& psi = psiS;
    const solveScalarField& source = sourceS;

    const label nCells = psi.size();

    solveScalarField pA(nCells);
    solveScalarField wA(nCells);

    solveScalar wArA = solverPerf.great_;
    solveScalar wArAold = wArA;

    matrix_.Amul(wA, psi, interfaceBouCoeffs_, interfaces_, cmpt);
    solveScalarField rA(source - wA);

    const solveScalar normFactor = this->normFactor(psi, source, wA, pA);

    solverPerf.initialResidual() =
        gSumMag(rA, matrix().mesh().comm())/normFactor;
    solverPerf.finalResidual() = solverPerf.initialResidual();

    if
    (
        minIter_ > 0
     || !solverPerf.checkConvergence(tolerance_, relTol_)
    )
    {
        const FFTPreconditioner precon(*this, controlDict_);

        do
        {
            wArAold = wArA;

            precon.precondition(wA, rA, cmpt);

            wArA = gSumProd(wA, rA, matrix().mesh().comm());

            if (solverPerf.nIterations() == 0)
            {
                pA = wA;
            }
            else
            {
                const solveScalar beta = wArA/wArAold;
                forAll(pA, celli)
                {
                    pA[celli] = wA[celli] + beta*pA[celli];
                }
            }

            matrix_.Amul(wA, pA, interfaceBouCoeffs_, interfaces_, cmpt);

            const solveScalar wApA = gSumProd(wA, pA, matrix().mesh().comm());

            if (solverPerf.checkSingularity(mag(wApA)/normFactor)) break;

            const solveScalar alpha = wArA/wApA;
            forAll(psi, celli)
            {
                psi[celli] += alpha*pA[celli];
                rA[celli] -= alpha*wA[celli];
            }

            solverPerf.finalResidual() =
                gSumMag(rA, matrix().mesh().comm())/normFactor;

        } while
        (
            (
                ++solverPerf.nIterations() < maxIter_
             && !solverPerf.checkConvergence(tolerance_, relTol_)
            )
         || solverPerf.nIterations() < minIter_
        );

        if (debug)
        {
            const fftPoisson::stageTimes& t =
                fftPoissonMesh::New
                (
                    refCast<const fvMesh>(matrix().mesh().thisDb()),
                    controlDict_, fieldName_
                ).times();
            Info<< "FFTPCG: accumulated over " << t.solves
                << " FFT solves: fft " << t.fft << " s, transpose "
                << t.transpose << " s, tridiagonal " << t.tridiagonal
                << " s" << endl;
        }
    }

    return solverPerf;
}


// ************************************************************************* //
