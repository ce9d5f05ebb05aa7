// Test: the diagnostics keep apart what the shear-cell rheometry must not mix
// (doc/rheometry.md). Three touching spheres in a row on a wall: A and B free, C a one-member
// fixed rigid group. Every particle touches the wall, A-B and B-C touch each other.
//  - counts: all touching contacts = 2 pairs + 3 wall contacts; the contacts of two particles
//    of no group (ContactCounts::*Free) = the A-B pair only;
//  - group forces: the B-C pair force on C lies along x (the line of centres) and the wall
//    force along y (the wall normal), so GroupForces::normal has no y part (to the tilt of
//    the row after one step) and the wall sums no x part; together they are C's whole contact force.
// Both the specialised (hertz + linearHistory) and the generic pair loop; with and without the
// stress sums (without them, and with no contact list, the loop passes only the pairs with a
// group member to its diagnostics: suspensionFoam's case); with the group member C at the end
// of the row of higher index (the pair B-C has it second) and of lower index (first).
#include "TestUtil.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace demtest;

namespace {

void runSplit(bool generic, bool stress = true, bool groupFirst = false)
{
    const double R = 1e-3, rho = 2500.0, delta = 5e-7;
    dem::ContactLawSpec law;
    law.normal = spec("hertz", {{"E", 1e7}, {"nu", 0.3}});
    law.tangential = spec("linearHistory", {{"mu", 0.5}, {"kt", 100.0}});
    dem::SystemOptions o;
    o.dt = 1e-7;
    o.genericForceLoop = generic;
    o.computeStress = stress;
    // (a recorded sub-step passes every pair to the diagnostics; without stress sums, record
    // none, so that the one sub-step here passes only the pairs with a group member)
    if (!stress) o.recordContacts = false;
    const dem::Box box(Vec3(-0.01, 0, -0.01), Vec3(0.01, 0.01, 0.01), {{false, false, false}});
    dem::System s(box, law, o);
    for (int k = 0; k < 3; ++k) {
        dem::ParticleSpec p;
        p.radius = R;
        p.density = rho;
        p.position = Vec3(k * (2 * R - delta), R - delta, 0);
        s.addParticle(p);
    }
    dem::WallSpec w;
    w.point = Vec3::Zero();
    w.normal = Vec3::UnitY();
    s.addWall(w);
    dem::RigidGroupSpec g;
    const std::size_t iC = groupFirst ? 0 : 2;   // C; B is particle 1
    g.members = {iC};
    g.axes = {{dem::AxisMode::Fixed, dem::AxisMode::Fixed, dem::AxisMode::Fixed}};
    const std::size_t gc = s.addRigidGroup(g);
    s.advance(o.dt);

    const auto& c = s.diagnostics().counts();
    EXPECT_EQ(c.rolling + c.sliding, 5.0);
    EXPECT_EQ(c.rollingFree + c.slidingFree, 1.0);
    const auto& G = s.diagnostics().groupForces(gc);
    const Vec3 fC = s.particles().fContact[iC];
    const double away = groupFirst ? -1.0 : 1.0;   // B pushes C away from it, along x
    EXPECT_GT(away * G.normal.x(), 0.0);
    EXPECT_LT(std::abs(G.normal.y()), 1e-6 * std::abs(G.normal.x()));   // (the row tilts by ~v dt / R)
    EXPECT_GT(G.wallNormal.y(), 0.0);         // the wall pushes C up
    EXPECT_EQ(G.wallNormal.x(), 0.0);
    EXPECT_NEAR((G.normal + G.tangential + G.lubrication + G.wall() - fC).norm(), 0.0, 1e-12 * fC.norm());
}

} // namespace

TEST(ContactSplit, FreePairsAndWallForcesApartSpecialised) { runSplit(false); }
TEST(ContactSplit, FreePairsAndWallForcesApartGeneric) { runSplit(true); }
TEST(ContactSplit, WithoutStressSumsSecondBodyInGroup) { runSplit(false, false, false); }
TEST(ContactSplit, WithoutStressSumsFirstBodyInGroup) { runSplit(false, false, true); }
TEST(ContactSplit, WithStressSumsFirstBodyInGroup) { runSplit(false, true, true); }
