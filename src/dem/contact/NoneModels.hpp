// libdem -- the "none" sub-model of the damping, tangential and lubrication categories:
// no dashpot, no tangential force, no lubrication (the category's defaults, SubModel.hpp).
#pragma once

#include "dem/contact/SubModel.hpp"

namespace dem {

struct NoDamping : DampingModelBase {
    static constexpr const char* typeName = "none";
    static NoDamping make(const SubModelSpec& s, LawContext&)
    {
        CoeffReader r(s, SubModelCategory::Damping, {});
        return {};
    }
};

struct NoTangential : TangentialModelBase {
    static constexpr const char* typeName = "none";
    static NoTangential make(const SubModelSpec& s, LawContext&)
    {
        CoeffReader r(s, SubModelCategory::Tangential, {});
        return {};
    }
    DEM_ALWAYS_INLINE void apply(const PairKinematics&, double /*fn*/, double /*delta*/, double /*h*/, bool /*first*/,
                                 ContactState&, PairForces& out) const
    {
        out.ft = P3::zero();
        out.ti = P3::zero();
        out.tj = P3::zero();
        out.status = ContactStatus::Rolling;
    }
};

struct NoLubrication : LubricationModelBase {
    static constexpr const char* typeName = "none";
    static NoLubrication make(const SubModelSpec& s, LawContext&)
    {
        CoeffReader r(s, SubModelCategory::Lubrication, {});
        return {};
    }
};

} // namespace dem
