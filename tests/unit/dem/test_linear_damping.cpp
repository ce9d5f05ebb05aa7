// Test: damping sub-model "linear" on the linear spring. A binary head-on collision (and one on
// a wall) rebounds with the set restitution e and lasts the collision time the law reports,
//   T_c = sqrt(m* (pi^2 + ln^2 e) / k_n)
// (linear spring-dashpot: T_c = pi / sqrt(k_n/m* - (c/2m*)^2), e = exp(-c T_c/(2 m*)),
// Schwager & Poeschel 2007 sec. 2; c = 2 m* ln(1/e) / T_c). The contact ends at zero overlap
// (the force may turn attractive near the end, clamp = 0), so both hold to the time-step error.
#include "TestUtil.hpp"

#include "dem/Errors.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace demtest;

namespace {

void run(bool wall, double e, double R1, double R2)
{
    const double kn = 500.0, rho = 2500.0, u = 0.1;
    dem::ContactLawSpec law;
    law.normal = spec("linear", {{"kn", kn}});
    law.damping = spec("linear", {{"e", e}});
    const PairProperties pair = pairProperties(wall, R1, R2, rho);
    const double meff = pair.meff, Reff = pair.Reff;
    const double L = std::log(1.0 / e);
    const double tcSet = std::sqrt(meff * (dem::pi * dem::pi + L * L) / kn);
    // the law's own collision time is the one the damping was set from
    const dem::ContactLaw built(law);
    EXPECT_NEAR(built.collisionTime(meff, Reff, wall, u) / tcSet, 1.0, 1e-14);
    EXPECT_FALSE(built.needsReferenceSpeed());
    const CollisionSetup c = headOn(wall, u, R1, R2, rho, tcSet / 4000.0);
    const CollisionResult r = collide(law, c);
    std::printf("[ linear ] %s e=%g R=(%g,%g): e measured %.6f, T_c/set - 1 = %+.2e\n", wall ? "pw" : "pp", e, R1,
                R2, r.e, r.tc / tcSet - 1.0);
    ASSERT_TRUE(r.ended);
    EXPECT_NEAR(r.e, e, 2e-3 * e);
    EXPECT_NEAR(r.tc / tcSet, 1.0, 2e-3);
}

} // namespace

TEST(LinearDamping, EqualSpheresE09) { run(false, 0.9, 0.5e-3, 0.5e-3); }
TEST(LinearDamping, UnequalSpheresE05) { run(false, 0.5, 0.4e-3, 0.7e-3); }
TEST(LinearDamping, SphereOnWallE07) { run(true, 0.7, 0.5e-3, 0.5e-3); }

TEST(LinearDamping, NeedsLinearSpringAndValidRestitution)
{
    dem::ContactLawSpec l;
    l.normal = spec("hertz", {{"kn", 1e6}});
    l.damping = spec("linear", {{"e", 0.5}});
    try {
        dem::ContactLaw law(l);
        FAIL() << "no error";
    } catch (const dem::InputError& err) {
        EXPECT_NE(std::string(err.what()).find("damping sub-model linear needs normal sub-model linear, not 'hertz'"),
                  std::string::npos) << err.what();
    }
    l.normal = spec("linear", {{"kn", 100.0}});
    l.damping = spec("linear", {{"e", 1.5}});
    try {
        dem::ContactLaw law(l);
        FAIL() << "no error";
    } catch (const dem::InputError& err) {
        const std::string m = err.what();
        EXPECT_NE(m.find("coefficient e of damping sub-model linear = 1.5"), std::string::npos) << m;
    }
}
