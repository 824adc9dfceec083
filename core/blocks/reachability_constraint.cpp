#include "kleg/core/blocks/reachability_constraint.h"

#include "kleg/core/model/rotation.h"

namespace kleg {

using Eigen::Map;
using Eigen::Vector3d;

ReachabilityConstraint::ReachabilityConstraint(const Layout& layout, const KnotReference& reference,
                                               const std::vector<Leg>& robot_legs, int first, int end,
                                               const std::vector<int>& legs)
    : ReachabilityConstraint(layout, reference, robot_legs, stanceFeet(layout, first, end, legs), Sampling::interval,
                             "reachability") {}

ReachabilityConstraint::ReachabilityConstraint(const Layout& layout, const KnotReference& reference,
                                               const std::vector<Leg>& robot_legs, std::vector<KnotFeet> samples)
    : ReachabilityConstraint(layout, reference, robot_legs, std::move(samples), Sampling::knot,
                             "swing reachability") {}

ReachabilityConstraint::ReachabilityConstraint(const Layout& layout, const KnotReference& reference,
                                               const std::vector<Leg>& robot_legs, std::vector<KnotFeet> samples,
                                               Sampling sampling, std::string name)
    : FootBoxConstraint(std::move(name), robot_legs, std::move(samples), sampling, "heading") {
  instances_.reserve(this->samples().size());
  for (const KnotFeet& s : this->samples()) {
    Instance inst{layout.comIndex(s.knot), yawRotation(reference.yaw[static_cast<std::size_t>(s.knot)]).transpose(),
                  {}};
    inst.entries.reserve(9);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (inst.Rt(r, c) != 0.0) inst.entries.push_back({r, c, inst.Rt(r, c)});
    instances_.push_back(std::move(inst));
  }
}

void ReachabilityConstraint::valuesAt(std::size_t sample, const double* x, double* g) const {
  const Instance& n = instances_[sample];
  const std::vector<int>& feet = samples()[sample].feet;
  const Map<const Vector3d> c(x + n.com);
  for (std::size_t k = 0; k < feet.size(); ++k) {
    Map<Vector3d> local(g + 3 * k);
    local = n.Rt * (Map<const Vector3d>(x + feet[k]) - c);
  }
}

void ReachabilityConstraint::jacobianAt(std::size_t sample, const double*, int row, SparseWriter& J) const {
  const Instance& n = instances_[sample];
  const std::vector<int>& feet = samples()[sample].feet;
  for (std::size_t k = 0; k < feet.size(); ++k) {
    const int r0 = row + 3 * static_cast<int>(k);
    for (const Entry& e : n.entries) {
      J.add(r0 + e.row, feet[k] + e.col, e.value);
      J.add(r0 + e.row, n.com + e.col, -e.value);
    }
  }
}

}  // namespace kleg
