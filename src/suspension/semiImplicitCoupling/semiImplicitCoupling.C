/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
\*---------------------------------------------------------------------------*/

#include "semiImplicitCoupling.H"

#include "dem/System.hpp"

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
    const scalar Kprevious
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
    if (!(K > 0.1*Kestimate && K < 10*Kestimate))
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
}


void Foam::semiImplicitCoupling::applyLoads
(
    const UList<immersedBoundary::load>& loads,
    dem::System& trial
)
{
    ++pass_;
    const dem::ParticleStore& P = trial.particles();

    // Smallest change of target that gives a secant: well above the
    // round-off of the loads
    scalar Uscale = 0;
    forAll(targetU_, i)
    {
        Uscale = max(Uscale, mag(targetU_[i]) + mag(U0_[i]));
        Uscale = max(Uscale, (mag(targetW_[i]) + mag(w0_[i]))*P.radius[i]);
    }
    const scalar minChange = 1e-6*Uscale;

    forAll(loads, i)
    {
        const immersedBoundary::load& L = loads[i];
        if (pass_ == 1 || P.group[i] >= 0)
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
        trial.setExternalForce(i, toVec3(F), toVec3(T));
        trial.setExternalDrag(i, Kt_[i], Kr_[i]);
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

    if (lastPass || mismatch_ <= tolerance)
    {
        return true;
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
