#include "kleg/phases/pattern_geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace kleg {
namespace {

/// +1 left of the feet's centre, −1 right of it, 0 on it.
int sideOf(const Robot& robot, int leg) {
  double centre = 0.0;
  for (const Leg& l : robot.legs) centre += l.nominal.y() / robot.legCount();
  const double y = robot.legs[static_cast<std::size_t>(leg)].nominal.y() - centre;
  return y > 1e-9 ? 1 : (y < -1e-9 ? -1 : 0);
}

std::string namesOf(const Robot& robot, const std::vector<int>& legs) {
  std::string text;
  for (int leg : legs) text += (text.empty() ? "" : ", ") + robot.legs[static_cast<std::size_t>(leg)].name;
  return text;
}

/// Why the legs of one support are not what `type` puts down together, or
/// empty: a trot's or tripod's support has one leg per
/// row, sides alternating front to back; a pace's one side; a bound's one row.
std::string mismatch(const std::string& type, const Robot& robot, std::vector<int> legs) {
  const auto x = [&](int leg) { return robot.legs[static_cast<std::size_t>(leg)].nominal.x(); };
  std::sort(legs.begin(), legs.end(), [&](int a, int b) { return x(a) > x(b); });
  for (int leg : legs)
    if (sideOf(robot, leg) == 0) return "";
  if (type == "pace") {
    for (int leg : legs)
      if (sideOf(robot, leg) != sideOf(robot, legs.front())) return "are not on one side";
    return "";
  }
  if (type == "bound") {
    // The two front-most or the two hind-most of the four.
    std::vector<int> rows(static_cast<std::size_t>(robot.legCount()));
    for (int leg = 0; leg < robot.legCount(); ++leg) rows[static_cast<std::size_t>(leg)] = leg;
    std::sort(rows.begin(), rows.end(), [&](int a, int b) { return x(a) > x(b); });
    if (std::abs(x(rows[1]) - x(rows[2])) < 1e-9) return "";  // no front pair to tell from the hind one
    const bool front = legs == std::vector<int>{rows[0], rows[1]} || legs == std::vector<int>{rows[1], rows[0]};
    const bool hind = legs == std::vector<int>{rows[2], rows[3]} || legs == std::vector<int>{rows[3], rows[2]};
    return front || hind ? "" : "are not one pair, front or hind";
  }
  for (std::size_t j = 1; j < legs.size(); ++j) {
    if (std::abs(x(legs[j]) - x(legs[j - 1])) < 1e-9) return "";  // level: no row order to judge
    if (sideOf(robot, legs[j]) == sideOf(robot, legs[j - 1])) return "are not on alternate sides front to back";
  }
  return "";
}

}  // namespace

void checkPatternGeometry(const ConfigNode& pattern, const std::vector<std::shared_ptr<const Phase>>& phases,
                          const Robot& robot) {
  const std::string type = pattern["type"].asText();
  // `alternating` is defined by index for any even K, and says no more.
  if (type != "trot" && type != "pace" && type != "bound" && type != "tripod") return;
  const int K = robot.legCount();
  for (const auto& phase : phases) {
    const std::vector<int> legs = phase->contactLegs(K);
    if (static_cast<int>(legs.size()) == K) continue;  // a full stance decides nothing
    const std::string why = mismatch(type, robot, legs);
    if (why.empty()) continue;
    pattern["type"].fail("the " + type + " puts " + namesOf(robot, legs) + " down together, which " + why +
                         " by their nominal feet: the patterns take legs listed front to back, left before right "
                         "(LF, RF, LH, RH; L1, R1, L2, R2, L3, R3), so list them so, or write the phases");
  }
}

}  // namespace kleg
