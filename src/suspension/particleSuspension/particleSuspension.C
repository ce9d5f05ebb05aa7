/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
\*---------------------------------------------------------------------------*/

#include "particleSuspension.H"
#include "OSspecific.H"

#include "dem/System.hpp"
#include "particleIO/ParticleSeriesWriter.hpp"
#include "particleIO/ContactNetworkWriter.hpp"
#include "particleIO/TimeSeriesWriter.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(particleSuspension, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleSuspension::particleSuspension
(
    const fvMesh& mesh,
    const scalar kinematicViscosity
)
:
    regIOobject
    (
        IOobject
        (
            "particleSuspensionState",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "suspensionProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    ib_(mesh, dict_.subOrEmptyDict("immersedBoundary"), kinematicViscosity),
    rhoFluid_(0),
    etaFluid_(0),
    dem_(),
    wallPatches_(),
    ids_(),
    loads_(),
    maxOverlapOverD_(0),
    warnedSinglePassMismatch_(false),
    shearCell_()
{
    buildSystem(kinematicViscosity);
    if (const dictionary* d = dict_.findDict("shearCell"))
    {
        shearCell_.reset(new shearCell(*d, mesh_, *dem_));
    }
    readRestart();
    openOutput();
}


Foam::particleSuspension::~particleSuspension()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::particleSuspension::rotationalResponseTime() const
{
    // rho_p d^2/(60 eta_f) of the smallest free particle (physics.md,
    // "Time-step limits of the explicit coupling")
    const dem::ParticleStore& P = dem_->particles();
    scalar tau = GREAT;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.group[i] < 0)
        {
            const scalar d = 2*P.radius[i];
            tau = min(tau, P.density[i]*d*d/(60*etaFluid_));
        }
    }
    return tau;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<Foam::ibParticle> Foam::particleSuspension::ibParticles() const
{
    const dem::ParticleStore& P = dem_->particles();
    List<ibParticle> list(P.size());
    forAll(list, i)
    {
        ibParticle& p = list[i];
        p.id = ids_[i];
        p.centre = ib_.periodic().wrap(point(P.x[i].x(), P.x[i].y(), P.x[i].z()));
        p.radius = P.radius[i];
        if (coupling_.active())
        {
            p.U = coupling_.targetVelocity()[i];
            p.omega = coupling_.targetSpin()[i];
        }
        else
        {
            p.U = vector(P.v[i].x(), P.v[i].y(), P.v[i].z());
            p.omega = vector(P.w[i].x(), P.w[i].y(), P.w[i].z());
        }
    }
    return list;
}


void Foam::particleSuspension::beginStep(volVectorField& U)
{
    if (shearCell_)
    {
        shearCell_->beginStep(U);
    }

    // Semi-implicit coupling: the loads' dependence on the particle's own
    // velocity over the step is taken implicitly, with coupling
    // iterations (semiImplicitCoupling, doc/immersedBoundary.md).
    // 'automatic' uses it only where the explicit coupling is unstable (dt
    // above about the rotational response time; half of it as the
    // switch): below, the explicit coupling needs one fluid pass.
    const scalar dt = mesh_.time().deltaTValue();
    coupling_.begin
    (
        *dem_,
        ib_.coupling() == "semiImplicit"
     || (ib_.coupling() == "automatic" && dt > 0.5*rotationalResponseTime())
    );
}


void Foam::particleSuspension::advanceDEM
(
    dem::System& system,
    const scalar dt
) const
{
    try
    {
        system.advance(dt);
    }
    catch (const std::exception& err)
    {
        FatalErrorInFunction
            << "libdem stopped in the DEM sub-steps of the step to time "
            << mesh_.time().timeName() << " (deltaT " << dt << " s, "
            << dict_.name() << "): " << err.what() << nl
            << "    The last written time is complete; restart from it"
            << " (with a smaller deltaT or other DEM settings)"
            << exit(FatalError);
    }
}


bool Foam::particleSuspension::advance
(
    const UList<immersedBoundary::load>& loads,
    const volVectorField& U,
    const label pass
)
{
    const scalar dt = mesh_.time().deltaTValue();
    if (pass == 1)
    {
        updateWallVelocities(U);
    }
    if (coupling_.active())
    {
        // Each pass advances a copy; the accepted one becomes the state
        auto trial = std::make_unique<dem::System>(*dem_);
        coupling_.applyLoads
        (
            loads, *trial, dt,
            ib_.couplingRelaxation() == "backwardEuler"
        );
        advanceDEM(*trial, dt);
        if
        (
           !coupling_.converged
            (
                loads, *trial, dt, ib_.couplingTolerance(),
                pass >= ib_.couplingIterations()
            )
        )
        {
            return false;
        }
        // Iterations asked for and not converged: every step. One pass
        // (the default) does not iterate, so its mismatch is no failure; it
        // is warned of once, each step's is on the log line below
        if (coupling_.mismatch() > ib_.couplingTolerance())
        {
            if (ib_.couplingIterations() > 1)
            {
                WarningInFunction
                    << "Coupling iterations not converged in " << pass
                    << " fluid passes (couplingIterations in "
                    << dict_.name() << "): momentum mismatch "
                    << coupling_.mismatch() << " of the largest particle"
                    << " momentum, tolerance " << ib_.couplingTolerance()
                    << endl;
            }
            else if (!warnedSinglePassMismatch_)
            {
                warnedSinglePassMismatch_ = true;
                WarningInFunction
                    << "One coupling pass per step (couplingIterations 1 in "
                    << dict_.name() << ") leaves fluid and particles "
                    << "disagreeing on " << coupling_.mismatch()
                    << " of the largest particle momentum (tolerance "
                    << ib_.couplingTolerance() << "). Warned once: each "
                    << "step's mismatch is on its 'particleSuspension:' log "
                    << "line; couplingIterations N > 1 iterates towards "
                    << "agreement (doc/immersedBoundary.md, 'Semi-implicit "
                    << "coupling')" << endl;
            }
        }
        // (assigned into the same object: function objects hold it)
        *dem_ = std::move(*trial);
    }
    else
    {
        forAll(loads, i)
        {
            const vector& F = loads[i].force;
            const vector& T = loads[i].torque;
            dem_->setExternalForce
            (
                i,
                dem::Vec3(F.x(), F.y(), F.z()),
                dem::Vec3(T.x(), T.y(), T.z())
            );
            // zero: a drag set in an earlier (semi-implicit) step would
            // otherwise be held after adjustTimeStep lowers dt
            dem_->setExternalDrag(i, 0, 0);
        }
        advanceDEM(*dem_, dt);
    }

    // Largest overlap of the step's last sub-step, relative to the smaller
    // diameter of the pair (a resolution check of the contact time)
    scalar overlapOverD = 0;
    const dem::ParticleStore& P = dem_->particles();
    for (const dem::ContactRecord& c : dem_->diagnostics().contacts())
    {
        const scalar R =
            c.j >= 0 ? min(P.radius[c.i], P.radius[c.j]) : P.radius[c.i];
        overlapOverD = max(overlapOverD, -c.gap/(2*R));
    }
    maxOverlapOverD_ = max(maxOverlapOverD_, overlapOverD);
    Info<< "particleSuspension: largest overlap/d " << overlapOverD
        << " (run: " << maxOverlapOverD_ << "), coupling ";
    if (coupling_.active())
    {
        Info<< "semi-implicit (" << pass << " fluid passes, mismatch "
            << coupling_.mismatch() << ")" << endl;
    }
    else
    {
        Info<< "explicit" << endl;
    }

    // Record the loads actually applied over the step (drag included)
    loads_ = loads;
    forAll(loads_, i)
    {
        const dem::Vec3 F = dem_->appliedExternalForce(i);
        const dem::Vec3 T = dem_->appliedExternalTorque(i);
        loads_[i].force = vector(F.x(), F.y(), F.z());
        loads_[i].torque = vector(T.x(), T.y(), T.z());
    }
    writeOutput();

    if (debug)
    {
        const dem::ParticleStore& P = dem_->particles();
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            Info<< "particle " << label(i) << ": x = (" << P.x[i].x() << ' '
                << P.x[i].y() << ' ' << P.x[i].z() << ") U = (" << P.v[i].x()
                << ' ' << P.v[i].y() << ' ' << P.v[i].z() << ") omega = ("
                << P.w[i].x() << ' ' << P.w[i].y() << ' ' << P.w[i].z()
                << ") F_h = " << loads[i].force << " T_h = " << loads[i].torque
                << endl;
        }
    }
    return true;
}


// ************************************************************************* //
