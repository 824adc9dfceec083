/// An example phase plugin: the `jump` phase type, a flight that must rise.
///
///   - {type: jump, duration: 0.3, apex: 0.08}
///
/// No leg is in contact (the physics are the flight's, added by
/// Phase::contribute); on top (addExtraBlocks), the CoM at the middle knot of the phase must be
/// at least `apex` above the CoM at takeoff, the phase's first knot. Load it
/// with `kleg plan … --plugin build/plugins/libkleg_jump_phase.so` or a
/// scenario's `plugins:` list.

#include <cstdio>
#include <memory>

#include "kleg/core/problem/problem_builder.h"
#include "kleg/phases/phase_registry.h"
#include "kleg/phases/plugin.h"
#include "kleg/phases/plugins/apex_height_constraint.h"

namespace kleg::plugins {
namespace {

class JumpPhase : public Phase {
 public:
  JumpPhase(double duration, double apex) : Phase(duration), apex_(apex) {}

  std::string type() const override { return "jump"; }
  std::vector<int> contactLegs(int) const override { return {}; }

  std::string describe() const override {
    char text[32];
    std::snprintf(text, sizeof text, " apex %.3g m", apex_);
    return Phase::describe() + text;
  }

 protected:
  void addExtraBlocks(const PhaseSpan& span, ProblemBuilder& builder) const override {
    // Knot first_interval is the takeoff; the middle knot is the apex of a
    // ballistic flight (the earlier of the two middle knots for an odd count).
    const int takeoff = span.first_interval;
    const int apex_knot = takeoff + span.intervalCount() / 2;
    builder.addConstraint(std::make_unique<ApexHeightConstraint>(
        "jump apex phase " + std::to_string(span.index), builder.layout(), takeoff, apex_knot, apex_));
  }

 private:
  double apex_;  ///< [m] least rise of the CoM from takeoff to mid-flight
};

}  // namespace
}  // namespace kleg::plugins

extern "C" void kleg_register_phases(kleg::PhaseRegistry& registry) {
  registry.add("jump", "no leg in contact; the CoM rises at least `apex` by mid-flight {duration, apex}",
               [](const kleg::ConfigNode& node, const kleg::Robot&) -> std::unique_ptr<kleg::Phase> {
                 node.allowOnly({"type", "duration", "apex"});
                 return std::make_unique<kleg::plugins::JumpPhase>(kleg::phaseDuration(node),
                                                                   node["apex"].positive());
               });
}
