// libdem -- implicit (backward Euler) update of the translational velocities under the
// squeeze-film lubrication of all lubricated pairs and the external drag, over tau = h/2
// (twice per sub-step: after each Verlet half kick, doc/dem.md "Implicit lubrication and drag"):
//   (M/tau + C + K) u = M u*/tau + K (u_ref - known) - C_known,
// u: the translational degrees of freedom (free particles; free axes of rigid groups, group
// mass), u*: the velocities after the half kick, C = sum over pairs of c_ij b b^T with
// b = n^T (S_i - S_j), c_ij = 6 pi eta_f R*^2/max(zeta, zeta_min) (B17 eq. 9), K the drag
// coefficients Kt; prescribed velocities (walls, prescribed/fixed group axes, the rotation of
// freely rotating groups) enter the right-hand side. M/tau + C + K is symmetric positive
// definite: solved with conjugate gradients (physics.md "Lubrication stiffness"; Hestenes &
// Stiefel 1952) preconditioned by block Jacobi (3 x 3 blocks per free particle, Saad 2003, sec.
// 10.2) or, as chosen, by block symmetric Gauss-Seidel with Eisenstat's trick (GaussSeidelCG.hpp),
// matrix-free: the operator and the sweeps go pair by pair from each pair's row b (<= 6
// unknowns), so that nothing is assembled or factorised per sub-step, from the kicked velocities
// plus the previous solve's change (doc/dem.md "Cost"). The rotational drag Kr is a
// per-particle division.
#pragma once

#include "dem/contact/ContactLaw.hpp"
#include "dem/GaussSeidelCG.hpp"
#include "dem/LubricatedPair.hpp"
#include "dem/Diagnostics.hpp"
#include "dem/NeighbourList.hpp"
#include "dem/ParticleStore.hpp"
#include "dem/RigidGroup.hpp"
#include "dem/Wall.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <vector>

namespace dem {

// The generalised row of a lubricated pair: g_n = b.u + (prescribed part) over its <= 6
// unknowns col[0..m).
struct PairRow {
    int m = 0;
    int blocks = 0;   // 2: b = (n, -n) on two free particles' blocks of three; 1: b = n on one; 0: other
    long col[6] = {0, 0, 0, 0, 0, 0};
    double b[6] = {0, 0, 0, 0, 0, 0};
    double c = 0.0;
};

// The preconditioner of the solve (SystemOptions::implicitPreconditioner; doc/dem.md "Cost")
enum class ImplicitPreconditioner { BlockJacobi, GaussSeidel };

class ImplicitDamping {
public:
    void setPreconditioner(ImplicitPreconditioner p) { preconditioner_ = p; }

    // The lubricated pairs at the current positions (neighbour list + walls), each with the part
    // of its resistance that the law integrates implicitly at the DEM step dt
    // (ReynoldsLubrication::implicitResistance, with the force loop's m*: invContactMass as in
    // computeContactForces); pairs without such a part are left out. The force loop collects
    // the same pairs into pairsToCollect() as it evaluates them (ForceLoopOptions::implicitPairs);
    // this walk is for the positions of a checkpoint, where no forces are evaluated.
    void collectPairs(const ParticleStore& P, const std::vector<double>& invContactMass, const NeighbourList& nl,
                      const std::vector<Wall>& walls, const ReynoldsLubrication& lub, double dt);
    std::vector<LubricatedPair>& pairsToCollect() { return pairs_; }
    const std::vector<LubricatedPair>& pairs() const { return pairs_; }

    // Backward-Euler update over tau (= h/2) of the velocities coupled by the lubricated pairs
    // or the drag; adds half of the applied lubrication and drag forces (the impulse over tau
    // divided by h) to the sub-step diagnostics, P.fLub and the drag impulse P.fDrag/tDrag
    // (sums of tau F; System::advance divides them by dtFluid). endOfSubstep: also write the
    // lubrication force into the contact records of the sub-step. reuseMatrix: the pairs, tau
    // and the drag coefficients are those of the previous call (only the right-hand side is
    // rebuilt). No-op without pairs and drag.
    void apply(ParticleStore& P, std::vector<RigidGroup>& groups, const std::vector<Wall>& walls, double tau,
               bool drag, bool reuseMatrix, bool stress, bool endOfSubstep, Diagnostics& diag);

    // the next solve starts from the kicked velocities alone (System::advance, at every
    // advance: a restart then continues bit for bit)
    void forgetPreviousChange() { haveChange_ = false; }
    // conjugate-gradient statistics of the last solve
    int lastIterations() const { return iterations_; }
    double lastError() const { return error_; }

private:
    long dof(const ParticleStore& P, std::size_t i, int axis) const;
    Vec3 prescribedVelocity(const ParticleStore& P, const std::vector<RigidGroup>& groups, std::size_t i) const;
    void assignDofs(const ParticleStore& P, const std::vector<RigidGroup>& groups, bool drag);
    void gatherVelocities(const ParticleStore& P, const std::vector<RigidGroup>& groups);
    int pairRow(const ParticleStore& P, const LubricatedPair& p, long* col, double* b) const;
    void precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;
    void linearise(const ParticleStore& P, double tau, bool drag);
    void applyOperator(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
    void conjugateGradients();
    void assembleRhs(const ParticleStore& P, const std::vector<RigidGroup>& groups, const std::vector<Wall>& walls,
                     double tau, bool drag);
    void solveAndStore(ParticleStore& P, std::vector<RigidGroup>& groups);
    void account(ParticleStore& P, std::vector<RigidGroup>& groups, const std::vector<Wall>& walls, double tau,
                 bool drag, bool stress, bool endOfSubstep, Diagnostics& diag);

    std::vector<LubricatedPair> pairs_;
    // degrees of freedom: free particle i -> particleDof_[i] .. +2; group g axis a -> groupDof_[3g+a]
    std::vector<long> particleDof_, groupDof_;
    std::vector<double> dofMass_;
    long ndof_ = 0;
    std::vector<PairRow> rows_;   // one per pair of pairs_, same order
    Eigen::VectorXd massDrag_;    // M/tau + K: the diagonal part of the operator
    ImplicitPreconditioner preconditioner_ = ImplicitPreconditioner::BlockJacobi;
    Eigen::VectorXd invDiagonal_; // block Jacobi: 1/diag(M/tau + C + K) outside the blocks, 0 in them
    GaussSeidelCG split_;         // Gauss-Seidel: the solver with its split of the operator
    Eigen::VectorXd rhs_, u_;
    Eigen::VectorXd r_, z_, p_, q_;   // conjugate-gradient work vectors
    std::vector<Vec3> force_;   // scratch: implicit force on each particle (torque of rotating groups)
    std::vector<long> blockDof_;     // first unknown of each free particle's block
    std::vector<Mat3> blockInverse_; // block Jacobi: the inverse of its 3 x 3 diagonal block
    std::vector<long> blockOf_;      // per particle: its block, -1 if none
    std::vector<std::size_t> blockBodies_;   // the particles with a block
    std::vector<std::size_t> freeBodies_;    // the free particles with unknowns (assignDofs)
    // first guess of a solve: the velocities after the half kick plus the change the previous
    // solve of the advance made (per free particle, per group axis); none at an advance's start
    Eigen::VectorXd uKick_;
    std::vector<Vec3> change_;       // per particle, zero but for changedBodies_
    std::vector<std::size_t> changedBodies_;
    std::vector<double> groupChange_;
    bool haveChange_ = false;
    int iterations_ = 0;
    double error_ = 0.0;
};

} // namespace dem
