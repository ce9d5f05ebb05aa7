#include "dem/GaussSeidelCG.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <stdexcept>

namespace dem {

namespace {

DEM_ALWAYS_INLINE void multiply(const Mat3& A, double x0, double x1, double x2, double* y)
{
    y[0] = A(0, 0) * x0 + A(0, 1) * x1 + A(0, 2) * x2;
    y[1] = A(1, 0) * x0 + A(1, 1) * x1 + A(1, 2) * x2;
    y[2] = A(2, 0) * x0 + A(2, 1) * x1 + A(2, 2) * x2;
}

// a += c n (n . x) for the film f and the partner's values x
template <class F>
DEM_ALWAYS_INLINE void addFilmTerm(const F& f, const double* x, double& a0, double& a1, double& a2)
{
    const double s = f.c * (f.n[0] * x[0] + f.n[1] * x[1] + f.n[2] * x[2]);
    a0 += s * f.n[0];
    a1 += s * f.n[1];
    a2 += s * f.n[2];
}

} // namespace

void GaussSeidelCG::reset(long ndof)
{
    ndof_ = ndof;
    blockDof_.clear();
    blockMatrix_.clear();
    plainDofs_.clear();
    plainInverse_.clear();
    groupDofs_.clear();
    groupIndex_.assign(static_cast<std::size_t>(ndof), -1);
    pending_.clear();
    groupRows_.clear();
    groupMatrix_.resize(0, 0);
}

long GaussSeidelCG::addBlock(long first, const Vec3& massDrag)
{
    blockDof_.push_back(first);
    blockMatrix_.push_back(massDrag.asDiagonal());
    return static_cast<long>(blockDof_.size()) - 1;
}

void GaussSeidelCG::addGroupUnknown(long dof, double massDrag)
{
    groupIndex_[static_cast<std::size_t>(dof)] = static_cast<long>(groupDofs_.size());
    groupDofs_.push_back(dof);
    // the dense block of the groups grows by a row and a column; addGroupRow adds the films
    groupMatrix_.conservativeResize(static_cast<long>(groupDofs_.size()), static_cast<long>(groupDofs_.size()));
    const long k = static_cast<long>(groupDofs_.size()) - 1;
    groupMatrix_.row(k).setZero();
    groupMatrix_.col(k).setZero();
    groupMatrix_(k, k) = massDrag;
}

void GaussSeidelCG::addPlainUnknown(long dof, double diagonal)
{
    plainDofs_.push_back(dof);
    plainInverse_.push_back(1.0 / diagonal);
}

void GaussSeidelCG::addFilm(long bi, long bj, const Vec3& n, double c)
{
    const Mat3 cnn = c * n * n.transpose();
    blockMatrix_[static_cast<std::size_t>(bi)] += cnn;
    blockMatrix_[static_cast<std::size_t>(bj)] += cnn;
    pending_.push_back({bi, bj, {n[0], n[1], n[2]}, c});
}

void GaussSeidelCG::addBlockDiagonal(long b, const Vec3& n, double c)
{
    blockMatrix_[static_cast<std::size_t>(b)] += c * n * n.transpose();
}

void GaussSeidelCG::addGroupRow(long block, int m, const long* col, const double* b, double c)
{
    GroupRow g{};
    g.block = block;
    g.blockDof = block >= 0 ? blockDof_[static_cast<std::size_t>(block)] : -1;
    g.c = c;
    Vec3 nb = Vec3::Zero();
    for (int r = 0; r < m; ++r) {
        const long k = groupIndex_[static_cast<std::size_t>(col[r])];
        if (k >= 0) {
            g.g[g.ng] = k;
            g.bg[g.ng] = b[r];
            ++g.ng;
        } else {
            // (every free particle of a pair has a block: ImplicitDamping::linearise)
            if (block < 0) throw std::logic_error("GaussSeidelCG: a particle unknown of a row without its block");
            g.bb[col[r] - g.blockDof] = b[r];
            nb[col[r] - g.blockDof] = b[r];
        }
    }
    for (int a = 0; a < g.ng; ++a)
        for (int e = 0; e < g.ng; ++e) groupMatrix_(g.g[a], g.g[e]) += c * g.bg[a] * g.bg[e];
    if (block >= 0) blockMatrix_[static_cast<std::size_t>(block)] += c * nb * nb.transpose();
    groupRows_.push_back(g);
}

void GaussSeidelCG::finalise()
{
    const std::size_t nBlocks = blockDof_.size();
    blockInverse_.resize(nBlocks);
    for (std::size_t b = 0; b < nBlocks; ++b) blockInverse_[b] = blockMatrix_[b].inverse();
    groupInverse_ = groupDofs_.empty() ? Eigen::MatrixXd() : Eigen::MatrixXd(groupMatrix_.inverse());
    // the films of each block, the earlier blocks' (L) and the later ones' (L^T) apart
    lowerStart_.assign(nBlocks + 1, 0);
    upperStart_.assign(nBlocks + 1, 0);
    for (const PendingFilm& f : pending_) {
        const std::size_t lo = static_cast<std::size_t>(std::min(f.bi, f.bj));
        const std::size_t hi = static_cast<std::size_t>(std::max(f.bi, f.bj));
        ++upperStart_[lo + 1];
        ++lowerStart_[hi + 1];
    }
    for (std::size_t b = 0; b < nBlocks; ++b) {
        lowerStart_[b + 1] += lowerStart_[b];
        upperStart_[b + 1] += upperStart_[b];
    }
    lowerFilms_.resize(static_cast<std::size_t>(lowerStart_[nBlocks]));
    upperFilms_.resize(static_cast<std::size_t>(upperStart_[nBlocks]));
    std::vector<long> up(upperStart_.begin(), upperStart_.end() - 1);
    fill_.assign(lowerStart_.begin(), lowerStart_.end() - 1);
    for (const PendingFilm& f : pending_) {
        const long lo = std::min(f.bi, f.bj), hi = std::max(f.bi, f.bj);
        upperFilms_[static_cast<std::size_t>(up[static_cast<std::size_t>(lo)]++)] =
            {{f.n[0], f.n[1], f.n[2]}, f.c, blockDof_[static_cast<std::size_t>(hi)]};
        lowerFilms_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(hi)]++)] =
            {{f.n[0], f.n[1], f.n[2]}, f.c, blockDof_[static_cast<std::size_t>(lo)]};
    }
    // the group rows of each block (its coupling to the groups in the backward sweep)
    blockRowStart_.assign(nBlocks + 1, 0);
    for (const GroupRow& g : groupRows_)
        if (g.block >= 0) ++blockRowStart_[static_cast<std::size_t>(g.block) + 1];
    for (std::size_t b = 0; b < nBlocks; ++b) blockRowStart_[b + 1] += blockRowStart_[b];
    blockRows_.resize(static_cast<std::size_t>(blockRowStart_[nBlocks]));
    fill_.assign(blockRowStart_.begin(), blockRowStart_.end() - 1);
    for (std::size_t k = 0; k < groupRows_.size(); ++k)
        if (groupRows_[k].block >= 0)
            blockRows_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(groupRows_[k].block)]++)] = k;
    const long ng = static_cast<long>(groupDofs_.size());
    gv_.resize(ng);
    gt_.resize(ng);
}

// y_g = G x_g over the groups' unknowns (G: the dense block or its inverse)
void GaussSeidelCG::setGroupProduct(const Eigen::MatrixXd& G, const double* x, double* y)
{
    const long ng = static_cast<long>(groupDofs_.size());
    for (long k = 0; k < ng; ++k) gv_[k] = x[groupDofs_[static_cast<std::size_t>(k)]];
    gt_.noalias() = G * gv_;
    for (long k = 0; k < ng; ++k) y[groupDofs_[static_cast<std::size_t>(k)]] = gt_[k];
}

// y_g += L_gb x_b: the groups' couplings to the blocks (the group rows' block parts)
void GaussSeidelCG::addGroupCoupling(const double* x, double* y) const
{
    for (const GroupRow& g : groupRows_) {
        if (g.block < 0) continue;
        const double* const xb = x + g.blockDof;
        const double s = g.c * (g.bb[0] * xb[0] + g.bb[1] * xb[1] + g.bb[2] * xb[2]);
        for (int k = 0; k < g.ng; ++k) y[groupDofs_[static_cast<std::size_t>(g.g[k])]] += s * g.bg[k];
    }
}

// (D + L) w = v - D t (t null: v): the blocks in order, the plain unknowns, then the groups
void GaussSeidelCG::forwardSolve(const Eigen::VectorXd& v, const Eigen::VectorXd* t, Eigen::VectorXd& w)
{
    w.resize(ndof_);
    const double* const V = v.data();
    const double* const T = t ? t->data() : nullptr;
    double* const W = w.data();
    for (std::size_t b = 0; b < blockDof_.size(); ++b) {
        const long d = blockDof_[b];
        double a0 = V[d], a1 = V[d + 1], a2 = V[d + 2];
        if (T) {
            double dt[3];
            multiply(blockMatrix_[b], T[d], T[d + 1], T[d + 2], dt);
            a0 -= dt[0];
            a1 -= dt[1];
            a2 -= dt[2];
        }
        // the off-diagonal block of a film is -c n n^T: (D + L) w = v adds c n (n . w_j)
        for (long e = lowerStart_[b]; e < lowerStart_[b + 1]; ++e) {
            const Film& f = lowerFilms_[static_cast<std::size_t>(e)];
            addFilmTerm(f, W + f.partner, a0, a1, a2);
        }
        multiply(blockInverse_[b], a0, a1, a2, W + d);
    }
    for (std::size_t k = 0; k < plainDofs_.size(); ++k) {
        const long d = plainDofs_[k];
        W[d] = plainInverse_[k] * V[d] - (T ? T[d] : 0.0);
    }
    if (groupDofs_.empty()) return;
    // w_g = G^-1 (v_g - G t_g - L_gb w_b): G t_g + L_gb w_b gathered in w_g first
    if (T) setGroupProduct(groupMatrix_, T, W);
    else
        for (const long d : groupDofs_) W[d] = 0.0;
    addGroupCoupling(W, W);
    for (const long d : groupDofs_) W[d] = V[d] - W[d];
    setGroupProduct(groupInverse_, W, W);
}

// (D + L^T) t = v: the groups, the plain unknowns, then the blocks in reverse order
void GaussSeidelCG::backwardSolve(const Eigen::VectorXd& v, Eigen::VectorXd& t)
{
    t.resize(ndof_);
    const double* const V = v.data();
    double* const T = t.data();
    if (!groupDofs_.empty()) setGroupProduct(groupInverse_, V, T);
    for (std::size_t k = 0; k < plainDofs_.size(); ++k) T[plainDofs_[k]] = plainInverse_[k] * V[plainDofs_[k]];
    for (std::size_t b = blockDof_.size(); b-- > 0;) {
        const long d = blockDof_[b];
        double a0 = V[d], a1 = V[d + 1], a2 = V[d + 2];
        for (long e = upperStart_[b]; e < upperStart_[b + 1]; ++e) {
            const Film& f = upperFilms_[static_cast<std::size_t>(e)];
            addFilmTerm(f, T + f.partner, a0, a1, a2);
        }
        for (long e = blockRowStart_[b]; e < blockRowStart_[b + 1]; ++e) {
            const GroupRow& g = groupRows_[blockRows_[static_cast<std::size_t>(e)]];
            double s = 0.0;
            for (int k = 0; k < g.ng; ++k) s += g.bg[k] * T[groupDofs_[static_cast<std::size_t>(g.g[k])]];
            s *= g.c;
            a0 -= s * g.bb[0];
            a1 -= s * g.bb[1];
            a2 -= s * g.bb[2];
        }
        multiply(blockInverse_[b], a0, a1, a2, T + d);
    }
}

// y = D x
void GaussSeidelCG::applyDiagonal(const Eigen::VectorXd& x, Eigen::VectorXd& y)
{
    y.resize(ndof_);
    const double* const X = x.data();
    double* const Y = y.data();
    for (std::size_t b = 0; b < blockDof_.size(); ++b) {
        const long d = blockDof_[b];
        multiply(blockMatrix_[b], X[d], X[d + 1], X[d + 2], Y + d);
    }
    for (std::size_t k = 0; k < plainDofs_.size(); ++k) Y[plainDofs_[k]] = X[plainDofs_[k]] / plainInverse_[k];
    if (!groupDofs_.empty()) setGroupProduct(groupMatrix_, X, Y);
}

// y += L x
void GaussSeidelCG::addLower(const Eigen::VectorXd& x, Eigen::VectorXd& y) const
{
    const double* const X = x.data();
    double* const Y = y.data();
    for (std::size_t b = 0; b < blockDof_.size(); ++b) {
        double a0 = 0.0, a1 = 0.0, a2 = 0.0;
        for (long e = lowerStart_[b]; e < lowerStart_[b + 1]; ++e) {
            const Film& f = lowerFilms_[static_cast<std::size_t>(e)];
            addFilmTerm(f, X + f.partner, a0, a1, a2);
        }
        const long d = blockDof_[b];
        Y[d] -= a0;
        Y[d + 1] -= a1;
        Y[d + 2] -= a2;
    }
    addGroupCoupling(X, Y);
}

// Saad 2003, Algorithm 9.1 on (D + L)^-1 A (D + L^T)^-1 with the preconditioner D; u advances by
// alpha t. The true residual (D + L) r~ = D r~ + L r~ (D r~ is the preconditioned residual) is
// formed once the transformed one, scaled by their ratio at the start, meets the threshold.
int GaussSeidelCG::solve(Eigen::VectorXd& u, const Eigen::VectorXd& r0, double threshold2, long maxIterations,
                         double& r2)
{
    r2 = r0.squaredNorm();
    if (r2 <= threshold2) return 0;
    forwardSolve(r0, nullptr, r_);   // r~ = (D + L)^-1 r
    const double ratio2 = r2 / std::max(r_.squaredNorm(), 1e-300);
    applyDiagonal(r_, z_);
    p_ = z_;
    double rz = r_.dot(z_);
    int iterations = 0;
    bool converged = false;
    while (iterations < maxIterations) {
        backwardSolve(p_, t_);
        forwardSolve(p_, &t_, w_);
        const double alpha = rz / (p_.dot(t_) + p_.dot(w_));
        u += alpha * t_;
        r_ -= alpha * (t_ + w_);
        ++iterations;
        applyDiagonal(r_, z_);
        if (ratio2 * r_.squaredNorm() <= threshold2) {
            q_ = z_;
            addLower(r_, q_);
            r2 = q_.squaredNorm();
            converged = r2 <= threshold2;
            if (converged) break;
        }
        const double rzNew = r_.dot(z_);
        p_ = z_ + (rzNew / rz) * p_;
        rz = rzNew;
    }
    if (!converged) {   // stopped at maxIterations: the true residual for the caller's check
        q_ = z_;
        addLower(r_, q_);
        r2 = q_.squaredNorm();
    }
    return iterations;
}

} // namespace dem
