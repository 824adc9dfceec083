/// The robot layer's derivation (docs/robots.md) on example-robot-data's
/// Go2: every grid point of each derived reach box is reached by the legs'
/// IK (checked by Pinocchio's forward kinematics, within 1e-6 m) and the box one bisection
/// step larger is not; max_normal_force follows a joint's effort limit; the
/// cache is read on a second load and missed when the stand changes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "kleg/core/input/limits.h"
#include "kleg/tools/robot/derivation_cache.h"
#include "kleg/tools/robot/urdf_robots.h"
#include "kleg/phases/scenario_loader.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

const fs::path kRobots = KLEG_ROBOTS_DIR;
const fs::path kGo2 = kRobots / "go2_description";

UrdfRobot go2(const fs::path& urdf = kGo2 / "urdf" / "go2.urdf") {
  UrdfRobot robot;
  robot.urdf = urdf.string();
  robot.srdf = (kGo2 / "srdf" / "go2.srdf").string();
  robot.srdf_config = "standing";
  for (const auto& [name, frame] : {std::pair{"LF", "FL_foot"}, {"RF", "FR_foot"}, {"LH", "RL_foot"}, {"RH", "RR_foot"}}) {
    UrdfLeg leg;
    leg.name = name;
    leg.frame = frame;
    leg.foot_radius = 0.023;
    robot.legs.push_back(leg);
  }
  return robot;
}

/// The cache in a folder of the test's own, for the test's lifetime.
class ScratchCache {
 public:
  ScratchCache() : folder_(freshFolder("kleg_robot_cache")) { ::setenv("XDG_CACHE_HOME", folder_.c_str(), 1); }
  ~ScratchCache() {
    ::unsetenv("XDG_CACHE_HOME");
    fs::remove_all(folder_);
  }
  const fs::path& folder() const { return folder_; }

 private:
  fs::path folder_;
};

TEST(RobotDerivation, EveryGridPointOfTheReachBoxIsReachedAndOneStepMoreIsNot) {
  const ScratchCache cache;
  const UrdfRobot keys = go2();
  const DerivedRobot derived = deriveUrdfRobot(keys, 0.7);
  ASSERT_EQ(derived.legs.size(), 4u);
  for (std::size_t i = 0; i < derived.legs.size(); ++i) {
    const DerivedLeg& leg = derived.legs[i];
    SCOPED_TRACE(leg.name);
    EXPECT_GT(leg.reach_scale, 0.01);
    EXPECT_TRUE((leg.range.array() > 0.0).all());
    EXPECT_TRUE((leg.range.array() <= leg.reach_scale * keys.reach_aspect.array()).all());
    const ReachCheck box = checkReach(keys, i, leg.range);
    EXPECT_TRUE(box.reached);
    EXPECT_LT(box.worst_residual, 1e-6);
    EXPECT_TRUE(box.within_limits);
    EXPECT_TRUE(checkReach(keys, i, leg.reach_scale * keys.reach_aspect).reached);
    EXPECT_FALSE(checkReach(keys, i, (leg.reach_scale + 1e-3) * keys.reach_aspect).reached)
        << "the box one bisection step larger is reached too";
  }
  // The trunk stands on its feet: the CoM above every contact point.
  EXPECT_GT(derived.nominal_height, 0.2);
  for (const DerivedLeg& leg : derived.legs) EXPECT_LT(leg.nominal.z(), -0.2);
}

/// Solo-12 standing as its SRDF says, from `urdf`.
UrdfRobot solo12(const fs::path& urdf = kRobots / "solo_description" / "robots" / "solo12.urdf") {
  UrdfRobot robot;
  robot.urdf = urdf.string();
  robot.srdf = (kRobots / "solo_description" / "srdf" / "solo.srdf").string();
  robot.srdf_config = "standing";
  for (const auto& [name, frame] : {std::pair{"LF", "FL_FOOT"}, {"RF", "FR_FOOT"}, {"LH", "HL_FOOT"}, {"RH", "HR_FOOT"}}) {
    UrdfLeg leg;
    leg.name = name;
    leg.frame = frame;
    robot.legs.push_back(leg);
  }
  return robot;
}

TEST(RobotDerivation, MaxNormalForceFollowsAKneesEffortLimit) {
  const ScratchCache cache;
  // Solo-12's knee binds its legs' force (Go2's hip abduction binds first):
  // a copy with FL_KFE's effort halved, 1000 N m to 500.
  const fs::path urdf = kRobots / "solo_description" / "robots" / "solo12.urdf";
  std::string text = readText(urdf);
  const std::string limit = "<limit effort=\"1000\"";
  const std::size_t at = text.find(limit, text.find("<joint name=\"FL_KFE\""));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, limit.size(), "<limit effort=\"500\"");
  const fs::path weaker = cache.folder() / "solo12_weak_knee.urdf";
  std::ofstream(weaker) << text;

  const DerivedRobot strong = deriveUrdfRobot(solo12(urdf), 0.7);
  const DerivedRobot weak = deriveUrdfRobot(solo12(weaker), 0.7);
  ASSERT_EQ(weak.legs.size(), 4u);
  EXPECT_TRUE(std::isfinite(strong.legs[0].max_normal_force));
  EXPECT_LT(weak.legs[0].max_normal_force, strong.legs[0].max_normal_force);
  EXPECT_GT(weak.legs[0].max_normal_force, 0.4 * strong.legs[0].max_normal_force);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_EQ(weak.legs[i].max_normal_force, strong.legs[i].max_normal_force);
  EXPECT_EQ(weak.mass, strong.mass);
  // A larger μ tilts the pyramid's edges: the same joints hold less.
  EXPECT_LT(deriveUrdfRobot(solo12(urdf), 1.0).legs[0].max_normal_force, strong.legs[0].max_normal_force);
}

TEST(RobotDerivation, TheCacheIsReadOnASecondLoadAndMissedWhenTheStandChanges) {
  const ScratchCache cache;
  bool cached = true;
  const DerivedRobot first = deriveUrdfRobot(go2(), 0.7, &cached);
  EXPECT_FALSE(cached);
  const auto files = [&] {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(cache.folder() / "kleg" / "robots")) found.push_back(entry.path());
    return found;
  };
  ASSERT_EQ(files().size(), 1u);
  const DerivedRobot second = deriveUrdfRobot(go2(), 0.7, &cached);
  EXPECT_TRUE(cached);
  EXPECT_EQ(second.mass, first.mass);
  EXPECT_EQ(second.inertia, first.inertia);
  EXPECT_EQ(second.legs[2].range, first.legs[2].range);
  EXPECT_EQ(second.legs[2].max_normal_force, first.legs[2].max_normal_force);
  EXPECT_EQ(second.urdf_sha256, first.urdf_sha256);
  EXPECT_EQ(first.urdf_sha256.size(), 64u);

  // The stand as joint angles, one knee bent further: another key.
  UrdfRobot bent = go2();
  bent.srdf.clear();
  for (const char* leg : {"FL", "FR", "RL", "RR"}) {
    bent.stand[std::string(leg) + "_hip_joint"] = leg[1] == 'L' ? 0.068 : -0.068;
    bent.stand[std::string(leg) + "_thigh_joint"] = 0.785;
    bent.stand[std::string(leg) + "_calf_joint"] = -1.44;
  }
  bent.stand["FL_calf_joint"] = -1.5;
  deriveUrdfRobot(bent, 0.7, &cached);
  EXPECT_FALSE(cached);
  EXPECT_EQ(files().size(), 2u);

  // A corrupt file is derived again and rewritten.
  const fs::path file = cache.folder() / "kleg" / "robots" / (derivationKey(go2(), readText(kGo2 / "urdf" / "go2.urdf"), readText(kGo2 / "srdf" / "go2.srdf"), 0.7) + ".json");
  ASSERT_TRUE(fs::exists(file));
  std::ofstream(file, std::ios::trunc) << "{\"format\": ";
  const DerivedRobot again = deriveUrdfRobot(go2(), 0.7, &cached);
  EXPECT_FALSE(cached);
  EXPECT_EQ(again.legs[2].range, first.legs[2].range);
  deriveUrdfRobot(go2(), 0.7, &cached);
  EXPECT_TRUE(cached);
}

TEST(RobotDerivation, ShaIsOpenSslsSha256) {
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

const fs::path kBad = fs::path(KLEG_EXAMPLES_DIR).parent_path() / "tests" / "corpus" / "bad";
const fs::path kHere = fs::path(KLEG_EXAMPLES_DIR).parent_path() / "tests" / "robot";

TEST(UrdfBadInput, MessagesNameTheUrdfElement) {
  for (const auto& [scenario, element] : {std::pair{"urdf_joint_no_limits.yaml", "joint 'L_knee'"},
                                          {"urdf_continuous.yaml", "joint 'L_knee'"},
                                          {"urdf_floating.yaml", "joint 'L_knee'"},
                                          {"urdf_shared_chain.yaml", "joint 'L_knee'"},
                                          {"urdf_stand_missing_joint.yaml", "joint 'R_knee'"},
                                          {"urdf_stand_outside_limits.yaml", "joint 'L_knee'"},
                                          {"urdf_no_frame.yaml", "frame 'R_toe'"},
                                          {"urdf_revolute_without_limit.yaml", "L_knee"}}) {
    const RunResult run = launchKleg({"check", (kBad / scenario).string()});
    EXPECT_EQ(run.exit_status, 2) << scenario;
    EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
    EXPECT_NE(run.err.find(element), std::string::npos) << run.err;
  }
}

TEST(UrdfBadInput, AUrdfOverTheSizeLimitIsRefusedUnread) {
  const fs::path folder = freshFolder("kleg_urdf_large");
  {
    std::ofstream(folder / "large.urdf").close();
    fs::resize_file(folder / "large.urdf", limits::kRobotFileBytes + 1);  // sparse: nothing to read
    std::ofstream scenario(folder / "large.yaml");
    scenario << readText(kHere / "stick_stance.yaml");
  }
  std::string text = readText(folder / "large.yaml");
  text = std::regex_replace(text, std::regex("urdf: .*"), "urdf: large.urdf");
  std::ofstream(folder / "large.yaml", std::ios::trunc) << text;
  const RunResult run = launchKleg({"plan", (folder / "large.yaml").string(), "--out", (folder / "out").string()});
  EXPECT_EQ(run.exit_status, 2);
  ASSERT_EQ(lines(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("large.yaml:5: robot.urdf: "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("more than the " + std::to_string(limits::kRobotFileBytes) + " bytes"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(folder / "out"));
  fs::remove_all(folder);
}

TEST(UrdfRobot, PlansWithMeshesThatResolveNowhere) {
  const fs::path out = freshFolder("kleg_stick") / "out";
  const RunResult run = launchKleg({"plan", (kHere / "stick_stance.yaml").string(), "--out", out.string(), "--no-plots"});
  EXPECT_EQ(run.exit_status, 0) << run.err;
  EXPECT_TRUE(fs::exists(out / "solution.json"));
  fs::remove_all(out.parent_path());
}

TEST(UrdfRobot, ABuildWithoutTheRobotLayerSaysWhatItNeeds) {
  const RobotDerivation installed = robotDerivation();
  setRobotDerivation({});
  const ConfigNode root = ConfigNode::loadFile((kHere / "stick_stance.yaml").string());
  try {
    loadScenario(root);
    ADD_FAILURE() << "loaded without a derivation";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "robot.urdf");
    EXPECT_EQ(e.where().line, 5);
    EXPECT_NE(std::string(e.what()).find("needs Pinocchio"), std::string::npos) << e.what();
  }
  setRobotDerivation(installed);
}

}  // namespace
}  // namespace kleg::test
