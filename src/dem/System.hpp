// libdem -- the DEM system: owns particles, rigid groups, walls, box, contact law, neighbour
// list, contact histories and diagnostics; advance(dtFluid) runs the sub-steps.
#pragma once

#include "dem/Box.hpp"
#include "dem/ContactHistory.hpp"
#include "dem/contact/ContactLaw.hpp"
#include "dem/Diagnostics.hpp"
#include "dem/ImplicitDamping.hpp"
#include "dem/NeighbourList.hpp"
#include "dem/ParticleStore.hpp"
#include "dem/RigidGroup.hpp"
#include "dem/Wall.hpp"

#include <vector>

namespace dem {

struct SystemOptions {
    Vec3 gravity = Vec3::Zero();      // [m/s^2]
    double fluidDensity = 0.0;        // rho_f for the buoyancy (rho_p - rho_f) V g [kg/m^3]
    double skin = 0.0;                // Verlet skin [m]; 0: 0.1 x the largest diameter
    double dt = 0.0;                  // DEM time step [s]; 0: T_c / substepsPerCollision
    int substepsPerCollision = 20;    // N in dt_DEM = T_c / N
    double referenceSpeed = 0.0;      // impact speed for the Hertz T_c estimate [m/s]
    double overlapTolerance = 1e-3;   // allowed initial overlap / min(R_i, R_j)
    bool recordContacts = true;       // contact list at the last sub-step of advance()
    bool computeStress = true;        // stress sums every sub-step
    bool genericForceLoop = false;    // pair loop with the diagnostic branches compiled in even when
                                      // nothing is recorded (same results; for cross-checks)
    // the implicit lubrication/drag solve's preconditioner (ImplicitDamping.hpp): block Jacobi,
    // or block Gauss-Seidel, half the iterations and about a third less DEM time in a viscous
    // (stiff-film) packing, the same answer to the solve's tolerance
    ImplicitPreconditioner implicitPreconditioner = ImplicitPreconditioner::BlockJacobi;
};

class System {
public:
    // Fewest sub-steps per collision time: velocity Verlet on a (damped) Hertz contact with
    // fewer sub-steps overshoots the overlap so far that particles pass through each other
    // (measured in the shear cell: 1 or 2 sub-steps sent a third of the particles through the
    // walls); B17 resolve a collision with ~10 steps, libdem's default is 20.
    static constexpr int minSubstepsPerCollision = 5;

    System(const Box& box, const ContactLawSpec& law, const SystemOptions& options = SystemOptions());
    // with a law already built (e.g. ContactLaw(spec, fluid): the coupling's fluid quantities)
    System(const Box& box, const ContactLaw& law, const SystemOptions& options = SystemOptions());

    // ---- set-up (throw InputError on bad input)
    std::size_t addParticle(const ParticleSpec& p);
    std::size_t addWall(const WallSpec& w);
    std::size_t addRigidGroup(const RigidGroupSpec& g);
    // Validates the whole set-up, fixes dt_DEM, builds the lists and evaluates the initial
    // forces. Called by advance() if needed; adding particles, walls or groups later makes
    // the next advance() call it again (contact histories are then reset).
    void initialise();

    // ---- coupling: the external (hydrodynamic) load is held over the next advance()
    void setExternalForce(std::size_t i, const Vec3& F, const Vec3& T = Vec3::Zero());
    // Implicit drag over the next advance(): the hydrodynamic force on particle i becomes
    // F_ext - Kt (v_i - v_i^ref), the torque T_ext - Kr (w_i - w_i^ref), with v^ref, w^ref the
    // velocities at the start of that advance(); Kt [N s/m], Kr [N m s] >= 0, treated by
    // backward Euler in the sub-steps (with the lubrication, ImplicitDamping.hpp).
    void setExternalDrag(std::size_t i, double Kt, double Kr);
    // Zero external forces, torques and drag coefficients (and the record of the applied drag).
    void clearExternalForces();
    // External force / torque actually applied to particle i over the last advance(): F_ext
    // plus the mean drag (its impulse / dtFluid).
    Vec3 appliedExternalForce(std::size_t i) const { return P_.fExt.at(i) + P_.fDrag.at(i) - P_.fWithheld.at(i); }
    Vec3 appliedExternalTorque(std::size_t i) const { return P_.tExt.at(i) + P_.tDrag.at(i) - P_.tWithheld.at(i); }
    void setGroupVelocity(std::size_t g, const Vec3& U);   // prescribed components
    void setGroupLoad(std::size_t g, const Vec3& load);
    void setWallVelocity(std::size_t w, const Vec3& V);

    // Advances by dtFluid in substepsFor(dtFluid) equal sub-steps.
    void advance(double dtFluid);
    // Sub-steps advance(dtFluid) takes: ceil(dtFluid/dtDEM), at least 1 (initialises the
    // system first, which sets dtDEM).
    long substepsFor(double dtFluid);

    // ---- state
    const ParticleStore& particles() const { return P_; }
    ParticleStore& particles() { return P_; }   // direct access (changing x needs initialise())
    std::size_t numParticles() const { return P_.size(); }
    const std::vector<RigidGroup>& groups() const { return groups_; }
    const std::vector<Wall>& walls() const { return walls_; }
    const Box& box() const { return box_; }
    const ContactLaw& law() const { return law_; }
    const SystemOptions& options() const { return opt_; }
    const NeighbourList& neighbourList() const { return nl_; }
    const Diagnostics& diagnostics() const { return diag_; }
    double dtDEM() const { return dt_; }
    long step() const { return step_; }
    double time() const { return time_; }
    bool initialised() const { return initialised_; }
    // Total force on a rigid group (all kinds + load), from the last evaluation (implicit
    // lubrication: of the last sub-step; drag: mean over the last advance()).
    Vec3 groupTotalForce(std::size_t g) const;
    // Total torque on a freely rotating group about its centre of mass, from the last
    // evaluation (zero for fixed-rotation groups).
    Vec3 groupTotalTorque(std::size_t g) const;
    // Contact history of a pair / a particle-wall pair (nullptr when not listed).
    const ContactState* pairHistory(std::size_t i, std::size_t j) const;
    const ContactState& wallHistory(std::size_t i, std::size_t w) const { return wallHist_[i * walls_.size() + w]; }
    // The implicit lubrication/drag solver (lubricated pairs, conjugate-gradient statistics).
    const ImplicitDamping& implicitDamping() const { return damping_; }

private:
    friend class Checkpoint;
    void substep(double h, bool first, bool last);
    void evaluateForces(double h);
    void collectLubricatedPairs();
    void applyImplicitDamping(double h, bool reuseMatrix, bool endOfSubstep);
    void updateBodyForces();
    void rebuildLists(bool wrap);
    void validateOverlaps() const;

    Box box_;
    ContactLaw law_;
    SystemOptions opt_;
    ParticleStore P_;
    std::vector<double> invContactMass_;
    std::vector<RigidGroup> groups_;
    std::vector<Wall> walls_;
    std::vector<ContactState> wallHist_;
    NeighbourList nl_;
    Diagnostics diag_;
    ImplicitDamping damping_;
    bool dragActive_ = false;   // some particle has Kt > 0 or Kr > 0
    bool withholdsHydrodynamics_ = false;   // the law withholds loads in collisions (B17 eq. 22)
    double dt_ = 0.0, time_ = 0.0, skin_ = 0.0;
    long step_ = 0;
    bool initialised_ = false;
};

} // namespace dem
