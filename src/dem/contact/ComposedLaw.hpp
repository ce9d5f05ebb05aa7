// libdem -- the contact law of one pair, composed at compile time from one sub-model of each
// category: normal elastic force, its dashpot, the tangential force, the lubrication of
// separated pairs. ContactLaw::visit hands the pair loop the ComposedLaw of the law chosen at
// input, so the loop is instantiated for it and every sub-model call is inlined.
#pragma once

#include "dem/ContactHistory.hpp"
#include "dem/contact/PairKinematics.hpp"

namespace dem {

template <class Normal, class Damping, class Tangential, class Lubrication>
struct ComposedLaw {
    using NormalModel = Normal;
    using DampingModel = Damping;
    using TangentialModel = Tangential;
    using LubricationModel = Lubrication;
    static constexpr bool lubricates = Lubrication::acts;
    static constexpr bool needsPairDensity = Damping::needsPairDensity;

    const Normal& normal;
    const Damping& damping;
    const Tangential& tangential;
    const Lubrication& lubrication;

    double extraCutoff() const { return lubrication.extraCutoff(); }

    // Forces of one pair; updates (or resets, once apart) its history st. h: the sub-step
    // (h = 0 evaluates without advancing the tangential spring).
    DEM_ALWAYS_INLINE void evaluate(const PairKinematics& in, ContactState& st, double h, PairForces& out) const
    {
        const double vn = dot(in.vrel, in.n);   // g_n (negative while approaching)
        if (in.gap > 0.0) {
            if (st.touching) st.reset();
            out.fn = 0.0;
            out.ft = P3::zero();
            out.ti = P3::zero();
            out.tj = P3::zero();
            out.touching = false;
            if constexpr (Damping::canWithholdHydrodynamics) out.withholdsHydrodynamics = false;
            out.status = ContactStatus::Lubrication;
            out.flub = lubrication.separatedForce(in, vn);
            return;
        }
        const double delta = -in.gap;
        const bool first = !st.touching;
        if (first) {
            st.touching = 1;
            st.sliding = 0;
            st.zt.setZero();
            damping.impact(vn, in, st);
        }
        // normal: elastic + dashpot, F_n = F_e(K, delta) - eta v_n (B17 eq. 10 / LIGGGHTS hertz)
        const double K = damping.prefactor(normal, in, st);
        const double fe = Normal::force(K, delta);
        const double kLocal = Normal::localStiffness(K, delta);
        const double eta = damping.coefficient(in.meff, kLocal, st);
        double fn = fe - eta * vn;
        if (normal.clampAttractive && fn < 0.0) fn = 0.0;
        out.fn = fn;
        out.flub = 0.0;
        out.touching = true;
        if constexpr (Damping::canWithholdHydrodynamics)
            out.withholdsHydrodynamics = damping.withholdsHydrodynamics(in, st);
        tangential.apply(in, fn, delta, h, first, st, out);
    }
};

} // namespace dem
