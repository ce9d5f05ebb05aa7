/*---------------------------------------------------------------------------*\
  suspensionFoam: src/fftPoisson/FFTPreconditioner/FFTPreconditioner.C
  (equation numbers: doc/pressureSolver.md)
\*---------------------------------------------------------------------------*/

#include "FFTPreconditioner.H"
#include "fftPoissonMesh.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(FFTPreconditioner, 0);

    lduMatrix::preconditioner::
        addsymMatrixConstructorToTable<FFTPreconditioner>
        addFFTPreconditionerSymMatrixConstructorToTable_;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::fftPoissonMesh& Foam::FFTPreconditioner::lookupMesh
(
    const lduMatrix::solver& sol,
    const dictionary& controls
)
{
    const fvMesh* meshPtr = dynamic_cast<const fvMesh*>(&sol.matrix().mesh());
    if (!meshPtr)
    {
        FatalErrorInFunction
            << "solver for " << sol.fieldName() << " (system/fvSolution):"
            << " the FFT preconditioner needs the matrix of a finite-volume"
            << " mesh (not a GAMG coarse level or a non-fvMesh matrix)."
            << exit(FatalError);
    }
    return fftPoissonMesh::New(*meshPtr, controls, sol.fieldName());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::FFTPreconditioner::FFTPreconditioner
(
    const lduMatrix::solver& sol,
    const dictionary& solverControls
)
:
    lduMatrix::preconditioner(sol),
    fft_(lookupMesh(sol, solverControls)),
    a_(Zero),
    shift_(0),
    reference_(false),
    refCell_(-1),
    refDiag_(0)
{
    const lduMatrix& A = sol.matrix();

    if (!A.hasUpper() && !A.hasLower())
    {
        FatalErrorInFunction
            << "solver for " << sol.fieldName() << ": the matrix is diagonal;"
            << " the FFT preconditioner is for the Laplacian of a pressure"
            << " equation." << exit(FatalError);
    }

    // Scale c, eq. (6): face coefficient over the geometric |Sf|/|d| of
    // its direction, the largest in magnitude (with its sign: OpenFOAM's
    // Laplacian has positive off-diagonals and a negative diagonal).  The
    // constant-coefficient operator gives one c; where the immersed
    // boundary lowers rAU the largest is the fluid's.  CG is invariant to
    // the scale of M, so only the direction ratios (geometry) matter there.
    // (the faces' directions are the mesh's, found once: this loop runs in
    // every solve)
    const scalarField& upper = A.upper();
    const List<direction>& faceDir = fft_.faceDirections();
    const scalar geometry[3] =
        {fft_.faceGeometry(0), fft_.faceGeometry(1), fft_.faceGeometry(2)};
    scalar cMax = -GREAT, cMin = GREAT;
    forAll(upper, facei)
    {
        const scalar c = upper[facei]/geometry[faceDir[facei]];
        cMax = max(cMax, c);
        cMin = min(cMin, c);
    }
    reduce(cMax, maxOp<scalar>());
    reduce(cMin, minOp<scalar>());
    const scalar c = (mag(cMax) >= mag(cMin) ? cMax : cMin);
    if (mag(c) < VSMALL)
    {
        FatalErrorInFunction
            << "solver for " << sol.fieldName() << ": all face coefficients"
            << " are zero." << exit(FatalError);
    }
    for (direction d = 0; d < 3; ++d)
    {
        a_[d] = c*fft_.faceGeometry(d);
    }

    // Row sums A 1, eq. (7): zero for the Laplacian with zero-gradient
    // walls and cyclic x, z (interfaces included); the one non-zero row is
    // the pressure reference (fvMatrix::setReference adds diag to diag)
    solveScalarField ones(A.diag().size(), 1.0);
    solveScalarField rowSum(A.diag().size());
    A.Amul
    (
        rowSum, tmp<solveScalarField>(ones), sol.interfaceBouCoeffs(),
        sol.interfaces(), 0
    );

    const scalarField& diag = A.diag();
    label nNonZero = 0;
    forAll(rowSum, celli)
    {
        if (mag(rowSum[celli]) > 1e-8*mag(diag[celli]))
        {
            ++nNonZero;
            refCell_ = celli;
        }
    }
    const label nGlobal = returnReduce(nNonZero, sumOp<label>());

    if (nGlobal == 1)
    {
        reference_ = true;
        if (nNonZero == 0) refCell_ = -1;
        refDiag_ = returnReduce
        (
            (refCell_ >= 0 ? rowSum[refCell_] : 0.0),
            sumOp<scalar>()
        );
    }
    else
    {
        refCell_ = -1;
        if (nGlobal > 1)
        {
            shift_ = gSum(rowSum)/fft_.nTotal();
        }
    }

    if (debug)
    {
        Info<< "FFTPreconditioner: c = " << c << ", a = " << a_
            << ", reference " << reference_ << " (d = " << refDiag_
            << "), shift " << shift_ << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::FFTPreconditioner::precondition
(
    solveScalarField& wA,
    const solveScalarField& rA,
    const direction
) const
{
    if (!reference_)
    {
        // (c L + shift I)^-1, or the pseudo-inverse when shift = 0
        fft_.solve(a_, shift_, rA, wA);
        return;
    }

    // Eq. (8): M z = r with M = c L + d e_r e_r^T, 1^T L = 0.  Summing the
    // rows gives d z_r = sum(r); then c L z = r - sum(r) e_r has a zero
    // sum, so z = L^+(...)/c + const, the constant fixing z_r.
    const solveScalar sumR = gSum(rA);
    solveScalarField r(rA);
    if (refCell_ >= 0)
    {
        r[refCell_] -= sumR;
    }
    fft_.solve(a_, 0, r, wA);

    const solveScalar z0r = returnReduce
    (
        (refCell_ >= 0 ? wA[refCell_] : solveScalar(0)),
        sumOp<solveScalar>()
    );
    const solveScalar add = sumR/refDiag_ - z0r;
    forAll(wA, celli)
    {
        wA[celli] += add;
    }
}


// ************************************************************************* //
