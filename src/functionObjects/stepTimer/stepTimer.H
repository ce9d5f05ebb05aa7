/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::stepTimer

Description
    Wall-clock and CPU time of every time step, to the microsecond, written
    by the master to postProcessing/<name>/<startTime>/stepTimer.dat:

        # Time  wall/step [s]  cpu/step [s]

    OpenFOAM v1912's timeInfo has the same columns, but its clock time is
    whole seconds and its CPU time 10 ms ticks: 2 % of a step of 0.5 s,
    too coarse for per-step statistics such as the median step of a
    benchmark (benchmarks/ibmOverhead). Here the wall time is
    std::chrono::steady_clock and the CPU time the process's
    (CLOCK_PROCESS_CPUTIME_ID), both between consecutive calls of
    execute(), i.e. one whole step including the function objects and the
    writes. The first row of a run also holds the start-up since the
    object was constructed.

    Works with any solver (pimpleFoam too):

    \verbatim
    stepTime
    {
        type    stepTimer;
        libs    (suspensionFunctionObjects);
    }
    \endverbatim

SourceFiles
    stepTimer.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_stepTimer_H
#define functionObjects_stepTimer_H

#include "timeFunctionObject.H"
#include "writeFile.H"

#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class stepTimer
:
    public timeFunctionObject,
    public writeFile
{
    // Private data

        //- Wall clock and process CPU time at the last call
        std::chrono::steady_clock::time_point wall0_;
        double cpu0_;

    // Private member functions

        //- Process CPU time [s]
        static double cpuSeconds();

        //- No copy construct, no copy assignment
        stepTimer(const stepTimer&) = delete;
        void operator=(const stepTimer&) = delete;


public:

    TypeName("stepTimer");


    // Constructors

        stepTimer
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~stepTimer() = default;


    // Member functions

        virtual bool read(const dictionary& dict);

        //- Write the times since the last call and restart the clocks
        virtual bool execute();

        virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
