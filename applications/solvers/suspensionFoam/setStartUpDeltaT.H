// Start-up sub-steps (createStartUpSubSteps.H): steps 1..N of the run are
// startUpDeltaT/N, step N + 1 goes back to startUpDeltaT (with
// adjustTimeStep: no more than the Courant bound of setDeltaT.H)
if (startUpSubSteps > 1 && runTime.timeIndex() <= startUpSubSteps)
{
    const scalar subStep = startUpDeltaT/startUpSubSteps;
    if (runTime.timeIndex() < startUpSubSteps)
    {
        runTime.setDeltaT(subStep, false);
        Info<< "start-up sub-step " << runTime.timeIndex() + 1 << " of "
            << startUpSubSteps << ": deltaT = " << subStep << endl;
    }
    else
    {
        const scalar courantBound =
            adjustTimeStep
          ? min(maxCo/(CoNum + SMALL)*subStep, maxDeltaT)
          : GREAT;
        runTime.setDeltaT(min(startUpDeltaT, courantBound), false);
        Info<< "start-up sub-steps done: deltaT = " << runTime.deltaTValue()
            << endl;
    }
}
