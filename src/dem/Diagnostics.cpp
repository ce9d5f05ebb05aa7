#include "dem/Diagnostics.hpp"

namespace dem {

GroupForces& GroupForces::operator+=(const GroupForces& o)
{
    normal += o.normal;
    tangential += o.tangential;
    lubrication += o.lubrication;
    external += o.external;
    body += o.body;
    load += o.load;
    wallNormal += o.wallNormal;
    wallTangential += o.wallTangential;
    wallLubrication += o.wallLubrication;
    return *this;
}

GroupForces& GroupForces::operator*=(double s)
{
    normal *= s;
    tangential *= s;
    lubrication *= s;
    external *= s;
    body *= s;
    load *= s;
    wallNormal *= s;
    wallTangential *= s;
    wallLubrication *= s;
    return *this;
}

ContactCounts& ContactCounts::operator+=(const ContactCounts& o)
{
    rolling += o.rolling;
    sliding += o.sliding;
    lubrication += o.lubrication;
    rollingFree += o.rollingFree;
    slidingFree += o.slidingFree;
    return *this;
}

ContactCounts& ContactCounts::operator*=(double s)
{
    rolling *= s;
    sliding *= s;
    lubrication *= s;
    rollingFree *= s;
    slidingFree *= s;
    return *this;
}

Mat3 Diagnostics::stress(StressKind k, double volume, bool averaged) const
{
    const StressSums& s = averaged ? stressAvg_ : stress_;
    switch (k) {
    case StressKind::Normal: return s.normal / volume;
    case StressKind::Tangential: return s.tangential / volume;
    case StressKind::Lubrication: return s.lubrication / volume;
    default: return (s.normal + s.tangential + s.lubrication) / volume;
    }
}

void Diagnostics::resize(std::size_t ngroups)
{
    group_.assign(ngroups, GroupForces());
    groupAvg_.assign(ngroups, GroupForces());
}

void Diagnostics::beginAdvance()
{
    stressAvg_.setZero();
    countsAvg_ = ContactCounts();
    for (auto& g : groupAvg_) g.setZero();
    acc_ = 0;
}

void Diagnostics::beginSubstep(bool recordContacts)
{
    record_ = recordContacts;
    if (record_) contacts_.clear();
    stress_.setZero();
    counts_ = ContactCounts();
    for (auto& g : group_) g.setZero();
}

void Diagnostics::endSubstep()
{
    stressAvg_.normal += stress_.normal;
    stressAvg_.tangential += stress_.tangential;
    stressAvg_.lubrication += stress_.lubrication;
    countsAvg_ += counts_;
    for (std::size_t g = 0; g < group_.size(); ++g) groupAvg_[g] += group_[g];
    ++acc_;
    record_ = false;
}

void Diagnostics::endAdvance()
{
    nsub_ = acc_;
    if (acc_ == 0) return;
    const double s = 1.0 / acc_;
    stressAvg_.normal *= s;
    stressAvg_.tangential *= s;
    stressAvg_.lubrication *= s;
    countsAvg_ *= s;
    for (auto& g : groupAvg_) g *= s;
}

void Diagnostics::setRecordedLubrication(std::size_t i, long j, const Vec3& flub, std::size_t& cursor)
{
    while (cursor < contacts_.size() && !(contacts_[cursor].i == i && contacts_[cursor].j == j)) ++cursor;
    if (cursor < contacts_.size()) contacts_[cursor].flub = flub;
}

} // namespace dem
