#include "kleg/core/scenario/leg_name.h"

#include <algorithm>

#include "kleg/core/input/limits.h"

namespace kleg {
namespace {

/// A leg's name starts column headers ("LF_force_x [N]") of CSV files that
/// plain readers (numpy.loadtxt with skiprows=1) split at every comma and
/// line break, quoted or not: so only characters no CSV reader treats
/// specially, and few of them.
bool legNameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
         c == '-';
}

/// The character a leg name may not have, in words that fit on one line.
std::string characterText(char c) {
  if (c == ' ') return "a space";
  if (c == '\t') return "a tab";
  if (c == '\n' || c == '\r') return "a line break";
  if (static_cast<unsigned char>(c) >= 0x80) return "a character that is not ASCII";
  if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "a control character";
  return std::string("'") + c + "'";
}

}  // namespace

/// robot.legs[i].name: 1 to limits::kLegName letters, digits, _ . or -.
std::string legName(const ConfigNode& leg, std::size_t index) {
  if (!leg.has("name")) return "leg" + std::to_string(index);
  const ConfigNode node = leg["name"];
  const std::string name = node.asText();
  const std::string rule = "a leg name is 1 to " + std::to_string(limits::kLegName) +
                           " ASCII letters, digits, '_', '.' or '-'";
  if (name.empty()) node.fail("is empty; " + rule);
  const auto bad = std::find_if_not(name.begin(), name.end(), legNameCharacter);
  if (bad != name.end())
    node.fail("has " + characterText(*bad) + " at character " + std::to_string(bad - name.begin() + 1) + "; " +
              rule);
  if (name.size() > limits::kLegName) node.fail("has " + std::to_string(name.size()) + " characters; " + rule);
  return name;
}

void checkLegCount(const ConfigNode& legs) {
  if (legs.size() == 0) legs.fail("the robot needs at least one leg");
  if (legs.size() > static_cast<std::size_t>(limits::kLegs))
    legs.fail("has " + std::to_string(legs.size()) + " legs; kleg plans for at most " + std::to_string(limits::kLegs));
}

void checkLegNameUnused(const ConfigNode& legs, std::size_t index, const std::string& name,
                        const std::vector<std::string>& earlier) {
  if (std::find(earlier.begin(), earlier.end(), name) == earlier.end()) return;
  const ConfigNode leg = legs[index];
  (leg.has("name") ? leg["name"] : leg).fail("leg name '" + name + "' is used twice");
}

}  // namespace kleg
