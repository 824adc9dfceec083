/// Phase types loaded as plugins: the example `jump` plugin built in the tree
/// (phases/plugins) registers through the loader, shows in `kleg list`, plans
/// from a scenario's `plugins:` list and reaches its apex; a missing file, a
/// library without the entry point or one that faults in it is bad input
/// naming the file.

#include <gtest/gtest.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "kleg/phases/gait_builder.h"
#include "kleg/phases/phase_registry.h"
#include "kleg/solvers/solver_registry.h"
#include "support/derivative_check.h"
#include "support/plugin_path.h"
#include "support/run_kleg.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

constexpr double kApex = 0.15;        ///< [m] more than the 0.32 s flight rises on its own
constexpr double kTolerance = 1e-6;   ///< solver tolerance and violation bound
constexpr int kBadInputStatus = 2;

std::string jumpPlugin() { return pluginPath("kleg_jump_phase"); }
std::string notAPlugin() { return pluginPath("kleg_not_a_plugin"); }
std::string missingPlugin() { return pluginPath("kleg_no_such_plugin"); }


int lineCount(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines + (!text.empty() && text.back() != '\n');
}

/// A quadruped standing, jumping forward 0.2 m, landing.
std::string jumpScenario(const std::string& plugins_line) {
  return plugins_line + quadrupedRobot(30.0, "  max_normal_force: 1200\n") +
         "task: {start: [0.0, 0.0], goal: [0.2, 0.0]}\n"
         "gait:\n"
         "  dt: 0.02\n"
         "  phases:\n"
         "    - {type: stance, duration: 0.3}\n"
         "    - {type: jump, duration: 0.32, apex: " + std::to_string(kApex) + "}\n"
         "    - {type: stance, duration: 0.3}\n";
}

std::string pluginsLine() { return "plugins: ['" + jumpPlugin() + "']\n"; }

const ConstraintBlock* findBlock(const Problem& problem, const std::string& name) {
  for (const auto& block : problem.constraintBlocks())
    if (block->name() == name) return block.get();
  return nullptr;
}

std::string loadError(const std::string& path) {
  try {
    loadPhasePlugin(path, SourceLocation{"--plugin", 0});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PhasePlugin, TheLoaderRegistersTheJumpType) {
  ASSERT_TRUE(std::filesystem::exists(jumpPlugin())) << jumpPlugin() << " is not built";
  loadPhasePlugin(jumpPlugin(), SourceLocation{"--plugin", 0});
  EXPECT_TRUE(PhaseRegistry::instance().has("jump"));
}

TEST(PhasePlugin, AMissingFileOrALibraryWithoutTheEntryPointIsBadInputNamingTheFile) {
  const std::string missing = loadError(missingPlugin());
  EXPECT_NE(missing.find(missingPlugin()), std::string::npos) << missing;
  ASSERT_TRUE(std::filesystem::exists(notAPlugin())) << notAPlugin() << " is not built";
  const std::string not_a_plugin = loadError(notAPlugin());
  EXPECT_NE(not_a_plugin.find(notAPlugin()), std::string::npos) << not_a_plugin;
  EXPECT_NE(not_a_plugin.find("kleg_register_phases"), std::string::npos) << not_a_plugin;
}

TEST(PhasePlugin, KlegListShowsThePluginsPhaseType) {
  const RunResult with = launchKleg({"list", "--plugin", jumpPlugin()});
  EXPECT_EQ(with.exit_status, 0) << with.output();
  EXPECT_NE(with.output().find("\n  jump "), std::string::npos) << with.output();
  const RunResult without = launchKleg({"list"});
  EXPECT_EQ(without.exit_status, 0) << without.output();
  EXPECT_EQ(without.output().find("\n  jump "), std::string::npos) << without.output();
}

TEST(PhasePlugin, ABadPluginOnTheCommandLineExitsTwoWithOneLineNamingTheFile) {
  const std::string scenario = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  for (const std::string& path : {missingPlugin(), notAPlugin()}) {
    const std::vector<std::vector<std::string>> commands = {
        {"list"}, {"check", scenario}, {"plan", scenario, "--quiet", "--no-plots"}};
    for (std::vector<std::string> command : commands) {
      SCOPED_TRACE(command[0] + " --plugin " + path);
      command.insert(command.end(), {"--plugin", path});
      const RunResult run = launchKleg(command);
      EXPECT_EQ(run.exit_status, kBadInputStatus) << run.output();
      EXPECT_EQ(lineCount(run.output()), 1) << run.output();
      EXPECT_NE(run.output().find(path), std::string::npos) << run.output();
    }
  }
}

TEST(PhasePlugin, ARelativePluginsEntryIsResolvedAgainstTheScenarioFile) {
  std::string message;
  try {
    scenarioFrom("plugins: [plugins/missing.so]\n" + smallTrot(), "/scenarios/jumps/here.yaml");
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("/scenarios/jumps/here.yaml:1"), std::string::npos) << message;
  EXPECT_NE(message.find("/scenarios/jumps/plugins/missing.so"), std::string::npos) << message;
}

TEST(PhasePlugin, AScenarioWithThePluginPlansAJumpThatReachesItsApex) {
  const auto scenario = scenarioFrom(jumpScenario(pluginsLine()), "jump.yaml");
  ASSERT_EQ(scenario->plugins.size(), 1u);
  ASSERT_EQ(scenario->gait.phases.size(), 3u);
  EXPECT_EQ(scenario->gait.phases[1]->type(), "jump");
  const PlanningProblem pp = assemble(scenario);
  const PhaseSpan& jump = pp.layout.spans[1];
  for (int i = jump.first_interval; i < jump.end_interval; ++i)
    EXPECT_TRUE(pp.layout.schedule->legsInContact(i).empty()) << "interval " << i;
  const ConstraintBlock* apex = findBlock(pp.problem, "jump apex phase 1");
  ASSERT_NE(apex, nullptr);

  SolverOptions options = scenario->solver;
  options.verbose = false;
  const SolverResult result = makeSolver("ipopt")->solve(pp.problem, options);
  ASSERT_TRUE(result.converged()) << result.brief();
  EXPECT_LE(result.max_violation, kTolerance);

  const int takeoff = jump.first_interval;
  const int middle = takeoff + jump.intervalCount() / 2;
  const double rise = result.x[pp.layout.comIndex(middle) + 2] - result.x[pp.layout.comIndex(takeoff) + 2];
  EXPECT_GE(rise, kApex - kTolerance);
  EXPECT_LT(rise, kApex + 1e-4) << "the apex row binds: a free flight would rise less";
  double g = 0.0;
  apex->values(result.x.data(), &g);
  EXPECT_DOUBLE_EQ(g, rise);
}

TEST(PhasePlugin, TheJumpPhaseAddsOneApexRowOnTheHeightsOfItsTakeoffAndMiddleKnots) {
  const PlanningProblem pp = problemFrom(jumpScenario(pluginsLine()));
  const ConstraintBlock* apex = findBlock(pp.problem, "jump apex phase 1");
  ASSERT_NE(apex, nullptr);
  EXPECT_EQ(apex->rows(), 1);
  EXPECT_DOUBLE_EQ(apex->lower()[0], kApex);
  // Its derivatives against differences: test_blocks.cpp (plugin_apex_height).
  const PhaseSpan& jump = pp.layout.spans[1];
  const int takeoff = jump.first_interval;
  const int middle = takeoff + jump.intervalCount() / 2;
  const Eigen::MatrixXd J = blockJacobian(*apex, pp.problem.initialGuess());
  EXPECT_EQ(J(0, pp.layout.comIndex(middle) + 2), 1.0);
  EXPECT_EQ(J(0, pp.layout.comIndex(takeoff) + 2), -1.0);
  EXPECT_EQ(J.cwiseAbs().sum(), 2.0);
}

TEST(PhasePlugin, TheJumpPhaseChecksItsKeys) {
  loadPhasePlugin(jumpPlugin(), SourceLocation{"--plugin", 0});
  for (const char* entry : {"{type: jump, duration: 0.3}", "{type: jump, duration: 0.3, apex: -0.1}",
                            "{type: jump, duration: 0.3, apex: 0.1, height: 1}"}) {
    SCOPED_TRACE(entry);
    EXPECT_THROW(scenarioFrom(quadrupedScenario(std::string("  dt: 0.02\n  phases:\n    - ") + entry + "\n")),
                 InputError);
  }
}

TEST(PhasePlugin, TheJumpExamplePlansWithThePluginAndNeedsIt) {
  const std::string example = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_jump.yaml";
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "kleg_test_quadruped_jump";
  std::filesystem::remove_all(out);
  const RunResult planned = launchKleg({"plan", example, "--plugin", jumpPlugin(), "--quiet", "--no-plots", "--out", out.string()});
  EXPECT_EQ(planned.exit_status, 0) << planned.output();
  EXPECT_TRUE(std::filesystem::exists(out / "solution.json"));
  std::filesystem::remove_all(out);

  const RunResult unknown = launchKleg({"check", example});
  EXPECT_EQ(unknown.exit_status, kBadInputStatus) << unknown.output();
  EXPECT_NE(unknown.output().find("unknown phase type 'jump'"), std::string::npos) << unknown.output();
}

/// A scenario file in a fresh folder whose gait has one phase `entry`.
std::string scenarioWithPhase(const std::string& entry) {
  const std::filesystem::path folder = freshFolder("kleg_plugin_scenario");
  const std::string path = (folder / "scenario.yaml").string();
  std::ofstream(path) << quadrupedScenario(
      "  dt: 0.05\n  phases:\n    - {type: stance, duration: 0.1}\n    - " + entry + "\n", "[0.0, 0.0]");
  return path;
}

/// Exit 2 with one line that names every one of `parts`.
void expectOneLineNaming(const RunResult& run, const std::vector<std::string>& parts) {
  EXPECT_EQ(run.exit_status, kBadInputStatus) << run.output();
  EXPECT_EQ(lineCount(run.output()), 1) << run.output();
  for (const std::string& part : parts)
    EXPECT_NE(run.output().find(part), std::string::npos) << part << " in " << run.output();
}

TEST(PhasePlugin, APluginCannotReplaceABuiltInType) {
  const std::string plugin = pluginPath("kleg_test_replacing_plugin");
  ASSERT_TRUE(std::filesystem::exists(plugin)) << plugin << " is not built";
  expectOneLineNaming(launchKleg({"list", "--plugin", plugin}), {plugin, "'stance'"});
  const std::string trot = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  expectOneLineNaming(launchKleg({"check", trot, "--plugin", plugin}), {plugin, "'stance'"});
}

TEST(PhasePlugin, ThePluginLoadedTwiceUnderAnotherNameRegistersOnce) {
  const std::filesystem::path folder = freshFolder("kleg_plugin_link");
  const std::filesystem::path link = folder / "libjump_again.so";
  std::filesystem::create_symlink(jumpPlugin(), link);
  const RunResult run = launchKleg({"list", "--plugin", jumpPlugin(), "--plugin", link.string()});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  std::filesystem::remove_all(folder);
}

TEST(PhasePlugin, AnExceptionInAPluginNamesThePlugin) {
  const std::string failing = pluginPath("kleg_test_failing_registration_plugin");
  const std::string throwing = pluginPath("kleg_test_throwing_plugin");
  ASSERT_TRUE(std::filesystem::exists(failing)) << failing << " is not built";
  ASSERT_TRUE(std::filesystem::exists(throwing)) << throwing << " is not built";
  expectOneLineNaming(launchKleg({"list", "--plugin", failing}), {failing, "this plugin cannot register"});

  const std::string bad_factory = scenarioWithPhase("{type: bad_factory, duration: 0.1}");
  expectOneLineNaming(launchKleg({"check", bad_factory, "--plugin", throwing}),
                      {bad_factory + ":14:", "gait.phases[1].type", throwing, "bad_factory fails to read its entry"});
  const std::string bad_blocks = scenarioWithPhase("{type: bad_blocks, duration: 0.1}");
  expectOneLineNaming(launchKleg({"check", bad_blocks, "--plugin", throwing}),
                      {throwing, "'bad_blocks'", "bad_blocks fails to add its blocks"});
  for (const std::string& path : {bad_factory, bad_blocks})
    std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

/// The fault kills a trial child, not kleg. How the child ends depends on the
/// build: SIGSEGV, or under AddressSanitizer its report and an abort or exit,
/// so the line is checked up to the parenthesis that names it.
TEST(PhasePlugin, APluginThatFaultsWhileRegisteringIsNamedAndKlegExitsTwo) {
  const std::string faulting = pluginPath("kleg_test_faulting_plugin");
  ASSERT_TRUE(std::filesystem::exists(faulting)) << faulting << " is not built";
  const std::string fault = "phase plugin '" + faulting + "' faulted while registering its phase types (";
  const std::string trot = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  const std::filesystem::path scratch = freshFolder("kleg_faulting_plugin");
  const std::filesystem::path out = scratch / "out";
  const RunResult plan =
      launchKleg({"plan", trot, "--plugin", faulting, "--quiet", "--no-plots", "--out", out.string()});
  EXPECT_TRUE(plan.exited) << plan.how();
  expectOneLineNaming(plan, {"kleg: --plugin: plugins: " + fault});
  EXPECT_FALSE(std::filesystem::exists(out)) << "plan wrote " << out;
  expectOneLineNaming(launchKleg({"list", "--plugin", faulting}), {fault});
  std::filesystem::remove_all(scratch);

  // Listed in a scenario, it is blamed on the scenario's line.
  const std::filesystem::path listed = freshFolder("kleg_faulting_plugin_listed");
  const std::string scenario = (listed / "scenario.yaml").string();
  std::ofstream(scenario) << "plugins: ['" + faulting + "']\n" + smallTrot();
  expectOneLineNaming(launchKleg({"check", scenario}), {"kleg: " + scenario + ":1: plugins: " + fault});
  std::filesystem::remove_all(listed);

  // In this process too (the tests' own, as a program using kleg would).
  const std::string error = loadError(faulting);
  EXPECT_EQ(error.rfind("--plugin: plugins: " + fault, 0), 0u) << error;
}

}  // namespace
}  // namespace kleg::test
