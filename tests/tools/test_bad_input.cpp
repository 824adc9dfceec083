/// Malformed scenarios through the real binary: every file of
/// tests/corpus/bad/ must end `kleg check` and `kleg plan` with exit status 2
/// and one line on stderr naming the file, the line and the key that
/// tests/corpus/bad/expected.txt lists for it, with nothing written and no
/// crash. And a scenario that cannot be solved must still write its outputs,
/// marked not converged, and exit 1.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "support/json_file.h"
#include "support/run_kleg.h"
#include "support/robot_layer.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(KLEG_EXAMPLES_DIR).parent_path() / "tests" / "corpus";
const fs::path kBad = kCorpus / "bad";

/// One line of expected.txt: "scenario.yaml named-file:line key".
struct BadCase {
  std::string scenario;   ///< file name in tests/corpus/bad/
  std::string named;      ///< the file the message must name (the scenario or a terrain file)
  int line = 0;           ///< the line it must name
  std::string key;        ///< the dotted key it must name; "-" for none
};

/// What gtest prints for a case: its line of expected.txt.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.scenario << " " << c.named << ":" << c.line << " " << c.key; }

std::vector<BadCase> manifest() {
  std::vector<BadCase> cases;
  std::ifstream in(kBad / "expected.txt");
  for (std::string text; std::getline(in, text);) {
    if (text.empty() || text[0] == '#') continue;
    std::istringstream fields(text);
    BadCase c;
    std::string where;
    fields >> c.scenario >> where >> c.key;
    const auto colon = where.rfind(':');
    c.named = where.substr(0, colon);
    c.line = std::stoi(where.substr(colon + 1));
    cases.push_back(c);
  }
  return cases;
}

std::string caseName(const testing::TestParamInfo<BadCase>& info) {
  std::string name = fs::path(info.param.scenario).stem().string();
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

/// The one line must read "kleg: FILE:LINE: KEY: message" (no KEY for "-").
void expectOneLineNaming(const RunResult& run, const BadCase& c) {
  EXPECT_TRUE(run.exited) << "ended by " << run.how() << "\n" << run.err;
  EXPECT_EQ(run.exit_status, 2) << run.err;
  const std::vector<std::string> err = lines(run.err);
  ASSERT_EQ(err.size(), 1u) << "stderr:\n" << run.err;
  const std::string prefix = "kleg: " + (kBad / c.named).string() + ":" + std::to_string(c.line) + ": ";
  EXPECT_EQ(err[0].rfind(prefix, 0), 0u) << err[0] << "\n  expected to start with " << prefix;
  if (c.key != "-") {
    EXPECT_EQ(err[0].compare(prefix.size(), c.key.size() + 2, c.key + ": "), 0)
        << err[0] << "\n  expected the key " << c.key;
  }
  EXPECT_GT(err[0].size(), prefix.size() + (c.key == "-" ? 0 : c.key.size() + 2)) << "no message: " << err[0];
}

class BadInput : public testing::TestWithParam<BadCase> {};

TEST_P(BadInput, CheckExitsTwoWithOneLine) {
  const BadCase& c = GetParam();
  const RunResult run = launchKleg({"check", (kBad / c.scenario).string()});
  expectOneLineNaming(run, c);
  EXPECT_EQ(run.out, "") << "check printed a report for a bad file";
}

TEST_P(BadInput, PlanExitsTwoAndWritesNothing) {
  const BadCase& c = GetParam();
  const fs::path scratch = freshFolder("kleg_bad");
  const fs::path out = scratch / "out";
  const RunResult run = launchKleg({"plan", (kBad / c.scenario).string(), "--out", out.string(), "--no-plots"});
  expectOneLineNaming(run, c);
  EXPECT_FALSE(fs::exists(out)) << "plan created " << out;
  EXPECT_TRUE(fs::is_empty(scratch));
  fs::remove_all(scratch);
}

/// The cases this build can load: a robot.urdf case needs the robot layer.
std::vector<BadCase> loadableCases() {
  std::vector<BadCase> cases;
  for (const BadCase& c : manifest())
    if (loadableHere(kBad / c.scenario)) cases.push_back(c);
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(loadableCases()), caseName);

// A build without the robot layer refuses every robot.urdf case too, with
// one line; where it is built, the cases above name their own keys.
TEST(BadInputCorpus, UrdfCasesAreRefusedWithOneLineWithoutTheRobotLayer) {
  if (kRobotLayerBuilt) return;  // BadInput runs them, each naming its key
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(kBad)) {
    if (entry.path().extension() != ".yaml" || !givesUrdfRobot(entry.path())) continue;
    ++cases;
    const RunResult run = launchKleg({"check", entry.path().string()});
    EXPECT_EQ(run.exit_status, 2) << entry.path() << "\n" << run.err;
    EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
  }
  EXPECT_GE(cases, 10);
}

TEST(BadInputCorpus, EveryScenarioIsListed) {
  std::set<std::string> listed;
  for (const BadCase& c : manifest()) {
    EXPECT_TRUE(fs::exists(kBad / c.scenario)) << c.scenario;
    EXPECT_TRUE(listed.insert(c.scenario).second) << c.scenario << " is listed twice";
  }
  for (const auto& entry : fs::directory_iterator(kBad)) {
    if (entry.path().extension() == ".yaml") {
      EXPECT_TRUE(listed.count(entry.path().filename().string())) << entry.path() << " is not in expected.txt";
    }
  }
  EXPECT_GE(listed.size(), 40u);
}

TEST(BadInputOverride, SetNamesTheCommandLine) {
  const RunResult run = launchKleg({"check", (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string(), "--set",
                                 "robot.mass=-1"});
  EXPECT_EQ(run.exit_status, 2) << run.how();
  const std::vector<std::string> err = lines(run.err);
  ASSERT_EQ(err.size(), 1u) << run.err;
  EXPECT_EQ(err[0].rfind("kleg: --set robot.mass: robot.mass: ", 0), 0u) << err[0];
}

TEST(BadInputOverride, TimeLimitMustBePositive) {
  const RunResult run = launchKleg({"check", (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string(), "--set",
                                 "solver.time_limit=-1"});
  EXPECT_EQ(run.exit_status, 2) << run.how();
  EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("solver.time_limit"), std::string::npos) << run.err;
}

/// A key written without a value is refused, from the command line too: it
/// does not fall back to the default.
TEST(BadInputOverride, NullOrEmptyIsRefusedNotTheDefault) {
  for (const char* value : {"null", "~", ""}) {
    SCOPED_TRACE(value);
    const RunResult run = launchKleg({"check", (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string(), "--set",
                                      std::string("robot.max_normal_force=") + value});
    EXPECT_EQ(run.exit_status, 2) << run.how();
    const std::vector<std::string> err = lines(run.err);
    ASSERT_EQ(err.size(), 1u) << run.err;
    EXPECT_EQ(err[0], "kleg: --set robot.max_normal_force: robot.max_normal_force: has no value");
  }
}

/// The leg-name rule holds for a name set on the command line, and the
/// message stays one line whatever the name holds.
TEST(BadInputOverride, LegNamesFollowTheSameRule) {
  const std::string trot = (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string();
  for (const std::string name : {"L,F", "\"L,F\\nX\"", "'<script>'", "LF_1.a-b_0123456789abcdefghijklmn"}) {
    SCOPED_TRACE(name);
    const RunResult run = launchKleg({"check", trot, "--set", "robot.legs.0.name=" + name});
    EXPECT_EQ(run.exit_status, 2) << run.how();
    const std::vector<std::string> err = lines(run.err);
    ASSERT_EQ(err.size(), 1u) << run.err;
    EXPECT_EQ(err[0].rfind("kleg: --set robot.legs.0.name: robot.legs[0].name: ", 0), 0u) << err[0];
    EXPECT_NE(err[0].find("a leg name is 1 to 32 ASCII letters, digits, '_', '.' or '-'"), std::string::npos) << err[0];
  }
  const RunResult longest = launchKleg({"check", trot, "--set", "robot.legs.0.name=LF_1.a-b_0123456789abcdefghijklm"});
  EXPECT_EQ(longest.exit_status, 0) << longest.output();
}

/// The key of a one-line refusal "kleg: FILE:LINE: KEY: message".
std::string refusedKey(const std::string& line) {
  const std::size_t file_end = line.find(": ", 6);
  const std::size_t key_begin = file_end + 2;
  return line.substr(key_begin, line.find(": ", key_begin) - key_begin);
}

/// Every key a refusal of a list item prints goes back into --set as
/// printed: the value set there mends the scenario.
TEST(BadInputOverride, TheKeyOfARefusalOfAListItemIsASetKey) {
  const std::pair<const char*, const char*> mends[] = {
      {"range_negative.yaml", "[0.15,0.10,0.10]"},
      {"nominal_length_2.yaml", "[0.35,-0.20,-0.45]"},
      {"duration_zero.yaml", "0.3"},
      {"support_leg_7.yaml", "3"},
  };
  for (const auto& [scenario, value] : mends) {
    SCOPED_TRACE(scenario);
    const std::string file = (kBad / scenario).string();
    const RunResult refused = launchKleg({"check", file});
    ASSERT_EQ(lines(refused.err).size(), 1u) << refused.err;
    const std::string key = refusedKey(lines(refused.err)[0]);
    EXPECT_NE(key.find('['), std::string::npos) << key;  // a list item, written as messages write it
    const RunResult mended = launchKleg({"check", file, "--set", key + "=" + value});
    EXPECT_EQ(mended.exit_status, 0) << "--set " << key << "=" << value << "\n" << mended.output();
  }
}

TEST(BadInputOverride, BracketAndDottedIndicesSetTheSameEntry) {
  const std::string trot = (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string();
  for (const std::string key : {"robot.legs[2].range", "robot.legs.2.range"}) {
    SCOPED_TRACE(key);
    const RunResult run = launchKleg({"check", trot, "--set", key + "=[0.1,-0.1,0.1]"});
    EXPECT_EQ(run.exit_status, 2) << run.how();
    const std::vector<std::string> err = lines(run.err);
    ASSERT_EQ(err.size(), 1u) << run.err;
    EXPECT_EQ(err[0], "kleg: --set " + key + ": robot.legs[2].range: ranges must not be negative");
  }
  const RunResult nested = launchKleg({"check", trot, "--set", "task.goal[0]=0.5", "--set", "robot.legs[3].nominal[2]=-0.4"});
  EXPECT_EQ(nested.exit_status, 0) << nested.output();
}

/// Out-of-range indices and malformed brackets: one line naming the --set key.
TEST(BadInputOverride, MalformedBracketsAreRefusedWithOneLine) {
  const std::string trot = (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string();
  const std::pair<const char*, const char*> cases[] = {
      {"robot.legs[4].range", "'[4]' is not an index of the list (0..4 excluded)"},
      {"robot.legs.4.range", "'4' is not an index of the list (0..4 excluded)"},
      {"robot.legs[0.range", "'[' without its ']'"},
      {"robot.legs[[0]].range", "'[' without its ']'"},
      {"robot.legs]0.range", "']' without its '['"},
      {"robot.legs[0]].range", "'].range' follows ']' without a '.'"},
      {"robot.legs[a].range", "'[a]' is not a list index: write its digits, as [0]"},
      {"robot.legs[].range", "'[]' is not a list index: write its digits, as [0]"},
      {"robot.legs[-1].range", "'[-1]' is not a list index: write its digits, as [0]"},
      {"robot.legs[99999999999].range", "'[99999999999]' is not a list index: write its digits, as [0]"},
      {"robot.legs[0]range", "'range' follows ']' without a '.'"},
      {"robot.legs.[0].range", "empty part in the key"},
      {"robot.legs[0].", "empty part in the key"},
      {"[0].robot", "empty part in the key"},
      {"robot[0].mass", "'[0]' indexes a list, but robot is not one"},
      {"planner.limits[0]", "'[0]' indexes a list, but planner.limits is not written"},
  };
  for (const auto& [key, why] : cases) {
    SCOPED_TRACE(key);
    const RunResult run = launchKleg({"check", trot, "--set", std::string(key) + "=1"});
    EXPECT_TRUE(run.exited) << run.how();
    EXPECT_EQ(run.exit_status, 2) << run.how();
    const std::vector<std::string> err = lines(run.err);
    ASSERT_EQ(err.size(), 1u) << run.err;
    EXPECT_EQ(err[0], "kleg: --set " + std::string(key) + ": " + key + ": " + why);
  }
}

TEST(GoodInput, ALegNameOf32AllowedCharactersIsAccepted) {
  const RunResult run = launchKleg({"inspect", (kCorpus / "leg_name_32_characters.yaml").string()});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(run.out.find("legs LF RF_1.a-b_0123456789abcdefghijklm LH RH\n"), std::string::npos) << run.out;
}

TEST(BadInputFile, MissingScenario) {
  const RunResult run = launchKleg({"check", (kBad / "no_such_scenario.yaml").string()});
  EXPECT_EQ(run.exit_status, 2) << run.how();
  const std::vector<std::string> err = lines(run.err);
  ASSERT_EQ(err.size(), 1u) << run.err;
  EXPECT_NE(err[0].find("no_such_scenario.yaml"), std::string::npos) << err[0];
}

/// A 1 s flight between two rests: the take-off speed it needs (about g·T/2
/// up, with the CoM back within ±0.1 m of its nominal height on landing) is
/// beyond what 4 × 300 N can give a 30 kg body inside the legs' reach.
TEST(Infeasible, FlightTooLongWritesOutputsMarkedNotConverged) {
  const fs::path out = freshFolder("kleg_infeasible");
  const RunResult run = launchKleg({"plan", (kCorpus / "infeasible_flight.yaml").string(), "--out", out.string(),
                                 "--no-plots", "--quiet"});
  EXPECT_TRUE(run.exited) << run.how() << "\n" << run.err;
  EXPECT_EQ(run.exit_status, 1) << run.out << run.err;
  ASSERT_TRUE(fs::exists(out / "solution.json")) << run.out << run.err;
  const nlohmann::json solution = readJson(out / "solution.json");
  EXPECT_NE(solution.at("status").get<std::string>(), "converged");
  EXPECT_NE(solution.at("status").get<std::string>(), "acceptable");
  EXPECT_EQ(solution.at("converged").get<bool>(), false);
  EXPECT_GT(solution.at("max_violation").get<double>(), 1e-3);
  EXPECT_NE(run.out.find("NOT CONVERGED"), std::string::npos) << run.out;
  fs::remove_all(out);
}

}  // namespace
}  // namespace kleg::test
