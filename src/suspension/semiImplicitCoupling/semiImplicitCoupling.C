/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
\*---------------------------------------------------------------------------*/

#include "semiImplicitCoupling.H"

#include "dem/System.hpp"

#include <cmath>

// * * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * //

namespace
{

Foam::vector toVector(const dem::Vec3& v)
{
    return Foam::vector(v.x(), v.y(), v.z());
}

dem::Vec3 toVec3(const Foam::vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::semiImplicitCoupling::semiImplicitCoupling()
:
    active_(false),
    pass_(0),
    mismatch_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::semiImplicitCoupling::secant
(
    const vector& dF,
    const vector& dU,
    const scalar minChange,
    const scalar Kestimate,
    const scalar Kprevious,
    const scalar maxRatio
)
{
    const scalar dU2 = magSqr(dU);
    if (!(dU2 > sqr(minChange)))
    {
        return Kprevious;
    }
    const scalar K = -(dF & dU)/dU2;
    // A secant far from the estimate is not the fluid's response to this
    // particle's change (neighbours changed more, or round-off): keep the
    // slope it would replace
    if (!(K > 0.1*Kestimate && K < maxRatio*Kestimate))
    {
        return Kprevious;
    }
    return K;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::semiImplicitCoupling::begin
(
    const dem::System& dem,
    const bool active
)
{
    active_ = active;
    pass_ = 0;
    mismatch_ = 0;
    const dem::ParticleStore& P = dem.particles();
    const label n = P.size();
    U0_.setSize(n);
    w0_.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        U0_[i] = toVector(P.v[i]);
        w0_[i] = toVector(P.w[i]);
    }
    targetU_ = U0_;
    targetW_ = w0_;
    Kt_.setSize(n, Zero);
    Kr_.setSize(n, Zero);

    const std::vector<dem::RigidGroup>& groups = dem.groups();
    const label ng = groups.size();
    groupFree_.setSize(ng);
    groupU0_.setSize(ng);
    groupK_.setSize(ng, Zero);
    for (label g = 0; g < ng; ++g)
    {
        for (direction a = 0; a < 3; ++a)
        {
            groupFree_[g][a] =
                groups[g].axes[a] == dem::AxisMode::Free && !groups[g].rotates
              ? 1 : 0;
        }
        groupU0_[g] = toVector(groups[g].velocity);
    }
    groupTarget_ = groupU0_;
}


Foam::vector Foam::semiImplicitCoupling::groupLoad
(
    const UList<immersedBoundary::load>& loads,
    const dem::System& dem,
    const label g
) const
{
    vector F(Zero);
    for (const std::size_t i : dem.groups()[g].members)
    {
        F += loads[i].force;
    }
    return cmptMultiply(F, groupFree_[g]);
}


Foam::scalar Foam::semiImplicitCoupling::backwardEulerScale
(
    const scalar kappa,
    const label nHalves
)
{
    // The drag acts by backward Euler over each of the nHalves half
    // sub-steps, so a constant load relaxes the particle over the step by
    // (1 + s kappa/nHalves)^-nHalves; one backward-Euler step of the whole
    // step relaxes it by 1/(1 + kappa). Equal for
    //     s = (nHalves/kappa) [(1 + kappa)^(1/nHalves) - 1]
    // (doc/immersedBoundary.md, "Relaxation over the step"); s -> 1 for
    // kappa -> 0, computed with log1p/expm1 for small kappa/nHalves
    if (!(kappa > 0) || nHalves < 1)
    {
        return 1;
    }
    return nHalves/kappa*std::expm1(std::log1p(kappa)/nHalves);
}


void Foam::semiImplicitCoupling::applyLoads
(
    const UList<immersedBoundary::load>& loads,
    dem::System& trial,
    const scalar dt,
    const bool backwardEuler
)
{
    ++pass_;
    const dem::ParticleStore& P = trial.particles();
    // half sub-steps of the step, over which the DEM's drag acts
    const label nHalves = backwardEuler ? 2*trial.substepsFor(dt) : 0;

    // Smallest change of target that gives a secant: well above the
    // round-off of the loads
    scalar Uscale = 0;
    forAll(targetU_, i)
    {
        Uscale = max(Uscale, mag(targetU_[i]) + mag(U0_[i]));
        Uscale = max(Uscale, (mag(targetW_[i]) + mag(w0_[i]))*P.radius[i]);
    }
    const scalar minChange = 1e-6*Uscale;

    // Groups: the slope of the free axes, shared by the members
    const std::vector<dem::RigidGroup>& groups = trial.groups();
    forAll(groupK_, g)
    {
        const auto& members = groups[g].members;
        scalar Kestimate = 0;
        for (const std::size_t i : members)
        {
            Kestimate += loads[i].dragCoeff;
        }
        if (pass_ == 1 || magSqr(groupFree_[g]) == 0)
        {
            groupK_[g] = Kestimate;
        }
        else
        {
            // no upper bound: a plate's drained resistance can be 100 x
            // the sum of its spheres' estimates
            groupK_[g] = secant
            (
                groupLoad(loads, trial, g) - groupPreviousF_[g],
                groupTarget_[g] - groupPrevious_[g],
                minChange, Kestimate, groupK_[g], GREAT
            );
        }
    }

    forAll(loads, i)
    {
        const immersedBoundary::load& L = loads[i];
        const label g = P.group[i];
        if (g >= 0)
        {
            Kt_[i] = groupK_[g]/groups[g].members.size();
            Kr_[i] = L.spinDragCoeff;
        }
        else if (pass_ == 1)
        {
            Kt_[i] = L.dragCoeff;
            Kr_[i] = L.spinDragCoeff;
        }
        else
        {
            Kt_[i] = secant
            (
                L.force - previousF_[i], targetU_[i] - previousU_[i],
                minChange, L.dragCoeff, Kt_[i]
            );
            Kr_[i] = secant
            (
                L.torque - previousT_[i], targetW_[i] - previousW_[i],
                minChange/P.radius[i], L.spinDragCoeff, Kr_[i]
            );
        }

        // F_t - K (U - U_t) = [F_t + K (U_t - U^n)] - K (U - U^n): libdem's
        // drag acts about the velocity at the start of advance()
        const vector F = L.force + Kt_[i]*(targetU_[i] - U0_[i]);
        const vector T = L.torque + Kr_[i]*(targetW_[i] - w0_[i]);

        // backwardEuler: load and drag scaled alike (the same velocity
        // U^n + F/K relaxed to), so that the step relaxes the particle as
        // one backward-Euler step; the momentum applied is then
        // dt [F_t - K (U^{n+1} - U_t)], and converged() finds U^{n+1} with
        // the same formula that gives Ubar in the exponential relaxation.
        // A group's members relax with the group's mass and slope
        scalar st = 1, sr = 1;
        if (backwardEuler)
        {
            const scalar m = g >= 0 ? groups[g].mass : P.mass[i];
            const scalar K = g >= 0 ? groupK_[g] : Kt_[i];
            st = backwardEulerScale(K*dt/m, nHalves);
            sr = backwardEulerScale(Kr_[i]*dt*P.invInertia[i], nHalves);
        }
        trial.setExternalForce(i, toVec3(st*F), toVec3(sr*T));
        trial.setExternalDrag(i, st*Kt_[i], sr*Kr_[i]);
    }
}


bool Foam::semiImplicitCoupling::converged
(
    const UList<immersedBoundary::load>& loads,
    const dem::System& trial,
    const scalar dt,
    const scalar tolerance,
    const bool lastPass
)
{
    const dem::ParticleStore& P = trial.particles();
    const label n = P.size();

    // Step-mean velocities from the applied drag: the applied load is
    // F_t - K (Ubar - U_t), so Ubar = U_t + (F_t - F_applied)/K
    List<vector> Ubar(targetU_), wbar(targetW_);
    scalar Uscale = 0;
    for (label i = 0; i < n; ++i)
    {
        if (P.group[i] >= 0)
        {
            continue;
        }
        if (Kt_[i] > 0)
        {
            Ubar[i] +=
                (loads[i].force - toVector(trial.appliedExternalForce(i)))/Kt_[i];
        }
        if (Kr_[i] > 0)
        {
            wbar[i] +=
                (loads[i].torque - toVector(trial.appliedExternalTorque(i)))/Kr_[i];
        }
        const scalar R = P.radius[i];
        Uscale = max(Uscale, max(mag(U0_[i]), mag(Ubar[i])));
        Uscale = max(Uscale, R*max(mag(w0_[i]), mag(wbar[i])));
    }

    // Momentum the fluid and the particle disagree on, relative to the
    // largest particle momentum m U_scale (angular: I U_scale/R)
    mismatch_ = 0;
    if (Uscale > 0)
    {
        for (label i = 0; i < n; ++i)
        {
            if (P.group[i] >= 0)
            {
                continue;
            }
            const scalar m = P.mass[i];
            const scalar I = 1/P.invInertia[i];
            const scalar R = P.radius[i];
            mismatch_ = max
            (
                mismatch_,
                Kt_[i]*dt*mag(Ubar[i] - targetU_[i])/(m*Uscale)
            );
            mismatch_ = max
            (
                mismatch_,
                Kr_[i]*dt*mag(wbar[i] - targetW_[i])*R/(I*Uscale)
            );
        }
    }

    // Groups' free axes: Ubar_g = U_g,t + (F_g,t - F_g,applied)/K_g
    const std::vector<dem::RigidGroup>& groups = trial.groups();
    List<vector> groupBar(groupTarget_);
    forAll(groupK_, g)
    {
        if (magSqr(groupFree_[g]) == 0 || !(groupK_[g] > 0))
        {
            continue;
        }
        vector applied(Zero);
        for (const std::size_t i : groups[g].members)
        {
            applied += toVector(trial.appliedExternalForce(i));
        }
        groupBar[g] +=
            cmptMultiply
            (
                groupLoad(loads, trial, g) - applied, groupFree_[g]
            )/groupK_[g];
        if (Uscale > 0)
        {
            mismatch_ = max
            (
                mismatch_,
                groupK_[g]*dt*mag(groupBar[g] - groupTarget_[g])
               /(groups[g].mass*Uscale)
            );
        }
    }

    if (lastPass || mismatch_ <= tolerance)
    {
        return true;
    }

    groupPrevious_ = groupTarget_;
    groupPreviousF_.setSize(groupK_.size());
    forAll(groupK_, g)
    {
        groupPreviousF_[g] = groupLoad(loads, trial, g);
    }
    groupTarget_ = groupBar;
    forAll(groupK_, g)
    {
        // members: the group's target on its free axes, the rest as the
        // DEM moves them
        const vector shift =
            cmptMultiply(groupTarget_[g] - groupU0_[g], groupFree_[g]);
        for (const std::size_t i : groups[g].members)
        {
            targetU_[i] = U0_[i] + shift;
        }
    }

    // Next pass: the fluid forced with the step-mean motion of this one
    previousU_ = targetU_;
    previousW_ = targetW_;
    previousF_.setSize(n);
    previousT_.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        previousF_[i] = loads[i].force;
        previousT_[i] = loads[i].torque;
        if (P.group[i] < 0)
        {
            targetU_[i] = Ubar[i];
            targetW_[i] = wbar[i];
        }
    }
    return false;
}


// ************************************************************************* //
