// The run controls, checked at the start and again every step (controlDict
// and fvSolution are re-read during a run, readTimeControls.H and
// pimpleControl::read, so an edit is checked too).
// - system/controlDict: a step that is not positive would reach the
//   immersed boundary and the DEM as deltaT <= 0 (the forcing divides by
//   it: SIGFPE; libdem throws), and setDeltaT.H turns maxCo <= 0 or
//   maxDeltaT <= 0 into such a step.
// - system/fvSolution PIMPLE: nOuterCorrectors 0 skips the fluid solve and
//   nCorrectors 0 the pressure equation, and the run would go on without
//   a word, the flow never made divergence-free.
{
    const auto mustBePositive =
        [](const dictionary& dict, const word& key, const scalar value)
    {
        if (!(value > 0) || !std::isfinite(value))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in " << dict.name() << " = "
                << value << " must be > 0" << exit(FatalIOError);
        }
    };
    const dictionary& controls = runTime.controlDict();
    mustBePositive(controls, "deltaT", controls.get<scalar>("deltaT"));
    if (adjustTimeStep)
    {
        // (adjustTimeStep yes: deltaT = min(maxCo/Co deltaT, maxDeltaT))
        mustBePositive(controls, "maxCo", maxCo);
        mustBePositive(controls, "maxDeltaT", maxDeltaT);
    }
    mustBePositive(pimple.dict(), "nOuterCorrectors", pimple.nCorrPIMPLE());
    mustBePositive(pimple.dict(), "nCorrectors", pimple.nCorrPISO());
}
