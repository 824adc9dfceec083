/// The plan in joint space as written: solution.json's `joints` against the
/// schema, joints.csv's rows and columns, summary.txt's lines.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "kleg/core/output/solution_writer.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/tools/schema/schema_check.h"
#include "test_joint_space_fixtures.h"

namespace kleg {
namespace {

constexpr double kG0 = 9.81;

/// The trot example assembled, its initial guess as the plan, and Go2
/// standing through as many knots as the joint-space plan.
class JointSpaceOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    auto scenario = std::make_shared<Scenario>(loadScenarioFile(std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml", {}));
    pp_ = std::make_unique<PlanningProblem>(assemble(scenario));
    result_.solver = "kleg-ipm";
    result_.status = SolverStatus::kConverged;
    result_.x = pp_->problem.initialGuess();
    result_.objective = 0.0;
    result_.max_violation = 0.0;
    plan_ = extractPlan(*pp_, result_.x);
    const PinocchioRobot robot = test::go2();
    const Plan standing = test::standingPlan(robot, pp_->layout.interval_count, pp_->layout.dt, kG0);
    joints_ = planInJointSpace(robot, standing, test::levelOptions(standing, kG0));
  }

  std::unique_ptr<PlanningProblem> pp_;
  SolverResult result_;
  Plan plan_;
  JointSpacePlan joints_;
};

TEST_F(JointSpaceOutputs, SolutionJsonJointsMatchTheSchema) {
  const std::string text = solutionJson(*pp_, plan_, result_, 0.0, nullptr, &joints_);
  const auto fault = schema::checkAgainstSchema("solution", text);
  EXPECT_FALSE(fault) << fault->key << ": " << fault->message;
  const nlohmann::json j = nlohmann::json::parse(text)["joints"];
  const std::size_t N = static_cast<std::size_t>(pp_->layout.interval_count);
  EXPECT_EQ(j["names"].size(), 12u);
  EXPECT_EQ(j["q"].size(), N + 1);
  EXPECT_EQ(j["q"][0].size(), 12u);
  EXPECT_EQ(j["tau"].size(), N);
  EXPECT_EQ(j["base"][0].size(), 7u);
  EXPECT_EQ(j["base_wrench_residual"].size(), N);
  EXPECT_EQ(j["leg"][3], "FR");  // FL_hip, FL_thigh, FL_calf, then FR's
  EXPECT_EQ(j["checks"]["torque"]["exceeded"], false);
  EXPECT_TRUE(j["checks"]["warnings"].empty());
  // Go2's knees: 45.43 N m, as its URDF says.
  EXPECT_DOUBLE_EQ(j["effort"][2].get<double>(), 45.43);

  // Without a URDF robot there is no `joints`; a `joints` missing a key is refused.
  EXPECT_FALSE(nlohmann::json::parse(solutionJson(*pp_, plan_, result_, 0.0)).contains("joints"));
  nlohmann::json broken = nlohmann::json::parse(text);
  broken["joints"].erase("tau");
  const auto missing = schema::checkAgainstSchema("solution", broken.dump());
  ASSERT_TRUE(missing);
  EXPECT_NE(missing->key.find("joints"), std::string::npos) << missing->key;
}

TEST_F(JointSpaceOutputs, JointsCsvHasOneRowPerKnotAndNanTorquesAtTheLast) {
  std::istringstream csv(jointsCsv(joints_));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(csv, line);) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  const std::size_t N = static_cast<std::size_t>(pp_->layout.interval_count);
  ASSERT_EQ(rows.size(), N + 2);  // the header, then the knots
  const std::size_t columns = 1 + 7 + 4 * 12 + 1 + 6 + 1;
  for (const auto& row : rows) ASSERT_EQ(row.size(), columns);
  EXPECT_EQ(rows[0][8], "FL_hip_joint_q [rad]");
  EXPECT_EQ(rows[0][11], "FL_hip_joint_tau [N m]");
  EXPECT_EQ(rows[0][columns - 1], "momentum_mismatch");
  EXPECT_NE(rows[1][11], "nan");
  EXPECT_EQ(rows[N + 1][11], "nan");
  EXPECT_EQ(rows[N + 1][columns - 2], "nan");  // base wrench: per interval
}

TEST_F(JointSpaceOutputs, SummaryNamesTheChecksAndAnExceededLimit) {
  const std::string plain = summaryText(*pp_, plan_, result_, 0.0, 0.0);
  EXPECT_EQ(plain.find("joint space"), std::string::npos);
  const std::string text = summaryText(*pp_, plan_, result_, 0.0, 0.0, nullptr, &joints_);
  EXPECT_NE(text.find("joint space: 12 joints"), std::string::npos) << text;
  EXPECT_NE(text.find("base wrench residual"), std::string::npos);
  EXPECT_EQ(text.find("exceeded:"), std::string::npos);
  JointSpacePlan tampered = joints_;
  tampered.effort[5] = 0.1;  // FR_calf_joint
  const std::string warned = summaryText(*pp_, plan_, result_, 0.0, 0.0, nullptr, &tampered);
  EXPECT_NE(warned.find("exceeded: FR_calf_joint (leg FR) torque "), std::string::npos) << warned;
  // Positions and velocities past their limits, named with the bound.
  tampered = joints_;
  tampered.upper[0] = joints_.q[0][0] - 0.01;  // FL_hip_joint
  tampered.velocity[4] = 1e-3;                  // FR_thigh_joint, standing still but for
  tampered.dq[3][4] = -0.5;                     // this
  const JointSpaceChecks checks = checkJointSpace(tampered);
  EXPECT_TRUE(checks.position.exceeded);
  EXPECT_TRUE(checks.velocity.exceeded);
  const std::vector<std::string> warnings = jointSpaceWarnings(tampered, checks);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("FL_hip_joint (leg FL) position "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find(" rad > upper bound "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("FR_thigh_joint (leg FR) velocity "), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[1].find(" rad/s > limit 0.001 rad/s at t = 0.060 s"), std::string::npos) << warnings[1];
}

}  // namespace
}  // namespace kleg
