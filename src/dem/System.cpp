#include "dem/System.hpp"
#include "dem/Errors.hpp"
#include "dem/ForceLoop.hpp"
#include "dem/Integrator.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

namespace {
const char* axisName(int a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }
} // namespace

System::System(const Box& box, const ContactLawSpec& law, const SystemOptions& options)
    : System(box, ContactLaw(law), options)
{
}

System::System(const Box& box, const ContactLaw& law, const SystemOptions& options)
    : box_(box), law_(law), opt_(options)
{
    if (const auto* b = law_.subModel<BiegertAdaptiveDamping>()) withholdsHydrodynamics_ = b->withholdInContact;
    requireNonNegative("option fluidDensity", opt_.fluidDensity);
    requireNonNegative("option skin", opt_.skin);
    requireNonNegative("option dt", opt_.dt);
    requireNonNegative("option referenceSpeed", opt_.referenceSpeed);
    requireNonNegative("option overlapTolerance", opt_.overlapTolerance);
    if (opt_.substepsPerCollision < minSubstepsPerCollision)
        inputError("option substepsPerCollision", opt_.substepsPerCollision,
                   "must be >= " + std::to_string(minSubstepsPerCollision) +
                       " (sub-steps per collision time; fewer do not resolve a contact)");
    for (int a = 0; a < 3; ++a) requireFinite(std::string("gravity ") + axisName(a), opt_.gravity[a]);
    damping_.setPreconditioner(opt_.implicitPreconditioner);
}

std::size_t System::addParticle(const ParticleSpec& p)
{
    const std::string id = "particle " + std::to_string(P_.size());
    if (!(p.radius > 0.0) || !std::isfinite(p.radius)) inputError("radius of " + id, p.radius, "must be > 0");
    if (!(p.density > 0.0) || !std::isfinite(p.density)) inputError("density of " + id, p.density, "must be > 0");
    for (int a = 0; a < 3; ++a) {
        requireFinite(std::string(axisName(a)) + " position of " + id, p.position[a]);
        requireFinite(std::string(axisName(a)) + " velocity of " + id, p.velocity[a]);
        requireFinite(std::string(axisName(a)) + " angular velocity of " + id, p.angularVelocity[a]);
        if (!box_.periodic(a) && (p.position[a] < box_.lo()[a] || p.position[a] > box_.hi()[a]))
            inputError(std::string(axisName(a)) + " position of " + id, p.position[a],
                       "must be inside the non-periodic box range [" + formatDouble(box_.lo()[a]) + ", " +
                           formatDouble(box_.hi()[a]) + "]");
    }
    initialised_ = false;
    return P_.add(p);
}

std::size_t System::addWall(const WallSpec& w)
{
    const std::string id = "wall " + std::to_string(walls_.size());
    const double len = w.normal.norm();
    if (!(len > 0.0) || !std::isfinite(len)) inputError("normal length of " + id, len, "must be > 0");
    for (int a = 0; a < 3; ++a) {
        requireFinite(std::string(axisName(a)) + " point of " + id, w.point[a]);
        requireFinite(std::string(axisName(a)) + " velocity of " + id, w.velocity[a]);
    }
    Wall W;
    W.point = w.point;
    W.normal = w.normal / len;
    W.velocity = w.velocity;
    W.name = w.name;
    walls_.push_back(W);
    initialised_ = false;
    return walls_.size() - 1;
}

std::size_t System::addRigidGroup(const RigidGroupSpec& s)
{
    const std::size_t gi = groups_.size();
    const std::string id = "rigid group " + std::to_string(gi) + (s.name.empty() ? "" : " (" + s.name + ")");
    if (s.members.empty()) inputError("number of members of " + id, 0.0, "must be > 0");
    RigidGroup g;
    g.name = s.name;
    g.axes = s.axes;
    g.load = s.load;
    g.prescribed = s.velocity;
    g.velocity = s.velocity;
    for (int a = 0; a < 3; ++a) {
        requireFinite(std::string(axisName(a)) + " load of " + id, s.load[a]);
        requireFinite(std::string(axisName(a)) + " velocity of " + id, s.velocity[a]);
        requireFinite(std::string(axisName(a)) + " angular velocity of " + id, s.angularVelocity[a]);
    }
    for (std::size_t k = 0; k < s.members.size(); ++k) {
        const std::size_t m = s.members[k];
        const std::string mid = "member " + std::to_string(k) + " of " + id;
        if (m >= P_.size())
            inputError(mid, static_cast<double>(m), "must be < the number of particles " + std::to_string(P_.size()));
        if (P_.group[m] >= 0)
            inputError(mid, static_cast<double>(m),
                       "is already a member of rigid group " + std::to_string(P_.group[m]));
        P_.group[m] = static_cast<int>(gi);
        g.mass += P_.mass[m];
    }
    g.members = s.members;
    g.applyConstraints();
    if (!s.fixedRotation) {
        // free rotation: centre of mass, inertia tensor about it (parallel-axis theorem) and the
        // principal body frame; offsets unwrapped by the minimum image relative to member 0
        g.rotates = true;
        const std::size_t n = g.members.size();
        const Vec3 x0 = P_.x[g.members[0]];
        std::vector<Vec3> d(n);
        Vec3 Xc = Vec3::Zero();
        for (std::size_t k = 0; k < n; ++k) {
            d[k] = P_.x[g.members[k]] - x0;
            box_.minimumImage(d[k]);
            Xc += P_.mass[g.members[k]] * d[k];
        }
        Xc /= g.mass;
        Mat3 I = Mat3::Zero();
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t m = g.members[k];
            d[k] -= Xc;
            const double R = P_.radius[m];
            I += (0.4 * P_.mass[m] * R * R + P_.mass[m] * d[k].squaredNorm()) * Mat3::Identity() -
                 P_.mass[m] * d[k] * d[k].transpose();
        }
        g.com = x0 + Xc;
        const Eigen::SelfAdjointEigenSolver<Mat3> es(I);
        Mat3 V = es.eigenvectors();
        if (V.determinant() < 0.0) V.col(2) = -V.col(2);
        g.inertiaBody = es.eigenvalues();
        for (int a = 0; a < 3; ++a)
            if (!(g.inertiaBody[a] > 0.0) || !std::isfinite(g.inertiaBody[a]))
                inputError("principal moment of inertia of " + id, g.inertiaBody[a], "must be > 0");
        g.orientation = Quat(V);
        g.orientation.normalize();
        const Mat3 R0 = g.orientation.toRotationMatrix();
        g.bodyOffsets.resize(n);
        g.bodyQuats.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            g.bodyOffsets[k] = R0.transpose() * d[k];
            g.bodyQuats[k] = g.orientation.conjugate() * P_.q[g.members[k]];
        }
        g.angularMomentum = I * s.angularVelocity;
        g.updateOmega();
    }
    Integrator::setMemberVelocities(P_, g);
    groups_.push_back(g);
    initialised_ = false;
    return gi;
}

void System::updateBodyForces()
{
    // gravity with buoyancy: (rho_p - rho_f) V g
    for (std::size_t i = 0; i < P_.size(); ++i) {
        const double R = P_.radius[i];
        const double V = 4.0 / 3.0 * pi * R * R * R;
        P_.fBody[i] = (P_.mass[i] - opt_.fluidDensity * V) * opt_.gravity;
    }
}

void System::rebuildLists(bool wrap)
{
    if (wrap)
        for (auto& x : P_.x) box_.wrap(x);
    nl_.build(P_.x, P_.radius, P_.group, box_);
}

void System::validateOverlaps() const
{
    const double tol = opt_.overlapTolerance;
    for (std::size_t i = 0; i < P_.size(); ++i) {
        for (std::size_t k = nl_.begin(i); k < nl_.end(i); ++k) {
            const std::size_t j = nl_.partner(k);
            const Vec3 d = P_.x[i] - P_.x[j] + nl_.shift(k);
            const double ov = P_.radius[i] + P_.radius[j] - d.norm();
            const double lim = tol * std::min(P_.radius[i], P_.radius[j]);
            if (ov > lim)
                inputError("initial overlap of particles " + std::to_string(i) + " and " + std::to_string(j), ov,
                           "m exceeds the tolerance " + formatDouble(lim) + " m (overlapTolerance x min radius)");
        }
        for (std::size_t w = 0; w < walls_.size(); ++w) {
            const double ov = P_.radius[i] - walls_[w].distance(P_.x[i]);
            const double lim = tol * P_.radius[i];
            if (ov > lim)
                inputError("initial overlap of particle " + std::to_string(i) + " with wall " + std::to_string(w), ov,
                           "m exceeds the tolerance " + formatDouble(lim) + " m (overlapTolerance x radius)");
        }
    }
}

void System::initialise()
{
    if (P_.size() == 0) inputError("number of particles", 0.0, "must be > 0");
    if (P_.size() > std::numeric_limits<std::uint32_t>::max())
        inputError("number of particles", static_cast<double>(P_.size()), "is too large");
    double Rmax = 0.0, Rmin = std::numeric_limits<double>::max();
    std::size_t iMin = 0;
    for (std::size_t i = 0; i < P_.size(); ++i) {
        Rmax = std::max(Rmax, P_.radius[i]);
        if (P_.radius[i] < Rmin) { Rmin = P_.radius[i]; iMin = i; }
    }
    skin_ = opt_.skin > 0.0 ? opt_.skin : 0.2 * Rmax;
    law_.setGravity(opt_.gravity.norm());
    updateBodyForces();
    // contact mass: members of groups with a constrained axis count as infinitely heavy;
    // members of fully free groups move with the group mass
    invContactMass_.assign(P_.size(), 0.0);
    for (std::size_t i = 0; i < P_.size(); ++i) {
        const int g = P_.group[i];
        if (g < 0) { invContactMass_[i] = P_.invMass[i]; continue; }
        const RigidGroup& G = groups_[static_cast<std::size_t>(g)];
        bool allFree = true;
        for (int a = 0; a < 3; ++a) allFree = allFree && G.axes[a] == AxisMode::Free;
        invContactMass_[i] = allFree ? 1.0 / G.mass : 0.0;
    }
    // DEM time step: explicit, or T_c / N (the most critical pair: smallest particle)
    if (opt_.dt > 0.0) {
        dt_ = opt_.dt;
        // an explicit step must still resolve the collision time, where the law can tell it
        if (!law_.needsReferenceSpeed() || opt_.referenceSpeed > 0.0) {
            const double m = P_.mass[iMin];
            double tc = law_.collisionTime(0.5 * m, 0.5 * Rmin, false, opt_.referenceSpeed);
            if (!walls_.empty()) tc = std::min(tc, law_.collisionTime(m, Rmin, true, opt_.referenceSpeed));
            if (std::isfinite(tc) && tc > 0.0 && dt_ > tc / minSubstepsPerCollision)
                inputError("option dt", dt_,
                           "exceeds the collision time " + formatDouble(tc) + " s / " +
                               std::to_string(minSubstepsPerCollision) + " (set a smaller dt)");
        }
    } else {
        if (law_.needsReferenceSpeed() && !(opt_.referenceSpeed > 0.0))
            inputError("option referenceSpeed", opt_.referenceSpeed,
                       "must be > 0 to estimate the Hertz collision time (or set option dt)");
        const double m = P_.mass[iMin];
        double tc = law_.collisionTime(0.5 * m, 0.5 * Rmin, false, opt_.referenceSpeed);
        if (!walls_.empty()) tc = std::min(tc, law_.collisionTime(m, Rmin, true, opt_.referenceSpeed));
        dt_ = tc / opt_.substepsPerCollision;
    }
    wallHist_.assign(P_.size() * walls_.size(), ContactState());
    diag_.resize(groups_.size());
    nl_ = NeighbourList();
    nl_.setCutoff(law_.extraCutoff(), skin_);
    rebuildLists(false);
    validateOverlaps();
    // initial forces (h = 0: tangential springs are not advanced)
    diag_.beginAdvance();
    diag_.beginSubstep(opt_.recordContacts);
    evaluateForces(0.0);
    diag_.endSubstep();
    diag_.endAdvance();
    initialised_ = true;
}

void System::setExternalForce(std::size_t i, const Vec3& F, const Vec3& T)
{
    if (i >= P_.size()) inputError("particle index", static_cast<double>(i), "must be < " + std::to_string(P_.size()));
    P_.fExt[i] = F;
    P_.tExt[i] = T;
}

void System::setExternalDrag(std::size_t i, double Kt, double Kr)
{
    if (i >= P_.size()) inputError("particle index", static_cast<double>(i), "must be < " + std::to_string(P_.size()));
    const std::string id = " of particle " + std::to_string(i);
    requireNonNegative("translational drag coefficient Kt" + id, Kt);
    requireNonNegative("rotational drag coefficient Kr" + id, Kr);
    if (withholdsHydrodynamics_ && (Kt > 0.0 || Kr > 0.0))
        inputError("damping option hydrodynamicsInContact withhold (B17 eq. 22) works with the explicit "
                   "fluid coupling only; a drag coefficient was set" + id);
    P_.dragKt[i] = Kt;
    P_.dragKr[i] = Kr;
    dragActive_ = dragActive_ || Kt > 0.0 || Kr > 0.0;
}

void System::clearExternalForces()
{
    for (auto& f : P_.fExt) f.setZero();
    for (auto& t : P_.tExt) t.setZero();
    std::fill(P_.dragKt.begin(), P_.dragKt.end(), 0.0);
    std::fill(P_.dragKr.begin(), P_.dragKr.end(), 0.0);
    for (auto& f : P_.fDrag) f.setZero();
    for (auto& t : P_.tDrag) t.setZero();
    dragActive_ = false;
}

void System::setGroupVelocity(std::size_t g, const Vec3& U)
{
    if (g >= groups_.size()) inputError("rigid group index", static_cast<double>(g), "is out of range");
    groups_[g].prescribed = U;
    groups_[g].applyConstraints();
    if (groups_[g].rotates) Integrator::setMemberVelocities(P_, groups_[g]);
    else for (std::size_t m : groups_[g].members) P_.v[m] = groups_[g].velocity;
}

void System::setGroupLoad(std::size_t g, const Vec3& load)
{
    if (g >= groups_.size()) inputError("rigid group index", static_cast<double>(g), "is out of range");
    groups_[g].load = load;
}

void System::setWallVelocity(std::size_t w, const Vec3& V)
{
    if (w >= walls_.size()) inputError("wall index", static_cast<double>(w), "is out of range");
    walls_[w].velocity = V;
}

Vec3 System::groupTotalForce(std::size_t g) const
{
    Vec3 F = Integrator::groupForce(P_, groups_.at(g));
    for (std::size_t m : groups_[g].members) F += P_.fLub[m] + P_.fDrag[m];
    return F;
}
Vec3 System::groupTotalTorque(std::size_t g) const { return Integrator::groupTorque(P_, groups_.at(g)); }

const ContactState* System::pairHistory(std::size_t i, std::size_t j) const
{
    const long k = nl_.find(i, j);
    return k < 0 ? nullptr : &nl_.history(static_cast<std::size_t>(k));
}

void System::evaluateForces(double h)
{
    ForceLoopOptions fo;
    fo.stress = opt_.computeStress;
    fo.generic = opt_.genericForceLoop;
    fo.lubricationStep = dt_;
    if (law_.implicitLubrication()) fo.implicitPairs = &damping_.pairsToCollect();
    computeContactForces(P_, invContactMass_, nl_, walls_, wallHist_, law_, h, fo, diag_);
    // per-group external / body / load parts (the contact parts come from the force loop)
    for (std::size_t g = 0; g < groups_.size(); ++g) {
        GroupForces& G = diag_.groupSum(g);
        for (std::size_t m : groups_[g].members) {
            G.external += P_.fExt[m];
            G.body += P_.fBody[m];
        }
        G.load = groups_[g].load;
    }
}

void System::collectLubricatedPairs()
{
    if (law_.implicitLubrication())
        damping_.collectPairs(P_, invContactMass_, nl_, walls_, *law_.subModel<ReynoldsLubrication>(), dt_);
}

void System::applyImplicitDamping(double h, bool reuseMatrix, bool endOfSubstep)
{
    if (law_.implicitLubrication() || dragActive_)
        damping_.apply(P_, groups_, walls_, 0.5 * h, dragActive_, reuseMatrix, opt_.computeStress, endOfSubstep,
                       diag_);
}

// Velocity Verlet with the lubrication and drag by backward Euler over each half step
// (symmetric splitting, doc/dem.md): kick(h/2), damp(h/2), drift(h), forces, kick(h/2), damp(h/2).
// Without implicit lubrication and drag the damping steps do nothing (plain velocity Verlet).
// Inside an advance() the first damping step has the matrix of the previous one (same pairs,
// h and drag); the first sub-step assembles it anew (drag, h or the set-up may have changed).
void System::substep(double h, bool first, bool last)
{
    diag_.beginSubstep(last && opt_.recordContacts);
    if (law_.implicitLubrication())
        for (auto& f : P_.fLub) f.setZero();
    Integrator::kick(P_, groups_, h);
    applyImplicitDamping(h, !first, false);
    Integrator::drift(P_, groups_, walls_, box_, h);
    if (nl_.needsRebuild(P_.x)) rebuildLists(true);
    evaluateForces(h);
    Integrator::kick(P_, groups_, h);
    applyImplicitDamping(h, false, true);
    ++step_;
    time_ += h;
    diag_.endSubstep();
}

long System::substepsFor(double dtFluid)
{
    if (!(dtFluid > 0.0) || !std::isfinite(dtFluid)) inputError("dtFluid", dtFluid, "must be > 0");
    if (!initialised_) initialise();
    const long n = static_cast<long>(std::ceil(dtFluid / dt_ * (1.0 - 1e-12)));
    return n < 1 ? 1 : n;
}

void System::advance(double dtFluid)
{
    const long n = substepsFor(dtFluid);
    const double h = dtFluid / static_cast<double>(n);
    // drag coefficients set back to zero switch the implicit drag off again
    if (dragActive_) {
        dragActive_ = std::any_of(P_.dragKt.begin(), P_.dragKt.end(), [](double k) { return k > 0.0; }) ||
                      std::any_of(P_.dragKr.begin(), P_.dragKr.end(), [](double k) { return k > 0.0; });
        if (!dragActive_) {   // no stale applied drag in appliedExternalForce/Torque
            for (auto& f : P_.fDrag) f.setZero();
            for (auto& t : P_.tDrag) t.setZero();
        }
    }
    if (dragActive_) {   // the drag acts relative to the velocities at the start
        P_.vRef = P_.v;
        P_.wRef = P_.w;
        for (auto& f : P_.fDrag) f.setZero();
        for (auto& t : P_.tDrag) t.setZero();
    }
    for (auto& f : P_.fWithheld) f.setZero();
    for (auto& t : P_.tWithheld) t.setZero();
    diag_.beginAdvance();
    damping_.forgetPreviousChange();
    for (long s = 0; s < n; ++s) substep(h, s == 0, s == n - 1);
    diag_.endAdvance();
    if (withholdsHydrodynamics_) {   // withheld impulse -> mean over the fluid step
        for (auto& f : P_.fWithheld) f /= dtFluid;
        for (auto& t : P_.tWithheld) t /= dtFluid;
    }
    if (dragActive_) {   // drag impulse -> mean drag force over the fluid step
        for (auto& f : P_.fDrag) f /= dtFluid;
        for (auto& t : P_.tDrag) t /= dtFluid;
    }
}

} // namespace dem
