// A copied System advances exactly as the original (the fluid side's semi-implicit coupling
// iterations advance copies and keep the accepted one, semiImplicitCoupling): implicit
// lubrication and implicit drag active, so the copy's ImplicitDamping must set up its own
// solver (Eigen's is not copied) and must not share state with the original.
#include "TestUtil.hpp"

#include <gtest/gtest.h>

using namespace demtest;

namespace {

const double R = 0.5e-3;

std::unique_ptr<dem::System> lubricatedPair()
{
    dem::ContactLawSpec law;
    law.normal = spec("hertz");
    law.damping = spec("biegertAdaptive", {{"Tc", 1e-4}, {"eDry", 0.97}, {"StCrit", 5}, {"rhoF", 1000}, {"nuF", 1e-3}});
    law.lubrication = spec("reynolds", {{"etaF", 1.0}, {"cutoff", 0.3 * R}, {"zetaMin", 3e-3 * R}},
                           {{"integration", "implicit"}});
    const dem::Box box(Vec3(-0.02, -0.02, -0.02), Vec3(0.02, 0.02, 0.02), {{false, false, false}});
    auto s = std::make_unique<dem::System>(box, law, dem::SystemOptions());
    for (int k = 0; k < 2; ++k) {
        dem::ParticleSpec p;
        p.radius = R;
        p.density = 1000.0;
        p.position = Vec3((k == 0 ? -1 : 1) * 1.05 * R, 0, 0);
        p.velocity = Vec3((k == 0 ? 1 : -1) * 1e-3, 0, 0);
        s->addParticle(p);
    }
    s->initialise();
    return s;
}

void step(dem::System& s, double Kt)
{
    for (std::size_t i = 0; i < s.numParticles(); ++i) {
        s.setExternalForce(i, Vec3(i == 0 ? 1e-5 : -1e-5, 0, 0));
        s.setExternalDrag(i, Kt, 0.1 * Kt * R * R);
    }
    s.advance(1e-4);
}

} // namespace

TEST(SystemCopy, AdvancesBitForBitAsTheOriginal)
{
    auto a = lubricatedPair();
    for (int n = 0; n < 3; ++n) step(*a, 1e-3);
    dem::System b(*a);
    for (int n = 0; n < 5; ++n) {
        step(*a, 2e-3);
        step(b, 2e-3);
    }
    for (std::size_t i = 0; i < a->numParticles(); ++i) {
        EXPECT_EQ(a->particles().x[i], b.particles().x[i]);
        EXPECT_EQ(a->particles().v[i], b.particles().v[i]);
        EXPECT_EQ(a->appliedExternalForce(i), b.appliedExternalForce(i));
    }
    EXPECT_GT(a->implicitDamping().pairs().size(), 0u);   // the lubrication was active
}

TEST(SystemCopy, IsIndependentOfTheOriginal)
{
    auto a = lubricatedPair();
    step(*a, 1e-3);
    dem::System b(*a);
    const Vec3 x0 = b.particles().x[0];
    for (int n = 0; n < 5; ++n) step(*a, 1e-3);   // the original moves on
    EXPECT_EQ(b.particles().x[0], x0);
    step(b, 1e-3);                                 // the copy still advances on its own data
    EXPECT_NE(b.particles().x[0], x0);
    b = *a;                                        // assignment takes the original's state
    step(*a, 1e-3);
    step(b, 1e-3);
    EXPECT_EQ(a->particles().x[0], b.particles().x[0]);
}
