// Test 2: undamped Hertz collision. Kinetic energy is recovered to 1e-6 and the contact time
// equals t_c = 2.87 (m*^2 / (R* E*^2 u_in))^(1/5) (Johnson 1985 sec. 11.4) within 1 %,
// with k_n = 4/3 E* sqrt(R*).
#include "TestUtil.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace demtest;

namespace {

void run(bool wall, double u, double R1, double R2)
{
    const double E = 1e7, nu = 0.3, rho = 2500.0;
    dem::ContactLawSpec law;
    law.normal = spec("hertz", {{"E", E}, {"nu", nu}});
    const double Estar = E / (2.0 * (1.0 - nu * nu));   // same material on both sides (and the wall)
    const PairProperties pair = pairProperties(wall, R1, R2, rho);
    const double meff = pair.meff, Reff = pair.Reff;
    const double tcTheory = 2.87 * std::pow(meff * meff / (Reff * Estar * Estar * u), 0.2);
    const CollisionSetup c = headOn(wall, u, R1, R2, rho, tcTheory / 2000.0);
    const CollisionResult r = collide(law, c);
    std::printf("[ hertz ] %s u=%g R=(%g,%g): KE after/before - 1 = %.2e, tc/theory - 1 = %+.4f %%, e = %.9f\n",
                wall ? "pw" : "pp", u, R1, R2, r.keRatio - 1.0, 100 * (r.tc / tcTheory - 1), r.e);
    ASSERT_TRUE(r.ended);
    EXPECT_NEAR(r.keRatio, 1.0, 1e-6);
    EXPECT_NEAR(r.tc / tcTheory, 1.0, 1e-2);
}

} // namespace

TEST(HertzUndamped, EqualSpheres) { run(false, 0.5, 0.5e-3, 0.5e-3); }
TEST(HertzUndamped, UnequalSpheres) { run(false, 0.05, 0.4e-3, 0.7e-3); }
TEST(HertzUndamped, SphereOnWall) { run(true, 0.2, 0.5e-3, 0.5e-3); }
