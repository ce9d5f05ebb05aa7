// libdem -- the registered contact sub-models, one list per category. A sub-model is known by
// its typeName in the input once its header is included here and its type is in the list;
// the law (ContactLaw) and the pair loop are instantiated from these lists.
#pragma once

#include "dem/contact/BiegertAdaptiveDamping.hpp"
#include "dem/contact/HertzNormal.hpp"
#include "dem/contact/LinearDamping.hpp"
#include "dem/contact/LinearHistoryTangential.hpp"
#include "dem/contact/LinearNormal.hpp"
#include "dem/contact/NoneModels.hpp"
#include "dem/contact/ReynoldsLubrication.hpp"
#include "dem/contact/ViscoelasticHertzDamping.hpp"

#include <variant>

namespace dem {

template <class... Models> struct SubModelList {
    using Variant = std::variant<Models...>;
};

using NormalModels = SubModelList<HertzNormal, LinearNormal>;
using DampingModels = SubModelList<NoDamping, ViscoelasticHertzDamping, BiegertAdaptiveDamping, LinearDamping>;
using TangentialModels = SubModelList<NoTangential, LinearHistoryTangential>;
using LubricationModels = SubModelList<NoLubrication, ReynoldsLubrication>;

} // namespace dem
