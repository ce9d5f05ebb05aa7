// Test 10: bad input throws dem::InputError (a std::invalid_argument) whose message names the
// parameter and its value.
#include "TestUtil.hpp"
#include "dem/Errors.hpp"

#include <gtest/gtest.h>

#include <functional>

using namespace demtest;

namespace {

// Runs f, expects an InputError whose message contains every string in `parts`.
void expectError(const std::function<void()>& f, std::vector<std::string> parts)
{
    try {
        f();
        ADD_FAILURE() << "no exception; expected one mentioning '" << parts.front() << "'";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(dynamic_cast<const dem::InputError*>(&e), nullptr);
        const std::string msg = e.what();
        for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "message: " << msg << "\nmissing: " << p;
    }
}

dem::ContactLawSpec goodLaw()
{
    dem::ContactLawSpec l;
    l.normal = spec("hertz");
    l.damping = spec("biegertAdaptive", {{"Tc", 1e-4}, {"eDry", 0.9}, {"uCrit", 1e-3}});
    l.tangential = spec("linearHistory", {{"mu", 0.3}});
    return l;
}

const dem::Box box(Vec3::Zero(), Vec3(0.01, 0.01, 0.01), {{true, false, true}});

dem::ParticleSpec particle(const Vec3& x, double R = 0.5e-3)
{
    dem::ParticleSpec p;
    p.position = x;
    p.radius = R;
    p.density = 2500.0;
    return p;
}

} // namespace

TEST(InputErrors, NegativeRadius)
{
    dem::System s(box, goodLaw());
    for (int i = 0; i < 12; ++i) s.addParticle(particle(Vec3(0.001 * (i % 8) + 0.0005, 0.002 + 0.001 * (i / 8), 0.005)));
    expectError([&] { s.addParticle(particle(Vec3(0.005, 0.005, 0.005), -0.001)); },
                {"radius of particle 12", "-0.001", "must be > 0"});
}

TEST(InputErrors, NonPositiveDensity)
{
    dem::System s(box, goodLaw());
    auto p = particle(Vec3(0.005, 0.005, 0.005));
    p.density = 0;
    expectError([&] { s.addParticle(p); }, {"density of particle 0", "= 0"});
}

TEST(InputErrors, RestitutionOutsideUnitInterval)
{
    auto l = goodLaw();
    l.damping.coeffs["eDry"] = 1.2;
    expectError([&] { dem::ContactLaw law(l); }, {"eDry", "1.2", "(0, 1]"});
    l.damping.coeffs["eDry"] = 0.0;
    expectError([&] { dem::ContactLaw law(l); }, {"eDry", "= 0"});
    dem::ContactLawSpec v;
    v.normal = spec("hertz", {{"E", 1e7}, {"nu", 0.3}});
    v.damping = spec("viscoelasticHertz", {{"e", -0.5}});
    expectError([&] { dem::ContactLaw law(v); }, {"coefficient e", "-0.5"});
}

TEST(InputErrors, NegativeFriction)
{
    auto l = goodLaw();
    l.tangential.coeffs["mu"] = -0.1;
    expectError([&] { dem::ContactLaw law(l); }, {"mu", "-0.1"});
    l.tangential.coeffs = {{"muS", 0.2}, {"muK", 0.5}};
    expectError([&] { dem::ContactLaw law(l); }, {"muK", "0.5", "muS = 0.2"});
}

TEST(InputErrors, LubricationCutoffBelowZetaMin)
{
    auto l = goodLaw();
    l.lubrication = spec("reynolds", {{"etaF", 1e-3}, {"cutoff", 1e-6}, {"zetaMin", 2e-6}});
    expectError([&] { dem::ContactLaw law(l); }, {"cutoff", "1e-06", "zetaMin = 2e-06"});
    l.lubrication.coeffs.erase("etaF");
    expectError([&] { dem::ContactLaw law(l); }, {"etaF", "missing"});
    l.lubrication = spec("reynolds", {{"etaF", 1e-3}, {"cutoff", 1e-4}, {"zetaMin", 2e-6}}, {{"integration", "semi"}});
    expectError([&] { dem::ContactLaw law(l); }, {"option integration = 'semi'", "reynolds", "implicit, explicit"});
    // implicitAbove: only with integration automatic, in (0, 1]
    l.lubrication = spec("reynolds", {{"etaF", 1e-3}, {"cutoff", 1e-4}, {"zetaMin", 2e-6}, {"implicitAbove", 0.2}},
                         {{"integration", "implicit"}});
    expectError([&] { dem::ContactLaw law(l); }, {"implicitAbove", "0.2", "integration = automatic"});
    l.lubrication = spec("reynolds", {{"etaF", 1e-3}, {"cutoff", 1e-4}, {"zetaMin", 2e-6}, {"implicitAbove", 0}});
    expectError([&] { dem::ContactLaw law(l); }, {"implicitAbove", "0", "(0, 1]"});
    l.lubrication = spec("reynolds", {{"etaF", 1e-3}, {"cutoff", 1e-4}, {"zetaMin", 2e-6}, {"implicitAbove", 3}});
    expectError([&] { dem::ContactLaw law(l); }, {"implicitAbove", "3", "(0, 1]"});
}

TEST(InputErrors, OverlappingStart)
{
    dem::System s(box, goodLaw());
    s.addParticle(particle(Vec3(0.004, 0.005, 0.005)));
    s.addParticle(particle(Vec3(0.0049, 0.005, 0.005)));   // overlap 1e-4 m
    expectError([&] { s.initialise(); }, {"initial overlap of particles 0 and 1", "0.0001"});
    dem::System t(box, goodLaw());
    t.addParticle(particle(Vec3(0.004, 0.0004, 0.005)));
    dem::WallSpec w;
    w.normal = Vec3::UnitY();
    t.addWall(w);
    expectError([&] { t.initialise(); }, {"overlap of particle 0 with wall 0", "= 9.99999", "tolerance 5e-07"});
}

TEST(InputErrors, ParticleOutsideNonPeriodicBox)
{
    dem::System s(box, goodLaw());
    expectError([&] { s.addParticle(particle(Vec3(0.005, 0.02, 0.005))); }, {"y position of particle 0", "0.02"});
    // periodic axes accept any position (it is wrapped)
    EXPECT_NO_THROW(s.addParticle(particle(Vec3(0.015, 0.005, -0.001))));
}

TEST(InputErrors, UnknownSubModelOrCoefficient)
{
    auto l = goodLaw();
    l.normal.name = "hertzz";
    expectError([&] { dem::ContactLaw law(l); }, {"normal sub-model", "'hertzz'", "known: hertz, linear"});
    l = goodLaw();
    l.tangential.name = "coulomb";
    expectError([&] { dem::ContactLaw law(l); }, {"tangential sub-model", "'coulomb'"});
    l = goodLaw();
    l.damping.coeffs["Tcc"] = 1.0;
    expectError([&] { dem::ContactLaw law(l); }, {"Tcc", "not a coefficient"});
    l = goodLaw();
    l.tangential.options["slip"] = "lammps2";
    expectError([&] { dem::ContactLaw law(l); }, {"slip", "lammps2"});
    dem::ContactLawSpec v;
    v.normal = spec("linear", {{"kn", 1e3}});
    v.damping = spec("viscoelasticHertz", {{"e", 0.5}});
    expectError([&] { dem::ContactLaw law(v); }, {"viscoelasticHertz", "needs normal sub-model hertz"});
}

TEST(InputErrors, OptionsAndCoupling)
{
    dem::SystemOptions o;
    o.substepsPerCollision = 0;
    expectError([&] { dem::System s(box, goodLaw(), o); }, {"substepsPerCollision", "= 0"});
    // fewer than 5 sub-steps per collision do not resolve a contact (the "1 or 2")
    for (int n : {1, 2, 4}) {
        o.substepsPerCollision = n;
        expectError([&] { dem::System s(box, goodLaw(), o); }, {"substepsPerCollision", ">= 5"});
    }
    o.substepsPerCollision = 5;
    EXPECT_NO_THROW(dem::System(box, goodLaw(), o));
    // an explicit DEM step above T_c/5 (Tc = 1e-4 s) is refused at initialise
    dem::SystemOptions e;
    e.dt = 5e-5;
    dem::System u(box, goodLaw(), e);
    u.addParticle(particle(Vec3(0.005, 0.005, 0.005)));
    expectError([&] { u.initialise(); }, {"option dt", "collision time"});
    dem::ContactLawSpec h;
    h.normal = spec("hertz", {{"E", 1e7}, {"nu", 0.3}});
    dem::System s(box, h);
    s.addParticle(particle(Vec3(0.005, 0.005, 0.005)));
    expectError([&] { s.initialise(); }, {"referenceSpeed", "= 0"});
    dem::System t(box, goodLaw());
    t.addParticle(particle(Vec3(0.005, 0.005, 0.005)));
    expectError([&] { t.advance(-1e-3); }, {"dtFluid", "-0.001"});
    dem::RigidGroupSpec g;
    g.members = {3};
    expectError([&] { t.addRigidGroup(g); }, {"member 0 of rigid group 0", "= 3"});
    dem::WallSpec w;
    w.normal = Vec3::Zero();
    expectError([&] { t.addWall(w); }, {"normal length of wall 0", "= 0"});
    expectError([&] { dem::Box b(Vec3::Zero(), Vec3(1, -1, 1), {{false, false, false}}); }, {"box length in y", "-1"});
}
