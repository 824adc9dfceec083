/// `kleg check --derivatives`: the blocks of the default example agree with
/// their central differences; a plugin block with a wrong Jacobian entry is
/// named, with its row and variable, and the check exits 1.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/plugin_path.h"
#include "support/run_kleg.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

TEST(CheckDerivatives, TheDefaultExamplesBlocksAgreeWithTheirDifferences) {
  const RunResult run =
      launchKleg({"check", "--derivatives", "--points", "1", std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  for (const char* block : {"dynamics", "friction", "reachability", "terrain contact", "objective"})
    EXPECT_NE(run.out.find("\n  " + std::string(block) + " "), std::string::npos) << block << "\n" << run.out;
  EXPECT_NE(run.out.find("derivatives: every block within 1e-06"), std::string::npos) << run.out;
}

TEST(CheckDerivatives, NamesAPluginBlockWhoseJacobianIsWrong) {
  const auto folder = freshFolder("kleg_check_derivatives");
  const std::string scenario = (folder / "miswritten.yaml").string();
  std::ofstream(scenario) << quadrupedScenario("  dt: 0.05\n  phases:\n    - {type: miswritten, duration: 0.2}\n",
                                               "[0.0, 0.0]");
  const RunResult run = launchKleg(
      {"check", "--derivatives", scenario, "--plugin", pluginPath("kleg_test_miswritten_derivative_plugin")});
  EXPECT_EQ(run.exit_status, 1) << run.output();
  // g = c_z² at knot 0, written as c_z: half the differences at com[2].
  EXPECT_NE(run.out.find("miswritten height Jacobian at row 0 miswritten height"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("com[2]: analytic"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("derivatives: miswritten height disagrees with its central differences"), std::string::npos)
      << run.out;
}

TEST(CheckDerivatives, RefusesANegativeCountOfPoints) {
  const RunResult run =
      launchKleg({"check", "--derivatives", "--points", "-1", std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml"});
  EXPECT_EQ(run.exit_status, 2) << run.output();
  EXPECT_NE(run.err.find("--points"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace kleg::test
