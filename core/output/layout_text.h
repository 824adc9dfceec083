#pragma once
/// The phases and contact runs of a problem in words, with the robot's leg
/// names and times in seconds: what summary.txt and `kleg inspect` show.

#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"

namespace kleg {

/// The phase holding interval i (its index in the gait), −1 when none does.
int phaseAt(const Layout& layout, int interval);

/// The legs by name, "LF RF"; "none" for no leg.
std::string legNames(const Scenario& scenario, const std::vector<int>& legs);

/// Intervals [first, end) as the time they cover: "0.400–0.800 s".
std::string timeSpan(const Layout& layout, int first, int end);

/// Phases [first, last] as "phase 2" or "phases 2–4".
std::string phaseSpan(int first, int last);

/// What the terrain pass did, in one line: "terrain pass: RRTConnect found a
/// body path of 2.41 m in 0.052 s; snapping moved 3 of 24 footholds, at
/// most 0.062 m".
std::string terrainPassLine(const TerrainPassSummary& pass);

/// One line per phase, each starting with `indent`:
/// "0  stance    0.000–0.400 s  intervals [0, 8)  legs LF RF LH RH".
std::string phaseLines(const PlanningProblem& problem, const std::string& indent);

}  // namespace kleg
