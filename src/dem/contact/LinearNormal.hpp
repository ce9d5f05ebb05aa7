// libdem -- normal sub-model "linear": F_n = kn delta (Cundall & Strack 1979).
// Coefficients: kn [N/m]; clamp = 1 keeps F_n >= 0.
#pragma once

#include "dem/Errors.hpp"
#include "dem/contact/SubModel.hpp"

#include <cmath>

namespace dem {

struct LinearNormal : NormalModelBase {
    static constexpr const char* typeName = "linear";
    double kn = 0.0;  // [N/m]

    static LinearNormal make(const SubModelSpec& s, LawContext&)
    {
        CoeffReader r(s, SubModelCategory::Normal, {"kn", "clamp"});
        LinearNormal l;
        l.kn = r.require("kn");
        requirePositive(r.label("kn"), l.kn);
        l.clampAttractive = r.get("clamp", 0.0) != 0.0;
        return l;
    }
    DEM_ALWAYS_INLINE double prefactor(double, bool) const { return kn; }
    DEM_ALWAYS_INLINE static double force(double K, double delta) { return K * delta; }
    DEM_ALWAYS_INLINE static double localStiffness(double K, double) { return K; }
    // undamped linear spring: half a period, t_c = pi sqrt(m*/k_n)
    double collisionTime(double meff, double, bool, double) const { return pi * std::sqrt(meff / kn); }
};

} // namespace dem
