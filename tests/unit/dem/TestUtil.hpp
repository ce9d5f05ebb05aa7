// Shared helpers of the libdem unit tests: two-body collision runner and measurements.
#pragma once

#include "dem/System.hpp"

#include <cmath>
#include <vector>

namespace demtest {

using dem::Vec3;

inline dem::SubModelSpec spec(const std::string& name, std::map<std::string, double> c = {},
                              std::map<std::string, std::string> o = {})
{
    return dem::SubModelSpec{name, std::move(c), std::move(o)};
}

struct CollisionResult {
    double e = NAN;        // -v_n(after)/v_n(before)
    double tc = NAN;       // contact duration (overlap > 0), linear interpolation between steps
    double dmax = 0.0;     // maximum overlap
    double et = NAN;       // contact-point tangential velocity ratio after/before
    double vtAfter = NAN;  // tangential centre velocity of body 1 after (wall case)
    double spin = 0.0;     // |omega_1| after
    double keRatio = NAN;  // kinetic energy after / before (translational + rotational)
    bool ended = false;
    long steps = 0;
};

struct CollisionSetup {
    bool wall = false;
    double vn = 0.1, vt = 0.0;       // relative normal / tangential speed (pp: split +-1/2)
    double R1 = 0.5e-3, R2 = 0.5e-3;
    double rho = 2500.0;
    double dt = 1e-6;
    double gap0 = -1.0;              // initial surface gap (default: 2 vn dt)
    long maxSteps = 1000000;
    long fixedSteps = 0;             // > 0: run exactly this many steps (measure at the end)
};

// A head-on collision at normal speed vn (the set-up most collision tests share)
inline CollisionSetup headOn(bool wall, double vn, double R1, double R2, double rho, double dt)
{
    CollisionSetup c;
    c.wall = wall;
    c.vn = vn;
    c.R1 = R1;
    c.R2 = R2;
    c.rho = rho;
    c.dt = dt;
    return c;
}

// m* and R* of the two bodies of collide() (wall: the sphere's own mass and radius)
struct PairProperties {
    double meff, Reff;
};
inline PairProperties pairProperties(bool wall, double R1, double R2, double rho)
{
    const double m1 = rho * 4.0 / 3.0 * dem::pi * R1 * R1 * R1;
    const double m2 = rho * 4.0 / 3.0 * dem::pi * R2 * R2 * R2;
    return {wall ? m1 : m1 * m2 / (m1 + m2), wall ? R1 : R1 * R2 / (R1 + R2)};
}

// Runs a head-on or oblique collision without gravity, one sub-step per advance().
inline CollisionResult collide(const dem::ContactLawSpec& law, const CollisionSetup& c)
{
    dem::SystemOptions o;
    o.dt = c.dt;
    o.recordContacts = false;
    o.computeStress = false;
    const dem::Box box(Vec3(-0.02, -0.02, -0.02), Vec3(0.02, 0.02, 0.02), {{false, false, false}});
    dem::System s(box, law, o);
    const double gap0 = c.gap0 > 0 ? c.gap0 : 2.0 * c.vn * c.dt;
    dem::ParticleSpec a, b;
    a.radius = c.R1;
    a.density = c.rho;
    b.radius = c.R2;
    b.density = c.rho;
    if (c.wall) {
        a.position = Vec3(0, 0, c.R1 + gap0);
        a.velocity = Vec3(c.vt, 0, -c.vn);
        s.addParticle(a);
        b.position = Vec3(0.01, 0.01, 0.01);   // parked far away
        s.addParticle(b);
        dem::WallSpec w;
        w.point = Vec3::Zero();
        w.normal = Vec3::UnitZ();
        s.addWall(w);
    } else {
        a.position = Vec3(-(c.R1 + 0.5 * gap0), 0, 0);
        a.velocity = Vec3(0.5 * c.vn, 0.5 * c.vt, 0);
        b.position = Vec3(c.R2 + 0.5 * gap0, 0, 0);
        b.velocity = Vec3(-0.5 * c.vn, -0.5 * c.vt, 0);
        s.addParticle(a);
        s.addParticle(b);
    }
    s.initialise();
    const auto& P = s.particles();
    auto state = [&](double& delta, double& vn, Vec3& vtc) {
        Vec3 n, vrel, vc;
        if (c.wall) {
            n = Vec3::UnitZ();
            delta = P.radius[0] - P.x[0].z();
            vrel = P.v[0];
            vc = vrel - (P.radius[0] * P.w[0]).cross(n);
        } else {
            const Vec3 d = P.x[0] - P.x[1];
            n = d.normalized();
            delta = P.radius[0] + P.radius[1] - d.norm();
            vrel = P.v[0] - P.v[1];
            vc = vrel - (P.radius[0] * P.w[0] + P.radius[1] * P.w[1]).cross(n);
        }
        vn = vrel.dot(n);
        vtc = vc - vc.dot(n) * n;
    };
    auto ke = [&]() {
        double k = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
            k += 0.5 * P.mass[i] * P.v[i].squaredNorm() +
                 0.5 * (0.4 * P.mass[i] * P.radius[i] * P.radius[i]) * P.w[i].squaredNorm();
        return k;
    };
    CollisionResult r;
    double d0, vn0;
    Vec3 vt0;
    state(d0, vn0, vt0);
    const double ke0 = ke();
    double tPrev = s.time(), dPrev = d0;
    double tOn = NAN;
    long after = 0;
    const long nmax = c.fixedSteps > 0 ? c.fixedSteps : c.maxSteps;
    for (long k = 0; k < nmax; ++k) {
        s.advance(c.dt);
        double d, vn;
        Vec3 vt;
        state(d, vn, vt);
        r.dmax = std::max(r.dmax, d);
        const double t = s.time();
        if (dPrev <= 0.0 && d > 0.0 && std::isnan(tOn)) tOn = tPrev + (t - tPrev) * (0.0 - dPrev) / (d - dPrev);
        if (dPrev > 0.0 && d <= 0.0 && !std::isnan(tOn) && !r.ended) {
            r.tc = tPrev + (t - tPrev) * dPrev / (dPrev - d) - tOn;
            r.ended = true;
        }
        tPrev = t;
        dPrev = d;
        r.steps = k + 1;
        if (c.fixedSteps == 0 && r.ended && ++after > 3) break;
    }
    double d1, vn1;
    Vec3 vt1;
    state(d1, vn1, vt1);
    r.e = -vn1 / vn0;
    if (vt0.norm() > 0) r.et = vt1.dot(vt0) / vt0.squaredNorm();
    r.vtAfter = P.v[0].x();
    r.spin = P.w[0].norm();
    r.keRatio = ke() / ke0;
    return r;
}

// The full wet frictional law (B17 adaptive damping, Coulomb friction, lubrication) for
// particles of diameter d, as the restart tests use it.
inline dem::ContactLawSpec wetFrictionalLaw(double d)
{
    dem::ContactLawSpec law;
    law.normal = spec("hertz");
    law.damping = spec("biegertAdaptive", {{"Tc", 2e-4}, {"eDry", 0.8}, {"StCrit", 5}, {"rhoF", 1000}, {"nuF", 1e-6}});
    law.tangential = spec("linearHistory", {{"muS", 0.4}, {"muK", 0.3}});
    law.lubrication = spec("reynolds", {{"etaF", 1e-3}, {"cutoff", 0.1 * d}, {"zetaMin", 1.5e-6}});
    return law;
}

// Gravity with buoyancy in water, 15 sub-steps per collision
inline dem::SystemOptions gravityOptions()
{
    dem::SystemOptions o;
    o.gravity = dem::Vec3(0, -9.81, 0);
    o.fluidDensity = 1000.0;
    o.substepsPerCollision = 15;
    return o;
}

} // namespace demtest
