// Test 7: two spheres squeezed together by a constant force F under lubrication only.
// With negligible inertia, 6 pi eta R*^2 (-dh/dt)/h = F gives the Reynolds solution
//   h(t) = h0 exp(-F t / (6 pi eta R*^2))      (B17 eq. 9; Reynolds 1886).
// Inertia is made negligible (light spheres: relaxation time m* h/(6 pi eta R*^2) <= 1e-5 of
// the decay time), and the spheres start at the terminal velocity.
#include "TestUtil.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace demtest;

namespace {

// integration: "implicit" (default) or "explicit" (the earlier scheme, bit for bit)
void squeezeFilmDecay(const std::string& integration)
{
    const double R = 1e-3, Reff = 0.5 * R, eta = 1.0, rho = 10.0, h0 = 1e-4;
    const double c = 6.0 * dem::pi * eta * Reff * Reff;
    const double T = 0.01;        // decay time
    const double F = c / T;
    dem::ContactLawSpec law;
    law.normal = spec("hertz", {{"kn", 1e6}});
    law.lubrication = spec("reynolds", {{"etaF", eta}, {"cutoff", 2 * h0}, {"zetaMin", 1e-7}},
                           {{"integration", integration}});
    dem::SystemOptions o;
    o.dt = 1e-8;
    const dem::Box box(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01), {{false, false, false}});
    dem::System s(box, law, o);
    const double v = 0.5 * F * h0 / c;   // terminal approach speed of each sphere
    dem::ParticleSpec a;
    a.radius = R;
    a.density = rho;
    a.position = Vec3(-(R + 0.5 * h0), 0, 0);
    a.velocity = Vec3(v, 0, 0);
    dem::ParticleSpec b = a;
    b.position = Vec3(R + 0.5 * h0, 0, 0);
    b.velocity = Vec3(-v, 0, 0);
    s.addParticle(a);
    s.addParticle(b);
    s.setExternalForce(0, Vec3(F, 0, 0));
    s.setExternalForce(1, Vec3(-F, 0, 0));
    double worst = 0;
    for (int k = 1; k <= 200; ++k) {
        s.advance(1e-4);   // one "fluid step" = 10^4 DEM sub-steps with the load held
        if (k % 50 == 0) {
            const auto& P = s.particles();
            const double h = (P.x[1] - P.x[0]).norm() - 2 * R;
            const double ht = h0 * std::exp(-s.time() / T);
            worst = std::max(worst, std::abs(h / ht - 1));
            std::printf("[ lubrication %s ] t/T = %.2f: h/h0 = %.6f, analytic %.6f, rel. err %+.2e\n",
                        integration.c_str(), s.time() / T, h / h0, ht / h0, h / ht - 1);
            EXPECT_NEAR(h / ht, 1.0, 1e-2);
        }
    }
    EXPECT_EQ(s.diagnostics().substepsLastAdvance(), 10000);
    EXPECT_EQ(s.diagnostics().counts().lubrication, 1.0);
    EXPECT_LT(worst, 1e-2);
}

} // namespace

TEST(Lubrication, ReynoldsSqueezeFilmDecay) { squeezeFilmDecay("implicit"); }
TEST(Lubrication, ReynoldsSqueezeFilmDecayExplicit) { squeezeFilmDecay("explicit"); }
// here c dt/m* = 6e-5: integration automatic takes the pair explicitly
TEST(Lubrication, ReynoldsSqueezeFilmDecayAutomatic) { squeezeFilmDecay("automatic"); }

TEST(Lubrication, ConstantBelowZetaMinAndZeroBeyondCutoff)
{
    dem::ContactLawSpec spec_;
    spec_.normal = spec("hertz", {{"kn", 1e6}});
    spec_.lubrication = spec("reynolds", {{"etaF", 2.0}, {"cutoff", 1e-4}, {"zetaMin", 1e-6}});
    const dem::ContactLaw law(spec_);
    const double R = 1e-3, vn = -0.01;
    const double fAtMin = law.subModel<dem::ReynoldsLubrication>()->force(1e-6, R, vn);
    EXPECT_NEAR(fAtMin, 6 * dem::pi * 2.0 * R * R * 0.01 / 1e-6, 1e-12 * std::abs(fAtMin));
    EXPECT_GT(fAtMin, 0.0);   // repulsive while approaching
    EXPECT_EQ(law.subModel<dem::ReynoldsLubrication>()->force(0.3e-6, R, vn), fAtMin);
    EXPECT_EQ(law.subModel<dem::ReynoldsLubrication>()->force(1.01e-4, R, vn), 0.0);
    EXPECT_LT(law.subModel<dem::ReynoldsLubrication>()->force(5e-5, R, -vn), 0.0);   // attractive while separating
}
