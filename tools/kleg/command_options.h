#pragma once
/// What the subcommands' option declarations share (docs/cli.md): the
/// options of every scenario command, the solver names, comma lists.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "commands.h"

namespace kleg::cli {

/// SCENARIO, --set KEY=VALUE …, --plugin PATH ….
void addScenarioOptions(CLI::App* command, ScenarioArguments& arguments);

/// "ceres, ipopt or nlopt-slsqp": the solvers this build registered.
std::string solverChoice(const char* last_separator);

/// A number within [low, high], else "must lie in [low, high], not VALUE";
/// unlike CLI::Range, it adds nothing to the help text.
CLI::Validator numberWithin(double low, double high);

/// "a,b,c" → {a, b, c}.
std::vector<std::string> splitList(const std::string& list);

}  // namespace kleg::cli
