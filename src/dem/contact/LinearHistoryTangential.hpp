// libdem -- tangential sub-model "linearHistory": linear spring on the accumulated tangential
// displacement zeta_t, dashpot, Coulomb cap with static (stick test) and kinetic (sliding)
// coefficients (B17 eqs. 12-17).
// Stiffness rules (option "stiffness"; auto: constant with kt, else what the damping offers):
//   b17     : k_t = kappa m* pi^2 / T_c^2, kappa = 2(1-nu)/(2-nu);
//             d_t = 2 sqrt(m* k_t) (-ln e) / sqrt(pi^2 + ln^2 e)            (B17 eq. 16-17)
//   mindlin : k_t = 8 G* sqrt(R* delta), gamma_t = 2 sqrt(5/6)|beta| sqrt(k_t m*)
//             (LIGGGHTS 3.8.0 tangential_model_history.h, Mindlin 1949 no-slip)
//   constant: k_t = kt, d_t = gammaT
// Slip variants (option "slip"):
//   b17      : zeta_t rotated onto the tangent plane keeping its length, += dt g_t;
//              F_trial = -k_t zeta_t - d_t g_t; slip when |F_trial| > mu |F_n|, then
//              F_t = mu_k |F_n| t and zeta_t = -(mu_k |F_n| t + d_t g_t)/k_t; lever arm R.
//              (LAMMPS pair granular 'mindlin' does the same, but with the torque arm R - delta/2)
//   liggghts : zeta_t += dt g_t, projected without rescaling; slip test on |k_t zeta_t| only,
//              no damping while sliding, zeta_t scaled to the cap; lever arm R - delta/2.
// Coefficients: mu | muS, muK; kt, gammaT (constant); Tc, e, nu (b17); e (mindlin).
#pragma once

#include "dem/Errors.hpp"
#include "dem/contact/SubModel.hpp"

#include <cmath>

namespace dem {

struct LinearHistoryTangential : TangentialModelBase {
    static constexpr const char* typeName = "linearHistory";
    static constexpr unsigned history = HistTangentialDisplacement | HistSlipState;
    enum class Stiffness { B17, Mindlin, Constant };
    enum class Slip { B17, Liggghts };
    Stiffness stiffness = Stiffness::B17;
    Slip slip = Slip::B17;
    double muS = 0.0, muK = 0.0;
    // b17
    double Tc = 0.0, e = 1.0, nu = 0.22, kappa = 0.0, ktPerMass = 0.0, dampFactor = 0.0;
    // mindlin
    double GstarPP = 0.0, GstarPW = 0.0, betaAbs = 0.0;
    // constant
    double kt = 0.0, gammaT = 0.0;

    static LinearHistoryTangential make(const SubModelSpec& s, LawContext& ctx);
    double slipTestFriction() const { return muS; }

    // k_t and d_t for a pair
    DEM_ALWAYS_INLINE void coefficients(double meff, double Reff, double delta, bool wall, double& k, double& d) const
    {
        switch (stiffness) {
        case Stiffness::B17:
            k = ktPerMass * meff;                          // kappa m* pi^2 / T_c^2
            d = dampFactor * std::sqrt(meff * k);          // 2 (-ln e)/sqrt(pi^2+ln^2 e) sqrt(m* k_t)
            break;
        case Stiffness::Mindlin:
            k = 8.0 * (wall ? GstarPW : GstarPP) * std::sqrt(Reff * delta);
            d = 2.0 * std::sqrt(5.0 / 6.0) * betaAbs * std::sqrt(k * meff);
            break;
        default:
            k = kt;
            d = gammaT;
        }
    }
    double leverReduction() const { return slip == Slip::Liggghts ? 0.5 : 0.0; }

    // Tangential force and torques of a touching pair with normal force fn and overlap delta.
    DEM_ALWAYS_INLINE void apply(const PairKinematics& in, double fn, double delta, double h, bool first,
                                 ContactState& st, PairForces& out) const
    {
        const double red = leverReduction() * delta;
        const double ai = in.Ri - red;
        const double aj = in.wall ? 0.0 : in.Rj - red;
        // slip velocity of the contact point: g = v_ij - (a_i w_i + a_j w_j) x n, tangential part
        const P3 g = in.vrel - cross(ai * in.wi + aj * in.wj, in.n);
        const P3 gt = g - dot(g, in.n) * in.n;
        double k, d;
        coefficients(in.meff, in.Reff, delta, in.wall, k, d);
        out.ft = force(in.n, gt, std::abs(fn), k, d, h, first, st);
        // torque: contact point at -a_i n from i and +a_j n from j
        const bool lig = slip == Slip::Liggghts;
        const double li = lig ? ai : in.Ri - 0.0;
        const double lj = lig ? aj : (in.wall ? 0.0 : in.Rj);
        const P3 nxf = cross(in.n, out.ft);
        out.ti = -li * nxf;
        out.tj = -lj * nxf;
        out.status = st.sliding ? ContactStatus::Sliding : ContactStatus::Rolling;
    }

    // Updates zeta_t in st and returns F_t (on body i) for the slip velocity gt, normal n,
    // normal force magnitude |F_n| and sub-step h.
    DEM_ALWAYS_INLINE P3 force(const P3& n, const P3& gt, double fnAbs, double k, double d, double h, bool first,
                               ContactState& st) const
    {
        P3 z = load(st.zt);
        const double mu = st.sliding ? muK : muS;
        const double cap = mu * fnAbs;
        if (slip == Slip::B17) {
            if (!first) {
                const double zn = dot(z, n);
                if (zn != 0.0) {
                    const double m2 = squaredNorm(z);
                    z -= zn * n;
                    const double p2 = squaredNorm(z);
                    if (p2 > 0.0) z = std::sqrt(m2 / p2) * z;
                }
            }
            z += h * gt;
            const P3 ftr = -k * z - d * gt;
            const double f2 = squaredNorm(ftr);
            if (f2 > cap * cap && f2 > 0.0) {
                const P3 ft = (muK * fnAbs / std::sqrt(f2)) * ftr;
                if (k > 0.0) z = -(ft + d * gt) / k;
                st.sliding = 1;
                store(z, st.zt);
                return ft;
            }
            st.sliding = 0;
            store(z, st.zt);
            return ftr;
        }
        // liggghts
        z += h * gt;
        z -= dot(z, n) * n;
        const P3 fs = -k * z;
        const double f2 = squaredNorm(fs);
        if (f2 > cap * cap && f2 > 0.0) {
            const double ratio = muK * fnAbs / std::sqrt(f2);
            store(ratio * z, st.zt);
            st.sliding = 1;
            return ratio * fs;
        }
        store(z, st.zt);
        st.sliding = 0;
        return fs - d * gt;
    }
};

inline LinearHistoryTangential LinearHistoryTangential::make(const SubModelSpec& s, LawContext& ctx)
{
    CoeffReader r(s, SubModelCategory::Tangential, {"mu", "muS", "muK", "kt", "gammaT", "Tc", "e", "nu"},
                  {"stiffness", "slip"});
    LinearHistoryTangential t;
    const double mu = r.get("mu", 0.0);
    requireNonNegative(r.label("mu"), mu);
    t.muS = r.get("muS", mu);
    t.muK = r.get("muK", r.has("muS") && !r.has("mu") ? t.muS : mu);
    requireNonNegative(r.label("muS"), t.muS);
    requireNonNegative(r.label("muK"), t.muK);
    if (t.muK > t.muS) inputError(r.label("muK"), t.muK, "must be <= muS = " + formatDouble(t.muS));
    std::string mode = r.option("stiffness", "auto");
    if (mode == "auto") {
        if (r.has("kt")) mode = "constant";
        else if (!ctx.tangentialRule.empty()) mode = ctx.tangentialRule;
        else inputError("tangential sub-model linearHistory: option stiffness = 'auto' needs kt, or "
                        "damping biegertAdaptive (-> b17) or viscoelasticHertz (-> mindlin)");
    }
    if (mode == "b17") {
        t.stiffness = Stiffness::B17;
        const bool fromDamping = ctx.tangentialRule == "b17";   // the damping offers T_c and e
        t.Tc = r.has("Tc") || !fromDamping ? r.require("Tc") : ctx.tangentialTc;
        requirePositive(r.label("Tc"), t.Tc);
        t.e = r.has("e") || !fromDamping ? r.require("e") : ctx.tangentialE;
        r.checkRestitution("e", t.e);
        t.nu = r.get("nu", 0.22);
        r.checkPoisson("nu", t.nu);
        t.kappa = 2.0 * (1.0 - t.nu) / (2.0 - t.nu);               // B17 eq. 16
        t.ktPerMass = t.kappa * pi * pi / (t.Tc * t.Tc);           // k_t = kappa m* pi^2/T_c^2
        t.dampFactor = 2.0 * restitutionDampingRatio(t.e);         // B17 eq. 17
    } else if (mode == "mindlin") {
        t.stiffness = Stiffness::Mindlin;
        if (!(ctx.shearModulusPP > 0.0))
            inputError("tangential stiffness mindlin needs normal sub-model hertz with E and nu");
        t.GstarPP = ctx.shearModulusPP;
        t.GstarPW = ctx.shearModulusPW;
        t.e = r.has("e") ? r.require("e") : (ctx.tangentialRule == "mindlin" ? ctx.tangentialE : 1.0);
        r.checkRestitution("e", t.e);
        t.betaAbs = restitutionDampingRatio(t.e);                  // LIGGGHTS normal_model_hertz.h
    } else if (mode == "constant") {
        t.stiffness = Stiffness::Constant;
        t.kt = r.require("kt");
        requirePositive(r.label("kt"), t.kt);
        t.gammaT = r.get("gammaT", 0.0);
        requireNonNegative(r.label("gammaT"), t.gammaT);
    } else {
        inputError("option stiffness = '" + mode + "' of tangential sub-model linearHistory is unknown "
                   "(known: auto, b17, mindlin, constant)");
    }
    t.slip = r.choice("slip", "b17", {"b17", "liggghts"}) == 0 ? Slip::B17 : Slip::Liggghts;
    return t;
}

} // namespace dem
