/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
  Built on OpenFOAM v1912 (www.openfoam.com), GPL-3.0-or-later.
-------------------------------------------------------------------------------
Application
    suspensionFoam

Group
    grpIncompressibleSolvers

Description
    Transient incompressible Navier-Stokes solver for particle-resolved
    suspensions (PIMPLE algorithm, as pimpleFoam, on a static mesh).

    Data flow of one fluid time step (doc/design.md):
      1. DEM state -> immersed boundary (solid fraction, rigid-body velocity)
      2. PIMPLE: momentum predictor, immersed-boundary forcing, pressure
         corrector(s) with the forcing flux in the pressure equation
      3. immersed boundary -> DEM: hydrodynamic force and torque per particle
      4. DEM sub-steps with the hydrodynamic loads held; in a semi-implicit
         step, 2-4 are repeated (coupling iterations) until the particles'
         mean motion over the step is the target the fluid was forced with
      5. function objects, restart state

    Without constant/suspensionProperties the solver is plain PIMPLE
    (pimpleFoam on a static mesh).

    Equations (incompressible, kinematic pressure p/rho):
        div(U) = 0
        ddt(U) + div(U U) - div(R) = -grad(p) + S_U

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "immersedBoundary.H"
#include "particleSuspension.H"
#include "clockTime.H"
#include "checkNumberRange.H"
#include "selectCompleteTime.H"

#include <malloc.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "keepFreedMemory.H"

    argList::addNote
    (
        "Transient incompressible solver for particle-resolved suspensions"
        " (PIMPLE; immersed boundary coupled to the DEM library libdem)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "checkInputNumbers.H"
    #include "startFromCompleteTime.H"
    #include "createTime.H"
    #include "checkStartTimeNumbers.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "checkControls.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    turbulence->validate();

    #include "CourantNo.H"
    #include "setInitialDeltaT.H"
    #include "createStartUpSubSteps.H"

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    // Wall time per stage of the step, reported at the end (where the
    // time goes: benchmarks/ibmOverhead)
    clockTime stageClock;
    scalar tGeometry = 0, tFluid = 0, tParticles = 0, tWrite = 0;
    scalar geometryCpuFirstStep = 0;
    label nSteps = 0;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "checkControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"
        #include "setStartUpDeltaT.H"

        ++runTime;

        if (ib)
        {
            #include "checkViscousNumber.H"
        }

        Info<< "Time = " << runTime.timeName() << nl << endl;
        ++nSteps;
        stageClock.timeIncrement();

        // 1. DEM state -> immersed boundary (geometry at the old time)
        autoPtr<volScalarField> pStart;
        if (suspension)
        {
            suspension->beginStep(U);
            ib->lineariseLoads(suspension->semiImplicitStep());
            ib->update(suspension->ibParticles());
            ib->imposeTargetVelocity(U);
            if (suspension->semiImplicitStep())
            {
                pStart.reset(new volScalarField("pStart", p));
            }
        }

        tGeometry += stageClock.timeIncrement();
        if (ib && nSteps == 1)
        {
            geometryCpuFirstStep = ib->geometryCpuTime();
        }

        for (label pass = 1; ; ++pass)
        {
            // 2. Pressure-velocity PIMPLE corrector loop, with forcing
            while (pimple.loop())
            {
                #include "UEqn.H"

                while (pimple.correct())
                {
                    #include "pEqn.H"
                }

                if (pimple.turbCorr())
                {
                    laminarTransport.correct();
                    turbulence->correct();
                }
            }

            tFluid += stageClock.timeIncrement();

            // 3. + 4. hydrodynamic loads -> DEM sub-steps over this step
            if (!suspension)
            {
                break;
            }
            if
            (
                suspension->advance
                (
                    ib->hydrodynamicLoads(U, suspension->rhoFluid()), U, pass
                )
            )
            {
                ib->acceptLoads();
                tParticles += stageClock.timeIncrement();
                break;
            }

            // 2b. Semi-implicit coupling iteration: the particles' mean
            // motion over the step differs from the target the fluid was
            // forced with; the fluid pass is repeated with the new target
            // from the start-of-step U, phi and p (semiImplicitCoupling),
            // so that every pass is the same function of its target (the
            // secant of the loads between passes is then the fluid's
            // response, not partly the pressure the last pass left)
            U.primitiveFieldRef() = U.oldTime().primitiveField();
            U.correctBoundaryConditions();
            phi = phi.oldTime();
            p = pStart();
            ib->setTargetVelocity(suspension->ibParticles());
            ib->imposeTargetVelocity(U);
            tParticles += stageClock.timeIncrement();
        }

        // 5. fields, restart state, function objects
        runTime.write();
        tWrite += stageClock.timeIncrement();

        runTime.printExecutionTime(Info);
    }

    if (nSteps)
    {
        const scalar total = tGeometry + tFluid + tParticles + tWrite;
        auto row = [&](const char* name, const scalar t)
        {
            Info<< "    " << name << ": " << t/nSteps << " s/step ("
                << 100*t/max(total, VSMALL) << " %)" << nl;
        };
        Info<< "Wall time per step over " << nSteps << " steps (this rank):"
            << nl;
        row("particle geometry and target velocity", tGeometry);
        row("fluid PIMPLE loop with forcing       ", tFluid);
        row("hydrodynamic loads and DEM sub-steps ", tParticles);
        row("output and function objects         ", tWrite);
        if (ib && nSteps > 1)
        {
            // Per rank, as thread CPU time: the rank-local part of the
            // geometry, which must fall as 1/ranks (benchmarks/geometryScaling);
            // without the first step, which calibrates the level-set radius
            // of every particle size once
            const scalar cpu =
                (ib->geometryCpuTime() - geometryCpuFirstStep)/(nSteps - 1);
            Info<< "Particle geometry CPU time per step and rank (cover"
                << " search, solid fractions, target field; steps 2-"
                << nSteps << "): min " << returnReduce(cpu, minOp<scalar>())
                << " mean "
                << returnReduce(cpu, sumOp<scalar>())/Pstream::nProcs()
                << " max " << returnReduce(cpu, maxOp<scalar>()) << " s over "
                << Pstream::nProcs() << " ranks; first step max "
                << returnReduce(geometryCpuFirstStep, maxOp<scalar>()) << " s"
                << nl;
        }
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
