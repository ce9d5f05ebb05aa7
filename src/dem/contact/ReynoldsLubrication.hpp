// libdem -- lubrication sub-model "reynolds": normal squeeze-film force (B17 eq. 9; Reynolds
// 1886 / Cox & Brenner 1967 leading term)
//   F_lub = -6 pi eta_f R*^2 g_n / max(zeta_n, zeta_min) n,   for 0 < zeta_n <= cutoff,
// held constant below zeta_min. cutoff and zetaMin in metres (cutoff >= zetaMin).
// Option integration: implicit (default; backward Euler on the pair resistance network in
// the sub-steps, ImplicitDamping.hpp) or explicit (the force enters the Verlet kicks; stable
// only for dt < 2 m*/c, physics.md "Lubrication stiffness").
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
    bool implicitIntegration = true;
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
        CoeffReader r(s, SubModelCategory::Lubrication, {"etaF", "cutoff", "zetaMin"}, {"integration", "part"});
        ReynoldsLubrication l;
        l.etaF = r.require("etaF");
        requirePositive(r.label("etaF"), l.etaF);
        l.cutoff = r.require("cutoff");
        requirePositive(r.label("cutoff"), l.cutoff);
        l.zetaMin = r.require("zetaMin");
        requirePositive(r.label("zetaMin"), l.zetaMin);
        if (l.cutoff < l.zetaMin)
            inputError(r.label("cutoff"), l.cutoff, "must be >= zetaMin = " + formatDouble(l.zetaMin));
        l.implicitIntegration = r.choice("integration", "implicit", {"implicit", "explicit"}) == 0;
        if (r.choice("part", "all", {"all", "unresolved"}) == 1) l.resolvedAtCutoff = 1.0 / l.cutoff;
        return l;
    }
    double extraCutoff() const { return cutoff; }
    bool implicit() const { return implicitIntegration; }
    // the resolved integration is part of the law's description (checkpoints compare it)
    void resolveOptions(SubModelSpec& s) const { s.options["integration"] = implicitIntegration ? "implicit" : "explicit"; }

    // scalar force along n on body i; vn = (v_i - v_j).n (explicit integration)
    double force(double gap, double Reff, double vn) const
    {
        if (gap > cutoff) return 0.0;
        if (resolvedAtCutoff > 0.0)
            return -6.0 * pi * etaF * Reff * Reff * vn * (1.0 / std::max(gap, zetaMin) - resolvedAtCutoff);
        return -6.0 * pi * etaF * Reff * Reff * vn / std::max(gap, zetaMin);
    }
    // implicit lubrication is applied after the solve (ImplicitDamping), not in the pair loop
    DEM_ALWAYS_INLINE double separatedForce(double gap, double Reff, double vn) const
    {
        return implicitIntegration ? 0.0 : force(gap, Reff, vn);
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
