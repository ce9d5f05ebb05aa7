// libdem -- per-step diagnostics: contact list, stress tensors, contact counts, forces on
// rigid groups by category; instantaneous (last sub-step) and averaged over the sub-steps
// of the last advance() call.
#pragma once

#include "dem/Types.hpp"

#include <vector>

namespace dem {

struct ContactRecord {
    std::size_t i = 0;
    long j = 0;                  // >= 0: particle index; < 0: wall -1-j
    Vec3 branch = Vec3::Zero();  // x_i - x_j (periodic image); wall: x_i - contact point
    Vec3 fn = Vec3::Zero();      // normal contact force on i
    Vec3 ft = Vec3::Zero();      // tangential contact force on i
    Vec3 flub = Vec3::Zero();    // lubrication force on i
    double gap = 0.0;            // surface gap (negative = overlap)
    ContactStatus status = ContactStatus::Rolling;
};

// Force on a rigid group, split by kind (sums over its member particles).
// normal, tangential, lubrication: particle-particle interactions only.
struct GroupForces {
    Vec3 normal = Vec3::Zero();       // normal contact
    Vec3 tangential = Vec3::Zero();   // tangential contact
    Vec3 lubrication = Vec3::Zero();
    Vec3 external = Vec3::Zero();     // external / hydrodynamic (set by the fluid solver)
    Vec3 body = Vec3::Zero();         // gravity with buoyancy
    Vec3 load = Vec3::Zero();         // applied load of the group
    // Particle-wall contact + lubrication on the members: kept apart from the kinds above,
    // which hold the particle-particle interactions only (shear cell: the plate must not
    // lean on the wall unnoticed, doc/rheometry.md)
    Vec3 wallNormal = Vec3::Zero();
    Vec3 wallTangential = Vec3::Zero();
    Vec3 wallLubrication = Vec3::Zero();
    Vec3 wall() const { return wallNormal + wallTangential + wallLubrication; }
    Vec3 total() const { return normal + tangential + lubrication + external + body + load + wall(); }
    void setZero() { *this = GroupForces(); }
    // a particle-particle force on a member (sign -1: the member is the pair's second body)
    void addPairForces(double sign, const Vec3& fn, const Vec3& ft, const Vec3& flub)
    {
        normal += sign * fn;
        tangential += sign * ft;
        lubrication += sign * flub;
    }
    void addWallForces(const Vec3& fn, const Vec3& ft, const Vec3& flub)
    {
        wallNormal += fn;
        wallTangential += ft;
        wallLubrication += flub;
    }
    GroupForces& operator+=(const GroupForces& o);
    GroupForces& operator*=(double s);
};

// Unnormalised stress sums S = sum over contacts of r (x) f (divide by a volume).
// r = x_i - x_j and f = force on i, so compressive contacts give a positive trace.
struct StressSums {
    Mat3 normal = Mat3::Zero();
    Mat3 tangential = Mat3::Zero();
    Mat3 lubrication = Mat3::Zero();
    void setZero() { normal.setZero(); tangential.setZero(); lubrication.setZero(); }
};

struct ContactCounts {
    double rolling = 0.0;      // touching and sticking (all contacts, walls included)
    double sliding = 0.0;      // touching, Coulomb cap active
    double lubrication = 0.0;  // apart, inside the lubrication cut-off
    // particle-particle contacts between two particles of no rigid group (the shear
    // cell's mobile-mobile contacts; contacts with the driven plates are biased to sliding)
    double rollingFree = 0.0;
    double slidingFree = 0.0;
    ContactCounts& operator+=(const ContactCounts& o);
    ContactCounts& operator*=(double s);
};

enum class StressKind { Normal, Tangential, Lubrication, Total };

class Diagnostics {
public:
    // ---- queries
    const std::vector<ContactRecord>& contacts() const { return contacts_; }
    // sum(r (x) f)/V; averaged = mean over the sub-steps of the last advance()
    Mat3 stress(StressKind k, double volume, bool averaged = false) const;
    const StressSums& stressSums(bool averaged = false) const { return averaged ? stressAvg_ : stress_; }
    const ContactCounts& counts(bool averaged = false) const { return averaged ? countsAvg_ : counts_; }
    const GroupForces& groupForces(std::size_t g, bool averaged = false) const
    {
        return averaged ? groupAvg_.at(g) : group_.at(g);
    }
    int substepsLastAdvance() const { return nsub_; }

    // ---- accumulation (used by System / ForceLoop / ImplicitDamping)
    void resize(std::size_t ngroups);
    void beginAdvance();
    void beginSubstep(bool recordContacts);   // clears the instantaneous values
    void endSubstep();                        // adds them to the averages
    void endAdvance();                        // divides the averages by the sub-step count
    bool recording() const { return record_; }
    std::size_t groupCount() const { return group_.size(); }
    // the instantaneous sum of group g, to add a force to
    GroupForces& groupSum(std::size_t g) { return group_[g]; }
    // adds the expression e (r (x) f of one contact) to the instantaneous stress sum of kind k
    // (k != Total); a template so that Eigen evaluates e in place, as the force loops always did
    template <class Expr> void addStress(StressKind k, const Expr& e);
    void addContact(const ContactRecord& c) { contacts_.push_back(c); }
    // sets flub of the record of pair (i, j), searching from cursor on (the records and the
    // implicitly lubricated pairs come in the same order); leaves cursor at the record
    void setRecordedLubrication(std::size_t i, long j, const Vec3& flub, std::size_t& cursor);
    void addCounts(const ContactCounts& c) { counts_ += c; }

private:
    std::vector<ContactRecord> contacts_;
    StressSums stress_;
    ContactCounts counts_;
    std::vector<GroupForces> group_;
    StressSums stressAvg_;
    ContactCounts countsAvg_;
    std::vector<GroupForces> groupAvg_;
    int nsub_ = 0, acc_ = 0;
    bool record_ = false;
};

template <class Expr> void Diagnostics::addStress(StressKind k, const Expr& e)
{
    switch (k) {
    case StressKind::Normal: stress_.normal.noalias() += e; break;
    case StressKind::Tangential: stress_.tangential.noalias() += e; break;
    default: stress_.lubrication.noalias() += e; break;
    }
}

} // namespace dem
