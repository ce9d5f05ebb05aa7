// Pressure corrector (PISO/PIMPLE, optionally SIMPLEC-consistent).
// Everything the momentum equation holds explicitly, forcing included, is
// in HbyA, so its flux phiHbyA satisfies continuity after the correction.

// A and H: those of UEqn.H where it computed them with this U (the first
// corrector after the predictor, with particles), then released
volScalarField rAU(1.0/(tAU.valid() ? tAU() : UEqn.A()()));
tAU.clear();

// Immersed-boundary forcing, before the flux is taken: the forcing flux
// enters the pressure equation. It is added before constrainHbyA, which
// then still sets HbyA = U on the fixed-velocity patches.
tmp<volVectorField> tHbyA(rAU*(tHU.valid() ? tHU() : UEqn.H()()));
tHU.clear();
if (ib)
{
    if (pimple.consistent())
    {
        FatalErrorInFunction
            << "PIMPLE 'consistent yes' (SIMPLEC) is not supported with"
            << " particles: set 'consistent no' in system/fvSolution"
            << exit(FatalError);
    }
    ib->addForcingFlux(tHbyA.ref(), rAU);
}
volVectorField HbyA(constrainHbyA(tHbyA, U, p));

surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA)
  + fvc::interpolate(rAU)*fvc::ddtCorr(U, phi)
);

adjustPhi(phiHbyA, U, p);

tmp<volScalarField> rAtU(rAU);

if (pimple.consistent())
{
    rAtU = 1.0/max(1.0/rAU - UEqn.H1(), 0.1/rAU);
    phiHbyA +=
        fvc::interpolate(rAtU() - rAU)*fvc::snGrad(p)*mesh.magSf();
    HbyA -= (rAU - rAtU())*fvc::grad(p);
}

if (pimple.nCorrPISO() <= 1)
{
    tUEqn.clear();
}

// Pressure boundary conditions consistent with the flux
constrainPressure(p, U, phiHbyA, rAtU());

// Non-orthogonal pressure corrector loop
while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(rAtU(), p) == fvc::div(phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
    }
}

#include "continuityErrs.H"

// Explicit pressure relaxation for the momentum corrector
p.relax();

U = HbyA - rAtU*fvc::grad(p);
U.correctBoundaryConditions();
fvOptions.correct(U);
