#pragma once
/// The constraint families of the elastic problem (docs/solvers.md,
/// "Diagnosis"): which constraint blocks stay hard, which get slack, how
/// the slack of each is weighed, and the parameter that would remove it.
/// The one table that says so is in constraint_family.cpp.

#include <string>

namespace kleg {

/// The block of the elastic problem that holds F^z ≤ f_max as rows where
/// the plan's problem has them as variable bounds.
constexpr const char* kForceLimitBlock = "force limit";

enum class Family {
  kHard,            ///< dynamics and initial state: no slack
  kFriction,        ///< μ f_n ≥ |f_t|
  kForceLimit,      ///< f_n ≤ f_max (a bound on F^z on flat ground)
  kReach,           ///< the reach boxes, in stance and in swing
  kTerrainContact,  ///< S_z = h(S_x, S_y)
  kFinalState,      ///< task.final
  kCorridor,        ///< the terrain pass's CoM corridor
  kFootholdRegion,  ///< the terrain pass's foothold regions
  kDurations,       ///< Σ d_p = T of optimized durations
  kSwingClearance,  ///< an optimized swing above the terrain
  kOther,           ///< a plugin's block, or one this table does not know
};

struct FamilyTraits {
  const char* name;       ///< "friction pyramid": how reports name the family
  double weight;          ///< w_family of the ℓ1 penalty
  bool sampled;           ///< rows sample time: each weighs its interval's share dt/T
  const char* parameter;  ///< the scenario key that would remove the slack, "" when none
};

/// The family of the rows of a constraint block named `block`; a row of the
/// friction block that says "f_n ≤ f_max" (`what`) is the force limit.
Family familyOf(const std::string& block, const std::string& what = "");
const FamilyTraits& traitsOf(Family family);

}  // namespace kleg
