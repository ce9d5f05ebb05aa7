/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
\*---------------------------------------------------------------------------*/

#include "stepTimer.H"
#include "addToRunTimeSelectionTable.H"

#include <ctime>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(stepTimer, 0);
    addToRunTimeSelectionTable(functionObject, stepTimer, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

double Foam::functionObjects::stepTimer::cpuSeconds()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::stepTimer::stepTimer
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    writeFile(time_, name, typeName, dict),
    wall0_(std::chrono::steady_clock::now()),
    cpu0_(cpuSeconds())
{
    read(dict);
    if (Pstream::master())
    {
        writeCommented(file(), "Time");
        writeTabbed(file(), "wall/step");
        writeTabbed(file(), "cpu/step");
        file() << nl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::stepTimer::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);
    writeFile::read(dict);
    return true;
}


bool Foam::functionObjects::stepTimer::execute()
{
    const auto wall = std::chrono::steady_clock::now();
    const double cpu = cpuSeconds();
    if (Pstream::master())
    {
        writeCurrentTime(file());
        file()
            << tab << std::chrono::duration<double>(wall - wall0_).count()
            << tab << cpu - cpu0_ << nl;
    }
    wall0_ = wall;
    cpu0_ = cpu;
    return true;
}


bool Foam::functionObjects::stepTimer::write()
{
    return true;
}


// ************************************************************************* //
