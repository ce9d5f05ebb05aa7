// Start-up sub-steps (controlDict 'startUpSubSteps N', default 1: none).
// The first time step of a run from its initial conditions (time index 0)
// is taken as N equal steps, the later ones are the controls' deltaT.
// Backward Euler keeps a fraction 1/(1 + x) of a mode that decays by e^-x
// over the step: after an impulsive start (a particle moving through fluid
// at rest) a step of many response times leaves its fast modes far from
// decayed, whatever the coupling (doc/immersedBoundary.md, "Start-up
// sub-steps"; Rannacher 1984, Numer. Math. 43, 309-327: smaller implicit
// steps at the start for non-smooth initial data). A run continued from a
// written time inside the start-up step takes the rest of its sub-steps.
const label startUpSubSteps
(
    runTime.controlDict().getOrDefault<label>("startUpSubSteps", 1)
);
if (startUpSubSteps < 1 || startUpSubSteps > 1000)
{
    FatalIOErrorInFunction(runTime.controlDict())
        << "Entry 'startUpSubSteps' in " << runTime.controlDict().name()
        << " = " << startUpSubSteps << " must be in [1, 1000]"
        << exit(FatalIOError);
}

// The step that is split: the first one the time controls set; on a
// restart the time's deltaT is the last (sub-)step's, so the fixed step is
// read again (adjustable: the sub-step restored, times N)
const scalar startUpDeltaT
(
    runTime.timeIndex() == 0 ? runTime.deltaTValue()
  : adjustTimeStep ? startUpSubSteps*runTime.deltaTValue()
  : runTime.controlDict().get<scalar>("deltaT")
);

// The loop's test (runTime.run(): endTime - deltaT/2 not yet reached) must
// see the sub-step, so that a run may end inside the start-up step
if (startUpSubSteps > 1 && runTime.timeIndex() < startUpSubSteps)
{
    runTime.setDeltaT(startUpDeltaT/startUpSubSteps, false);
}
