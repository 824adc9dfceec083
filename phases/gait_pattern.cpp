#include "kleg/phases/gait_pattern.h"

#include <algorithm>
#include <numeric>

#include "kleg/core/input/did_you_mean.h"
#include "kleg/phases/flight_phase.h"
#include "kleg/phases/stance_phase.h"
#include "kleg/phases/support_phase.h"
#include "kleg/phases/swing_phase.h"

namespace kleg {
namespace {

constexpr double kDefaultSettle = 0.2;  ///< [s] full stance at both ends
constexpr int kDefaultCycles = 1;

/// One airborne step of a cycle, as docs/scenario.md lists it: swing(leg),
/// support(legs) or flight. The phase type is kept as written (not inferred
/// from the contact set), so a generated gait is the same problem as the
/// explicit phases it stands for, type for type.
struct Step {
  enum class Kind { kSwing, kSupport, kFlight };
  Kind kind;
  int leg = -1;           ///< the lifted leg (swing)
  std::vector<int> legs;  ///< the legs in contact (support)
};

Step swingStep(int leg) { return {Step::Kind::kSwing, leg, {}}; }
Step supportStep(std::vector<int> legs) { return {Step::Kind::kSupport, -1, std::move(legs)}; }
Step flightStep() { return {Step::Kind::kFlight, -1, {}}; }

bool fits(const std::string& type, int K) {
  if (type == "wave" || type == "pronk") return K >= 1;
  if (type == "alternating") return K >= 2 && K % 2 == 0;
  if (type == "trot" || type == "pace" || type == "bound") return K == 4;
  if (type == "tripod") return K == 6;
  if (type == "walk") return K == 2;
  if (type == "hop") return K == 1;
  return false;
}

/// The alternating groups: A holds the legs whose ⌊λ/2⌋ + λ mod 2 is even.
/// With legs numbered front to back, left before right, A is every other
/// leg down each side, starting left front: the trot pairs for K = 4, the
/// tripods for K = 6, {0, 3, 4, 7} / {1, 2, 5, 6} for K = 8.
bool inGroupA(int leg) { return (leg / 2 + leg % 2) % 2 == 0; }

std::vector<Step> cycleSteps(const std::string& type, int K, const std::vector<int>& order) {
  if (type == "wave") {
    std::vector<Step> steps;
    for (int leg : order) steps.push_back(swingStep(leg));
    return steps;
  }
  if (type == "alternating") {
    std::vector<int> a, b;
    for (int leg = 0; leg < K; ++leg) (inGroupA(leg) ? a : b).push_back(leg);
    return {supportStep(a), supportStep(b)};
  }
  if (type == "trot") return {supportStep({0, 3}), supportStep({1, 2})};
  if (type == "pace") return {supportStep({1, 3}), supportStep({0, 2})};
  if (type == "bound") return {supportStep({2, 3}), supportStep({0, 1})};
  if (type == "tripod") return {supportStep({0, 3, 4}), supportStep({1, 2, 5})};
  if (type == "walk") return {swingStep(0), swingStep(1)};
  return {flightStep()};  // pronk, hop
}

std::vector<int> allLegs(int K) {
  std::vector<int> legs(static_cast<std::size_t>(K));
  std::iota(legs.begin(), legs.end(), 0);
  return legs;
}

/// "K = 4", "an even K": what the pattern's `legs` field asks of the robot.
std::string fitText(const std::string& legs) { return legs == "even" ? "an even K" : "K = " + legs; }

std::shared_ptr<const Phase> makePhase(const Step& step, double duration) {
  switch (step.kind) {
    case Step::Kind::kSwing: return std::make_shared<SwingPhase>(duration, step.leg);
    case Step::Kind::kSupport: return std::make_shared<SupportPhase>(duration, step.legs);
    case Step::Kind::kFlight: break;
  }
  return std::make_shared<FlightPhase>(duration);
}

}  // namespace

std::vector<GaitPatternInfo> gaitPatterns() {
  return {
      {"wave", "any", "swing(0) … swing(K-1): each leg alone in turn (order may reorder)"},
      {"alternating", "even", "support(A), support(B): trot for K = 4, tripod for K = 6"},
      {"trot", "4", "support [0, 3], support [1, 2]"},
      {"pace", "4", "support [1, 3], support [0, 2]"},
      {"bound", "4", "support [2, 3], support [0, 1]"},
      {"tripod", "6", "support [0, 3, 4], support [1, 2, 5]"},
      {"walk", "2", "swing(0), swing(1)"},
      {"pronk", "any", "flight: all legs leave the ground together"},
      {"hop", "1", "flight"},
  };
}

std::size_t stepsPerCycle(const std::string& type, int K) {
  std::vector<int> order(static_cast<std::size_t>(std::max(K, 0)));
  std::iota(order.begin(), order.end(), 0);
  return cycleSteps(type, K, order).size();
}

std::vector<std::shared_ptr<const Phase>> expandGaitPattern(const ConfigNode& pattern, int K) {
  pattern.allowOnly({"type", "cycles", "swing", "stance", "settle", "order"});
  const ConfigNode type_node = pattern["type"];
  const std::string type = type_node.asText();
  const auto known = gaitPatterns();
  const auto info = std::find_if(known.begin(), known.end(), [&](const GaitPatternInfo& p) { return p.name == type; });
  if (info == known.end()) {
    std::string list;
    for (const auto& p : known) list += (list.empty() ? "" : ", ") + p.name;
    std::vector<std::string> names;
    for (const auto& p : known) names.push_back(p.name);
    const std::string nearest = nearestName(type, names);
    type_node.fail("unknown gait pattern '" + type + "'" + (nearest.empty() ? "" : ", did you mean " + nearest + "?") +
                   " (known: " + list + ")");
  }
  if (!fits(type, K))
    type_node.fail("gait pattern '" + type + "' does not fit K = " + std::to_string(K) + " legs (" + type + " needs " +
                   fitText(info->legs) + ")");
  const int cycles = pattern.integer("cycles", kDefaultCycles);
  if (cycles < 1) pattern["cycles"].fail("must be at least 1");
  const double swing = pattern["swing"].positive();
  const double stance = pattern.has("stance") ? pattern["stance"].nonNegative() : 0.0;
  const double settle = pattern.has("settle") ? pattern["settle"].nonNegative() : kDefaultSettle;

  std::vector<int> order = allLegs(K);
  if (pattern.has("order")) {
    const ConfigNode order_node = pattern["order"];
    if (type != "wave") order_node.fail("only the wave pattern takes an order, not '" + type + "'");
    order = order_node.asIntegers();
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    if (sorted != allLegs(K))
      order_node.fail("must list every leg 0.." + std::to_string(K - 1) + " exactly once");
  }

  // settle, then per cycle each step followed by its stance, then settle.
  std::vector<std::shared_ptr<const Phase>> phases;
  if (settle > 0.0) phases.push_back(std::make_shared<StancePhase>(settle));
  const std::vector<Step> steps = cycleSteps(type, K, order);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    for (const Step& step : steps) {
      phases.push_back(makePhase(step, swing));
      if (stance > 0.0) phases.push_back(std::make_shared<StancePhase>(stance));
    }
  }
  if (settle > 0.0) phases.push_back(std::make_shared<StancePhase>(settle));
  return phases;
}

}  // namespace kleg
