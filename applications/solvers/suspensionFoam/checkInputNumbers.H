// Numbers that overflow a double (1e400) in system/ or constant/: a
// FatalIOError naming file, line, keyword and value, before OpenFOAM's
// tokenizer reads them and dies with SIGFPE (src/suspension/
// particleSuspension/checkNumberRange.H). The undecomposed case holds the
// dictionaries in parallel as well.
Foam::checkCaseNumberRange(args.rootPath()/args.globalCaseName());
