/// The plausible mistakes a new user makes with the default trot, each run
/// through `kleg plan` as the user would: none plans silently. Each is
/// refused before the solve (exit 2, one line naming the key and what would
/// do), or the solve ends infeasible (exit 1) and the diagnosis names the
/// family of constraints the mistake breaks, with the parameter to change.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "support/run_kleg.h"

namespace kleg::test {
namespace {

const std::string kTrot = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";

struct Mistake {
  const char* name;
  std::string scenario;
  std::vector<std::string> sets;
  int exit_status;             ///< 2: refused before the solve; 1: diagnosed
  std::vector<std::string> says;  ///< what its output must contain
};

RunResult plan(const Mistake& m) {
  std::vector<std::string> arguments{"plan", m.scenario, "--no-plots", "--quiet", "--out",
                                     (freshFolder("kleg_mistake") / "out").string()};
  for (const std::string& set : m.sets) arguments.insert(arguments.end(), {"--set", set});
  return launchKleg(arguments);
}

class CommonMistake : public testing::TestWithParam<Mistake> {};

TEST_P(CommonMistake, IsRefusedOrDiagnosedNamingWhatItBreaks) {
  const Mistake& m = GetParam();
  const RunResult run = plan(m);
  ASSERT_TRUE(run.exited) << run.how();
  EXPECT_EQ(run.exit_status, m.exit_status) << run.output();
  if (m.exit_status == 2) {
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
  }
  for (const std::string& words : m.says) EXPECT_NE(run.output().find(words), std::string::npos) << words << "\n" << run.output();
  // What it says of the mistake reads without e-notation: the refusal, or
  // the diagnosis's findings (the solver's own lines keep theirs).
  std::string said = m.exit_status == 2 ? run.err : "";
  std::istringstream lines(run.out);
  for (std::string line; m.exit_status == 1 && std::getline(lines, line);)
    if (line.rfind("  the ", 0) == 0) said += line + "\n";
  if (m.exit_status == 1) {
    EXPECT_FALSE(said.empty()) << "no finding: " << run.out;
  }
  EXPECT_EQ(said.find("e+0"), std::string::npos) << "a number in e-notation: " << said;
}

INSTANTIATE_TEST_SUITE_P(
    Trot, CommonMistake,
    testing::Values(
        Mistake{"mass_30000_kg", kTrot, {"robot.mass=30000"}, 2,
                {"robot.max_normal_force: 800 N per foot", "holding up 30000 kg", "raise it to at least"}},
        Mistake{"max_normal_force_50", kTrot, {"robot.max_normal_force=50"}, 2,
                {"--set robot.max_normal_force", "50 N per foot", "raise it to at least 126.1 N"}},
        Mistake{"heavy_robot", kTrot, {"robot.mass=175"}, 1,
                {"diagnosis", "the normal force", "raise robot.max_normal_force to at least"}},
        Mistake{"friction_0_05", kTrot, {"environment.friction=0.05"}, 1,
                {"diagnosis", "the friction pyramid", "raise environment.friction to at least"}},
        Mistake{"goal_5_m_away", kTrot, {"task.goal=[5.0,0.0]"}, 1,
                {"diagnosis", "the reach box", "more in x", "of robot.legs to at least"}},
        Mistake{"legs_cannot_reach_the_ground", kTrot, {"robot.nominal_height=0.7"}, 2,
                {"robot.nominal_height", "cannot touch the ground"}},
        Mistake{"yaw_in_degrees", kTrot, {"task.yaw=90"}, 2, {"task.yaw", "did you mean 1.571 (90°)?"}},
        Mistake{"legs_listed_right_first", kTrot,
                {"robot.legs[0].name=RF", "robot.legs[0].nominal=[0.35,-0.2,-0.45]", "robot.legs[1].name=LF",
                 "robot.legs[1].nominal=[0.35,0.2,-0.45]"},
                2, {"trot"}},
        Mistake{"stairs_without_the_terrain_pass", std::string(KLEG_EXAMPLES_DIR) + "/stairs.yaml",
                {"planner.enabled=false"}, 2, {"environment.terrain", "set planner.enabled: true"}}),
    [](const testing::TestParamInfo<Mistake>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace kleg::test
