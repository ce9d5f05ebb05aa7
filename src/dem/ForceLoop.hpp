// libdem -- evaluation of all contact and lubrication forces (the hot loop).
#pragma once

#include "dem/ContactHistory.hpp"
#include "dem/contact/ContactLaw.hpp"
#include "dem/Diagnostics.hpp"
#include "dem/LubricatedPair.hpp"
#include "dem/NeighbourList.hpp"
#include "dem/ParticleStore.hpp"
#include "dem/Wall.hpp"

#include <vector>

namespace dem {

struct ForceLoopOptions {
    bool stress = true;   // accumulate the stress sums
    bool generic = false; // always use the generic pair loop (no specialised fast path)
    double lubricationStep = 0.0;   // PairKinematics::lubricationStep (the DEM step)
    // where not null (a law with implicit lubrication): cleared and filled with the separated
    // pairs whose film resistance the implicit solve takes at the step lubricationStep, as
    // ImplicitDamping::collectPairs finds them (same order, same arithmetic), so that the
    // solve needs no second walk over the neighbour list (9 % of the DEM stage in
    // benchmarks/ibmOverhead)
    std::vector<LubricatedPair>* implicitPairs = nullptr;
};

// Overwrites P.fContact / P.tContact with the contact + lubrication forces of all pairs in
// the neighbour list and all particle-wall pairs; updates the contact histories (sub-step h;
// h = 0 evaluates without advancing the tangential springs); fills the instantaneous
// diagnostics (counts, stress sums, per-group contact forces, contact list if recording).
// invContactMass: 1/m used in m* (0 for members of constrained rigid groups).
void computeContactForces(ParticleStore& P, const std::vector<double>& invContactMass,
                          NeighbourList& nl, const std::vector<Wall>& walls,
                          std::vector<ContactState>& wallHistory, const ContactLaw& law, double h,
                          const ForceLoopOptions& opt, Diagnostics& diag);

} // namespace dem
