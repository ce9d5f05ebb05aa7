// Implicit squeeze-film lubrication (backward Euler on the pair resistance network,
// ImplicitDamping): bodies pushed together by a constant force F through a fluid of viscosity
// eta approach at the quasi-steady speed -g_n = F max(zeta, zeta_min)/(6 pi eta R*^2)
// (B17 eq. 9 balanced by F; inertia lag m* zeta F/(6 pi eta R*^2)^2 <= 0.3 % here), with a
// realistic DEM step T_c/20 for which the explicit scheme is unstable below
// zeta = (6 pi eta R*^2) h/(2 m*) ~ 0.02 R.
#include "TestUtil.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

using namespace demtest;

namespace {

const double d = 1e-3, R = 0.5 * d, rho = 1000.0, eta = 1.0;
const double zetaMin = 3e-3 * R, cutoff = 0.3 * R;
const double F = 1e-4;          // [N]
const double dtFluid = 1e-4;    // one "fluid step" per advance()

dem::ContactLawSpec wetLaw(const std::string& integration)
{
    dem::ContactLawSpec law;
    law.normal = spec("hertz");
    law.damping = spec("biegertAdaptive", {{"Tc", 1e-4}, {"eDry", 0.97}, {"StCrit", 5}, {"rhoF", 1000}, {"nuF", 1e-3}});
    law.lubrication = spec("reynolds", {{"etaF", eta}, {"cutoff", cutoff}, {"zetaMin", zetaMin}},
                           {{"integration", integration}});
    return law;
}

double resistanceCoefficient(double Reff) { return 6.0 * dem::pi * eta * Reff * Reff; }

std::unique_ptr<dem::System> freeSpace(const std::string& integration,
                                       dem::ImplicitPreconditioner pre = dem::ImplicitPreconditioner::BlockJacobi)
{
    const dem::Box box(Vec3(-0.02, -0.02, -0.02), Vec3(0.02, 0.02, 0.02), {{false, false, false}});
    dem::SystemOptions o;
    o.implicitPreconditioner = pre;
    return std::make_unique<dem::System>(box, wetLaw(integration), o);
}

dem::ParticleSpec sphere(const Vec3& x, const Vec3& v)
{
    dem::ParticleSpec p;
    p.radius = R;
    p.density = rho;
    p.position = x;
    p.velocity = v;
    return p;
}

double kineticEnergy(const dem::ParticleStore& P, const dem::System& s)
{
    double k = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.group[i] < 0) k += 0.5 * P.mass[i] * P.v[i].squaredNorm();
    for (const auto& g : s.groups()) k += 0.5 * g.mass * g.velocity.squaredNorm();
    return k;
}

// Samples of an approach: gap and approach speed of one pair after every advance().
struct Approach {
    double worstAbove = 0.0;   // max relative speed error for zeta >= zeta_min
    double worstBelow = 0.0;   // ... below zeta_min
    long samples = 0, samplesBelow = 0;
    bool monotonic = true;     // the gap decreased at every sample
    bool energyGrew = false;
    bool finite = true;
    double maxSpeedRatio = 0.0;
    double firstRiseGap = NAN; // the gap at the first sample where it did not decrease
};

// Advances until contact (gap <= 0) or maxAdvances; gapSpeed(gap, speed) measures the pair.
template <class Measure>
Approach approach(dem::System& s, double c0, int maxAdvances, Measure gapSpeed, bool print)
{
    Approach a;
    double gapPrev = 1e9, kePrev = kineticEnergy(s.particles(), s);
    for (int k = 0; k < maxAdvances; ++k) {
        s.advance(dtFluid);
        double gap, speed;
        gapSpeed(gap, speed);
        if (!std::isfinite(gap) || !std::isfinite(speed)) { a.finite = false; break; }
        if (gap <= 0.0) break;
        const double expect = F * std::max(gap, zetaMin) / c0;
        const double err = std::abs(speed / expect - 1.0);
        a.maxSpeedRatio = std::max(a.maxSpeedRatio, std::abs(speed / expect));
        if (gap >= zetaMin) a.worstAbove = std::max(a.worstAbove, err);
        else { a.worstBelow = std::max(a.worstBelow, err); ++a.samplesBelow; }
        if (gap >= gapPrev && a.monotonic) {
            a.monotonic = false;
            a.firstRiseGap = gapPrev;
        }
        const double ke = kineticEnergy(s.particles(), s);
        if (ke > kePrev * (1.0 + 1e-12)) a.energyGrew = true;
        if (print && k % 50 == 0)
            std::printf("[ implicit lub ] t = %.4f s: zeta/R = %.3e, speed/analytic - 1 = %+.2e\n", s.time(), gap / R,
                        speed / expect - 1.0);
        gapPrev = gap;
        kePrev = ke;
        ++a.samples;
    }
    return a;
}

// Two free spheres, force F on each towards the other, starting inside the cut-off at the
// quasi-steady approach speed.
Approach twoSpheres(const std::string& integration, bool print,
                    dem::ImplicitPreconditioner pre = dem::ImplicitPreconditioner::BlockJacobi)
{
    auto s = freeSpace(integration, pre);
    const double Reff = 0.5 * R, c0 = resistanceCoefficient(Reff);
    const double gap0 = 0.99 * cutoff, v0 = F * gap0 / c0;
    s->addParticle(sphere(Vec3(-(R + 0.5 * gap0), 0, 0), Vec3(0.5 * v0, 0, 0)));
    s->addParticle(sphere(Vec3(R + 0.5 * gap0, 0, 0), Vec3(-0.5 * v0, 0, 0)));
    s->setExternalForce(0, Vec3(F, 0, 0));
    s->setExternalForce(1, Vec3(-F, 0, 0));
    s->initialise();
    EXPECT_NEAR(s->dtDEM(), 1e-4 / 20, 1e-18);
    const auto& P = s->particles();
    return approach(*s, c0, 2000, [&](double& gap, double& speed) {
        const Vec3 dx = P.x[1] - P.x[0];
        gap = dx.norm() - 2 * R;
        speed = (P.v[0] - P.v[1]).dot(dx.normalized());   // -g_n
    }, print);
}

// The two spheres' approach: at the Reynolds speed within 2 % above and below zeta_min, the
// gap falling and the kinetic energy never growing, all the way to contact
void expectReynoldsApproach(const Approach& a)
{
    EXPECT_TRUE(a.finite);
    EXPECT_GT(a.samples, 400);
    EXPECT_GT(a.samplesBelow, 50);
    EXPECT_LT(a.worstAbove, 0.02);
    EXPECT_LT(a.worstBelow, 0.02);
    EXPECT_TRUE(a.monotonic);
    EXPECT_FALSE(a.energyGrew);
}

} // namespace

TEST(ImplicitLubrication, TwoSpheresApproachAtTheReynoldsSpeed)
{
    const Approach a = twoSpheres("implicit", true);
    const double m = rho * 4.0 / 3.0 * dem::pi * R * R * R;
    const double stiffness = resistanceCoefficient(0.5 * R) / zetaMin * (1e-4 / 20) / (0.5 * m);
    std::printf("[ implicit lub ] c(zeta_min) h/m* = %.1f (explicit limit 2); %ld samples (%ld below zeta_min); "
                "max speed error %.2e (zeta >= zeta_min), %.2e (below)\n",
                stiffness, a.samples, a.samplesBelow, a.worstAbove, a.worstBelow);
    EXPECT_GT(stiffness, 2.0);   // the set-up is beyond the explicit stability limit
    expectReynoldsApproach(a);
}

TEST(ImplicitLubrication, AutomaticSwitchesPairsToImplicitWhereStiff)
{
    // integration automatic, implicitAbove 0.1, with a cut-off of 3 R: the pair starts explicit
    // (c h/m* = 0.016) and becomes implicit below zeta = 6 pi eta R*^2 h/(0.1 m*) = 0.45 R. The same approach with
    // integration implicit is the reference: the approach speeds must agree within 0.5 % at
    // every sample (through the switch), the speed must be the Reynolds speed within 2 % below
    // 0.3 R (at wider gaps the pair's inertia lags it by m* F zeta/c0^2, 2.8 % at 3 R, in both),
    // and the approach stays monotone, with the kinetic energy never growing.
    const double wideCutoff = 3 * R;
    const double c0 = resistanceCoefficient(0.5 * R);
    const auto run = [&](const std::string& integration, std::vector<double>& speeds, long& implicitSamples,
                         double& switchGap) {
        dem::ContactLawSpec law = wetLaw(integration);
        law.lubrication.coeffs["cutoff"] = wideCutoff;
        if (integration == "automatic") law.lubrication.coeffs["implicitAbove"] = 0.1;
        const dem::Box box(Vec3(-0.02, -0.02, -0.02), Vec3(0.02, 0.02, 0.02), {{false, false, false}});
        dem::System s(box, law, dem::SystemOptions());
        const double gap0 = 0.99 * wideCutoff, v0 = F * gap0 / c0;
        s.addParticle(sphere(Vec3(-(R + 0.5 * gap0), 0, 0), Vec3(0.5 * v0, 0, 0)));
        s.addParticle(sphere(Vec3(R + 0.5 * gap0, 0, 0), Vec3(-0.5 * v0, 0, 0)));
        s.setExternalForce(0, Vec3(F, 0, 0));
        s.setExternalForce(1, Vec3(-F, 0, 0));
        s.initialise();
        const auto& P = s.particles();
        implicitSamples = 0;
        double worstNear = 0.0;
        const Approach a = approach(s, c0, 3000, [&](double& gap, double& speed) {
            const Vec3 dx = P.x[1] - P.x[0];
            gap = dx.norm() - 2 * R;
            speed = (P.v[0] - P.v[1]).dot(dx.normalized());
            if (gap > 0.0) speeds.push_back(speed);
            if (gap > 0.0 && gap <= 0.3 * R)
                worstNear = std::max(worstNear, std::abs(speed / (F * std::max(gap, zetaMin) / c0) - 1.0));
            if (!s.implicitDamping().pairs().empty()) {
                if (implicitSamples == 0) switchGap = gap;
                ++implicitSamples;
            }
        }, false);
        EXPECT_TRUE(a.finite);
        EXPECT_GT(a.samplesBelow, 50);
        EXPECT_LT(worstNear, 0.02);
        EXPECT_TRUE(a.monotonic);
        EXPECT_FALSE(a.energyGrew);
        return worstNear;
    };
    std::vector<double> vAuto, vImplicit;
    long implicitAuto = 0, implicitRef = 0;
    double switchGap = NAN, switchRef = NAN;
    const double nearAuto = run("automatic", vAuto, implicitAuto, switchGap);
    const double nearRef = run("implicit", vImplicit, implicitRef, switchRef);
    ASSERT_EQ(vAuto.size(), vImplicit.size());
    double worstPair = 0.0;
    for (std::size_t k = 0; k < vAuto.size(); ++k) worstPair = std::max(worstPair, std::abs(vAuto[k] / vImplicit[k] - 1.0));
    std::printf("[ automatic lub ] %zu samples, %ld of them implicit (first at zeta/R = %.3f, expected 0.45); "
                "max |v_automatic/v_implicit - 1| = %.2e; Reynolds speed below 0.3 R within %.2e (implicit %.2e)\n",
                vAuto.size(), implicitAuto, switchGap / R, worstPair, nearAuto, nearRef);
    EXPECT_GT(static_cast<long>(vAuto.size()) - implicitAuto, 50);   // explicit samples
    EXPECT_GT(implicitAuto, 400);
    EXPECT_NEAR(switchGap / R, 0.45, 0.05);
    EXPECT_LT(worstPair, 5e-3);
}

TEST(ImplicitLubrication, ExplicitOptionIsUnstableForTheSameSetUp)
{
    const Approach a = twoSpheres("explicit", false);
    std::printf("[ explicit lub ] %ld samples: finite %d, monotonic %d (first rise at zeta/R = %.3e), energy grew %d, "
                "max |speed/analytic| = %.3e\n",
                a.samples, a.finite, a.monotonic, a.firstRiseGap / R, a.energyGrew, a.maxSpeedRatio);
    // the squeeze-film mode grows by |1 - c h/m*| > 1 per sub-step below zeta ~ 0.02 R
    EXPECT_TRUE(!a.finite || !a.monotonic || a.maxSpeedRatio > 2.0);
}

TEST(ImplicitLubrication, SphereApproachesMovingWall)
{
    // wall y = 0 moving with (1e-3, 1e-5, 0) m/s: the normal part enters the right-hand side,
    // g_n = (v - V_wall).n; R* = R, m* = m
    auto s = freeSpace("implicit");
    const Vec3 Vw(1e-3, 1e-5, 0);
    dem::WallSpec w;
    w.normal = Vec3::UnitY();
    w.velocity = Vw;
    s->addWall(w);
    const double c0 = resistanceCoefficient(R), gap0 = 0.99 * cutoff;
    s->addParticle(sphere(Vec3(0, R + gap0, 0), Vw - Vec3(0, F * gap0 / c0, 0)));
    s->setExternalForce(0, Vec3(0, -F, 0));
    const auto& P = s->particles();
    const auto& W = s->walls();
    const Approach a = approach(*s, c0, 5000, [&](double& gap, double& speed) {
        gap = W[0].distance(P.x[0]) - R;
        speed = -(P.v[0] - W[0].velocity).dot(W[0].normal);
    }, false);
    std::printf("[ wall lub ] %ld samples (%ld below zeta_min), max speed error %.2e / %.2e, tangential v %.3e\n",
                a.samples, a.samplesBelow, a.worstAbove, a.worstBelow, P.v[0].x());
    EXPECT_GT(a.samples, 300);
    EXPECT_GT(a.samplesBelow, 20);
    EXPECT_LT(a.worstAbove, 0.02);
    EXPECT_LT(a.worstBelow, 0.02);
    EXPECT_TRUE(a.monotonic);
    EXPECT_EQ(P.v[0].x(), Vw.x());   // no tangential lubrication: the x velocity is untouched
}

namespace {

void spheresUnderFreeRigidPlate(dem::ImplicitPreconditioner pre)
{
    // a plate of 3 spheres (free in y, x prescribed 0, z fixed) loaded with -2F; two free spheres
    // below members 0 and 2 pushed up with F: each film carries F, c (v_s - U).y = F. The plate's
    // free axis is one unknown with the group mass, coupling both films.
    auto s = freeSpace("implicit", pre);
    const double c0 = resistanceCoefficient(0.5 * R), gap0 = 0.99 * cutoff, v0 = F * gap0 / c0;
    dem::RigidGroupSpec g;
    for (int k = 0; k < 3; ++k) g.members.push_back(s->addParticle(sphere(Vec3(3 * d * k, 0, 0), Vec3::Zero())));
    g.axes = {{dem::AxisMode::Prescribed, dem::AxisMode::Free, dem::AxisMode::Fixed}};
    g.load = Vec3(0, -2 * F, 0);
    g.name = "plate";
    s->addRigidGroup(g);
    const std::size_t a0 = s->addParticle(sphere(Vec3(0, -(2 * R + gap0), 0), Vec3(0, v0, 0)));
    const std::size_t a1 = s->addParticle(sphere(Vec3(6 * d, -(2 * R + gap0), 0), Vec3(0, v0, 0)));
    s->setExternalForce(a0, Vec3(0, F, 0));
    s->setExternalForce(a1, Vec3(0, F, 0));
    const auto& P = s->particles();
    const auto& G = s->groups()[0];
    double asym = 0, worstLub = 0;
    const Approach a = approach(*s, c0, 2000, [&](double& gap, double& speed) {
        gap = P.x[0].y() - P.x[a0].y() - 2 * R;
        speed = P.v[a0].y() - G.velocity.y();
        asym = std::max(asym, std::abs(P.v[a1].y() - P.v[a0].y()));
        const double lub = s->diagnostics().groupForces(0).lubrication.y() / (2 * F);
        if (gap > 0) worstLub = std::max(worstLub, std::abs(lub - 1.0));
    }, false);
    std::printf("[ plate lub ] %ld samples (%ld below zeta_min), max speed error %.2e / %.2e, plate U_y = %.3e, "
                "max |lubrication on plate / 2F - 1| = %.2e\n",
                a.samples, a.samplesBelow, a.worstAbove, a.worstBelow, G.velocity.y(), worstLub);
    EXPECT_GT(a.samples, 300);
    EXPECT_GT(a.samplesBelow, 50);
    EXPECT_LT(a.worstAbove, 0.02);
    EXPECT_LT(a.worstBelow, 0.02);
    EXPECT_TRUE(a.monotonic);
    EXPECT_LT(asym, 1e-12);
    EXPECT_EQ(G.velocity.x(), 0.0);
    EXPECT_LT(worstLub, 0.02);   // the recorded film forces balance the load
}

} // namespace

TEST(ImplicitLubrication, SpheresUnderFreeRigidPlate)
{
    spheresUnderFreeRigidPlate(dem::ImplicitPreconditioner::BlockJacobi);
}

TEST(ImplicitLubrication, DiagnosticsHoldTheAppliedForce)
{
    // a pair across a periodic boundary: contact record, stress sum and P.fLub hold
    // -c g_n n at the new velocities; momentum is conserved (internal force)
    const dem::Box box(Vec3::Zero(), Vec3(4 * d, 4 * d, 4 * d), {{true, true, true}});
    dem::System s(box, wetLaw("implicit"));
    const double gap0 = 0.1 * R;
    s.addParticle(sphere(Vec3(0.5 * gap0 + R, 2 * d, 2 * d), Vec3(-0.01, 0, 0)));
    s.addParticle(sphere(Vec3(4 * d - R - 0.5 * gap0, 2 * d, 2 * d), Vec3(0.01, 0.002, 0)));
    s.advance(dtFluid);
    const auto& P = s.particles();
    const auto& C = s.diagnostics().contacts();
    ASSERT_EQ(C.size(), 1u);
    Vec3 dx = P.x[0] - P.x[1];
    s.box().minimumImage(dx);
    const Vec3 n = dx.normalized();
    const double gap = dx.norm() - 2 * R;
    const double c = resistanceCoefficient(0.5 * R) / std::max(gap, zetaMin);
    const Vec3 Fend = -c * (P.v[0] - P.v[1]).dot(n) * n;
    EXPECT_LT((C[0].flub - Fend).norm(), 1e-12 * Fend.norm());
    EXPECT_EQ(C[0].status, dem::ContactStatus::Lubrication);
    // P.fLub and the stress hold the sub-step's impulse / h (the mean of its two half steps)
    EXPECT_EQ(P.fLub[0], -P.fLub[1]);
    EXPECT_GT(P.fLub[0].dot(n), 0.0);   // approaching across the periodic boundary: repulsive
    const dem::Mat3 S = s.diagnostics().stressSums().lubrication;
    EXPECT_NEAR(S.trace(), dx.dot(P.fLub[0]), 1e-4 * std::abs(S.trace()));
    EXPECT_GT(S.trace(), 0.0);   // compressive film
    const Vec3 p = P.mass[0] * P.v[0] + P.mass[1] * P.v[1];
    EXPECT_LT((p - P.mass[0] * Vec3(0, 0.002, 0)).norm(), 1e-11 * P.mass[0] * 0.01);
    EXPECT_GT(s.implicitDamping().lastIterations(), 0);
}

// The Gauss-Seidel preconditioner (GaussSeidelCG) solves the same systems: the Reynolds approach
// of two spheres, the spheres under a free plate (the rigid group's unknown in the dense block,
// its films as group rows), and a dense periodic lattice at 1 Pa s whose films percolate, with
// one isolated sphere under drag alone (a plain unknown). In the lattice both preconditioners
// meet the same tolerance (1e-14), so the velocities agree to round-off, and Gauss-Seidel
// needs fewer iterations.
TEST(ImplicitLubrication, GaussSeidelTwoSpheresApproachAtTheReynoldsSpeed)
{
    expectReynoldsApproach(twoSpheres("implicit", false, dem::ImplicitPreconditioner::GaussSeidel));
}

TEST(ImplicitLubrication, GaussSeidelSpheresUnderFreeRigidPlate)
{
    spheresUnderFreeRigidPlate(dem::ImplicitPreconditioner::GaussSeidel);
}

namespace {

struct LatticeRun {
    std::vector<Vec3> v;
    long iterations = 0, solves = 0;
};

LatticeRun denseLattice(dem::ImplicitPreconditioner pre)
{
    const double a = 1.05 * d;   // spacing: gap 0.1 R < cutoff, every neighbour in a film
    const int n = 4;
    const dem::Box box(Vec3::Zero(), Vec3(n * a, n * a, n * a + 6 * d), {{true, true, true}});
    dem::SystemOptions o;
    o.implicitPreconditioner = pre;
    dem::System s(box, wetLaw("implicit"), o);
    unsigned seed = 12345u;
    auto uniform = [&seed]() {   // deterministic, in [-1, 1)
        seed = seed * 1664525u + 1013904223u;
        return 2.0 * (seed >> 8) / 16777216.0 - 1.0;
    };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
                s.addParticle(sphere(Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a),
                                     0.01 * Vec3(uniform(), uniform(), uniform())));
    const std::size_t lone = s.addParticle(sphere(Vec3(0.5 * a, 0.5 * a, n * a + 3 * d), Vec3(0.01, 0, 0)));
    s.setExternalDrag(lone, 1e-4, 0.0);
    LatticeRun r;
    for (int k = 0; k < 3; ++k) {
        s.advance(dtFluid);
        r.iterations += s.implicitDamping().lastIterations();
        ++r.solves;
    }
    r.v = s.particles().v;
    return r;
}

} // namespace

TEST(ImplicitLubrication, GaussSeidelDenseLatticeSameSolveFewerIterations)
{
    const LatticeRun jacobi = denseLattice(dem::ImplicitPreconditioner::BlockJacobi);
    const LatticeRun gs = denseLattice(dem::ImplicitPreconditioner::GaussSeidel);
    ASSERT_EQ(jacobi.v.size(), gs.v.size());
    double vmax = 0, dv = 0;
    for (std::size_t i = 0; i < gs.v.size(); ++i) {
        vmax = std::max(vmax, jacobi.v[i].norm());
        dv = std::max(dv, (jacobi.v[i] - gs.v[i]).norm());
    }
    std::printf("[ gauss-seidel ] lattice: max |dv|/max |v| = %.2e, iterations of the last solves %ld (Jacobi) "
                "against %ld\n", dv / vmax, jacobi.iterations, gs.iterations);
    EXPECT_LT(dv, 1e-10 * vmax);
    EXPECT_GT(vmax, 1e-4);   // the lattice moved (the films did not freeze it)
    EXPECT_LT(gs.iterations, jacobi.iterations);
}
