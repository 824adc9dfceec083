/// `kleg plan` of a Go2 read from its URDF: the plan in joint space follows
/// the solve, into solution.json (robot, joints: matching the schema),
/// joints.csv, summary.txt and the console; a limit exceeded is named there
/// and leaves the exit status alone; the last knot's angles put each foot
/// where solution.json has it at that knot, in the air or on the ground.
#include <gtest/gtest.h>
#include <pinocchio/algorithm/frames.hpp>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "kleg/tools/schema/schema_check.h"
#include "../support/json_file.h"
#include "test_joint_space_fixtures.h"

namespace kleg {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

class Go2Plan : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder of the test's own: ctest runs the tests side by side.
    folder_ = fs::path(::testing::TempDir()) /
              (std::string("kleg_go2_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    // The derivation's cache in the test's own folder.
    setenv("XDG_CACHE_HOME", (folder_ / "cache").c_str(), 1);
  }
  void TearDown() override { fs::remove_all(folder_); }

  /// The Go2 trotting 0.4 m, its URDF `urdf`.
  fs::path scenario(const std::string& name, const std::string& urdf) {
    const std::string robots = std::string(KLEG_ROBOTS_DIR) + "/go2_description";
    std::ostringstream yaml;
    yaml << "name: " << name << "\nrobot:\n  urdf: " << urdf << "\n  stand: {srdf: " << robots
         << "/srdf/go2.srdf, config: standing}\n  legs:\n";
    for (const auto& [leg, foot] : {std::pair{"LF", "FL_foot"}, {"RF", "FR_foot"}, {"LH", "RL_foot"}, {"RH", "RR_foot"}})
      yaml << "    - {name: " << leg << ", frame: " << foot << ", max_normal_force: 300}\n";
    yaml << "environment: {gravity: 9.81, friction: 0.7, terrain: {type: flat}}\n"
            "task: {start: [0.0, 0.0], goal: [0.4, 0.0], final: {com_xy: true, rest: true}}\n"
            "gait:\n  dt: 0.02\n  pattern: {type: trot, cycles: 2, swing: 0.2, stance: 0.0, settle: 0.2}\n"
            "weights: {k: 1.0, F: 1.0e-4, S: 10.0}\n"
            "solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}\n";
    const fs::path path = folder_ / (name + ".yaml");
    std::ofstream(path) << yaml.str();
    return path;
  }

  /// kleg plan's exit status; its standard output and error in `output`.
  int plan(const fs::path& scenario, const fs::path& out, std::string& output) {
    const fs::path log = folder_ / "output.txt";
    const std::string command = std::string(KLEG_BINARY) + " plan " + scenario.string() + " --quiet --no-plots --out " +
                                out.string() + " > " + log.string() + " 2>&1";
    const int status = std::system(command.c_str());
    output = readText(log);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path folder_;
};

TEST_F(Go2Plan, JointsFollowTheSolveIntoEveryFile) {
  const std::string urdf = std::string(KLEG_ROBOTS_DIR) + "/go2_description/urdf/go2.urdf";
  std::string output;
  const fs::path out = folder_ / "out";
  ASSERT_EQ(plan(scenario("go2_trot", urdf), out, output), 0) << output;
  const std::string text = readText(out / "solution.json");
  const auto fault = schema::checkAgainstSchema("solution", text);
  EXPECT_FALSE(fault) << fault->key << ": " << fault->message;
  const nlohmann::json solution = nlohmann::json::parse(text);
  ASSERT_TRUE(solution.contains("robot"));
  EXPECT_NEAR(solution["robot"]["mass"].get<double>(), solution["mass"].get<double>(), 1e-12);
  EXPECT_EQ(solution["robot"]["legs"][3]["frame"], "RR_foot");
  ASSERT_TRUE(solution.contains("joints"));
  const nlohmann::json& joints = solution["joints"];
  const std::size_t knots = solution["time"].size();
  EXPECT_EQ(joints["q"].size(), knots);
  EXPECT_EQ(joints["tau"].size(), knots - 1);
  // Every foothold and swing point reached, the plan's own CoM included.
  for (const auto& r : joints["ik_residual"]) EXPECT_LT(r.get<double>(), 1e-6);
  EXPECT_TRUE(joints["checks"]["warnings"].empty()) << joints["checks"]["warnings"];
  // The base of the first knot holds the CoM above the ground: z near the stand's.
  EXPECT_GT(joints["base"][0][2].get<double>(), 0.2);

  std::istringstream csv(readText(out / "joints.csv"));
  std::size_t lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, knots + 1);
  EXPECT_NE(readText(out / "summary.txt").find("joint space: 12 joints"), std::string::npos);
  EXPECT_NE(output.find("joint space: 12 joints"), std::string::npos) << output;
}

TEST_F(Go2Plan, ExceededEffortIsNamedOnTheConsoleAndLeavesTheExitStatus) {
  // Go2's knees (45.43 N m) cut to 2 N m: the stance legs need more.
  const std::string robots = std::string(KLEG_ROBOTS_DIR) + "/go2_description";
  const std::string weak = replaceAll(readText(robots + "/urdf/go2.urdf"), "effort=\"45.43\"", "effort=\"2\"");
  ASSERT_NE(weak, readText(robots + "/urdf/go2.urdf"));
  const fs::path urdf = folder_ / "go2_weak_knees.urdf";
  std::ofstream(urdf) << weak;
  std::string output;
  const fs::path out = folder_ / "weak";
  ASSERT_EQ(plan(scenario("go2_weak", urdf.string()), out, output), 0) << output;
  EXPECT_NE(output.find("exceeded: "), std::string::npos) << output;
  EXPECT_NE(output.find("_calf_joint (leg "), std::string::npos) << output;
  EXPECT_NE(output.find(" N m > effort 2 N m at t = "), std::string::npos) << output;
  const nlohmann::json torque = test::readJson(out / "solution.json")["joints"]["checks"]["torque"];
  EXPECT_EQ(torque["exceeded"], true);
  EXPECT_EQ(torque["limit"], 2.0);
}

TEST_F(Go2Plan, LastKnotsAnglesPutTheFeetWhereTheSolutionHasThem) {
  // Optimized swings and no settle at the end: two legs are in the air at
  // knot N, at their own P_N, not where the last interval left them.
  const std::string urdf = std::string(KLEG_ROBOTS_DIR) + "/go2_description/urdf/go2.urdf";
  const fs::path trot = scenario("go2_end", urdf);
  const std::string text = replaceAll(replaceAll(readText(trot), "settle: 0.2", "settle: 0.0"), "robot:\n",
                                      "robot:\n  swing: optimized\n");
  std::ofstream(trot) << text;
  std::string output;
  const fs::path out = folder_ / "out";
  ASSERT_EQ(plan(trot, out, output), 0) << output;
  const nlohmann::json solution = test::readJson(out / "solution.json");
  const nlohmann::json& joints = solution["joints"];
  const std::size_t N = solution["time"].size() - 1, K = solution["legs"].size();
  const PinocchioRobot robot = test::go2();
  ASSERT_EQ(joints["names"].get<std::vector<std::string>>(), robot.joint_names);
  Eigen::VectorXd q(robot.model.nq);
  for (Eigen::Index j = 0; j < 7; ++j) q[j] = joints["base"][N][static_cast<std::size_t>(j)].get<double>();
  for (Eigen::Index j = 7; j < q.size(); ++j) q[j] = joints["q"][N][static_cast<std::size_t>(j - 7)].get<double>();
  pinocchio::Data data(robot.model);
  pinocchio::framesForwardKinematics(robot.model, data, q);
  const auto vec = [](const nlohmann::json& v) { return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>()); };
  int in_air = 0, moved = 0;
  for (std::size_t leg = 0; leg < K; ++leg) {
    const nlohmann::json& air = solution["swing"][N][leg];
    const Eigen::Vector3d last = vec(solution["foot"][N - 1][leg]), wanted = air.is_null() ? last : vec(air);
    in_air += !air.is_null();
    moved += (wanted - last).norm() > 1e-4;
    const Eigen::Vector3d contact = data.oMf[robot.legs[leg].foot].translation() -
                                    robot.legs[leg].foot_radius * Eigen::Vector3d::UnitZ();
    EXPECT_LT((contact - wanted).norm(), 1e-6) << "leg " << leg << ": at " << contact.transpose() << ", not "
                                               << wanted.transpose();
  }
  EXPECT_EQ(in_air, 2);
  EXPECT_GE(moved, 1) << "P_N is where the last interval left every foot: the test sees nothing";
  EXPECT_LT(joints["ik_residual"][N].get<double>(), 1e-6);
}

}  // namespace
}  // namespace kleg
