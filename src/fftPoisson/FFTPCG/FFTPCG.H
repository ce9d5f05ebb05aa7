/*---------------------------------------------------------------------------*\
  suspensionFoam: src/fftPoisson/FFTPCG/FFTPCG.H

Class
    Foam::FFTPCG

Description
    Conjugate gradient preconditioned with the FFT direct solver of the
    constant-coefficient Laplacian (FFTPreconditioner): exact in one
    iteration when the matrix is that Laplacian (uniform rAU), a few
    iterations where the immersed boundary changes rAU; always to the
    tolerance/relTol asked, like GAMG (doc/pressureSolver.md).

    system/fvSolution:
        p
        {
            solver          FFTPCG;
            tolerance       1e-8;
            relTol          0.01;
            // redistribute yes;    // decomposition other than y slabs
            // fftwPlanner  measure; // faster FFTs, not bit-reproducible
        }
    and in system/controlDict:  libs ("libfftPoisson.so");

    Equivalent to  solver PCG; preconditioner FFT;

\*---------------------------------------------------------------------------*/

#ifndef FFTPCG_H
#define FFTPCG_H

#include "lduMatrix.H"

namespace Foam
{

class FFTPCG
:
    public lduMatrix::solver
{
public:

    TypeName("FFTPCG");


    // Constructors

        FFTPCG
        (
            const word& fieldName,
            const lduMatrix& matrix,
            const FieldField<Field, scalar>& interfaceBouCoeffs,
            const FieldField<Field, scalar>& interfaceIntCoeffs,
            const lduInterfaceFieldPtrsList& interfaces,
            const dictionary& solverControls
        );


    //- Destructor
    virtual ~FFTPCG() = default;


    // Member Functions

        virtual solverPerformance solve
        (
            scalarField& psi,
            const scalarField& source,
            const direction cmpt = 0
        ) const;
};

} // End namespace Foam

#endif
