#pragma once
/// A simulation of a plan (the folder `kleg simulate` writes: simulate.csv
/// and simulate.json) as the viewer page overlays it on the plan: the
/// simulated robot's base pose, joint angles, CoM and measured contact
/// forces at the plan's knots.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace kleg::cli {

/// At most this many of a simulation's rows reach the page: a longer one is
/// thinned evenly, its last row kept, so that the page loads fast.
constexpr std::size_t kMostViewedSimulationRows = 2000;

/// The simulation `kleg simulate` writes by default for `solution`: the
/// folder `simulate` beside it, when it holds simulate.csv.
std::optional<std::string> simulationBeside(const std::string& solution);

/// Reads the simulation in `folder` of the plan `solution` (read from
/// `solution_path`) and returns what the page draws of it. Throws InputError
/// naming the file, the line and the key when a file is missing or
/// malformed, when the plan has no joints to pose, or when the simulation is
/// of another plan (its columns are not the plan's joints and legs, a row's
/// time is not a knot, or its planned CoM is not the plan's).
nlohmann::json readViewedSimulation(const std::string& folder, const std::string& solution_path,
                                    const nlohmann::json& solution);

}  // namespace kleg::cli
