/// kleg-ipm's options through the real binary: `--set solver.ipm.<key>`
/// changes the solve (a larger μ₀ takes the trot more iterations, its
/// default the same as none), and a bad value, an unknown key or an `ipm`
/// setting for another solver is refused before anything is written, with
/// one line naming the option.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "kleg/solvers/solver_registry.h"
#include "support/json_file.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

const fs::path kTrot = fs::path(KLEG_SOURCE_DIR) / "examples" / "quadruped_trot.yaml";

/// The iterations of a converged plan of the trot with `settings` (--set each).
int trotIterations(const std::vector<std::string>& settings) {
  const fs::path out = freshFolder("kleg_ipm_options");
  std::vector<std::string> arguments{"plan", kTrot.string(), "--out", (out / "plan").string(), "--no-plots",
                                     "--quiet"};
  for (const std::string& setting : settings) arguments.insert(arguments.end(), {"--set", setting});
  const RunResult run = launchKleg(arguments);
  EXPECT_TRUE(run.exited) << run.how();
  EXPECT_EQ(run.exit_status, 0) << run.out << run.err;
  const fs::path solution = out / "plan" / "solution.json";
  if (!fs::exists(solution)) {
    ADD_FAILURE() << "no solution.json: " << run.err;
    return -1;
  }
  const nlohmann::json json = readJson(solution);
  EXPECT_EQ(json.at("solver").get<std::string>(), "kleg-ipm");
  EXPECT_EQ(json.at("status").get<std::string>(), "converged");
  fs::remove_all(out);
  return json.at("iterations").get<int>();
}

TEST(IpmOptionsCli, ASettingChangesTheSolveAndTheDefaultsChangeNothing) {
  const int plain = trotIterations({});
  EXPECT_EQ(trotIterations({"solver.ipm.mu_init=0.01", "solver.ipm.max_soc=4"}), plain)
      << "the defaults, written out, solve as none";
  const int larger_barrier = trotIterations({"solver.ipm.mu_init=1"});
  EXPECT_GT(larger_barrier, plain) << "μ₀ = 1 starts farther from the solution than μ₀ = 0.01";
}

/// A plan refused with one line starting with `prefix`, and nothing written.
void expectRefused(const std::vector<std::string>& settings, const std::string& prefix) {
  const fs::path out = freshFolder("kleg_ipm_refused");
  std::vector<std::string> arguments{"plan", kTrot.string(), "--out", (out / "plan").string(), "--no-plots"};
  for (const std::string& setting : settings) arguments.insert(arguments.end(), {"--set", setting});
  const RunResult run = launchKleg(arguments);
  EXPECT_TRUE(run.exited) << run.how();
  EXPECT_EQ(run.exit_status, 2) << run.out << run.err;
  const std::vector<std::string> err = lines(run.err);
  ASSERT_EQ(err.size(), 1u) << run.err;
  EXPECT_EQ(err[0].rfind(prefix, 0), 0u) << err[0] << "\n  expected to start with " << prefix;
  EXPECT_EQ(run.out, "") << "a refused plan printed progress";
  EXPECT_TRUE(fs::is_empty(out)) << "a refused plan wrote into " << out;
  fs::remove_all(out);
}

TEST(IpmOptionsCli, BadSettingsOnTheCommandLineAreRefusedBeforeAnythingRuns) {
  expectRefused({"solver.ipm.tau_min=1"}, "kleg: --set solver.ipm.tau_min: solver.ipm.tau_min: must be in (0, 1)");
  expectRefused({"solver.ipm.max_soc=1.5"}, "kleg: --set solver.ipm.max_soc: solver.ipm.max_soc: must be an integer");
  expectRefused({"solver.ipm.max_soc=-1"},
                "kleg: --set solver.ipm.max_soc: solver.ipm.max_soc: must be an integer of at least 0");
  expectRefused({"solver.ipm.tau_mni=0.9"},
                "kleg: --set solver.ipm.tau_mni: solver.ipm.tau_mni: unknown key (did you mean tau_min?)");
  expectRefused({"solver.ipm.mu_init=fast"}, "kleg: --set solver.ipm.mu_init: solver.ipm.mu_init: ");
  expectRefused({"solver.ipm.min_hessian_perturbation=1"},
                "kleg: --set solver.ipm.min_hessian_perturbation: solver.ipm.min_hessian_perturbation: must be at "
                "most first_hessian_perturbation");
  for (const std::string& other : solverNames()) {
    if (other == "kleg-ipm") continue;
    expectRefused({"solver.name=" + other, "solver.ipm.max_soc=2"},
                  "kleg: --set solver.ipm.max_soc: solver.ipm.max_soc: the solver is " + other +
                      ", which reads no solver.ipm settings");
  }
}

}  // namespace
}  // namespace kleg::test
