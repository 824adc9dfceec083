#pragma once
/// The cost blocks of the objective (docs/model.md), each a QuadraticCost:
///
///   ½ Σ_{i=0..N} ‖l_i − l_d,i‖²,  ½ w_k Σ_{i=0..N} ‖k_i − k_d,i‖²           (every knot)
///   ½ w_F Σ_i Σ_{λ∈C(i)} ‖F_λ,i‖²,  ½ w_S Σ_i Σ_{λ∈C(i)} ‖S_λ(i) − S_d,λ(i)‖²   (per phase)
///   ½ w_θ Σ_{i=0..N} ‖θ_i − θ_d,i‖²,  θ_d,i = (0, 0, ψ_ref(t_i))          (rigid body, every knot)
///
/// The foothold term is summed per interval, so a longer contact run weighs more.

#include "kleg/core/model/knot_reference.h"
#include "kleg/core/model/layout.h"
#include "kleg/core/model/phase.h"
#include "kleg/core/nlp/quadratic_cost.h"

namespace kleg {

QuadraticCost linearMomentumCost(const Layout& layout, const KnotReference& reference);
QuadraticCost angularMomentumCost(const Layout& layout, const KnotReference& reference, double weight);
/// Over the intervals and legs in contact of one phase.
QuadraticCost forceCost(const Layout& layout, const PhaseSpan& span, double weight);
QuadraticCost footholdCost(const Layout& layout, const KnotReference& reference, const PhaseSpan& span, double weight);
/// Level roll and pitch, and the reference heading.
QuadraticCost orientationCost(const Layout& layout, const KnotReference& reference, double weight);

}  // namespace kleg
