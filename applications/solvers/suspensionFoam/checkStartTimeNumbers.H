// The start time's ascii fields (0/U with 'uniform (1e400 0 0)'), checked
// like the dictionaries in checkInputNumbers.H before createFields.H reads
// them
Foam::checkDirNumberRange(runTime.timePath());
