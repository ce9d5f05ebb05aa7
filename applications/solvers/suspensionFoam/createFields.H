// Fields of the fluid phase. Kinematic pressure p = p_static/rho_f.

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

// Coupled patch values as the running solver holds them (neighbour-cell
// values): decomposePar writes interpolated face values there, and the
// old-time copy the first step takes would otherwise keep them, so a serial
// run continued on N ranks would not follow the N-rank run.
U.correctBoundaryConditions();
p.correctBoundaryConditions();

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

singlePhaseTransportModel laminarTransport(U, phi);

autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, laminarTransport)
);

#include "createFvOptions.H"

// Particles: only when constant/suspensionProperties exists
autoPtr<particleSuspension> suspension;
immersedBoundary* ib = nullptr;
{
    IOobject suspensionHeader
    (
        "suspensionProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (suspensionHeader.typeHeaderOk<IOdictionary>(true))
    {
        // The coupling needs one Newtonian viscosity. Taken as the extreme
        // of the field, not as an average: a sum over the cells rounds
        // differently on different rank counts, and the DEM restart check
        // compares the viscosity bit for bit.
        const scalarField nuCells(laminarTransport.nu()().primitiveField());
        const scalar nuMax = gMax(nuCells), nuMin = gMin(nuCells);
        // (first: with nu <= 0 the uniformity test below reads the wrong
        // way round, and the forcing and the lubrication scale with nu)
        if (!(nuMin > 0))
        {
            FatalIOErrorInFunction(laminarTransport)
                << "Entry 'nu' in " << laminarTransport.name() << " = "
                << nuMin << " m^2/s: the particle coupling needs nu > 0"
                << exit(FatalIOError);
        }
        if (nuMax > nuMin*(1 + 1e-12))
        {
            FatalErrorInFunction
                << "The particle coupling needs a uniform (Newtonian) viscosity;"
                << " constant/transportProperties gives nu from " << nuMin
                << " to " << nuMax << " m^2/s" << exit(FatalError);
        }
        suspension.reset(new particleSuspension(mesh, nuMax));
        ib = &suspension->ib();
    }
    else
    {
        Info<< "No constant/suspensionProperties: running without particles"
            << nl << endl;
    }
}
