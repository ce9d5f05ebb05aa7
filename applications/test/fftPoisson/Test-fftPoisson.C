/*---------------------------------------------------------------------------*\
  suspensionFoam: applications/test/fftPoisson/Test-fftPoisson.C

Description
    Manufactured-solution checks of the FFT pressure solver (src/fftPoisson,
    doc/pressureSolver.md) on the case's mesh, serial or -parallel:

      1. constant coefficient: fvm::laplacian(one, p) == fvc::laplacian(one, pExact),
         reference cell 0 set to pExact[0].  pExact is the exact discrete
         solution; solvers/pExact (FFTPCG, maxIter 1) must return it to
         1e-10 relative in ONE iteration (the direct solve);
      2. variable coefficient (gamma = 0.05 inside a sphere, 1 outside,
         like rAU at the immersed boundary): solvers/pVariable (FFTPCG) and
         solvers/pGAMG (GAMG), both to the same tolerance; each within
         1e-7 of pExact and of each other, FFTPCG in fewer than 60
         iterations.

    Prints PASS/FAIL lines; exit 1 on any failure.  Libraries from
    system/controlDict (libs ("libfftPoisson.so")).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    volScalarField p
    (
        IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );

    // A smooth periodic-in-x,z field plus a cell-order-independent
    // "rough" part (from the centres), so every wavenumber is exercised
    const boundBox& bb = mesh.bounds();
    const vector L = bb.span();
    volScalarField pExact("pExact", p);
    forAll(pExact, celli)
    {
        const vector& x = mesh.C()[celli];
        const scalar X = 2*constant::mathematical::pi*x.x()/L.x();
        const scalar Z = 2*constant::mathematical::pi*x.z()/L.z();
        const scalar Y = constant::mathematical::pi*x.y()/L.y();
        pExact[celli] =
            std::cos(X)*std::cos(Y) + 0.5*std::sin(2*Z + 1)*x.y()/L.y()
          + 0.1*std::sin(37*X + 11*Y + 23*Z);
    }
    pExact.correctBoundaryConditions();

    // Reference in cell 0 of the master, -1 elsewhere (as OpenFOAM's
    // setRefCell does; the needReference() inside is collective)
    const label refCell = (Pstream::master() ? 0 : -1);
    const scalar refValue =
        returnReduce
        (
            (Pstream::master() ? pExact[0] : 0.0), sumOp<scalar>()
        );

    label failures = 0;
    auto check = [&](const word& what, const bool ok, const scalar value)
    {
        Info<< (ok ? "PASS " : "FAIL ") << what << ": " << value << endl;
        if (!ok) ++failures;
    };
    auto relErr = [&](const volScalarField& a, const volScalarField& b)
    {
        return gMax(mag(a.primitiveField() - b.primitiveField())())
            /gMax(mag(b.primitiveField())());
    };

    // 1. Constant coefficient: one FFTPCG iteration is the exact solve
    {
        p = dimensionedScalar(p.dimensions(), Zero);
        const surfaceScalarField one
        (
            IOobject("one", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar("one", dimless, 1.0)
        );
        fvScalarMatrix pEqn
        (
            fvm::laplacian(one, p) == fvc::laplacian(one, pExact)
        );
        pEqn.setReference(refCell, refValue);
        solverPerformance perf = pEqn.solve(mesh.solverDict("pExact"));
        const scalar err = relErr(p, pExact);
        check("constant coefficient, 1 iteration, max |p - pExact|/max |pExact|",
              err < 1e-10, err);
        check("constant coefficient, iterations == 1",
              perf.nIterations() == 1, perf.nIterations());
    }

    // 2. Variable coefficient: FFT-preconditioned CG and GAMG
    {
        const point c = bb.midpoint();
        const scalar R = 0.2*cmptMin(L);
        volScalarField gamma
        (
            IOobject("gamma", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar("one", dimless, 1.0)
        );
        forAll(gamma, celli)
        {
            if (mag(mesh.C()[celli] - c) < R) gamma[celli] = 0.05;
        }
        gamma.correctBoundaryConditions();
        const surfaceScalarField gammaf(fvc::interpolate(gamma));

        volScalarField pFFT("pFFT", p), pGAMG("pGAMG", p);
        label iterFFT = 0;
        for (volScalarField* f : {&pFFT, &pGAMG})
        {
            volScalarField& q = *f;
            q = dimensionedScalar(q.dimensions(), Zero);
            fvScalarMatrix qEqn
            (
                fvm::laplacian(gammaf, q) == fvc::laplacian(gammaf, pExact)
            );
            qEqn.setReference(refCell, refValue);
            const bool isFFT = (f == &pFFT);
            solverPerformance perf =
                qEqn.solve(mesh.solverDict(isFFT ? "pVariable" : "pGAMG"));
            if (isFFT) iterFFT = perf.nIterations();
            check(word(isFFT ? "FFTPCG" : "GAMG")
                + " variable coefficient, max |p - pExact|/max |pExact|",
                  relErr(q, pExact) < 1e-7, relErr(q, pExact));
        }
        check("variable coefficient, FFTPCG vs GAMG", relErr(pFFT, pGAMG) < 1e-7,
              relErr(pFFT, pGAMG));
        check("variable coefficient, FFTPCG iterations < 60", iterFFT < 60,
              iterFFT);
    }

    Info<< (failures ? "FAILED" : "ALL PASSED") << endl;
    return failures ? 1 : 0;
}
