/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Function
    Foam::selectCompleteTime

Description
    Before Time is constructed: make 'startFrom latestTime' start from the
    latest COMPLETE time directory, and refuse 'startFrom startTime' at an
    incomplete one.

    Why: a run killed while writing leaves a time directory with truncated
    or missing files; OpenFOAM picks it as the latest time and the restart
    then fails on a truncated field (or, for uniform/time, already in the
    Time constructor) until the user removes it by hand.

    A time directory T that is not the case's earliest time is incomplete
    when
      - it holds no field file and no uniform/time (killed right after
        mkdir), or
      - T/uniform/time exists (OpenFOAM writes it first, so the solver wrote
        T) and an OpenFOAM file in it (the files of T and T/uniform/time) is
        empty or does not end with the end divider '// ***...*** //' that
        OpenFOAM writes last (truncated), or U, p or phi is missing, or the
        particles' restart state
        uniform/suspension/{dem.checkpoint,immersedBoundary.state} is
        missing in a case with constant/suspensionProperties (unless
        'reseedParticles yes;' asks for new particles).
    A time directory that the user made (no uniform/time, e.g. a copy of 0/,
    whose files need not end with the divider) is left to the solver's own
    checks. Compressed fields (.gz) are taken
    as written.

    startFrom latestTime: an incomplete latest time directory is renamed
    T.incomplete (not a time name, so OpenFOAM ignores it; nothing is
    deleted) with a warning that names what is missing, until the latest one
    is complete. The run then writes T anew. In parallel the ranks decide
    together (processorN/T).

    Header-only, so that it needs no library.

\*---------------------------------------------------------------------------*/

#ifndef selectCompleteTime_H
#define selectCompleteTime_H

#include "argList.H"
#include "IFstream.H"
#include "dictionary.H"
#include "instant.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "Time.H"

#include <fstream>
#include <string>

namespace Foam
{

//- Why an OpenFOAM file is not completely written ("" when it is, or when
//  it is not an OpenFOAM file)
inline std::string incompleteFoamFile(const fileName& path)
{
    std::ifstream is(path.c_str(), std::ios::binary);
    if (!is) return "cannot be read";
    is.seekg(0, std::ios::end);
    const std::streamoff size = is.tellg();
    if (size <= 0) return "is empty";
    const std::streamoff headLen = std::min<std::streamoff>(size, 4096);
    std::string head(headLen, '\0');
    is.seekg(0);
    is.read(&head[0], headLen);
    const bool foam =
        head.compare(0, 2, "/*") == 0 || head.find("FoamFile") != std::string::npos;
    if (!foam) return "";
    const std::streamoff tailLen = std::min<std::streamoff>(size, 200);
    std::string tail(tailLen, '\0');
    is.seekg(size - tailLen);
    is.read(&tail[0], tailLen);
    const auto last = tail.find_last_not_of(" \t\r\n");
    const std::string divider("*** //");
    if
    (
        last == std::string::npos || last + 1 < divider.size()
     || tail.compare(last + 1 - divider.size(), divider.size(), divider) != 0
     || tail.rfind("// ***") == std::string::npos
    )
    {
        return "is truncated (no end divider)";
    }
    return "";
}


//- Why the time directory is incomplete ("" when complete)
inline std::string incompleteTimeDir
(
    const fileName& caseDir,
    const fileName& timeDir,
    const bool needParticleState
)
{
    const fileName dir(caseDir/timeDir);
    const fileNameList files(readDir(dir, fileName::FILE));
    const bool solverWritten = isFile(dir/"uniform"/"time");
    if (files.empty() && !solverWritten)
    {
        return "it holds no field file";
    }
    if (!solverWritten)
    {
        return "";
    }
    for (const fileName& f : files)
    {
        if (f.hasExt("gz")) continue;
        const std::string why(incompleteFoamFile(dir/f));
        if (!why.empty()) return f + " " + why;
    }
    {
        const std::string why(incompleteFoamFile(dir/"uniform"/"time"));
        if (!why.empty()) return "uniform/time " + why;
    }
    for (const word field : {"U", "p", "phi"})
    {
        if (!isFile(dir/field) && !isFile(dir/field + ".gz"))
        {
            return field + " is missing";
        }
    }
    if (needParticleState)
    {
        for (const word f : {"dem.checkpoint", "immersedBoundary.state"})
        {
            if (!isFile(dir/"uniform"/"suspension"/f))
            {
                return "uniform/suspension/" + f + " is missing";
            }
        }
    }
    return "";
}


//- Before createTime.H: see the file's description
inline void selectCompleteTime(const argList& args)
{
    const fileName rootCase(args.rootPath()/args.globalCaseName());
    const fileName caseDir(args.path());

    // controlDict as a plain dictionary (Time does not exist yet)
    dictionary controlDict;
    {
        IFstream is(rootCase/"system"/"controlDict");
        if (!is.good()) return;       // Time's own error names the file
        controlDict.read(is);
        controlDict.name() = is.name();   // for the messages
    }
    const word startFrom(controlDict.getOrDefault<word>("startFrom", "startTime"));

    bool needParticleState = false;
    {
        const fileName propsPath(rootCase/"constant"/"suspensionProperties");
        if (isFile(propsPath))
        {
            IFstream is(propsPath);
            const dictionary props(is);
            needParticleState = !props.getOrDefault<bool>("reseedParticles", false);
        }
    }

    // Sorted time directories; findTimes lists 'constant' first (as 0)
    DynamicList<instant> times;
    for (const instant& t : Time::findTimes(caseDir))
    {
        if (t.name() != "constant") times.append(t);
    }

    if (startFrom == "startTime")
    {
        const scalar t0 = controlDict.get<scalar>("startTime");
        std::string why;
        word name;
        for (label i = 1; i < times.size(); ++i)
        {
            if (mag(times[i].value() - t0) <= 1e-12*max(scalar(1), mag(t0)))
            {
                name = times[i].name();
                why = incompleteTimeDir(caseDir, name, needParticleState);
            }
        }
        bool bad = !why.empty();
        reduce(bad, orOp<bool>());
        if (bad)
        {
            FatalIOErrorInFunction(controlDict)
                << "startFrom startTime: the time directory "
                << (why.empty() ? string("(on another rank)") : string(caseDir/name))
                << " is incomplete: " << why.c_str()
                << " (a run killed while writing?). Start from an earlier"
                << " time, or use 'startFrom latestTime;' to start from the"
                << " latest complete one" << exit(FatalIOError);
        }
        return;
    }
    if (startFrom != "latestTime")
    {
        return;
    }

    // The ranks agree on the latest time that is complete on all of them
    while (true)
    {
        scalar latest = times.size() > 1 ? times.last().value() : -GREAT;
        reduce(latest, maxOp<scalar>());
        if (latest == -GREAT)
        {
            return;                   // no time but the earliest
        }
        const bool here =
            times.size() > 1
         && mag(times.last().value() - latest) <= 1e-12*max(scalar(1), mag(latest));
        const word name(here ? times.last().name() : word::null);
        std::string why =
            here
          ? incompleteTimeDir(caseDir, name, needParticleState)
          : std::string("missing on this rank");
        bool bad = !why.empty();
        reduce(bad, orOp<bool>());
        if (!bad)
        {
            if (times.size() > 1)
            {
                Info<< "selectCompleteTime: starting from the latest complete"
                    << " time directory " << name << nl << endl;
            }
            return;
        }
        if (here)
        {
            fileName aside(caseDir/name + ".incomplete");
            for (label k = 1; exists(aside); ++k)
            {
                aside = caseDir/name + ".incomplete." + Foam::name(k);
            }
            if (!mv(caseDir/name, aside))
            {
                FatalErrorInFunction
                    << "startFrom latestTime: the latest time directory "
                    << caseDir/name << " is incomplete (" << why.c_str()
                    << ") and cannot be renamed to " << aside
                    << exit(FatalError);
            }
            // Every rank says what it found (the parallel log shows the master)
            WarningInFunction
                << "startFrom latestTime: time directory "
                << caseDir/name << " is incomplete: " << why.c_str()
                << " (a run killed while writing?); renamed to "
                << aside.name() << " (kept, not read) and the run starts from"
                << " the latest complete time directory instead" << nl << endl;
            times.remove();
        }
    }
}

} // End namespace Foam

#endif
