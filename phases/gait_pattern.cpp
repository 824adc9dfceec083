#include "kleg/phases/gait_pattern.h"

#include <algorithm>
#include <numeric>
#include <set>

#include "kleg/phases/flight_phase.h"
#include "kleg/phases/stance_phase.h"
#include "kleg/phases/support_phase.h"
#include "kleg/phases/swing_phase.h"

namespace kleg {
namespace {

constexpr double kDefaultSettle = 0.2;  ///< [s] full stance at both ends

std::vector<int> allBut(int leg_count, int leg) {
  std::vector<int> legs;
  for (int l = 0; l < leg_count; ++l)
    if (l != leg) legs.push_back(l);
  return legs;
}

bool fits(const std::string& type, int K) {
  if (type == "wave" || type == "pronk") return K >= 1;
  if (type == "alternating") return K >= 2 && K % 2 == 0;
  if (type == "trot" || type == "pace" || type == "bound") return K == 4;
  if (type == "tripod") return K == 6;
  if (type == "walk") return K == 2;
  if (type == "hop") return K == 1;
  return false;
}

}  // namespace

std::vector<GaitPatternInfo> gaitPatterns() {
  return {
      {"wave", "any", "each leg swings alone in turn (order may reorder)"},
      {"alternating", "even", "two alternating groups: trot for K = 4, tripod for K = 6"},
      {"trot", "4", "support [0, 3], support [1, 2]"},
      {"pace", "4", "support [1, 3], support [0, 2]"},
      {"bound", "4", "support [2, 3], support [0, 1]"},
      {"tripod", "6", "support [0, 3, 4], support [1, 2, 5]"},
      {"walk", "2", "swing(0), swing(1)"},
      {"pronk", "any", "all legs leave the ground together"},
      {"hop", "1", "flight"},
  };
}

std::vector<std::vector<int>> patternSteps(const std::string& type, int K, const std::vector<int>& order) {
  if (type == "wave") {
    std::vector<std::vector<int>> steps;
    for (int leg : order) steps.push_back(allBut(K, leg));
    return steps;
  }
  if (type == "alternating") {
    std::vector<int> a, b;
    for (int leg = 0; leg < K; ++leg) ((leg / 2 + leg % 2) % 2 == 0 ? a : b).push_back(leg);
    return {a, b};
  }
  if (type == "trot") return {{0, 3}, {1, 2}};
  if (type == "pace") return {{1, 3}, {0, 2}};
  if (type == "bound") return {{2, 3}, {0, 1}};
  if (type == "tripod") return {{0, 3, 4}, {1, 2, 5}};
  if (type == "walk") return {{1}, {0}};
  return {{}};  // pronk, hop: one flight
}

std::vector<std::shared_ptr<const Phase>> expandGaitPattern(const ConfigNode& pattern, int K) {
  pattern.allowOnly({"type", "cycles", "swing", "stance", "settle", "order"});
  const ConfigNode type_node = pattern["type"];
  const std::string type = type_node.asText();
  const auto known = gaitPatterns();
  if (std::none_of(known.begin(), known.end(), [&](const GaitPatternInfo& p) { return p.name == type; })) {
    std::string list;
    for (const auto& p : known) list += (list.empty() ? "" : ", ") + p.name;
    type_node.fail("unknown gait pattern '" + type + "' (known: " + list + ")");
  }
  if (!fits(type, K)) {
    const auto info = std::find_if(known.begin(), known.end(), [&](const GaitPatternInfo& p) { return p.name == type; });
    type_node.fail("gait pattern '" + type + "' does not fit K = " + std::to_string(K) + " legs (it needs " +
                   info->legs + ")");
  }
  const int cycles = pattern.integer("cycles", 1);
  if (cycles < 1) pattern["cycles"].fail("must be at least 1");
  const double swing = pattern["swing"].positive();
  const double stance = pattern.has("stance") ? pattern["stance"].nonNegative() : 0.0;
  const double settle = pattern.has("settle") ? pattern["settle"].nonNegative() : kDefaultSettle;

  std::vector<int> order(static_cast<std::size_t>(K));
  std::iota(order.begin(), order.end(), 0);
  if (pattern.has("order")) {
    const ConfigNode order_node = pattern["order"];
    if (type != "wave") order_node.fail("only the wave pattern takes an order");
    order = order_node.asIntegers();
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> all(static_cast<std::size_t>(K));
    std::iota(all.begin(), all.end(), 0);
    if (sorted != all) order_node.fail("must list every leg 0.." + std::to_string(K - 1) + " once");
  }

  std::vector<std::shared_ptr<const Phase>> phases;
  if (settle > 0.0) phases.push_back(std::make_shared<StancePhase>(settle));
  const auto steps = patternSteps(type, K, order);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    for (const auto& support : steps) {
      if (support.empty()) {
        phases.push_back(std::make_shared<FlightPhase>(swing));
      } else if (static_cast<int>(support.size()) == K - 1) {
        int lifted = 0;  // the one leg missing from the support
        while (std::binary_search(support.begin(), support.end(), lifted)) ++lifted;
        phases.push_back(std::make_shared<SwingPhase>(swing, lifted));
      } else
        phases.push_back(std::make_shared<SupportPhase>(swing, support));
      if (stance > 0.0) phases.push_back(std::make_shared<StancePhase>(stance));
    }
  }
  if (settle > 0.0) phases.push_back(std::make_shared<StancePhase>(settle));
  return phases;
}

}  // namespace kleg
