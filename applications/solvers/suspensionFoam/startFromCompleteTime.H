// startFrom latestTime: start from the latest complete time directory, an
// incomplete one (run killed while writing) is renamed T.incomplete with a
// warning; startFrom startTime at an incomplete one is refused
// (src/suspension/particleSuspension/selectCompleteTime.H). Before
// createTime.H, since Time already reads T/uniform/time.
Foam::selectCompleteTime(args);
