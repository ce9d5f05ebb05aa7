#include "dem/ImplicitDamping.hpp"
#include "dem/Errors.hpp"
#include "dem/Integrator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dem {

namespace {

// relative residual |b - A u|/|b| of the conjugate-gradient solve. The residual is an impulse
// that no pair exchanges and a velocity error that no film damps, and each solve starts from the
// previous solve's change (solveAndStore), so that its error is not the same from step to step:
// at 1e-10 the momentum of a dense gas drifted by 7e-12 in 2000 sub-steps (dem.Momentum); at
// 1e-12 the kinetic energy of a squeeze film at zeta_min oscillated by 2-4e-12 from one advance to
// the next (dem.ImplicitLubrication); at 1e-13 two shear-cell runs 1e-13 apart in their pressure
// drifted apart 3 times faster than from the kicked velocities alone (U 1.6e-5 after 50 steps,
// case.shearCell.pressureSolvers). 1e-14 costs 4 iterations more than 1e-13. A solve that stalls
// above acceptedError (round-off in a very ill-conditioned network) is an error.
constexpr double cgTolerance = 1e-14;
constexpr double acceptedError = 1e-8;

} // namespace

void ImplicitDamping::collectPairs(const ParticleStore& P, const std::vector<double>& invContactMass,
                                   const NeighbourList& nl, const std::vector<Wall>& walls,
                                   const ReynoldsLubrication& lub, double dt)
{
    // same geometry and order as the force loop (pairs ascending (i, j), then particle-wall),
    // so that the contact records can be matched in one pass; with integration automatic each
    // pair carries only the part of its resistance the force loop did not take (the excess over
    // c_s = implicitAbove m*/dt, with the force loop's m*, effectiveMass), and a pair without
    // such an excess is left out
    pairs_.clear();
    const std::size_t N = P.size();
    for (std::size_t i = 0; i < N; ++i) {
        const double Ri = P.radius[i];
        for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
            const std::size_t j = nl.partner(k);
            const Vec3 d = P.x[i] - P.x[j] + nl.shift(k);
            const double Rs = Ri + P.radius[j];
            const double rc = Rs + lub.cutoff;
            const double r2 = d.squaredNorm();
            if (r2 >= rc * rc) continue;
            const double r = std::sqrt(r2);
            const double gap = r - Rs;
            if (!(gap > 0.0)) continue;   // touching: no lubrication force (B17 eq. 9)
            const double meff = effectiveMass(invContactMass[i], invContactMass[j], P.mass[i], P.mass[j]);
            const double c = lub.implicitResistanceAt(gap, Ri * P.radius[j] / Rs, meff, dt);
            if (c > 0.0) pairs_.push_back({i, static_cast<long>(j), d / r, d, c});
        }
    }
    for (std::size_t i = 0; i < N; ++i)
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const double dist = walls[w].distance(P.x[i]);
            const double gap = dist - P.radius[i];
            if (!(gap > 0.0)) continue;
            const double c = lub.implicitResistanceAt(gap, P.radius[i], P.mass[i], dt);   // R* = R_i, m* = m_i
            if (c > 0.0) pairs_.push_back({i, -1 - static_cast<long>(w), walls[w].normal, dist * walls[w].normal, c});
        }
}

long ImplicitDamping::dof(const ParticleStore& P, std::size_t i, int axis) const
{
    const int g = P.group[i];
    if (g >= 0) return groupDof_[3 * static_cast<std::size_t>(g) + axis];
    return particleDof_[i] < 0 ? -1 : particleDof_[i] + axis;
}

// The part of v_i that is not an unknown of the solve: 0 for a free particle; for a group
// member its velocity without the free-axis components of U (prescribed or fixed axes, and
// Omega x r of a freely rotating group).
Vec3 ImplicitDamping::prescribedVelocity(const ParticleStore& P, const std::vector<RigidGroup>& groups,
                                         std::size_t i) const
{
    const int g = P.group[i];
    if (g < 0) return Vec3::Zero();
    const RigidGroup& G = groups[static_cast<std::size_t>(g)];
    Vec3 v = P.v[i];
    for (int a = 0; a < 3; ++a)
        if (G.axes[a] == AxisMode::Free) v[a] -= G.velocity[a];
    return v;
}

void ImplicitDamping::assignDofs(const ParticleStore& P, const std::vector<RigidGroup>& groups, bool drag)
{
    particleDof_.assign(P.size(), -1);
    groupDof_.assign(3 * groups.size(), -1);
    dofMass_.clear();
    freeBodies_.clear();
    auto involve = [&](std::size_t i) {
        const int g = P.group[i];
        if (g < 0) {
            if (particleDof_[i] >= 0) return;
            particleDof_[i] = static_cast<long>(dofMass_.size());
            dofMass_.insert(dofMass_.end(), 3, P.mass[i]);
            freeBodies_.push_back(i);
            return;
        }
        // a free axis of a rigid group is one unknown with the group mass
        const RigidGroup& G = groups[static_cast<std::size_t>(g)];
        for (int a = 0; a < 3; ++a) {
            long& d = groupDof_[3 * static_cast<std::size_t>(g) + a];
            if (G.axes[a] != AxisMode::Free || d >= 0) continue;
            d = static_cast<long>(dofMass_.size());
            dofMass_.push_back(G.mass);
        }
    };
    for (const LubricatedPair& p : pairs_) {
        involve(p.i);
        if (p.j >= 0) involve(static_cast<std::size_t>(p.j));
    }
    if (drag)
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.dragKt[i] > 0.0) involve(i);
    ndof_ = static_cast<long>(dofMass_.size());
}

void ImplicitDamping::gatherVelocities(const ParticleStore& P, const std::vector<RigidGroup>& groups)
{
    u_.resize(ndof_);
    for (const std::size_t i : freeBodies_) u_.segment<3>(particleDof_[i]) = P.v[i];
    for (std::size_t g = 0; g < groups.size(); ++g)
        for (int a = 0; a < 3; ++a)
            if (groupDof_[3 * g + a] >= 0) u_[groupDof_[3 * g + a]] = groups[g].velocity[a];
}

// pair (i, j): g_n = b.u + n.(k_i - k_j), b = n^T (S_i - S_j); F_i = -c g_n n gives the
// generalised force -c b (b.u + n.(k_i - k_j)): c b b^T in A, -c b n.(k_i - k_j) in rhs.
// Returns the number of unknowns of the pair (<= 6) in col/b.
int ImplicitDamping::pairRow(const ParticleStore& P, const LubricatedPair& p, long* col, double* b) const
{
    int m = 0;
    for (int a = 0; a < 3; ++a) {
        const long di = dof(P, p.i, a);
        if (di >= 0) { col[m] = di; b[m++] = p.n[a]; }
    }
    if (p.j >= 0)
        for (int a = 0; a < 3; ++a) {
            const long dj = dof(P, static_cast<std::size_t>(p.j), a);
            if (dj >= 0) { col[m] = dj; b[m++] = -p.n[a]; }
        }
    return m;
}

// The operator's pieces for the current pairs, tau and drag: each pair's row, the diagonal part
// M/tau + K, and the preconditioner's. Both have a 3 x 3 block per free particle of the pairs,
// M/tau + K + sum c n n^T (the films' directions, which the diagonal alone does not see).
// Block Jacobi: the blocks' inverses and 1/diag for the other unknowns (rigid groups, particles
// with drag alone). Gauss-Seidel: the split A = D + L + L^T (GaussSeidelCG), with the groups'
// unknowns in one dense block of D and the diagonal for particles with drag alone.
void ImplicitDamping::linearise(const ParticleStore& P, double tau, bool drag)
{
    massDrag_.resize(ndof_);
    for (long d = 0; d < ndof_; ++d) massDrag_[d] = dofMass_[static_cast<std::size_t>(d)] / tau;
    // drag -Kt (v_i - v_ref): Kt on the diagonal of i's unknowns
    if (drag)
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (!(P.dragKt[i] > 0.0)) continue;
            for (int a = 0; a < 3; ++a) {
                const long d = dof(P, i, a);
                if (d >= 0) massDrag_[d] += P.dragKt[i];
            }
        }
    const bool gaussSeidel = preconditioner_ == ImplicitPreconditioner::GaussSeidel;
    if (!gaussSeidel) invDiagonal_ = massDrag_;
    // blocks for the free particles of the pairs, in the order of the pairs; blockOf_ is -1
    // except for the current blocks
    if (gaussSeidel) split_.reset(ndof_);
    if (blockOf_.size() != P.size()) blockOf_.assign(P.size(), -1);
    for (const std::size_t i : blockBodies_) blockOf_[i] = -1;
    blockBodies_.clear();
    blockDof_.clear();
    blockInverse_.clear();
    auto addBlock = [&](std::size_t i) {
        if (P.group[i] >= 0 || blockOf_[i] >= 0) return;
        blockOf_[i] = static_cast<long>(blockDof_.size());
        blockBodies_.push_back(i);
        blockDof_.push_back(particleDof_[i]);
        if (gaussSeidel) split_.addBlock(particleDof_[i], massDrag_.segment<3>(particleDof_[i]));
        else blockInverse_.push_back(massDrag_.segment<3>(particleDof_[i]).asDiagonal());
    };
    for (const LubricatedPair& p : pairs_) {
        addBlock(p.i);
        if (p.j >= 0) addBlock(static_cast<std::size_t>(p.j));
    }
    if (gaussSeidel) {
        for (const long d : groupDof_)
            if (d >= 0) split_.addGroupUnknown(d, massDrag_[d]);
        for (const std::size_t i : freeBodies_)   // free particles with drag alone
            if (blockOf_[i] < 0)
                for (int a = 0; a < 3; ++a) split_.addPlainUnknown(particleDof_[i] + a, massDrag_[particleDof_[i] + a]);
    }
    rows_.resize(pairs_.size());
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        const LubricatedPair& p = pairs_[k];
        PairRow& row = rows_[k];
        row.m = pairRow(P, p, row.col, row.b);
        row.c = p.c;
        // the common cases (a free particle and a free particle, a wall or a fixed body) as
        // contiguous blocks of three (applyOperator)
        const long bi = blockOf_[p.i];
        const long bj = p.j >= 0 ? blockOf_[static_cast<std::size_t>(p.j)] : -1;
        row.blocks = bi >= 0 && bj >= 0 && row.m == 6 ? 2 : bi >= 0 && row.m == 3 ? 1 : 0;
        if (gaussSeidel) {
            if (row.blocks == 2) split_.addFilm(bi, bj, p.n, p.c);
            else if (row.blocks == 1) split_.addBlockDiagonal(bi, p.n, p.c);
            else if (row.m > 0) split_.addGroupRow(bi >= 0 ? bi : bj, row.m, row.col, row.b, row.c);
            continue;
        }
        for (int r = 0; r < row.m; ++r) invDiagonal_[row.col[r]] += row.c * row.b[r] * row.b[r];
        const Mat3 cnn = p.c * p.n * p.n.transpose();
        if (bi >= 0) blockInverse_[static_cast<std::size_t>(bi)] += cnn;
        if (bj >= 0) blockInverse_[static_cast<std::size_t>(bj)] += cnn;
    }
    if (gaussSeidel) {
        split_.finalise();
        return;
    }
    invDiagonal_ = invDiagonal_.cwiseInverse();
    for (std::size_t b = 0; b < blockDof_.size(); ++b) {
        blockInverse_[b] = blockInverse_[b].inverse().eval();
        invDiagonal_.segment<3>(blockDof_[b]).setZero();   // the block's unknowns: blockInverse_
    }
}

// z = preconditioner r (block Jacobi, linearise)
void ImplicitDamping::precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
    z = invDiagonal_.cwiseProduct(r);
    for (std::size_t b = 0; b < blockDof_.size(); ++b)
        z.segment<3>(blockDof_[b]) = blockInverse_[b] * r.segment<3>(blockDof_[b]);
}

// y = (M/tau + K + sum_pairs c b b^T) x
void ImplicitDamping::applyOperator(const Eigen::VectorXd& x, Eigen::VectorXd& y) const
{
    y = massDrag_.cwiseProduct(x);
    const double* const X = x.data();
    double* const Y = y.data();
    for (const PairRow& row : rows_) {
        const double* const b = row.b;
        if (row.blocks == 2) {   // b = (n, -n) on two blocks of three
            const double* xi = X + row.col[0];
            const double* xj = X + row.col[3];
            const double s = row.c * (b[0] * (xi[0] - xj[0]) + b[1] * (xi[1] - xj[1]) + b[2] * (xi[2] - xj[2]));
            double* yi = Y + row.col[0];
            double* yj = Y + row.col[3];
            for (int a = 0; a < 3; ++a) {
                yi[a] += s * b[a];
                yj[a] -= s * b[a];
            }
            continue;
        }
        if (row.blocks == 1) {   // b = n on one block of three
            const double* xi = X + row.col[0];
            const double s = row.c * (b[0] * xi[0] + b[1] * xi[1] + b[2] * xi[2]);
            double* yi = Y + row.col[0];
            for (int a = 0; a < 3; ++a) yi[a] += s * b[a];
            continue;
        }
        double s = 0.0;
        for (int r = 0; r < row.m; ++r) s += b[r] * X[row.col[r]];
        s *= row.c;
        for (int r = 0; r < row.m; ++r) Y[row.col[r]] += s * b[r];
    }
}

// Preconditioned conjugate gradients on (M/tau + C + K) u = rhs from the guess in u_ (Saad
// 2003, Algorithm 9.1; block Jacobi: precondition; Gauss-Seidel: GaussSeidelCG), stopped at
// |rhs - A u| <= cgTolerance |rhs|.
void ImplicitDamping::conjugateGradients()
{
    const double rhsNorm2 = rhs_.squaredNorm();
    iterations_ = 0;
    error_ = 0.0;
    if (rhsNorm2 == 0.0) {
        u_.setZero();
        return;
    }
    const double threshold = cgTolerance * cgTolerance * rhsNorm2;
    applyOperator(u_, q_);
    r_ = rhs_ - q_;
    double r2 = r_.squaredNorm();
    const long maxIterations = 2 * ndof_ + 100;
    if (preconditioner_ == ImplicitPreconditioner::GaussSeidel) {   // GaussSeidelCG.hpp
        iterations_ = split_.solve(u_, r_, threshold, maxIterations, r2);
        error_ = std::sqrt(r2 / rhsNorm2);
        return;
    }
    if (r2 > threshold) {
        precondition(r_, z_);
        p_ = z_;
        double rz = r_.dot(z_);
        while (iterations_ < maxIterations) {
            applyOperator(p_, q_);
            const double alpha = rz / p_.dot(q_);
            u_ += alpha * p_;
            r_ -= alpha * q_;
            ++iterations_;
            r2 = r_.squaredNorm();
            if (r2 <= threshold) break;
            precondition(r_, z_);
            const double rzNew = r_.dot(z_);
            p_ = z_ + (rzNew / rz) * p_;
            rz = rzNew;
        }
    }
    error_ = std::sqrt(r2 / rhsNorm2);
}

void ImplicitDamping::assembleRhs(const ParticleStore& P, const std::vector<RigidGroup>& groups,
                                  const std::vector<Wall>& walls, double tau, bool drag)
{
    rhs_.resize(ndof_);
    for (long d = 0; d < ndof_; ++d) rhs_[d] = dofMass_[static_cast<std::size_t>(d)] / tau * u_[d];
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        const LubricatedPair& p = pairs_[k];
        const PairRow& row = rows_[k];
        if (row.m == 0) continue;
        const Vec3 vj = p.j >= 0 ? prescribedVelocity(P, groups, static_cast<std::size_t>(p.j))
                                 : walls[static_cast<std::size_t>(-1 - p.j)].velocity;
        const double kn = p.n.dot(prescribedVelocity(P, groups, p.i) - vj);
        for (int r = 0; r < row.m; ++r) rhs_[row.col[r]] -= p.c * row.b[r] * kn;
    }
    // drag: Kt (v_ref - k_i)
    if (drag)
        for (std::size_t i = 0; i < P.size(); ++i) {
            const double kt = P.dragKt[i];
            if (!(kt > 0.0)) continue;
            const Vec3 target = P.vRef[i] - prescribedVelocity(P, groups, i);
            for (int a = 0; a < 3; ++a) {
                const long d = dof(P, i, a);
                if (d >= 0) rhs_[d] += kt * target[a];
            }
        }
}

void ImplicitDamping::solveAndStore(ParticleStore& P, std::vector<RigidGroup>& groups)
{
    // First guess: the velocities after the half kick (u_) plus the change the previous solve of
    // this advance made to the same bodies. The change is what the films take from the kick,
    // and the kicks of successive half steps are nearly equal. At St = 0.01 (tutorial cell,
    // 1 Pa s) this and block Jacobi (the default) take 38.5 iterations per solve to 1e-14 (Jacobi
    // from the kicked velocities took 49.3 to 1e-12), block Gauss-Seidel 18 (doc/dem.md "Cost").
    uKick_ = u_;
    if (change_.size() != P.size()) change_.assign(P.size(), Vec3::Zero());
    if (haveChange_) {
        for (const std::size_t i : freeBodies_) u_.segment<3>(particleDof_[i]) += change_[i];
        for (std::size_t k = 0; k < groupDof_.size(); ++k)
            if (groupDof_[k] >= 0) u_[groupDof_[k]] += groupChange_[k];
    }
    conjugateGradients();
    // change_ is zero except for the bodies of the last solve
    for (const std::size_t i : changedBodies_) change_[i].setZero();
    for (const std::size_t i : freeBodies_)
        change_[i] = u_.segment<3>(particleDof_[i]) - uKick_.segment<3>(particleDof_[i]);
    changedBodies_ = freeBodies_;
    groupChange_.assign(groupDof_.size(), 0.0);
    for (std::size_t k = 0; k < groupDof_.size(); ++k)
        if (groupDof_[k] >= 0) groupChange_[k] = u_[groupDof_[k]] - uKick_[groupDof_[k]];
    haveChange_ = true;
    if (!(error_ <= acceptedError))
        throw std::runtime_error("libdem implicit lubrication/drag: conjugate gradients reached a relative "
                                 "residual of " + formatDouble(error_) + " after " +
                                 std::to_string(iterations_) + " iterations (" + std::to_string(ndof_) +
                                 " unknowns)");
    for (const std::size_t i : freeBodies_) P.v[i] = u_.segment<3>(particleDof_[i]);
    for (std::size_t g = 0; g < groups.size(); ++g) {
        bool moved = false;
        for (int a = 0; a < 3; ++a) {
            const long d = groupDof_[3 * g + a];
            if (d < 0) continue;
            groups[g].velocity[a] = u_[d];
            moved = true;
        }
        if (moved) Integrator::setMemberVelocities(P, groups[g]);
    }
}

void ImplicitDamping::apply(ParticleStore& P, std::vector<RigidGroup>& groups, const std::vector<Wall>& walls,
                            double tau, bool drag, bool reuseMatrix, bool stress, bool endOfSubstep,
                            Diagnostics& diag)
{
    if (pairs_.empty() && !drag) return;
    if (!reuseMatrix) {
        assignDofs(P, groups, drag);
        if (ndof_ > 0) linearise(P, tau, drag);
    }
    if (ndof_ > 0) {
        gatherVelocities(P, groups);
        assembleRhs(P, groups, walls, tau, drag);
        solveAndStore(P, groups);
    }
    // rotational drag, backward Euler per free particle: (I/tau + Kr) w = I w*/tau + Kr w_ref
    if (drag)
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (P.group[i] >= 0 || !(P.dragKr[i] > 0.0)) continue;
            const double a = tau * P.dragKr[i] * P.invInertia[i];
            P.w[i] = (P.w[i] + a * P.wRef[i]) / (1.0 + a);
        }
    account(P, groups, walls, tau, drag, stress, endOfSubstep, diag);
}

// The forces the solve applied (at the new velocities), weighted by tau/h = 1/2 in the sub-step
// diagnostics, so that a sub-step records its impulse / h. Freely rotating groups receive the
// torque of these forces explicitly, L += tau sum (x_i - X) x F_i + T_i (their rotation is not
// an unknown of the solve; doc/dem.md).
void ImplicitDamping::account(ParticleStore& P, std::vector<RigidGroup>& groups, const std::vector<Wall>& walls,
                              double tau, bool drag, bool stress, bool endOfSubstep, Diagnostics& diag)
{
    bool rotating = false;
    for (const RigidGroup& G : groups) rotating = rotating || G.rotates;
    if (rotating) force_.assign(P.size(), Vec3::Zero());
    const bool record = endOfSubstep && diag.recording();
    std::size_t r = 0;
    for (const LubricatedPair& p : pairs_) {
        const Vec3 vj = p.j >= 0 ? P.v[static_cast<std::size_t>(p.j)] : walls[static_cast<std::size_t>(-1 - p.j)].velocity;
        const Vec3 F = (-p.c * p.n.dot(P.v[p.i] - vj)) * p.n;
        const Vec3 Fh = 0.5 * F;
        P.fLub[p.i] += Fh;
        if (P.group[p.i] >= 0) {
            // wall lubrication of a group member is kept apart (GroupForces::wallLubrication)
            GroupForces& G = diag.groupSum(static_cast<std::size_t>(P.group[p.i]));
            (p.j >= 0 ? G.lubrication : G.wallLubrication) += Fh;
        }
        if (p.j >= 0) {
            const std::size_t j = static_cast<std::size_t>(p.j);
            P.fLub[j] -= Fh;
            if (P.group[j] >= 0) diag.groupSum(static_cast<std::size_t>(P.group[j])).lubrication -= Fh;
            if (rotating) force_[j] -= F;
        }
        if (rotating) force_[p.i] += F;
        if (stress) diag.addStress(StressKind::Lubrication, p.branch * Fh.transpose());
        if (record) diag.setRecordedLubrication(p.i, p.j, F, r);   // records and pairs in the same order (collectPairs)
    }
    if (drag)
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (!(P.dragKt[i] > 0.0) && !(P.dragKr[i] > 0.0)) continue;
            const Vec3 Fd = -P.dragKt[i] * (P.v[i] - P.vRef[i]);
            P.fDrag[i] += tau * Fd;
            P.tDrag[i] += (-tau * P.dragKr[i]) * (P.w[i] - P.wRef[i]);
            if (P.group[i] >= 0) diag.groupSum(static_cast<std::size_t>(P.group[i])).external += 0.5 * Fd;
            if (rotating) force_[i] += Fd;
        }
    if (!rotating) return;
    for (RigidGroup& G : groups) {
        if (!G.rotates) continue;
        const Mat3 R = G.orientation.toRotationMatrix();
        Vec3 T = Vec3::Zero();
        for (std::size_t k = 0; k < G.members.size(); ++k) {
            const std::size_t m = G.members[k];
            T += (R * G.bodyOffsets[k]).cross(force_[m]);
            if (drag) T -= P.dragKr[m] * (P.w[m] - P.wRef[m]);
        }
        G.angularMomentum += tau * T;
        G.updateOmega();
        Integrator::setMemberVelocities(P, G);
    }
}

} // namespace dem
