#include "kleg/core/blocks/reachability_constraint.h"

#include "kleg/core/model/rotation.h"

namespace kleg {

using Eigen::Map;
using Eigen::Vector3d;

ReachabilityConstraint::ReachabilityConstraint(const Layout& layout, const KnotReference& reference,
                                               const std::vector<Leg>& robot_legs, int first, int end,
                                               const std::vector<int>& legs)
    : IntervalConstraint("reachability", first, end, 3 * static_cast<int>(legs.size())), legs_(legs) {
  for (int i = first; i < end; ++i) {
    Instance inst{layout.comIndex(i), yawRotation(reference.yaw[static_cast<std::size_t>(i)]).transpose(), {}};
    for (std::size_t c = 0; c < legs.size(); ++c) {
      const Leg& leg = robot_legs[static_cast<std::size_t>(legs[c])];
      inst.contacts.push_back({layout.footholdIndex(i, legs[c])});
      for (int a = 0; a < 3; ++a)
        setBounds(i, 3 * static_cast<int>(c) + a, leg.nominal[a] - leg.range[a], leg.nominal[a] + leg.range[a]);
    }
    std::vector<Entry> nonzero;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (inst.Rt(r, c) != 0.0) nonzero.push_back({r, c, inst.Rt(r, c)});
    entries_.push_back(std::move(nonzero));
    instances_.push_back(std::move(inst));
  }
}

void ReachabilityConstraint::valuesAt(int interval, const double* x, double* g) const {
  const Instance& n = instances_[static_cast<std::size_t>(interval - first())];
  const Map<const Vector3d> c(x + n.com);
  for (std::size_t k = 0; k < n.contacts.size(); ++k) {
    Map<Vector3d> local(g + 3 * k);
    local = n.Rt * (Map<const Vector3d>(x + n.contacts[k].foothold) - c);
  }
}

void ReachabilityConstraint::jacobianAt(int interval, const double*, int row, SparseWriter& J) const {
  const Instance& n = instances_[static_cast<std::size_t>(interval - first())];
  const auto& entries = entries_[static_cast<std::size_t>(interval - first())];
  for (std::size_t k = 0; k < n.contacts.size(); ++k) {
    const int r0 = row + 3 * static_cast<int>(k);
    for (const Entry& e : entries) {
      J.add(r0 + e.row, n.contacts[k].foothold + e.col, e.value);
      J.add(r0 + e.row, n.com + e.col, -e.value);
    }
  }
}

RowMeaning reachRowMeaning(const std::vector<int>& legs, int r, const char* frame) {
  RowMeaning meaning;
  meaning.leg = legs[static_cast<std::size_t>(r / 3)];
  meaning.what = std::string("reach box ") + "xyz"[r % 3] + " (" + frame + " frame)";
  meaning.unit = "m";
  return meaning;
}

RowMeaning ReachabilityConstraint::describeRowAt(int, int r) const { return reachRowMeaning(legs_, r, "heading"); }

}  // namespace kleg
