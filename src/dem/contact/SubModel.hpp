// libdem -- what every contact sub-model shares: its category, the reader that validates its
// coefficients, the context through which it hands derived values to the sub-models built
// after it, the hook through which it takes fluid quantities (FluidContext), and the defaults
// of each category's interface (a sub-model overrides what it does).
//
// A sub-model is one self-contained struct (cf. LAMMPS src/GRANULAR/gran_sub_mod_*, waLBerla
// mesa_pd/kernel/*): its name (typeName), its parameters, make() (reads and validates them),
// the history fields it needs, its share of the collision time and its force. The pair loop is
// a template over the four sub-model types (ComposedLaw.hpp), so a sub-model's functions are
// inlined into it and nothing is dispatched per pair.
#pragma once

#include "dem/ContactHistory.hpp"
#include "dem/contact/FluidContext.hpp"
#include "dem/contact/PairKinematics.hpp"
#include "dem/contact/SubModelSpec.hpp"

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace dem {

enum class SubModelCategory { Normal = 0, Damping = 1, Tangential = 2, Lubrication = 3 };
const char* toString(SubModelCategory c);

// Reads and validates the coefficients and options of one sub-model: a coefficient or option
// the sub-model does not list is an error naming it and its value.
class CoeffReader {
public:
    CoeffReader(const SubModelSpec& s, SubModelCategory c, std::vector<std::string> coeffs,
                std::vector<std::string> options = {});
    bool has(const std::string& k) const { return spec_.coeffs.count(k) != 0; }
    double get(const std::string& k, double def) const;
    double require(const std::string& k) const;
    std::string option(const std::string& k, const std::string& def) const;
    // The index in `known` of option k (def when absent); any other value throws InputError
    // "option k = 'v' of <category> sub-model <name> is unknown (known: a, b, ...)".
    std::size_t choice(const std::string& k, const std::string& def, const std::vector<std::string>& known) const;
    std::string label(const std::string& k) const;   // "coefficient E of normal sub-model hertz"
    void checkPoisson(const std::string& k, double nu) const;       // nu in (-1, 0.5)
    void checkRestitution(const std::string& k, double e) const;    // e in (0, 1]

private:
    const SubModelSpec& spec_;
    SubModelCategory cat_;
};

// A coefficient given relative to a scale of the fluid context (e.g. cutoffCells: the cut-off in
// fluid cells) becomes the absolute one (cutoff [m]) in s: relative > 0, not both given; the
// errors name the keyword and its value. Nothing is done when s has no 'relative'.
void absoluteFromRelative(SubModelSpec& s, SubModelCategory c, const std::string& relative,
                          const std::string& absolute, double scale);

// |beta| = -ln e / sqrt(ln^2 e + pi^2), the damping ratio gamma/omega_0 of a linear
// spring-dashpot that rebounds with restitution e (LinearDamping.hpp; LIGGGHTS
// normal_model_hertz.h's beta; B17 eq. 17's d_t / (2 sqrt(m* k_t)))
inline double restitutionDampingRatio(double e)
{
    const double le = std::log(e);
    return std::abs(le / std::sqrt(le * le + pi * pi));
}

// What the sub-models built so far offer the later ones (built in the order normal, damping,
// tangential, lubrication). A sub-model writes its part in make(); nobody reads another's struct.
struct LawContext {
    double shearModulusPP = 0.0;              // G* particle-particle (hertz with E, nu; 0: not known)
    double shearModulusPW = 0.0;              // G* particle-wall
    // the stiffness rule that linearHistory's stiffness = auto resolves to ("" = none), with
    // the collision time and restitution that rule takes by default (0 = none offered)
    std::string tangentialRule;
    double tangentialTc = 0.0;
    double tangentialE = 0.0;
};

// ---- defaults of each category's interface (a sub-model derives from one and hides what it changes)

struct NormalModelBase {
    // Fluid quantities the sub-model takes from the coupling (ContactLaw(spec, fluid), before
    // make()): written into its coefficients as defaults or resolved relative values, so that
    // the law's text (describe(), compared by checkpoints) records the values used.
    static void resolveFluid(SubModelSpec&, const FluidContext&) {}
    static constexpr unsigned history = 0;
    static constexpr bool collisionTimeNeedsSpeed = false;   // T_c depends on the impact speed u
    bool clampAttractive = false;                            // normal option clamp = 1: F_n >= 0
    void requireStiffness() const {}                         // called unless the damping sets it
};

struct DampingModelBase {
    static void resolveFluid(SubModelSpec&, const FluidContext&) {}   // (see NormalModelBase)
    static constexpr unsigned history = 0;
    static constexpr bool setsStiffness = false;      // replaces the normal prefactor (per collision)
    static constexpr bool needsPairDensity = false;   // reads rhoP, D of PairKinematics at impact
    template <class Normal> static constexpr bool worksWith = true;
    static constexpr const char* requiredNormal = "";
    template <class Normal> static constexpr bool collisionTimeNeedsSpeed = Normal::collisionTimeNeedsSpeed;

    void setGravity(double) {}
    // restitution of a dry collision the damping is set for (1: undamped); for the rheometry
    double dryRestitution() const { return 1.0; }
    // B17 eq. 22: whether a touching contact withholds the external (hydrodynamic) load of its
    // particles (only dampings that declare canWithholdHydrodynamics are asked)
    static constexpr bool canWithholdHydrodynamics = false;
    DEM_ALWAYS_INLINE bool withholdsHydrodynamics(const PairKinematics&, const ContactState&) const { return false; }
    // at first contact (before the force of that step)
    DEM_ALWAYS_INLINE void impact(double /*vn*/, const PairKinematics&, ContactState&) const {}
    // the elastic prefactor K of F_e = K f(delta)
    template <class Normal>
    DEM_ALWAYS_INLINE double prefactor(const Normal& normal, const PairKinematics& in, const ContactState&) const
    {
        return normal.prefactor(in.Reff, in.wall);
    }
    // the dashpot coefficient eta of F_n = F_e - eta v_n, from m* and the local stiffness
    DEM_ALWAYS_INLINE double coefficient(double /*meff*/, double /*kLocal*/, const ContactState&) const { return 0.0; }
    // the collision time: the normal spring's unless the damping changes it
    template <class Normal>
    double collisionTime(const Normal& normal, double meff, double Reff, bool wall, double u) const
    {
        return normal.collisionTime(meff, Reff, wall, u);
    }
};

// base of a damping defined for one normal sub-model only (e.g. viscoelasticHertz: hertz)
template <class RequiredNormal> struct DampingModelFor : DampingModelBase {
    template <class Normal> static constexpr bool worksWith = std::is_same_v<Normal, RequiredNormal>;
    static constexpr const char* requiredNormal = RequiredNormal::typeName;
};

struct TangentialModelBase {
    static void resolveFluid(SubModelSpec&, const FluidContext&) {}   // (see NormalModelBase)
    static constexpr unsigned history = 0;
    double slipTestFriction() const { return 0.0; }   // mu of the stick/slip test (0: no friction)
};

struct LubricationModelBase {
    static void resolveFluid(SubModelSpec&, const FluidContext&) {}   // (see NormalModelBase)
    static constexpr unsigned history = 0;
    static constexpr bool acts = false;      // a force on separated pairs exists
    double extraCutoff() const { return 0.0; }
    bool implicit() const { return false; }
    void resolveOptions(SubModelSpec&) const {}   // the options its checkpoint line records
    // force along n on separated pairs (gap > 0) evaluated in the pair loop; vn = (v_i - v_j).n
    DEM_ALWAYS_INLINE double separatedForce(const PairKinematics& /*in*/, double /*vn*/) const { return 0.0; }
};

} // namespace dem
