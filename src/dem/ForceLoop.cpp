#include "dem/ForceLoop.hpp"

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace dem {

namespace {

DEM_ALWAYS_INLINE void addTo(Vec3& v, const P3& a) { store(load(v) + a, v); }
DEM_ALWAYS_INLINE void subtractFrom(Vec3& v, const P3& a) { store(load(v) - a, v); }

// What the force loops record besides the forces: stress sums, contact list, group sums.
struct DiagnosticsRequest {
    bool stress, record, groups;
    bool any() const { return stress || record || groups; }
};

// The law's lubrication is the squeeze film that the implicit solve can take a part of
template <class Law>
constexpr bool hasReynoldsFilm = std::is_same_v<typename Law::LubricationModel, ReynoldsLubrication>;

// Diagnostics of one particle pair: plate-group forces by kind, the stress sum r (x) f
// (r = x_i - x_j, f the force on i) and the contact record.
void accountPair(Diagnostics& diag, const DiagnosticsRequest& want, long i, long j, int gi, int gj, const Vec3& d,
                 double invr, const Vec3& n, double fn, const Vec3& Fn, const Vec3& ft, double flub, double gap,
                 ContactStatus status)
{
    const Vec3 Fl = flub * n;
    if (want.groups) {
        if (gi >= 0) diag.groupSum(static_cast<std::size_t>(gi)).addPairForces(1.0, Fn, ft, Fl);
        if (gj >= 0) diag.groupSum(static_cast<std::size_t>(gj)).addPairForces(-1.0, Fn, ft, Fl);
    }
    if (want.stress) {
        diag.addStress(StressKind::Normal, (fn * invr) * (d * d.transpose()));
        diag.addStress(StressKind::Tangential, d * ft.transpose());
        diag.addStress(StressKind::Lubrication, (flub * invr) * (d * d.transpose()));
    }
    if (want.record) {
        ContactRecord c;
        c.i = static_cast<std::size_t>(i);
        c.j = j;
        c.branch = d;
        c.fn = Fn;
        c.ft = ft;
        c.flub = Fl;
        c.gap = gap;
        c.status = status;
        diag.addContact(c);
    }
}

// The particle-particle loop for the law Law (a ComposedLaw). Diagnose = false is the hot
// path (nothing recorded); Diagnose = true tests per pair what `want` asks for.
template <class Law, bool Diagnose>
void pairLoop(const Law& law, ParticleStore& P, const std::vector<double>& invContactMass, NeighbourList& nl,
              double h, double lubricationStep, const DiagnosticsRequest& want, Diagnostics& diag,
              ContactCounts& counts, std::vector<LubricatedPair>* implicitPairs)
{
    const std::size_t N = P.size();
    const double extra = law.extraCutoff();
    const bool groups = Diagnose && want.groups;
    const Vec3* const X = P.x.data();
    const Vec3* const V = P.v.data();
    const Vec3* const W = P.w.data();
    const double* const R = P.radius.data();
    const double* const invM = invContactMass.data();
    Vec3* const FC = P.fContact.data();
    Vec3* const TC = P.tContact.data();
    double nRoll = 0, nSlide = 0, nLub = 0, fRoll = 0, fSlide = 0;   // f: contacts of two particles of no group
    for (std::size_t i = 0; i < N; ++i) {
        const std::size_t kb = nl.begin(i), ke = nl.end(i);
        if (kb == ke) continue;
        const P3 xi = load(X[i]), vi = load(V[i]), wi = load(W[i]);
        const double Ri = R[i];
        const double invMi = invM[i];
        const int gi = groups ? P.group[i] : -1;
        P3 fi = P3::zero(), ti = P3::zero();
        for (std::size_t k = kb; k < ke; ++k) {
            const std::size_t j = nl.partner(k);
            const P3 d = (xi - load(X[j])) + load(nl.shift(k));
            const double r2 = squaredNorm(d);
            const double Rj = R[j];
            const double Rs = Ri + Rj;
            const double rc = Rs + extra;
            ContactState& st = nl.history(k);
            if (r2 >= rc * rc) {
                if (st.touching) st.reset();
                continue;
            }
            const double r = std::sqrt(r2);
            const double invr = 1.0 / r;
            PairKinematics in;
            in.wall = false;
            in.lubricationStep = lubricationStep;
            in.n = invr * d;
            in.gap = r - Rs;
            if (!Law::lubricates && in.gap > 0.0) {   // apart, no lubrication
                if (st.touching) st.reset();
                continue;
            }
            in.Reff = Ri * Rj / Rs;
            in.meff = effectiveMass(invMi, invM[j], P.mass[i], P.mass[j]);
            in.vrel = vi - load(V[j]);
            in.wi = wi;
            in.wj = load(W[j]);
            in.Ri = Ri;
            in.Rj = Rj;
            if constexpr (Law::needsPairDensity) {
                in.rhoP = 0.5 * (P.density[i] + P.density[j]);
                in.D = 4.0 * in.Reff;
            } else {
                in.rhoP = in.D = 0.0;
            }
            PairForces out;
            law.evaluate(in, st, h, out);
            if constexpr (hasReynoldsFilm<Law>) {
                // the film's implicit part, as ImplicitDamping::collectPairs computes it
                if (implicitPairs && in.gap > 0.0) {
                    const double c = law.lubrication.implicitResistanceAt(in.gap, in.Reff, in.meff, lubricationStep);
                    if (c > 0.0) implicitPairs->push_back({i, static_cast<long>(j), (d / r).vec(), d.vec(), c});
                }
            }
            const P3 Fn = out.fn * in.n;
            P3 F = Fn + out.ft;
            if constexpr (Law::lubricates) F = F + out.flub * in.n;
            fi += F;
            subtractFrom(FC[j], F);
            ti += out.ti;
            addTo(TC[j], out.tj);
            if constexpr (Law::DampingModel::canWithholdHydrodynamics) {
                if (out.withholdsHydrodynamics) P.hydroWithheld[i] = P.hydroWithheld[j] = 1;
            }
            if (out.touching) {
                const bool s = out.status == ContactStatus::Sliding;
                if (s) nSlide += 1; else nRoll += 1;
                if (!groups || (gi < 0 && P.group[j] < 0)) { if (s) fSlide += 1; else fRoll += 1; }
            } else {
                nLub += 1;
            }
            // only pairs with something to record: with group sums alone (the shear cell's
            // plates, no stress sums) most pairs are of two particles of no group, and the
            // call per pair was 11 % of the DEM stage there (benchmarks/ibmOverhead)
            if (Diagnose && (want.stress || want.record || (groups && (gi >= 0 || P.group[j] >= 0))))
                accountPair(diag, want, static_cast<long>(i), static_cast<long>(j), gi, P.group[j], d.vec(), invr,
                            in.n.vec(), out.fn, Fn.vec(), out.ft.vec(), out.flub, in.gap, out.status);
        }
        addTo(FC[i], fi);
        addTo(TC[i], ti);
    }
    counts.rolling += nRoll;
    counts.sliding += nSlide;
    counts.lubrication += nLub;
    counts.rollingFree = fRoll;
    counts.slidingFree = fSlide;
}

// The particle-wall loop (R* = R_i, m* = m_i) for the law Law.
template <class Law>
void wallLoop(const Law& law, ParticleStore& P, const std::vector<Wall>& walls, std::vector<ContactState>& wallHistory,
              double h, double lubricationStep, const DiagnosticsRequest& want, Diagnostics& diag,
              ContactCounts& counts, std::vector<LubricatedPair>* implicitPairs)
{
    const std::size_t N = P.size(), nw = walls.size();
    const double extra = law.extraCutoff();
    PairKinematics in;
    PairForces out;
    in.wall = true;
    in.lubricationStep = lubricationStep;
    in.wj = P3::zero();
    in.Rj = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
        const double Ri = P.radius[i];
        for (std::size_t w = 0; w < nw; ++w) {
            const Wall& W = walls[w];
            const double dist = W.distance(P.x[i]);
            const double gap = dist - Ri;
            ContactState& st = wallHistory[i * nw + w];
            if (gap > extra || (gap > 0.0 && !Law::lubricates)) {
                if (st.touching) st.reset();
                continue;
            }
            in.n = load(W.normal);
            in.gap = gap;
            in.Reff = Ri;
            in.meff = P.mass[i];
            in.vrel = load(P.v[i]) - load(W.velocity);
            in.wi = load(P.w[i]);
            in.Ri = Ri;
            in.rhoP = P.density[i];
            in.D = 2.0 * Ri;
            law.evaluate(in, st, h, out);
            if constexpr (hasReynoldsFilm<Law>) {
                if (implicitPairs && gap > 0.0) {   // R* = R_i, m* = m_i (collectPairs)
                    const double c = law.lubrication.implicitResistanceAt(gap, Ri, P.mass[i], lubricationStep);
                    if (c > 0.0) implicitPairs->push_back({i, -1 - static_cast<long>(w), W.normal, dist * W.normal, c});
                }
            }
            const P3 Fn = out.fn * in.n;
            const P3 Fl = out.flub * in.n;
            addTo(P.fContact[i], (Fn + out.ft) + Fl);
            addTo(P.tContact[i], out.ti);
            if constexpr (Law::DampingModel::canWithholdHydrodynamics) {
                if (out.withholdsHydrodynamics) P.hydroWithheld[i] = 1;
            }
            if (out.touching) {
                if (out.status == ContactStatus::Sliding) counts.sliding += 1; else counts.rolling += 1;
            } else {
                counts.lubrication += 1;
            }
            // wall forces on group members apart from the particle-particle kinds
            if (P.group[i] >= 0)
                diag.groupSum(static_cast<std::size_t>(P.group[i])).addWallForces(Fn.vec(), out.ft.vec(), Fl.vec());
            if (!want.stress && !want.record) continue;
            const Vec3 rb = dist * W.normal;   // contact point (on the plane) -> centre
            if (want.stress) {
                diag.addStress(StressKind::Normal, rb * Fn.vec().transpose());
                diag.addStress(StressKind::Tangential, rb * out.ft.vec().transpose());
                diag.addStress(StressKind::Lubrication, rb * Fl.vec().transpose());
            }
            if (want.record) {
                ContactRecord c;
                c.i = i;
                c.j = -1 - static_cast<long>(w);
                c.branch = rb;
                c.fn = Fn.vec();
                c.ft = out.ft.vec();
                c.flub = Fl.vec();
                c.gap = gap;
                c.status = out.status;
                diag.addContact(c);
            }
        }
    }
}

} // namespace

void computeContactForces(ParticleStore& P, const std::vector<double>& invContactMass,
                          NeighbourList& nl, const std::vector<Wall>& walls,
                          std::vector<ContactState>& wallHistory, const ContactLaw& law, double h,
                          const ForceLoopOptions& opt, Diagnostics& diag)
{
    const std::size_t N = P.size();
    for (std::size_t i = 0; i < N; ++i) {
        P.fContact[i].setZero();
        P.tContact[i].setZero();
        P.hydroWithheld[i] = 0;
    }
    const DiagnosticsRequest want{opt.stress, diag.recording(), diag.groupCount() > 0};
    if (opt.implicitPairs) opt.implicitPairs->clear();
    ContactCounts counts;
    // one dispatch per evaluation: the loops below are instantiated for the law's sub-models
    law.visit([&](const auto& composed) {
        using Law = std::decay_t<decltype(composed)>;
        if (want.any() || opt.generic)
            pairLoop<Law, true>(composed, P, invContactMass, nl, h, opt.lubricationStep, want, diag, counts,
                                 opt.implicitPairs);
        else
            pairLoop<Law, false>(composed, P, invContactMass, nl, h, opt.lubricationStep, want, diag, counts,
                                  opt.implicitPairs);
        if (!walls.empty())
            wallLoop(composed, P, walls, wallHistory, h, opt.lubricationStep, want, diag, counts, opt.implicitPairs);
    });
    diag.addCounts(counts);
}

} // namespace dem
