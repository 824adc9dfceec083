#pragma once
/// The terrain pass (SPEC section 3): an OMPL planner finds a body path from
/// start to goal over ground the body may cross (traversability.h), the path
/// is simplified, smoothed and timed over the horizon (timed_path.h), and each
/// contact run gets a foothold near its nominal place along that path, moved
/// to the nearest cell a foot may stand on (ground_cells.h). Where the ground
/// has cells a foot must avoid, the seed also gives every foothold a box of
/// good cells and, with no-go regions, every knot a disc around the path for
/// the CoM; the assembler makes the blocks. OMPL stays inside the source
/// file.
///
/// Repeatability: OMPL draws every random generator's seed from one
/// process-wide generator. The pass re-seeds it with planner.seed before it
/// builds its planner and simplifier, and runs one pass at a time, so the same
/// scenario and seed give the same path whenever the planner finishes by
/// itself (a non-optimizing planner stops at its first solution; an optimizing
/// one after kOptimizingIterations iterations) before planner.time_limit.
/// Planners whose OMPL specification says multithreaded (PRM, PRMstar) search
/// in two threads and repeat only up to thread timing.

#include <string>
#include <vector>

#include "kleg/core/problem/contact_schedule.h"
#include "kleg/core/problem/seed.h"

namespace kleg {

struct Scenario;

/// Iterations after which an optimizing planner (RRTstar, BITstar, …) stops
/// improving its path, so that its result does not depend on the wall clock.
constexpr unsigned kOptimizingIterations = 1000;

/// The names planner.planner accepts, in the order `kleg list` shows them.
std::vector<std::string> terrainPassPlanners();

/// The seed of the terrain pass, with one foothold per run of `schedule`
/// (the scenario's). InputError when planner.planner is unknown, when the
/// start or goal pose is not traversable, when the planner finds no path
/// ("no path from start to goal: …") or a contact run has no foothold within
/// the leg's reach.
Seed terrainPassSeed(const Scenario& scenario, const ContactSchedule& schedule);

}  // namespace kleg
