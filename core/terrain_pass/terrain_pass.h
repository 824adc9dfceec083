#pragma once
/// The terrain pass: an OMPL planner finds a body path from
/// start to goal over ground the body may cross (traversability.h), the path
/// is simplified, smoothed and timed over the horizon (body_path_planner.h),
/// and each contact run gets a foothold near its nominal place along that
/// path, moved to the nearest cell a foot may stand on (foothold_snapping.h).
/// Where the ground has cells a foot must avoid, the seed also gives every
/// foothold a box of good cells and, with no-go regions, every knot a disc
/// around the path for the CoM; the assembler makes the blocks.

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/model/seed.h"

namespace kleg {

struct Scenario;

/// The seed of the terrain pass, with one foothold per run of `schedule`
/// (the scenario's). InputError when planner.planner is unknown, when the
/// start or goal pose is not traversable, when the planner finds no path
/// ("no path from start to goal: …") or a contact run has no foothold within
/// the leg's reach.
Seed terrainPassSeed(const Scenario& scenario, const ContactSchedule& schedule);

}  // namespace kleg
