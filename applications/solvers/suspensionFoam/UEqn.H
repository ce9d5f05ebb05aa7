// Momentum predictor.
// With particles (immersedBoundary.H): the predictor is solved with the
// forcing as an implicit penalty towards the particles' rigid-body
// velocity; then the explicit forcing f of the unpenalised equation is set
// from the predicted velocity, and pEqn.H adds rAU f to HbyA, so the
// forcing flux is part of the pressure equation.

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(U) + fvm::div(phi, U)
  + turbulence->divDevReff(U)
 ==
    fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

fvOptions.constrain(UEqn);

// (computed once: the forcing needs the gradient the predictor used)
const volVectorField gradp(fvc::grad(p));

// With particles, A = UEqn.A() and H = UEqn.H() at the predicted velocity
// are computed once: the penalty needs A, the forcing A and H, and the first
// pressure corrector (pEqn.H) the same two fields, U being unchanged until
// then. H is a pass over every face, three components.
tmp<volScalarField> tAU;
tmp<volVectorField> tHU;
if (ib)
{
    tAU = UEqn.A();
}

if (pimple.momentumPredictor())
{
    if (ib)
    {
        ib->solvePenalisedPredictor(UEqn, tAU(), gradp);
    }
    else
    {
        solve(UEqn == -gradp);
    }

    fvOptions.correct(U);
}

if (ib)
{
    tHU = UEqn.H();
    ib->computeForcing(UEqn, tAU(), tHU(), gradp);
}
