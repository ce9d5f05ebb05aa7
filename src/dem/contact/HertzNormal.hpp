// libdem -- normal sub-model "hertz": F_n = K delta^(3/2)
// (B17 eq. 10; Hertz 1882, Johnson 1985 eq. 4.23).
// K is either the explicit coefficient kn [N/m^1.5], or from the material:
//   K = 4/3 E* sqrt(R*),  E* = [(1-nu_i^2)/E_i + (1-nu_j^2)/E_j]^-1  (Johnson 1985 eq. 4.22-4.23).
// Under the biegertAdaptive damping K is replaced by the per-collision k_n (B17 App. B).
// Coefficients: kn | E, nu [, Ewall, nuWall (default: the particle's)]; clamp = 1 keeps F_n >= 0.
#pragma once

#include "dem/Errors.hpp"
#include "dem/contact/SubModel.hpp"

#include <cmath>

namespace dem {

struct HertzNormal : NormalModelBase {
    static constexpr const char* typeName = "hertz";
    static constexpr bool collisionTimeNeedsSpeed = true;
    // undamped Hertz duration t_c = 3.218 (m*^2/(K^2 u))^(1/5) (Johnson 1985 sec. 11.4; B17's tau0)
    static constexpr double durationFactor = 3.218;
    bool fromMaterial = false;
    double kn = 0.0;                       // explicit prefactor
    double E = 0.0, nu = 0.0;              // particle material
    double Ewall = 0.0, nuWall = 0.0;      // wall material (default: particle material)
    double EstarPP = 0.0, EstarPW = 0.0;   // effective moduli

    static HertzNormal make(const SubModelSpec& s, LawContext& ctx)
    {
        CoeffReader r(s, SubModelCategory::Normal, {"kn", "E", "nu", "Ewall", "nuWall", "clamp"});
        HertzNormal h;
        if (r.has("kn")) {
            h.kn = r.get("kn", 0.0);
            requirePositive(r.label("kn"), h.kn);
        }
        if (r.has("E")) {
            h.fromMaterial = !r.has("kn");
            h.E = r.get("E", 0.0);
            requirePositive(r.label("E"), h.E);
            h.nu = r.get("nu", 0.0);
            r.checkPoisson("nu", h.nu);
            h.Ewall = r.get("Ewall", h.E);
            requirePositive(r.label("Ewall"), h.Ewall);
            h.nuWall = r.get("nuWall", h.nu);
            r.checkPoisson("nuWall", h.nuWall);
            h.EstarPP = effectiveModulus(h.E, h.nu, h.E, h.nu);
            h.EstarPW = effectiveModulus(h.E, h.nu, h.Ewall, h.nuWall);
            // the Mindlin tangential spring (linearHistory stiffness mindlin) takes G*
            ctx.shearModulusPP = effectiveShearModulus(h.E, h.nu, h.E, h.nu);
            ctx.shearModulusPW = effectiveShearModulus(h.E, h.nu, h.Ewall, h.nuWall);
        }
        h.clampAttractive = r.get("clamp", 0.0) != 0.0;
        return h;
    }
    void requireStiffness() const
    {
        if (!fromMaterial && !(kn > 0.0)) inputError("normal sub-model hertz needs kn or E (or damping biegertAdaptive)");
    }

    DEM_ALWAYS_INLINE double prefactor(double Reff, bool wall) const
    {
        return fromMaterial ? 4.0 / 3.0 * (wall ? EstarPW : EstarPP) * std::sqrt(Reff) : kn;
    }
    DEM_ALWAYS_INLINE static double force(double K, double delta) { return K * delta * std::sqrt(delta); }
    // dF/d(delta) * 2/3 = K sqrt(delta): LIGGGHTS' "k_n" (= 4/3 Y* a)
    DEM_ALWAYS_INLINE static double localStiffness(double K, double delta) { return K * std::sqrt(delta); }
    double collisionTime(double meff, double Reff, bool wall, double u) const
    {
        const double K = prefactor(Reff, wall);
        return durationFactor * std::pow(meff * meff / (K * K * u), 0.2);
    }

    // E* = [(1-nu1^2)/E1 + (1-nu2^2)/E2]^-1   (Johnson 1985 eq. 4.22)
    static double effectiveModulus(double E1, double nu1, double E2, double nu2)
    {
        return 1.0 / ((1.0 - nu1 * nu1) / E1 + (1.0 - nu2 * nu2) / E2);
    }
    // G* = [2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2]^-1   (LIGGGHTS global_properties.cpp)
    static double effectiveShearModulus(double E1, double nu1, double E2, double nu2)
    {
        return 1.0 / (2.0 * (2.0 - nu1) * (1.0 + nu1) / E1 + 2.0 * (2.0 - nu2) * (1.0 + nu2) / E2);
    }
};

} // namespace dem
