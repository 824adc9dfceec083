/// The libraries a kleg process maps: its backends only when it runs them
/// (docs/architecture.md, "Libraries opened when first used"), and none of
/// kleg's own shared libraries unless a module it opens links them. The
/// dynamic loader names every file it maps under LD_DEBUG=files.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

/// The file names (no folder, no version) of the libraries `run` mapped.
std::set<std::string> mappedLibraries(const RunResult& run) {
  std::set<std::string> names;
  static const std::regex file(R"(file=(\S+))");
  for (std::sregex_iterator it(run.err.begin(), run.err.end(), file), end; it != end; ++it) {
    std::string name = fs::path((*it)[1].str()).filename().string();
    name = name.substr(0, name.find(".so"));
    names.insert(name);
  }
  return names;
}

RunResult launchTraced(const std::vector<std::string>& arguments) {
  RunOptions options;
  options.environment = {"LD_DEBUG=files"};
  return launchKleg(arguments, options);
}

/// Each backend's library and kleg's library that carries it.
const std::vector<std::pair<std::string, std::string>> kBackends = {
    {"libipopt", "libkleg_solver_ipopt"},      {"libceres", "libkleg_solver_ceres"},
    {"libnlopt", "libkleg_solver_nlopt_slsqp"}, {"libompl", "libkleg_ompl"},
    {"libpinocchio_default", "libkleg_robot"},  {"libmujoco", "libkleg_simulate"},
};

/// None of kleg's own shared libraries, nor the shared C++ runtime, is among
/// `mapped` where the command line has its layers and the runtime linked in
/// (and opens no module).
void expectOwnLibrariesUnmapped(const std::set<std::string>& mapped, const std::string& command) {
#ifdef KLEG_TEST_LINKED_LAYERS
  for (const std::string& name : mapped) EXPECT_NE(name.rfind("libkleg_", 0), 0u) << command << " mapped " << name;
  EXPECT_EQ(mapped.count("libstdc++"), 0u) << command << " mapped the shared C++ runtime";
#else
  (void)mapped;
  (void)command;
#endif
}

void expectUnmapped(const std::set<std::string>& mapped, const std::set<std::string>& used,
                    const std::string& command) {
  for (const auto& [backend, carrier] : kBackends) {
    if (used.count(backend)) continue;
    EXPECT_EQ(mapped.count(backend), 0u) << command << " mapped " << backend;
    EXPECT_EQ(mapped.count(carrier), 0u) << command << " mapped " << carrier;
  }
}

using Modules = SmallTrotFolder;

TEST_F(Modules, KlegMapsNoBackendItDoesNotRun) {
  const RunResult run = launchTraced({"--version"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const std::set<std::string> mapped = mappedLibraries(run);
  ASSERT_TRUE(mapped.count("libc")) << "LD_DEBUG named no library: " << run.err.substr(0, 400);
  expectUnmapped(mapped, {}, "kleg --version");
  expectOwnLibrariesUnmapped(mapped, "kleg --version");
}

TEST_F(Modules, ACheckMapsNoSolver) {
  // The small trot solves with kleg-ipm, the default, and sets no solver.<section>.<key> to check.
  const RunResult run = launchTraced({"check", scenario_});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const std::set<std::string> mapped = mappedLibraries(run);
  ASSERT_TRUE(mapped.count("libc")) << "LD_DEBUG named no library: " << run.err.substr(0, 400);
  EXPECT_EQ(mapped.count("libkleg_solver_kleg_ipm"), 0u) << "kleg check opened the solver it does not run";
  expectUnmapped(mapped, {}, "kleg check");
  expectOwnLibrariesUnmapped(mapped, "kleg check");
}

TEST_F(Modules, APlanWithKlegIpmMapsNoLibraryOfKlegs) {
  const RunResult run = launchTraced({"plan", scenario_, "--out", (folder_ / "out").string(), "--no-plots"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const std::set<std::string> mapped = mappedLibraries(run);
  ASSERT_TRUE(mapped.count("libc")) << "LD_DEBUG named no library: " << run.err.substr(0, 400);
  expectUnmapped(mapped, {}, "kleg plan");
  expectOwnLibrariesUnmapped(mapped, "kleg plan");
}

TEST_F(Modules, APlanMapsItsSolverAlone) {
  const RunResult run =
      launchTraced({"plan", scenario_, "--solver", "ipopt", "--out", (folder_ / "out").string(), "--no-plots"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const std::set<std::string> mapped = mappedLibraries(run);
  EXPECT_TRUE(mapped.count("libkleg_solver_ipopt"));
  EXPECT_TRUE(mapped.count("libipopt"));
  expectUnmapped(mapped, {"libipopt"}, "kleg plan --solver ipopt");
}

TEST_F(Modules, ATerrainPassThatPlansAPathMapsOmpl) {
  const RunResult run = launchTraced({"plan", std::string(KLEG_EXAMPLES_DIR) + "/gap.yaml", "--out",
                                      (folder_ / "out").string(), "--no-plots"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const std::set<std::string> mapped = mappedLibraries(run);
  EXPECT_TRUE(mapped.count("libkleg_ompl"));
  EXPECT_TRUE(mapped.count("libompl"));
  expectUnmapped(mapped, {"libompl"}, "kleg plan gap.yaml");
}

#ifdef KLEG_TEST_ROBOT_LAYER
TEST_F(Modules, ARobotFromItsUrdfMapsPinocchioAndNotMujoco) {
  const RunResult run = launchTraced({"plan", std::string(KLEG_EXAMPLES_DIR) + "/go2_trot.yaml", "--out",
                                      (folder_ / "out").string(), "--no-plots"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const std::set<std::string> mapped = mappedLibraries(run);
  EXPECT_TRUE(mapped.count("libkleg_robot"));
  EXPECT_TRUE(mapped.count("libpinocchio_default"));
  EXPECT_TRUE(fs::exists(folder_ / "out" / "joints.csv")) << "the joint-space pass did not run";
  expectUnmapped(mapped, {"libpinocchio_default"}, "kleg plan go2_trot.yaml");
}
#endif

}  // namespace
}  // namespace kleg::test
