// libdem -- conjugate gradients preconditioned by block symmetric Gauss-Seidel, for the implicit
// damping's operator A = M/tau + K + sum_pairs c b b^T (ImplicitDamping.hpp), with Eisenstat's
// trick (Eisenstat 1981, SIAM J. Sci. Stat. Comput. 2, 1-4; Saad 2003, sec. 9.2.2 and 10.2):
//
//   A = D + L + L^T,   M = (D + L) D^-1 (D + L^T),
//
// D block diagonal: a 3 x 3 block per free particle of a pair ((m/tau + Kt) I + sum c n n^T over
// its films), one dense block for all unknowns of rigid groups (free axes), the diagonal for the
// other unknowns (drag alone); L the films between free particles (-c n n^T, the blocks in the
// order they were added) and the groups' couplings to the particles (the groups last). CG on
// (D + L)^-1 A (D + L^T)^-1 with the preconditioner D has the iterates of PCG on A with M, and
// its operator is t + (D + L)^-1 (p - D t), t = (D + L^T)^-1 p: one backward and one forward
// sweep over the films, without a product with A. On the eta_f = 1000 x water, St = 0.01 shear
// cell it takes 18 iterations per solve where block Jacobi took 37 (doc/dem.md "Cost").
#pragma once

#include "dem/Types.hpp"

#include <Eigen/Core>

#include <vector>

namespace dem {

class GaussSeidelCG {
public:
    // Set-up of one operator: reset(ndof), then the blocks and unknowns (addBlock, addGroupUnknown,
    // addPlainUnknown), then the couplings (addFilm, addBlockDiagonal, addGroupRow), then finalise().
    void reset(long ndof);
    // a free particle's block on unknowns first .. first + 2 with D_b = diag(massDrag); its index
    long addBlock(long first, const Vec3& massDrag);
    void addGroupUnknown(long dof, double massDrag);
    void addPlainUnknown(long dof, double diagonal);
    // a film c n n^T between blocks bi and bj (b = (n, -n))
    void addFilm(long bi, long bj, const Vec3& n, double c);
    // c n n^T on block b alone (a film to a wall or a body without unknowns)
    void addBlockDiagonal(long b, const Vec3& n, double c);
    // a row c b b^T over the unknowns col[0..m) of which the group unknowns and at most one
    // block's three; block: that block or -1
    void addGroupRow(long block, int m, const long* col, const double* b, double c);
    void finalise();

    // Solves A u = rhs from the guess u, whose true residual rhs - A u is r0, until the true
    // residual's squared norm is <= threshold2 or maxIterations; returns the iterations and the
    // final squared residual in r2.
    int solve(Eigen::VectorXd& u, const Eigen::VectorXd& r0, double threshold2, long maxIterations,
              double& r2);

private:
    struct Film {          // seen from one block: the partner's first unknown
        double n[3];
        double c;
        long partner;
    };
    struct GroupRow {      // a row with group unknowns: its block part and group part
        long block, blockDof;
        double bb[3];
        int ng;
        long g[6];         // indices into groupDofs_
        double bg[6];
        double c;
    };
    struct PendingFilm {
        long bi, bj;
        double n[3];
        double c;
    };

    void forwardSolve(const Eigen::VectorXd& v, const Eigen::VectorXd* t, Eigen::VectorXd& w);
    void backwardSolve(const Eigen::VectorXd& v, Eigen::VectorXd& t);
    void applyDiagonal(const Eigen::VectorXd& x, Eigen::VectorXd& y);
    void setGroupProduct(const Eigen::MatrixXd& G, const double* x, double* y);
    void addGroupCoupling(const double* x, double* y) const;
    void addLower(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;

    long ndof_ = 0;
    std::vector<long> blockDof_;
    std::vector<Mat3> blockMatrix_, blockInverse_;
    std::vector<long> plainDofs_;
    std::vector<double> plainInverse_;
    std::vector<long> groupDofs_;
    std::vector<long> groupIndex_;            // per unknown: its index in groupDofs_, or -1
    Eigen::MatrixXd groupMatrix_, groupInverse_;
    std::vector<PendingFilm> pending_;
    std::vector<long> lowerStart_, upperStart_, fill_;
    std::vector<Film> lowerFilms_, upperFilms_;
    std::vector<GroupRow> groupRows_;
    std::vector<long> blockRowStart_;          // the group rows of each block, in blockRows_
    std::vector<std::size_t> blockRows_;
    Eigen::VectorXd r_, z_, p_, t_, w_, q_, gv_, gt_;
};

} // namespace dem
