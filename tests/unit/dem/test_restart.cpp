// Test 9: checkpoint at step n, restart into a fresh System, continue to 2n: the state
// (positions, velocities, spins, orientations, rigid group, contact histories, step counter)
// equals an uninterrupted run bit for bit.
#include "TestUtil.hpp"
#include "dem/Checkpoint.hpp"
#include "dem/Errors.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include <cstdio>
#include <random>
#include <sstream>

using namespace demtest;

namespace {

const double d = 1e-3;

// integration: the lubrication option (implicit is the default)
std::unique_ptr<dem::System> makeSystem(const std::string& integration = "implicit")
{
    dem::ContactLawSpec law = wetFrictionalLaw(d);
    law.lubrication.options["integration"] = integration;
    const dem::SystemOptions o = gravityOptions();
    const double L = 6 * 1.1 * d;
    const dem::Box box(Vec3::Zero(), Vec3(L, 12 * d, L), {{true, false, true}});
    auto s = std::make_unique<dem::System>(box, law, o);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i)
            for (int k = 0; k < 6; ++k) {
                dem::ParticleSpec p;
                p.radius = 0.5 * d * (1.0 + 0.05 * u(rng));
                p.density = 2500.0;
                p.position = Vec3((i + 0.5) * 1.1 * d, (j + 0.6) * 1.1 * d, (k + 0.5) * 1.1 * d);
                p.velocity = Vec3(u(rng), u(rng), u(rng)) * 0.05;
                s->addParticle(p);
            }
    dem::RigidGroupSpec g;
    g.name = "lid";
    for (int i = 0; i < 5; ++i)
        for (int k = 0; k < 5; ++k) {
            dem::ParticleSpec p;
            p.radius = 0.65 * d;
            p.density = 2500.0;
            p.position = Vec3((i + 0.5) * 1.32 * d, 9.5 * d, (k + 0.5) * 1.32 * d);
            g.members.push_back(s->addParticle(p));
        }
    g.axes = {{dem::AxisMode::Prescribed, dem::AxisMode::Free, dem::AxisMode::Fixed}};
    g.velocity = Vec3(0.01, 0, 0);
    g.load = Vec3(0, -2e-3, 0);
    s->addRigidGroup(g);
    dem::WallSpec w;
    w.normal = Vec3::UnitY();
    s->addWall(w);
    dem::WallSpec top;
    top.point = Vec3(0, 12 * d, 0);
    top.normal = -Vec3::UnitY();
    s->addWall(top);
    return s;
}

// drag: the fluid side also sets implicit drag coefficients before every step (not checkpointed)
void runFluidSteps(dem::System& s, int n, bool drag = false)
{
    for (int k = 0; k < n; ++k) {
        // a "hydrodynamic" load that changes every fluid step
        for (std::size_t i = 0; i < s.numParticles(); ++i) {
            s.setExternalForce(i, Vec3(1e-7 * std::sin(0.1 * k + i), 0, 0), Vec3(0, 0, 1e-11));
            if (drag) s.setExternalDrag(i, 1e-5 * (1.0 + 0.5 * std::cos(0.2 * k + i)), 1e-12);
        }
        s.advance(2e-4 / 3.0);
    }
}

template <class V>
long countDiff(const std::vector<V>& a, const std::vector<V>& b)
{
    long n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += (a[i] == b[i]) ? 0 : 1;
    return n;
}

void bitForBitContinuation(const std::string& integration, bool drag)
{
    const int n = 300;
    auto A = makeSystem(integration);
    runFluidSteps(*A, n, drag);
    std::stringstream ck;
    dem::Checkpoint::write(*A, ck);
    const long stepN = A->step(), buildsN = A->neighbourList().builds();
    runFluidSteps(*A, n, drag);

    auto B = makeSystem(integration);
    dem::Checkpoint::read(*B, ck);
    EXPECT_EQ(B->step(), stepN);
    runFluidSteps(*B, n, drag);

    const auto& PA = A->particles();
    const auto& PB = B->particles();
    long touching = 0, histDiff = 0;
    for (std::size_t i = 0; i < PA.size(); ++i)
        for (std::size_t j = i + 1; j < PA.size(); ++j) {
            const dem::ContactState* ha = A->pairHistory(i, j);
            const dem::ContactState* hb = B->pairHistory(i, j);
            const bool ta = ha && ha->touching, tb = hb && hb->touching;
            if (ta) ++touching;
            if (ta != tb || (ta && (ha->zt != hb->zt || ha->kn != hb->kn || ha->dn != hb->dn || ha->sliding != hb->sliding)))
                ++histDiff;
        }
    long wallDiff = 0, wallTouching = 0;
    for (std::size_t i = 0; i < PA.size(); ++i)
        for (std::size_t w = 0; w < 2; ++w) {
            const auto& a = A->wallHistory(i, w);
            const auto& b = B->wallHistory(i, w);
            wallTouching += a.touching;
            if (a.touching != b.touching || a.zt != b.zt || a.kn != b.kn) ++wallDiff;
        }
    std::printf("[ restart %s%s ] steps %ld -> %ld, rebuilds %ld -> %ld, %ld touching pairs, %ld wall contacts, "
                "%zu lubricated pairs, lid y %.6e\n",
                integration.c_str(), drag ? " + drag" : "", stepN, A->step(), buildsN, A->neighbourList().builds(),
                touching, wallTouching, A->implicitDamping().pairs().size(), A->groups()[0].displacement.y());
    if (integration == "implicit") EXPECT_GT(A->implicitDamping().pairs().size(), 5u);
    EXPECT_GT(A->neighbourList().builds(), buildsN);   // lists were rebuilt after the checkpoint
    EXPECT_GT(touching, 20);
    EXPECT_GT(wallTouching, 5);
    EXPECT_EQ(A->step(), B->step());
    EXPECT_EQ(A->time(), B->time());
    EXPECT_EQ(countDiff(PA.x, PB.x), 0);
    EXPECT_EQ(countDiff(PA.v, PB.v), 0);
    EXPECT_EQ(countDiff(PA.w, PB.w), 0);
    EXPECT_EQ(countDiff(PA.fContact, PB.fContact), 0);
    long qd = 0;
    for (std::size_t i = 0; i < PA.size(); ++i) qd += PA.q[i].coeffs() == PB.q[i].coeffs() ? 0 : 1;
    EXPECT_EQ(qd, 0);
    EXPECT_EQ(histDiff, 0);
    EXPECT_EQ(wallDiff, 0);
    EXPECT_EQ(A->groups()[0].velocity, B->groups()[0].velocity);
    EXPECT_EQ(A->groups()[0].displacement, B->groups()[0].displacement);
    // and the diagnostics of the last advance agree as well
    EXPECT_EQ(A->diagnostics().groupForces(0, true).normal, B->diagnostics().groupForces(0, true).normal);
    EXPECT_EQ(A->diagnostics().groupForces(0, true).lubrication, B->diagnostics().groupForces(0, true).lubrication);
    EXPECT_EQ(A->diagnostics().groupForces(0, true).external, B->diagnostics().groupForces(0, true).external);
    EXPECT_EQ(A->diagnostics().stressSums(true).lubrication, B->diagnostics().stressSums(true).lubrication);
    EXPECT_EQ(countDiff(PA.fDrag, PB.fDrag), 0);
}

} // namespace

TEST(Restart, BitForBitContinuation) { bitForBitContinuation("implicit", false); }
TEST(Restart, BitForBitContinuationExplicitLubrication) { bitForBitContinuation("explicit", false); }
TEST(Restart, BitForBitContinuationAutomaticLubrication) { bitForBitContinuation("automatic", false); }
TEST(Restart, BitForBitContinuationWithDrag) { bitForBitContinuation("implicit", true); }

TEST(Restart, Version2LubricationIsReadAsExplicit)
{
    // before version 3 the law line had no integration option; such a file was written by the
    // explicit scheme and restarts only a system with integration explicit
    auto A = makeSystem("explicit");
    runFluidSteps(*A, 20);
    std::stringstream ck, v2;
    dem::Checkpoint::write(*A, ck);
    std::string line;
    const std::string opt = ",integration=explicit";
    while (std::getline(ck, line)) {
        if (line.rfind("libdem-checkpoint ", 0) == 0) line = "libdem-checkpoint 2";
        if (line.rfind("law ", 0) == 0) {
            ASSERT_NE(line.find(opt), std::string::npos);
            line.erase(line.find(opt), opt.size());
        }
        v2 << line << '\n';
    }
    const std::string text = v2.str();
    auto B = makeSystem("explicit");
    std::stringstream in(text);
    dem::Checkpoint::read(*B, in);
    runFluidSteps(*A, 5);
    runFluidSteps(*B, 5);
    EXPECT_EQ(countDiff(A->particles().x, B->particles().x), 0);
    auto C = makeSystem("implicit");
    std::stringstream in2(text);
    EXPECT_THROW(dem::Checkpoint::read(*C, in2), dem::InputError);
}

TEST(Restart, FileRoundTripAndMismatchDetection)
{
    auto A = makeSystem();
    runFluidSteps(*A, 20);
    const std::string path = testing::TempDir() + "/dem_checkpoint_test.txt";
    dem::Checkpoint::writeFile(*A, path);
    auto B = makeSystem();
    dem::Checkpoint::readFile(*B, path);
    EXPECT_EQ(countDiff(A->particles().x, B->particles().x), 0);
    // a system with another contact law must refuse the file
    dem::ContactLawSpec other;
    other.normal = spec("hertz", {{"E", 1e7}, {"nu", 0.3}});
    dem::SystemOptions o;
    o.dt = 1e-6;
    dem::System C(A->box(), other, o);
    for (std::size_t i = 0; i < A->numParticles(); ++i) {
        dem::ParticleSpec p;
        p.radius = A->particles().radius[i];
        p.density = 2500.0;
        p.position = A->particles().x[i];
        C.addParticle(p);
    }
    EXPECT_THROW(dem::Checkpoint::readFile(C, path), dem::InputError);
    std::remove(path.c_str());
}

// The checkpoint is written under '<path>.tmp' and renamed: a file that cannot be written
// throws IOError naming the path and leaves the previous checkpoint untouched; a successful
// write leaves no temporary file.
TEST(Restart, CheckpointWriteIsAtomic)
{
    auto A = makeSystem();
    runFluidSteps(*A, 5);
    const std::string path = testing::TempDir() + "/dem_checkpoint_atomic.txt";
    dem::Checkpoint::writeFile(*A, path);
    std::ifstream tmp(path + ".tmp");
    EXPECT_FALSE(tmp.good());
    std::ifstream first(path);
    const std::string before((std::istreambuf_iterator<char>(first)), std::istreambuf_iterator<char>());
    const std::string bad = testing::TempDir() + "/no_such_dir/dem_checkpoint.txt";
    try {
        dem::Checkpoint::writeFile(*A, bad);
        ADD_FAILURE() << "no IOError for " << bad;
    } catch (const dem::IOError& e) {
        EXPECT_NE(std::string(e.what()).find("no_such_dir/dem_checkpoint.txt"), std::string::npos) << e.what();
    }
    std::ifstream again(path);
    const std::string after((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>());
    EXPECT_EQ(before, after);
    std::remove(path.c_str());
}
