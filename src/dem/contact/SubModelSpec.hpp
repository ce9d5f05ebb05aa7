// libdem -- run-time description of a contact law: sub-model names + coefficients.
#pragma once

#include <map>
#include <string>

namespace dem {

// One sub-model, selected by name (the typeName of a sub-model in Registry.hpp) with its coefficients (SI units)
// and string options.
struct SubModelSpec {
    std::string name;
    std::map<std::string, double> coeffs;
    std::map<std::string, std::string> options;
};

// The composition normal + damping + tangential + lubrication (cf. the idea of LAMMPS'
// GRANULAR granular_model; no code taken from it).
struct ContactLawSpec {
    SubModelSpec normal{"hertz", {}, {}};
    SubModelSpec damping{"none", {}, {}};
    SubModelSpec tangential{"none", {}, {}};
    SubModelSpec lubrication{"none", {}, {}};
};

} // namespace dem
