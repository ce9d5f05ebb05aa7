#include "dem/contact/SubModel.hpp"
#include "dem/Errors.hpp"

#include <algorithm>

namespace dem {

const char* toString(SubModelCategory c)
{
    switch (c) {
    case SubModelCategory::Normal: return "normal";
    case SubModelCategory::Damping: return "damping";
    case SubModelCategory::Tangential: return "tangential";
    default: return "lubrication";
    }
}

CoeffReader::CoeffReader(const SubModelSpec& s, SubModelCategory c, std::vector<std::string> coeffs,
                         std::vector<std::string> options)
    : spec_(s), cat_(c)
{
    for (const auto& kv : s.coeffs) {
        if (std::find(coeffs.begin(), coeffs.end(), kv.first) == coeffs.end())
            inputError(label(kv.first), kv.second, "is not a coefficient of this sub-model");
        requireFinite(label(kv.first), kv.second);
    }
    for (const auto& kv : s.options)
        if (std::find(options.begin(), options.end(), kv.first) == options.end())
            inputError("option " + kv.first + " = '" + kv.second + "' of " + toString(c) +
                       " sub-model " + s.name + " is unknown");
}

std::string CoeffReader::label(const std::string& k) const
{
    return "coefficient " + k + " of " + toString(cat_) + " sub-model " + spec_.name;
}

double CoeffReader::get(const std::string& k, double def) const
{
    const auto it = spec_.coeffs.find(k);
    return it == spec_.coeffs.end() ? def : it->second;
}

double CoeffReader::require(const std::string& k) const
{
    const auto it = spec_.coeffs.find(k);
    if (it == spec_.coeffs.end()) inputError(label(k) + " is missing");
    return it->second;
}

std::string CoeffReader::option(const std::string& k, const std::string& def) const
{
    const auto it = spec_.options.find(k);
    return it == spec_.options.end() ? def : it->second;
}

std::size_t CoeffReader::choice(const std::string& k, const std::string& def,
                                const std::vector<std::string>& known) const
{
    const std::string v = option(k, def);
    for (std::size_t i = 0; i < known.size(); ++i)
        if (v == known[i]) return i;
    std::string list;
    for (const std::string& w : known) list += (list.empty() ? "" : ", ") + w;
    inputError("option " + k + " = '" + v + "' of " + toString(cat_) + " sub-model " + spec_.name +
               " is unknown (known: " + list + ")");
}

void CoeffReader::checkPoisson(const std::string& k, double nu) const
{
    if (!(nu > -1.0 && nu < 0.5)) inputError(label(k), nu, "must be in (-1, 0.5)");
}

void CoeffReader::checkRestitution(const std::string& k, double e) const
{
    if (!(e > 0.0 && e <= 1.0)) inputError(label(k), e, "must be in (0, 1]");
}

void absoluteFromRelative(SubModelSpec& s, SubModelCategory c, const std::string& relative,
                          const std::string& absolute, double scale)
{
    auto& coeffs = s.coeffs;
    const auto rel = coeffs.find(relative);
    if (rel == coeffs.end()) return;
    const std::string owner = std::string(toString(c)) + " sub-model " + s.name;
    // the keyword as given (the law sees only the absolute value, whose name the user did not write)
    if (!(rel->second > 0.0)) inputError("coefficient '" + relative + "' of " + owner, rel->second, "must be > 0");
    if (coeffs.count(absolute))
        inputError("Give '" + absolute + "' or '" + relative + "', not both, in " + owner);
    coeffs[absolute] = rel->second * scale;
    coeffs.erase(relative);
}

} // namespace dem
