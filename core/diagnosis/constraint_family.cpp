#include "kleg/core/diagnosis/constraint_family.h"

#include <array>
#include <utility>

namespace kleg {
namespace {

// A foot off the ground is not a plan whatever the robot: terrain contact
// weighs more than the robot's own limits, so that a leg that cannot reach
// the ground is blamed on its reach, not on the terrain.
constexpr double kWorldWeight = 10.0;

constexpr std::array<std::pair<Family, FamilyTraits>, 11> kTraits{{
    {Family::kHard, {"hard rows", 0.0, false, ""}},
    {Family::kFriction, {"friction pyramid", 1.0, true, "environment.friction"}},
    {Family::kForceLimit, {"normal force limit", 1.0, true, "robot.max_normal_force"}},
    {Family::kReach, {"reach box", 1.0, true, "robot.legs.range"}},
    {Family::kTerrainContact, {"terrain contact", kWorldWeight, false, ""}},
    {Family::kFinalState, {"final state", 1.0, false, "task.goal"}},
    {Family::kCorridor, {"CoM corridor", 1.0, true, ""}},
    {Family::kFootholdRegion, {"foothold region", 1.0, false, ""}},
    {Family::kDurations, {"phase durations", 1.0, false, "gait.optimize_durations"}},
    {Family::kSwingClearance, {"swing clearance", 1.0, true, "robot.swing_clearance"}},
    {Family::kOther, {"plugin rows", 1.0, false, ""}},
}};

// The blocks by name (core/blocks, core/problem/problem_builder.cpp).
constexpr std::array<std::pair<const char*, Family>, 15> kBlocks{{
    {"dynamics", Family::kHard},
    {"orientation dynamics", Family::kHard},
    {"initial state", Family::kHard},
    {"stance feet", Family::kHard},
    {"friction", Family::kFriction},
    {kForceLimitBlock, Family::kForceLimit},
    {"reachability", Family::kReach},
    {"swing reachability", Family::kReach},
    {"terrain contact", Family::kTerrainContact},
    {"final state", Family::kFinalState},
    {"com corridor", Family::kCorridor},
    {"foothold regions", Family::kFootholdRegion},
    {"stone regions", Family::kFootholdRegion},
    {"horizon", Family::kDurations},
    {"swing clearance", Family::kSwingClearance},
}};

}  // namespace

Family familyOf(const std::string& block, const std::string& what) {
  for (const auto& [name, family] : kBlocks) {
    if (block != name) continue;
    if (family == Family::kFriction && what.find("f_max") != std::string::npos) return Family::kForceLimit;
    return family;
  }
  return Family::kOther;
}

const FamilyTraits& traitsOf(Family family) {
  for (const auto& [f, traits] : kTraits)
    if (f == family) return traits;
  return kTraits.back().second;
}

}  // namespace kleg
