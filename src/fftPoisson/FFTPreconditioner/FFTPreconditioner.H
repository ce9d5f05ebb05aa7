/*---------------------------------------------------------------------------*\
  suspensionFoam: src/fftPoisson/FFTPreconditioner/FFTPreconditioner.H

Class
    Foam::FFTPreconditioner

Description
    Preconditioner "FFT": the direct inverse of the constant-coefficient
    Laplacian on the periodic-wall box (fftPoissonMesh), scaled to the
    matrix (doc/pressureSolver.md, eqs. (6)-(8)):

        M = c L + d e_r e_r^T

    L: the geometric 7-point operator (face coefficients |Sf|/|d|), c: the
    matrix's largest face coefficient over the geometric one (the fluid's
    rAU where the immersed boundary lowers it), d e_r: the pressure
    reference, found as the one row whose sum (A 1) is not zero
    (fvMatrix::setReference doubles that diagonal).  M^-1 by
    Sherman-Morrison on the singular L, eq. (8).  When the matrix is the
    constant-coefficient Laplacian, M = A and one CG iteration is exact.

    Other row sums (fixed-value patches): M = c L + mean(A 1) I instead,
    still symmetric and of the matrix's sign, a weaker preconditioner.

    Usable with any CG:  p { solver PCG; preconditioner FFT; ... }
    (FFTPCG is the same with this preconditioner built in.)

\*---------------------------------------------------------------------------*/

#ifndef FFTPreconditioner_H
#define FFTPreconditioner_H

#include "lduMatrix.H"

namespace Foam
{

class fftPoissonMesh;

class FFTPreconditioner
:
    public lduMatrix::preconditioner
{
    // Private data

        const fftPoissonMesh& fft_;

        //- Face coefficients c |Sf|/|d| per direction
        vector a_;

        //- Diagonal shift (several non-zero row sums)
        scalar shift_;

        //- Pressure reference: the one non-zero row sum d at cell r
        bool reference_;
        label refCell_;      // local index, -1 if on another rank
        scalar refDiag_;

        static const fftPoissonMesh& lookupMesh
        (
            const lduMatrix::solver& sol,
            const dictionary& controls
        );


public:

    TypeName("FFT");


    // Constructors

        FFTPreconditioner
        (
            const lduMatrix::solver& sol,
            const dictionary& solverControls
        );


    //- Destructor
    virtual ~FFTPreconditioner() = default;


    // Member Functions

        virtual void precondition
        (
            solveScalarField& wA,
            const solveScalarField& rA,
            const direction cmpt = 0
        ) const;

        //- The scale c and the reference (for the log)
        const vector& faceCoeffs() const { return a_; }
        bool hasReference() const { return reference_; }
        scalar shift() const { return shift_; }
};

} // End namespace Foam

#endif
