// libdem -- damping sub-model "biegertAdaptive": Biegert, Vowinckel & Meiburg 2017 (B17),
// J. Comput. Phys. 340, App. B. k_n and d_n are set once per collision, from the normal impact
// speed u_in at first contact, so that a dry collision lasts T_c and rebounds with e_dry:
//   eta = (ln e_dry)^2,  lambda = [-C eta/2 + sqrt(C^2 eta^2/4 + alpha^2 tau0^2 eta)] / (alpha^2 tau0^2),
//   t* = (T_c/tau0) sqrt(1 - A lambda - B lambda^2),  d_n = 2 lambda m* / t*,
//   k_n = m* / sqrt(u_in t*^5),
// A = 0.716, B = 0.830, C = 0.744, alpha = 1.111, tau0 = 3.218 (B17 App. B fit).
// Enduring contacts (B17 sec. 2.4): u_in is raised to u_crit = 9 St_crit rho_f nu_f/(rho_p D)
// (or the coefficient uCrit), and k_n >= m* |g| (1e-3 R*)^(-3/2) when gravity is set.
// Option gravityFloor: all (default) applies that floor to every contact; enduring applies it
// only to contacts that begin below u_crit (the enduring contacts of B17 sec. 2.4), so that a
// collision above u_crit keeps the stretched duration T_c (B17 sec. 2.3: T_c = 10 fluid steps)
// instead of the floor's much shorter one. The overlap then stays bounded consistently: a
// collision's peak overlap is delta_max = (5/4)^(2/5) u_in t* (Hertz, undamped; B17 eq. 10 with
// the App. B stiffness), the resting overlap under the weight 1e-3 R* (doc/wetCollision.md).
// Option hydrodynamicsInContact: keep (default) or withhold: while a particle is in a contact
// whose impact speed exceeded u_crit (impact Stokes number above St_crit), its external
// (hydrodynamic) force and torque are not applied (B17 eq. 22: the fluid cannot respond to a
// collision that lasts a few fluid steps; doc/wetCollision.md). The contact is recognised from
// its stiffness, k_n < m*/sqrt(u_crit t*^5) (u_in > u_crit and not raised by the floor). Works
// with the explicit coupling only (System::setExternalDrag refuses a drag).
// Coefficients: Tc, eDry [, uCrit | StCrit (5), rhoF, nuF]. Needs normal hertz (without kn/E).
// With a fluid context: rhoF and nuF default to the fluid's, TcFluidSteps gives T_c in fluid
// time steps (B17: 10).
#pragma once

#include "dem/contact/HertzNormal.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

struct BiegertAdaptiveDamping : DampingModelFor<HertzNormal> {
    static constexpr const char* typeName = "biegertAdaptive";
    static constexpr unsigned history = HistNormalCoefficients;
    static constexpr bool setsStiffness = true;
    static constexpr bool needsPairDensity = true;
    template <class Normal> static constexpr bool collisionTimeNeedsSpeed = false;   // T_c is an input
    static constexpr double A = 0.716, B = 0.830, C = 0.744, alpha = 1.111, tau0 = HertzNormal::durationFactor;
    double Tc = 0.0;        // collision time [s]
    double eDry = 1.0;      // dry restitution
    double uCrit = 0.0;     // explicit critical speed [m/s] (0: from St_crit)
    double StCrit = 5.0, rhoF = 0.0, nuF = 0.0;
    double gravity = 0.0;   // |g|, set by the System
    bool floorEnduringOnly = false;   // gravityFloor enduring: the floor only below u_crit
    bool withholdInContact = false;   // hydrodynamicsInContact withhold (B17 eq. 22)
    static constexpr bool canWithholdHydrodynamics = true;
    double lambda = 0.0, tstar = 0.0;

    static void resolveFluid(SubModelSpec& s, const FluidContext& f)
    {
        if (!s.coeffs.count("rhoF")) s.coeffs["rhoF"] = f.density;
        if (!s.coeffs.count("nuF")) s.coeffs["nuF"] = f.kinematicViscosity;
        absoluteFromRelative(s, SubModelCategory::Damping, "TcFluidSteps", "Tc", f.timeStep);
        // B17 eq. 22 withholds the whole hydrodynamic load in a collision; a semi-implicit
        // coupling's load is linearised about a target and cannot be withheld in part
        const auto it = s.options.find("hydrodynamicsInContact");
        if (it != s.options.end() && it->second == "withhold" && !f.explicitCoupling)
            inputError("option hydrodynamicsInContact = 'withhold' of damping sub-model biegertAdaptive "
                       "needs the explicit coupling (coupling explicit in immersedBoundary; doc/wetCollision.md)");
    }
    static BiegertAdaptiveDamping make(const SubModelSpec& s, LawContext& ctx)
    {
        CoeffReader r(s, SubModelCategory::Damping, {"Tc", "eDry", "uCrit", "StCrit", "rhoF", "nuF"},
                      {"gravityFloor", "hydrodynamicsInContact"});
        BiegertAdaptiveDamping d;
        d.Tc = r.require("Tc");
        requirePositive(r.label("Tc"), d.Tc);
        d.eDry = r.require("eDry");
        r.checkRestitution("eDry", d.eDry);
        d.uCrit = r.get("uCrit", 0.0);
        requireNonNegative(r.label("uCrit"), d.uCrit);
        d.StCrit = r.get("StCrit", 5.0);
        requireNonNegative(r.label("StCrit"), d.StCrit);
        d.rhoF = r.get("rhoF", 0.0);
        requireNonNegative(r.label("rhoF"), d.rhoF);
        d.nuF = r.get("nuF", 0.0);
        requireNonNegative(r.label("nuF"), d.nuF);
        d.floorEnduringOnly = r.choice("gravityFloor", "all", {"all", "enduring"}) == 1;
        d.withholdInContact = r.choice("hydrodynamicsInContact", "keep", {"keep", "withhold"}) == 1;
        if (!(d.uCrit > 0.0) && !(d.StCrit > 0.0 && d.rhoF > 0.0 && d.nuF > 0.0))
            inputError(r.label("uCrit"), d.uCrit, "must be > 0 (or give StCrit, rhoF and nuF > 0)");
        const double le = std::log(d.eDry);
        const double et = le * le;
        const double a2t2 = alpha * alpha * tau0 * tau0;
        d.lambda = (-C * et / 2.0 + std::sqrt(C * C * et * et / 4.0 + a2t2 * et)) / a2t2;
        d.tstar = (d.Tc / tau0) * std::sqrt(1.0 - A * d.lambda - B * d.lambda * d.lambda);
        // the tangential spring of B17 (eq. 16-17) takes the same T_c and e
        ctx.tangentialRule = "b17";
        ctx.tangentialTc = d.Tc;
        ctx.tangentialE = d.eDry;
        return d;
    }
    void setGravity(double g) { gravity = g; }
    double dryRestitution() const { return eDry; }
    // u_crit of B17 sec. 2.4 for the pair (rhoP, D: see doc/dem.md)
    double criticalSpeed(double rhoP, double D) const
    {
        if (uCrit > 0.0) return uCrit;
        return 9.0 * StCrit * rhoF * nuF / (rhoP * D);
    }
    void impact(double vn, const PairKinematics& in, ContactState& st) const
    {
        const double ucrit = criticalSpeed(in.rhoP, in.D);
        const double uin = std::max(std::abs(vn), ucrit);
        const double t5 = tstar * tstar * tstar * tstar * tstar;
        double kn = in.meff / std::sqrt(uin * t5);
        if (gravity > 0.0 && !(floorEnduringOnly && std::abs(vn) > ucrit)) {
            const double dl = 1e-3 * in.Reff;
            kn = std::max(kn, in.meff * gravity / (dl * std::sqrt(dl)));
        }
        st.kn = kn;
        st.dn = 2.0 * lambda * in.meff / tstar;
    }
    // B17 eq. 22: a collision that began above u_crit, i.e. softer than one at u_crit
    DEM_ALWAYS_INLINE bool withholdsHydrodynamics(const PairKinematics& in, const ContactState& st) const
    {
        if (!withholdInContact) return false;
        const double uc = criticalSpeed(in.rhoP, in.D);
        const double t5 = tstar * tstar * tstar * tstar * tstar;
        return st.kn < in.meff / std::sqrt(uc * t5);
    }
    template <class Normal>
    DEM_ALWAYS_INLINE double prefactor(const Normal&, const PairKinematics&, const ContactState& st) const { return st.kn; }
    DEM_ALWAYS_INLINE double coefficient(double, double, const ContactState& st) const { return st.dn; }
    template <class Normal> double collisionTime(const Normal&, double, double, bool, double) const { return Tc; }
};

} // namespace dem
