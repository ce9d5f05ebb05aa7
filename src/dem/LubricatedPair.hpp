// libdem -- a pair whose squeeze-film resistance the implicit solve takes (ImplicitDamping),
// collected by the force loop (computeContactForces) or, after a restart, by
// ImplicitDamping::collectPairs, in the same order and with the same arithmetic.
#pragma once

#include "dem/Types.hpp"

#include <cstddef>

namespace dem {

// One pair inside the lubrication range (0 < gap <= cutoff) at the last force evaluation, with the part of
// its resistance the implicit solve takes (ReynoldsLubrication::implicitResistance).
struct LubricatedPair {
    std::size_t i = 0;
    long j = 0;                  // >= 0: particle; < 0: wall -1-j
    Vec3 n = Vec3::Zero();       // unit normal from j to i
    Vec3 branch = Vec3::Zero();  // x_i - x_j (periodic image); wall: centre minus its projection
    double c = 0.0;              // the implicit part of the resistance c_ij [N s/m]
};

} // namespace dem
