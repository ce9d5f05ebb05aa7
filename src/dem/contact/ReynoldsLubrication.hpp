// libdem -- lubrication sub-model "reynolds": normal squeeze-film force (B17 eq. 9; Reynolds
// 1886 / Cox & Brenner 1967 leading term)
//   F_lub = -6 pi eta_f R*^2 g_n / max(zeta_n, zeta_min) n,   for 0 < zeta_n <= cutoff,
// held constant below zeta_min. cutoff and zetaMin in metres (cutoff >= zetaMin).
// Option integration: automatic (default), implicit or explicit. implicit: backward Euler on the
// pair resistance network in the sub-steps (ImplicitDamping.hpp), every pair; explicit: the
// force enters the Verlet kicks (stable only for dt < 2 m*/c, physics.md "Lubrication
// stiffness"); automatic: the resistance is split, c = min(c, c_s) + (c - c_s)+ with
// c_s = implicitAbove m*/dt (coefficient, default 0.01; dt the DEM step): the first part
// explicit, the excess of a stiff film implicit. The force is continuous in the gap, and a
// dilute or weakly viscous suspension does not pay for the solve (doc/dem.md, "Implicit
// lubrication and drag").
// Option part: all (default; B17 eq. 9 as above) or unresolved: the part of the force the fluid
// grid does not resolve, F_lub = -6 pi eta_f R*^2 g_n [1/max(zeta_n, zeta_min) - 1/cutoff] n, so
// that the force goes to zero at the cut-off where the resolved flow takes over (the correction
// lambda(eps) - lambda(eps_Delta) of Breugem 2010 / Costa, Boersma, Westerweel & Breugem 2015,
// Phys. Rev. E 92, 053012, eqs. 9-10, leading term; doc/wetCollision.md).
// Coefficients: etaF [Pa s], cutoff [m], zetaMin [m]. With a fluid context: etaF defaults to
// eta_f, cutoffCells (in fluid cells; B17: 2) or cutoffRadius (in the mean radius of the
// particles of no rigid group; the seed paper: 0.2) give the cut-off, zetaMinRadius (in the mean
// radius of all particles) zeta_min.
#pragma once

#include "dem/Errors.hpp"
#include "dem/contact/SubModel.hpp"

#include <algorithm>

namespace dem {

struct ReynoldsLubrication : LubricationModelBase {
    static constexpr const char* typeName = "reynolds";
    static constexpr bool acts = true;
    double etaF = 0.0;     // dynamic viscosity [Pa s]
    double cutoff = 0.0;   // [m]
    double zetaMin = 0.0;  // [m]
    enum class Integration { Automatic, Implicit, Explicit };
    Integration integration = Integration::Automatic;
    double implicitAbove = 0.01;     // automatic: a pair with c dt/m* above this is implicit
    double resolvedAtCutoff = 0.0;   // 1/cutoff with option part unresolved, else 0

    static void resolveFluid(SubModelSpec& s, const FluidContext& f)
    {
        if (!s.coeffs.count("etaF")) s.coeffs["etaF"] = f.dynamicViscosity;
        if (s.coeffs.count("cutoffCells") && s.coeffs.count("cutoffRadius"))
            inputError("Give 'cutoffCells' or 'cutoffRadius', not both, in lubrication sub-model reynolds");
        absoluteFromRelative(s, SubModelCategory::Lubrication, "cutoffCells", "cutoff", f.cellSize);
        absoluteFromRelative(s, SubModelCategory::Lubrication, "cutoffRadius", "cutoff", f.mobileMeanRadius);
        absoluteFromRelative(s, SubModelCategory::Lubrication, "zetaMinRadius", "zetaMin", f.meanRadius);
    }
    static ReynoldsLubrication make(const SubModelSpec& s, LawContext&)
    {
        CoeffReader r(s, SubModelCategory::Lubrication, {"etaF", "cutoff", "zetaMin", "implicitAbove"},
                      {"integration", "part"});
        ReynoldsLubrication l;
        l.etaF = r.require("etaF");
        requirePositive(r.label("etaF"), l.etaF);
        l.cutoff = r.require("cutoff");
        requirePositive(r.label("cutoff"), l.cutoff);
        l.zetaMin = r.require("zetaMin");
        requirePositive(r.label("zetaMin"), l.zetaMin);
        if (l.cutoff < l.zetaMin)
            inputError(r.label("cutoff"), l.cutoff, "must be >= zetaMin = " + formatDouble(l.zetaMin));
        l.integration = static_cast<Integration>(
            r.choice("integration", "automatic", {"automatic", "implicit", "explicit"}));
        if (r.has("implicitAbove")) {
            if (l.integration != Integration::Automatic)
                inputError(r.label("implicitAbove"), r.require("implicitAbove"),
                           "applies only with option integration = automatic");
            l.implicitAbove = r.require("implicitAbove");
            // explicit damping of a pair is unstable from c dt/m* = 2, and far from the exact
            // decay exp(-c dt/m*) well before
            if (!(l.implicitAbove > 0.0 && l.implicitAbove <= 1.0))
                inputError(r.label("implicitAbove"), l.implicitAbove, "must be in (0, 1]");
        }
        if (r.choice("part", "all", {"all", "unresolved"}) == 1) l.resolvedAtCutoff = 1.0 / l.cutoff;
        return l;
    }
    double extraCutoff() const { return cutoff; }
    // the implicit solve runs (for all pairs or for the stiff ones)
    bool implicit() const { return integration != Integration::Explicit; }
    // the resolved integration is part of the law's description (checkpoints compare it)
    void resolveOptions(SubModelSpec& s) const
    {
        static const char* const names[] = {"automatic", "implicit", "explicit"};
        s.options["integration"] = names[static_cast<int>(integration)];
        if (integration == Integration::Automatic) s.coeffs["implicitAbove"] = implicitAbove;
    }
    // The part of the resistance c (reduced mass meff, DEM step dt) that the implicit solve takes
    // (ImplicitDamping::collectPairs); the pair loop takes the rest, explicitResistance. automatic:
    // what exceeds c_s = implicitAbove meff/dt.
    DEM_ALWAYS_INLINE double implicitResistance(double c, double meff, double dt) const
    {
        if (integration == Integration::Automatic) return std::max(c - implicitAbove * meff / dt, 0.0);
        return integration == Integration::Implicit ? c : 0.0;
    }
    // the implicit part of the film's resistance at gap zeta, R* and m* (0: none), where the
    // force loop and ImplicitDamping::collectPairs both take it from
    DEM_ALWAYS_INLINE double implicitResistanceAt(double gap, double Reff, double meff, double dt) const
    {
        return implicitResistance(resistance(gap, Reff), meff, dt);
    }
    DEM_ALWAYS_INLINE double explicitResistance(double c, double meff, double dt) const
    {
        if (integration == Integration::Automatic) return std::min(c, implicitAbove * meff / dt);
        return integration == Integration::Explicit ? c : 0.0;
    }

    // scalar force along n on body i; vn = (v_i - v_j).n (explicit integration)
    double force(double gap, double Reff, double vn) const
    {
        if (gap > cutoff) return 0.0;
        if (resolvedAtCutoff > 0.0)
            return -6.0 * pi * etaF * Reff * Reff * vn * (1.0 / std::max(gap, zetaMin) - resolvedAtCutoff);
        return -6.0 * pi * etaF * Reff * Reff * vn / std::max(gap, zetaMin);
    }
    // the pair loop's force: what the implicit solve does not integrate (ImplicitDamping)
    DEM_ALWAYS_INLINE double separatedForce(const PairKinematics& in, double vn) const
    {
        switch (integration) {
        case Integration::Explicit: return force(in.gap, in.Reff, vn);
        case Integration::Implicit: return 0.0;
        case Integration::Automatic: break;
        }
        if (!(in.lubricationStep > 0.0)) return -resistance(in.gap, in.Reff) * vn;   // no step given
        return -explicitResistance(resistance(in.gap, in.Reff), in.meff, in.lubricationStep) * vn;
    }
    // pair resistance c = 6 pi eta_f R*^2 / max(zeta_n, zeta_min) (F_lub = -c g_n n), 0 beyond
    // the cut-off (implicit integration; force() is kept as the explicit expression so that
    // the explicit option reproduces the earlier results bit for bit)
    double resistance(double gap, double Reff) const
    {
        if (gap > cutoff) return 0.0;
        if (resolvedAtCutoff > 0.0)
            return 6.0 * pi * etaF * Reff * Reff * (1.0 / std::max(gap, zetaMin) - resolvedAtCutoff);
        return 6.0 * pi * etaF * Reff * Reff / std::max(gap, zetaMin);
    }
};

} // namespace dem
