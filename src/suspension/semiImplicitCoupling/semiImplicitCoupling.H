/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Class
    Foam::semiImplicitCoupling

Description
    Coupling iterations of the semi-implicit fluid-particle coupling
    (doc/immersedBoundary.md, "Semi-implicit coupling").

    Where the fluid step is many particle response times long, the load on
    a particle depends strongly on the velocity the fluid is forced with
    over the step. The fluid pass forces the fluid with a target (U_t,
    w_t) and returns the load F_t; over the step the load is taken as
        F(U) = F_t - K (U - U_t)
    (K the one-step resistance), which the DEM sub-steps integrate
    implicitly together with the contacts and the lubrication. The
    momentum the particle receives is F_t dt - K (Ubar - U_t) dt, Ubar its
    mean velocity over the step; the fluid received F_t dt. They agree
    only when Ubar = U_t, so the step is repeated (on a copy of the DEM
    state, the fluid pass from the same old time) with U_t = Ubar until
        K dt |Ubar - U_t| <= tol m U_scale      (and the same for spin)
    for every free particle, U_scale the largest particle speed (or the
    pass count reaches its limit, with a warning). K starts from the
    immersed boundary's estimate (immersedBoundary::load::dragCoeff) and
    from the second pass on is the secant of the loads between passes,
        K = -(F_k - F_{k-1}) . (U_k - U_{k-1}) / |U_k - U_{k-1}|^2,
    which for a fluid step linear in the target (Stokes flow) is the
    exact slope along the change: the iterations then converge in about
    three passes in a transient and in one where the flow changes slowly.
    With couplingRelaxation backwardEuler the held load and its drag are
    scaled so that the step relaxes a particle as one backward-Euler step;
    the same formula then gives the end-of-step velocity instead of Ubar,
    and the iterations converge to the monolithic backward-Euler step of
    fluid and particle (backwardEulerScale).
    Rigid groups (plates) keep their prescribed velocity as target; their
    free axes (the top plate's y) are iterated with the group's load and a
    slope shared by its members.

SourceFiles
    semiImplicitCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef semiImplicitCoupling_H
#define semiImplicitCoupling_H

#include "immersedBoundary.H"

namespace dem
{
    class System;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class semiImplicitCoupling
{
    // Private data

        //- Whether the current step uses the semi-implicit coupling
        bool active_;

        //- Fluid pass of the current step (1, 2, ...)
        label pass_;

        //- Velocities at the start of the step
        List<vector> U0_, w0_;

        //- Targets of the current pass and of the previous one
        List<vector> targetU_, targetW_;
        List<vector> previousU_, previousW_;

        //- Loads of the previous pass (secant)
        List<vector> previousF_, previousT_;

        //- Slopes K_t, K_r of the current pass [kg/s], [kg m^2/s]
        List<scalar> Kt_, Kr_;

        //- Largest relative momentum mismatch of the last pass
        scalar mismatch_;

        // Rigid groups (plates): the free axes (the top plate's y) are
        // iterated like a particle, with the group's total load and one
        // slope K_g shared by its members (K_g/n each): the resistance of a
        // plate pushing fluid through the packing (Darcy) is far above the
        // sum of its spheres' estimates, and only the secant finds it

            //- 1 on a group's free axes, 0 elsewhere
            List<vector> groupFree_;
            List<vector> groupU0_, groupTarget_, groupPrevious_, groupPreviousF_;
            List<scalar> groupK_;


    // Private member functions

        //- Secant slope along the change of target, or the previous slope
        //  where the change is too small to give one
        static scalar secant
        (
            const vector& dF,
            const vector& dU,
            const scalar minChange,
            const scalar Kestimate,
            const scalar Kprevious,
            const scalar maxRatio = 10
        );

        //- Factor on the held load and drag that makes nHalves backward-
        //  Euler half sub-steps relax a particle as one backward-Euler step
        //  of kappa = K dt/m
        static scalar backwardEulerScale
        (
            const scalar kappa,
            const label nHalves
        );

        //- Sum of the members' loads along the group's free axes
        vector groupLoad
        (
            const UList<immersedBoundary::load>& loads,
            const dem::System& dem,
            const label g
        ) const;

public:

    // Constructors

        semiImplicitCoupling();


    // Member functions

        //- Start a step: targets = the DEM's velocities
        void begin(const dem::System& dem, const bool active);

        //- Whether this step is semi-implicit
        bool active() const
        {
            return active_;
        }

        //- Targets of the current pass
        const List<vector>& targetVelocity() const
        {
            return targetU_;
        }

        const List<vector>& targetSpin() const
        {
            return targetW_;
        }

        //- Set the pass's loads on a copy of the DEM state: the load
        //  F(U) = F_t - K (U - U_t) as libdem's held force plus implicit
        //  drag about the start-of-step velocity; with backwardEuler both
        //  scaled so that the step of length dt relaxes the particle as one
        //  backward-Euler step (backwardEulerScale)
        void applyLoads
        (
            const UList<immersedBoundary::load>& loads,
            dem::System& trial,
            const scalar dt,
            const bool backwardEuler
        );

        //- After the trial advance: true when fluid and particles agree
        //  within the tolerance (or on the last pass); otherwise the next
        //  pass's targets are set
        bool converged
        (
            const UList<immersedBoundary::load>& loads,
            const dem::System& trial,
            const scalar dt,
            const scalar tolerance,
            const bool lastPass
        );

        //- Fluid passes of the step so far
        label passes() const
        {
            return pass_;
        }

        //- Largest relative momentum mismatch of the last pass
        scalar mismatch() const
        {
            return mismatch_;
        }
};

} // End namespace Foam

#endif

// ************************************************************************* //
