/// `kleg list`: what this build knows by name.
#include <cstdio>

#include "command_options.h"
#include "commands.h"
#include "kleg/core/terrain_pass/planner_catalogue.h"
#include "kleg/core/terrain/terrain_registry.h"
#include "kleg/phases/gait_builder.h"
#include "kleg/phases/gait_pattern.h"
#include "kleg/phases/phase_registry.h"
#include "kleg/solvers/solver_registry.h"

namespace kleg::cli {

int runList(const std::vector<std::string>& plugins) {
  for (const std::string& plugin : plugins) loadPhasePlugin(plugin, SourceLocation{"--plugin", 0});
  std::printf("phase types:\n");
  for (const auto& entry : PhaseRegistry::instance().entries())
    std::printf("  %-12s %s\n", entry.type.c_str(), entry.summary.c_str());
  std::printf("gait patterns:\n");
  for (const auto& pattern : gaitPatterns())
    std::printf("  %-12s K %-5s %s\n", pattern.name.c_str(), pattern.legs.c_str(), pattern.summary.c_str());
  std::printf("terrains:\n");
  for (const auto& type : terrainTypes()) std::printf("  %s\n", type.c_str());
  std::printf("terrain-pass planners (OMPL):\n ");
  for (const auto& name : terrainPassPlanners()) std::printf(" %s", name.c_str());
  std::printf("\n");
  std::printf("solvers:\n");
  for (const auto& name : solverNames()) std::printf("  %s\n", name.c_str());
  return kConverged;
}

Command addListCommand(CLI::App& kleg) {
  auto plugins = std::make_shared<std::vector<std::string>>();
  CLI::App* command = kleg.add_subcommand("list", "registered phase types, gait patterns, terrains, solvers");
  command->add_option("--plugin", *plugins, "load a phase-type plugin library")->type_name("PATH");
  return {command, [plugins] { return runList(*plugins); }};
}

}  // namespace kleg::cli
