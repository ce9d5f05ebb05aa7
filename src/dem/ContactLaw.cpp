#include "dem/ContactLaw.hpp"
#include "dem/Errors.hpp"
#include "dem/contact/SubModelRegistry.hpp"

#include <cmath>
#include <cstdio>

namespace dem {

ContactLaw::ContactLaw(const ContactLawSpec& spec) : spec_(spec)
{
    const auto& reg = SubModelRegistry::instance();
    reg.apply(SubModelCategory::Normal, spec.normal, *this, spec);
    reg.apply(SubModelCategory::Damping, spec.damping, *this, spec);
    reg.apply(SubModelCategory::Tangential, spec.tangential, *this, spec);
    reg.apply(SubModelCategory::Lubrication, spec.lubrication, *this, spec);
    // the resolved integration is part of the law's description (checkpoints compare it)
    if (lubKind == Lubrication::Reynolds)
        spec_.lubrication.options["integration"] = reynolds.implicit ? "implicit" : "explicit";
    if (normalKind == Normal::Hertz && dampKind != Damping::BiegertAdaptive && !hertz.fromMaterial &&
        !(hertz.kn > 0.0))
        inputError("normal sub-model hertz needs kn or E (or damping biegertAdaptive)");
}

unsigned ContactLaw::historyFields() const
{
    unsigned h = 0;
    h |= normalKind == Normal::Hertz ? HertzNormal::history : LinearNormal::history;
    if (dampKind == Damping::BiegertAdaptive) h |= BiegertAdaptiveDamping::history;
    if (tangKind == Tangential::LinearHistory) h |= LinearHistoryTangential::history;
    return h;
}

bool ContactLaw::needsReferenceSpeed() const
{
    return normalKind == Normal::Hertz && dampKind != Damping::BiegertAdaptive;
}

double ContactLaw::collisionTime(double meff, double Reff, bool wall, double u) const
{
    if (dampKind == Damping::BiegertAdaptive) return biegert.Tc;
    if (normalKind == Normal::Linear) return pi * std::sqrt(meff / linear.kn);   // undamped linear spring
    // undamped Hertz: t_c = 3.218 (m*^2/(K^2 u))^(1/5) = 2.87 (m*^2/(R* E*^2 u))^(1/5) (Johnson 1985 sec. 11.4)
    const double K = hertz.prefactor(Reff, wall);
    return BiegertAdaptiveDamping::tau0 * std::pow(meff * meff / (K * K * u), 0.2);
}

std::string ContactLaw::describe() const
{
    std::string s;
    auto one = [&](const char* cat, const SubModelSpec& m) {
        s += std::string(s.empty() ? "" : " ") + cat + "=" + m.name + "(";
        bool firstItem = true;
        for (const auto& kv : m.coeffs) {
            // decimal, the shortest text that reads back to the same double:
            // the checkpoint compares this text bit for bit and the restart
            // refusal prints it (hex floats were exact but unreadable)
            s += (firstItem ? "" : ",") + kv.first + "=" + formatDouble(kv.second);
            firstItem = false;
        }
        for (const auto& kv : m.options) {
            s += (firstItem ? "" : ",") + kv.first + "=" + kv.second;
            firstItem = false;
        }
        s += ")";
    };
    one("normal", spec_.normal);
    one("damping", spec_.damping);
    one("tangential", spec_.tangential);
    one("lubrication", spec_.lubrication);
    return s;
}

} // namespace dem
