/// `kleg view` and the plan.html of `kleg plan`: the page holds the plans it
/// was given, in the viewer's template, with its strings escaped and a
/// Content-Security-Policy; bad solutions are refused with the file and key
/// by `kleg view` and `kleg plot` alike, and devices, pipes and files over
/// the byte limit before they are read. What the page shows is checked in a
/// browser (tests/viewer).

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "kleg/core/input/limits.h"
#include "kleg/core/input/sha256.h"
#include "support/small_trot_folder.h"
#include "support/viewer_page_plans.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class View : public SmallTrotFolder {
 protected:

  fs::path plan(const std::string& name, std::vector<std::string> extra = {}) {
    const fs::path out = folder_ / name;
    std::vector<std::string> arguments{"plan", scenario_, "--quiet", "--out", out.string()};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    const RunResult run = launchKleg(arguments);
    EXPECT_EQ(run.exit_status, 0) << run.output();
    return out;
  }
};

TEST_F(View, ThePageHoldsEachSolutionInOrder) {
  const fs::path a = plan("a", {"--no-plots"});
  const fs::path b = plan("b", {"--no-plots", "--set", "gait.dt=0.025"});
  const fs::path page = folder_ / "both.html";
  const RunResult run = launchKleg({"view", (a / "solution.json").string(), (b / "solution.json").string(), "--out",
                                    page.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(run.out.find("wrote " + page.string() + " (2 plans"), std::string::npos) << run.out;
  const std::string html = readText(page);
  EXPECT_EQ(html.find("@KLEG_PLANS@"), std::string::npos);
  EXPECT_EQ(html.find("@KLEG_VIEWER_SCRIPT@"), std::string::npos);
  EXPECT_NE(html.find("<canvas id=\"scene\">"), std::string::npos);
  // Self-contained: nothing is fetched when it opens.
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link "), std::string::npos);
  const json plans = plansOf(page);
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(plans[0]["path"], (a / "solution.json").string());
  const json original = readJson(b / "solution.json");
  const json& shown = plans[1]["solution"];
  EXPECT_EQ(shown["time"].size(), original["time"].size());
  EXPECT_EQ(shown["legs"], original["legs"]);
  EXPECT_EQ(shown["contact"], original["contact"]);
  // Rounded to 6 significant digits, no further.
  const double z = original["com"][3][2], shown_z = shown["com"][3][2];
  EXPECT_NEAR(shown_z, z, 1e-6 * std::abs(z) + 1e-300);
  EXPECT_FALSE(shown.contains("lin_mom"));  // what the page does not draw stays out
}

TEST_F(View, ThePageGoesBesideTheFirstSolutionByDefault) {
  const fs::path a = plan("a", {"--no-plots"});
  ASSERT_FALSE(fs::exists(a / "plan.html"));
  const RunResult run = launchKleg({"view", (a / "solution.json").string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  EXPECT_EQ(plansOf(a / "plan.html").size(), 1u);
}

TEST_F(View, PlanWritesPlanHtmlUnlessTheFiguresAreLeftOut) {
  const fs::path only = plan("only", {"--plots", "view"});
  EXPECT_EQ(plansOf(only / "plan.html").size(), 1u);
  EXPECT_FALSE(fs::exists(only / "com.png"));
  const fs::path other = plan("other", {"--plots", "com"});
  EXPECT_FALSE(fs::exists(other / "plan.html"));
  EXPECT_TRUE(fs::exists(other / "com.png"));
  EXPECT_FALSE(fs::exists(plan("none", {"--no-plots"}) / "plan.html"));
}

TEST_F(View, BadSolutionsAreRefusedWithTheFileAndKey) {
  const fs::path truncated = folder_ / "truncated.json";
  std::ofstream(truncated) << "{\n  \"time\": [0,\n";
  RunResult run = launchKleg({"view", truncated.string(), "--out", (folder_ / "never.html").string()});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_EQ(run.err, "kleg: " + truncated.string() + ":3: not valid JSON\n");

  const fs::path short_foot = folder_ / "short.json";
  json solution = readJson(plan("a", {"--no-plots"}) / "solution.json");
  solution["foot"].erase(solution["foot"].begin());
  std::ofstream(short_foot) << solution.dump();
  run = launchKleg({"view", short_foot.string(), "--out", (folder_ / "never.html").string()});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find(short_foot.string() + ": foot: expected an array of 20"), std::string::npos) << run.err;

  solution.erase("foot");
  std::ofstream(short_foot) << solution.dump();
  run = launchKleg({"view", short_foot.string(), "--out", (folder_ / "never.html").string()});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find(short_foot.string() + ": foot: missing"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(folder_ / "never.html"));

  EXPECT_EQ(launchKleg({"view"}).exit_status, 2);
  EXPECT_EQ(launchKleg({"view", (folder_ / "nope.json").string()}).exit_status, 2);
}

TEST_F(View, ASolutionThatBreaksTheSchemaIsRefusedWithTheKey) {
  const json solution = readJson(plan("a", {"--no-plots"}) / "solution.json");
  const fs::path file = folder_ / "broken.json";
  const fs::path page = folder_ / "never.html";
  const auto refused = [&](const json& broken, const std::string& key_and_message) {
    std::ofstream(file) << broken.dump();
    const RunResult run = launchKleg({"view", file.string(), "--out", page.string()});
    EXPECT_EQ(run.exit_status, 2) << run.output();
    EXPECT_EQ(run.err, "kleg: " + file.string() + ": " + key_and_message + "\n");
    EXPECT_FALSE(fs::exists(page));
  };
  json broken = solution;
  broken.erase("problem");
  refused(broken, "problem: missing");
  broken = solution;
  broken["footholds"][1].erase("desired");
  refused(broken, "footholds[1].desired: missing");
  broken = solution;
  broken["iterations"] = "3";
  refused(broken, "iterations: must be a whole number");
  broken = solution;
  broken["problem"]["variables"] = -1;
  refused(broken, "problem.variables: must be at least 0");
  broken = solution;
  broken["status"] = "done";
  refused(broken, "status: must be one of converged, acceptable, max_iterations, time_limit, infeasible, diverged, "
                  "error");
  broken = solution;
  broken["notes"] = "added by hand";
  refused(broken, "notes: not a key the schema knows");
  // The second of two solutions is checked too, and nothing is written.
  const fs::path good = folder_ / "good.json";
  std::ofstream(good) << solution.dump();
  const RunResult run = launchKleg({"view", good.string(), file.string(), "--out", page.string()});
  EXPECT_EQ(run.exit_status, 2) << run.output();
  EXPECT_NE(run.err.find(file.string() + ": notes: "), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(page));
}

TEST_F(View, AMissingTemplateIsOneLineAndPlanStillWritesItsFiles) {
  const fs::path a = plan("a", {"--no-plots"});
  RunOptions options;
  options.environment = {"KLEG_VIEWER_TEMPLATE=/nonexistent/kleg_viewer.html"};
  const RunResult view = launchKleg({"view", (a / "solution.json").string()}, options);
  EXPECT_EQ(view.exit_status, 2);
  EXPECT_NE(view.err.find("kleg_viewer.html"), std::string::npos) << view.err;
  const fs::path out = folder_ / "b";
  const RunResult run = launchKleg({"plan", scenario_, "--quiet", "--plots", "view", "--out", out.string()}, options);
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(run.err.find("kleg: plots skipped: plan.html: "), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(out / "solution.json"));
  EXPECT_FALSE(fs::exists(out / "plan.html"));
}

/// Names that would be markup, a script's end, a comment that swallows the
/// viewer's script, or line ends to JavaScript.
const std::vector<std::string> kHostileNames = {
    "<img src=x onerror=\"window.pwned=1\">", "</script><script>window.pwned=1</script>", "<!--<script>",
    "<![CDATA[x]]>", "a\u2028b\u2029c", "\"quoted\" & 'single' &amp;"};

TEST_F(View, ThePageEscapesEveryStringAndStatesAContentSecurityPolicy) {
  json solution = readJson(plan("a", {"--no-plots"}) / "solution.json");
  // Where the schema admits any text (status and model are names it lists).
  solution["scenario"] = kHostileNames[0] + kHostileNames[1];
  solution["solver"] = kHostileNames[2];
  for (std::size_t leg = 0; leg < 4; ++leg) solution["legs"][leg] = kHostileNames[leg + 2];
  const fs::path file = folder_ / "hostile.json";
  std::ofstream(file) << solution.dump();
  const fs::path page = folder_ / "hostile.html";
  const RunResult run = launchKleg({"view", file.string(), "--out", page.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();

  const std::string html = readText(page);
  const std::string open = "<script id=\"kleg-plans\" type=\"application/json\">";
  const std::size_t start = html.find(open) + open.size();
  const std::string data = html.substr(start, html.find("</script>", start) - start);
  for (const char* raw : {"<", ">", "&", "\u2028", "\u2029"})
    EXPECT_EQ(data.find(raw), std::string::npos) << "the plans hold a raw " << raw;
  const json shown = plansOf(page)[0]["solution"];
  EXPECT_EQ(shown["scenario"], kHostileNames[0] + kHostileNames[1]);
  for (std::size_t leg = 0; leg < 4; ++leg) EXPECT_EQ(shown["legs"][leg], kHostileNames[leg + 2]);

  // Only the page's own script and style, by hash; nothing from anywhere.
  const std::regex policy(R"re(<meta http-equiv="Content-Security-Policy" content="([^"]*)">)re");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(html, match, policy)) << "no Content-Security-Policy";
  const std::string csp = match[1];
  EXPECT_LT(static_cast<std::size_t>(match.position(0)), html.find("<style>")) << "the policy comes after the style";
  for (const char* directive : {"default-src 'none'", "connect-src 'none'", "img-src 'none'", "base-uri 'none'"})
    EXPECT_NE(csp.find(directive), std::string::npos) << csp;
  EXPECT_TRUE(std::regex_search(csp, std::regex(R"(script-src 'sha256-[A-Za-z0-9+/]{43}=')"))) << csp;
  EXPECT_TRUE(std::regex_search(csp, std::regex(R"(style-src 'sha256-[A-Za-z0-9+/]{43}=')"))) << csp;
  EXPECT_EQ(csp.find("unsafe"), std::string::npos) << csp;
}

/// Runs `argv` to its end, killed after `seconds` (a read that blocks).
RunResult runWithin(const std::vector<std::string>& argv, double seconds) {
  const fs::path capture = freshFolder("kleg_run");
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = ::fork();
  if (child == 0) {
    ::freopen("/dev/null", "r", stdin);
    ::freopen((capture / "stdout").c_str(), "w", stdout);
    ::freopen((capture / "stderr").c_str(), "w", stderr);
    std::vector<char*> words;
    for (const std::string& word : argv) words.push_back(const_cast<char*>(word.c_str()));
    words.push_back(nullptr);
    ::execv(words[0], words.data());
    ::_exit(127);
  }
  RunResult run;
  int status = 0;
  const auto deadline = start + std::chrono::duration<double>(seconds);
  while (::waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.exited = WIFEXITED(status);
  run.exit_status = run.exited ? WEXITSTATUS(status) : -1;
  run.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  run.out = readText(capture / "stdout");
  run.err = readText(capture / "stderr");
  fs::remove_all(capture);
  return run;
}

/// The plotting script on its own, as kleg runs it.
const char* const kPlotScript = KLEG_SOURCE_DIR "/tools/plot/kleg_plot.py";

RunResult runPlotScript(const fs::path& solution, const fs::path& out) {
  return runWithin({"/usr/bin/python3", kPlotScript, solution.string(), "--out", out.string()}, 60.0);
}

/// `kleg view`, `kleg plot` and the plotting script on its own refuse `path`
/// at once, with one line naming it and holding `part`, and write nothing.
void expectAllRefuse(const fs::path& folder, const fs::path& path, const std::string& part) {
  const fs::path page = folder / "never.html";
  const fs::path figures = folder / "never";
  for (const auto& arguments :
       {std::vector<std::string>{KLEG_BINARY, "view", path.string(), "--out", page.string()},
        std::vector<std::string>{KLEG_BINARY, "plot", path.string(), "--out", figures.string()},
        std::vector<std::string>{"/usr/bin/python3", kPlotScript, path.string(), "--out", figures.string()}}) {
    const std::string what = arguments[1] + " " + path.string();
    const RunResult run = runWithin(arguments, 10.0);
    EXPECT_TRUE(run.exited) << what << ": " << run.how();
    EXPECT_EQ(run.exit_status, 2) << what << ": " << run.output();
    EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
    EXPECT_NE(run.err.find("kleg: " + path.string() + ":"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(part), std::string::npos) << what << ": " << run.err;
    EXPECT_LT(run.seconds, 3.0) << what;
  }
  EXPECT_FALSE(fs::exists(page));
  EXPECT_FALSE(fs::exists(figures));
}

TEST_F(View, DevicesPipesAndHugeFilesAreRefusedBeforeTheyAreRead) {
  expectAllRefuse(folder_, "/dev/zero", "not a regular file");
  const fs::path fifo = folder_ / "fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectAllRefuse(folder_, fifo, "not a regular file");
  // One byte past the limit, sparse.
  const fs::path huge = folder_ / "huge.json";
  std::ofstream(huge) << "[";
  fs::resize_file(huge, limits::kSolutionBytes + 1);
  expectAllRefuse(folder_, huge, std::to_string(limits::kSolutionBytes) + " bytes");
}

TEST_F(View, ThePlottingScriptHoldsTheSameByteLimit) {
  const std::string script = readText(KLEG_SOURCE_DIR "/tools/plot/kleg_figures/inputs.py");
  const std::regex line(R"(\nSOLUTION_BYTES = (\d+) << (\d+))");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(script, match, line)) << "kleg_figures/inputs.py has no SOLUTION_BYTES";
  EXPECT_EQ(std::stoull(match[1]) << std::stoull(match[2]), limits::kSolutionBytes);
}

/// A solution of the small trot with one change, and what kleg view and kleg
/// plot say of it.
class MalformedSolution : public View {
 protected:
  void SetUp() override {
    View::SetUp();
    good_ = readJson(plan("a", {"--no-plots"}) / "solution.json");
  }

  /// Writes the changed solution; expects `kleg view` and `kleg plot` to
  /// refuse it with "kleg: FILE: KEY: MESSAGE", and the plotting script on
  /// its own, when it draws from the key, to name its array.
  void expectRefused(const json& solution, const std::string& key, const std::string& message,
                     bool script_reads_it = true) {
    const fs::path file = folder_ / "bad.json";
    std::ofstream(file) << solution.dump(1);
    const fs::path page = folder_ / "never.html";
    const fs::path figures = folder_ / "never";
    for (const auto& arguments : {std::vector<std::string>{"view", file.string(), "--out", page.string()},
                                  std::vector<std::string>{"plot", file.string(), "--out", figures.string()}}) {
      const RunResult run = launchKleg(arguments);
      EXPECT_EQ(run.exit_status, 2) << arguments[0] << " " << key;
      EXPECT_EQ(run.err, "kleg: " + file.string() + ": " + key + ": " + message + "\n") << arguments[0];
    }
    EXPECT_FALSE(fs::exists(page));
    EXPECT_FALSE(fs::exists(figures));
    if (!script_reads_it) return;
    // The script names the array, "com" for com[3][2], and the rest in its message.
    const RunResult run = runPlotScript(file, figures);
    EXPECT_EQ(run.exit_status, 2) << key << ": " << run.output();
    EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
    EXPECT_NE(run.err.find("kleg: " + file.string() + ": key '" + key.substr(0, key.find('['))), std::string::npos)
        << run.err;
    EXPECT_FALSE(fs::exists(figures));
  }

  json good_;
};

TEST_F(MalformedSolution, ALegNameThatIsNotTextIsRefusedByItsIndex) {
  json bad = good_;
  bad["legs"][1] = json::object({{"name", "RF"}});
  expectRefused(bad, "legs[1]", "must be a string");
  const RunResult script = runPlotScript(folder_ / "bad.json", folder_ / "never");
  EXPECT_EQ(script.err, "kleg: " + (folder_ / "bad.json").string() + ": key 'legs[1]': must be a string\n");
  bad["legs"][1] = 7;
  expectRefused(bad, "legs[1]", "must be a string");
  bad["legs"] = "LF";
  expectRefused(bad, "legs", "expected an array");
}

TEST_F(MalformedSolution, NumbersMustBeFiniteNumbers) {
  json bad = good_;
  bad["com"][3][2] = "0.45";
  expectRefused(bad, "com[3][2]", "must be a finite number");
  bad = good_;
  bad["force"][2][1][0] = nullptr;
  expectRefused(bad, "force[2][1][0]", "must be a finite number");
  // 1e999, beyond a double.
  const fs::path file = folder_ / "infinite.json";
  json probe = good_;
  probe["com"][0] = {1e300, 0.0, 0.45};
  std::string written = probe.dump();
  const std::size_t at = written.find("1e+300");
  ASSERT_NE(at, std::string::npos);
  written.replace(at, 6, "1e999");
  std::ofstream(file) << written;
  const RunResult run = launchKleg({"view", file.string(), "--out", (folder_ / "never.html").string()});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_EQ(run.err, "kleg: " + file.string() + ": not valid JSON: a number beyond the range of a double\n");
  // Python reads it as infinity.
  const RunResult plot = runPlotScript(file, folder_ / "never");
  EXPECT_EQ(plot.exit_status, 2);
  EXPECT_NE(plot.err.find("kleg: " + file.string() + ": key 'com': com[0][0] is Infinity, expected a finite number"),
            std::string::npos)
      << plot.err;
}

TEST_F(MalformedSolution, ArraysMustHaveTheLengthsOfTheTimeAxisAndTheLegs) {
  json bad = good_;
  bad["com"].erase(bad["com"].begin());
  expectRefused(bad, "com", "expected an array of 21");
  bad = good_;
  bad["contact"][4].erase(bad["contact"][4].begin());
  expectRefused(bad, "contact[4]", "expected an array of 4");
  bad = good_;
  bad["contact"][4][1] = 1;
  expectRefused(bad, "contact[4][1]", "must be true or false");
  bad = good_;
  bad["foot"][0][0] = {0.1, 0.2};
  expectRefused(bad, "foot[0][0]", "expected an array of 3");
  bad = good_;
  bad["swing"].erase(bad["swing"].begin());
  expectRefused(bad, "swing", "expected an array of 21");
  bad = good_;
  bad["swing"][20].erase(bad["swing"][20].begin());
  expectRefused(bad, "swing[20]", "expected an array of 4");
  bad = good_;
  bad["swing"][0][0] = {0.1, 0.2};  // null in contact, else a point
  expectRefused(bad, "swing[0][0]", "expected an array of 3");
  bad = good_;
  bad["orientation"] = json::array({json::array({0.0, 0.0, 0.0})});
  expectRefused(bad, "orientation", "expected an array of 21");
  bad = good_;
  bad["reference"]["yaw"].erase(bad["reference"]["yaw"].begin());
  expectRefused(bad, "reference.yaw", "expected an array of 21");
}

TEST_F(MalformedSolution, TheTimeAxisMustRise) {
  json bad = good_;
  bad["time"][5] = bad["time"][4];
  expectRefused(bad, "time[5]", "must be greater than the value before it");
  bad["time"] = json::array({0.0});
  expectRefused(bad, "time", "expected at least 2 values");
}

TEST_F(MalformedSolution, NamesTheViewerShowsMustBeText) {
  json bad = good_;
  bad["scenario"] = json::array({"trot"});
  expectRefused(bad, "scenario", "must be a string");
  bad = good_;
  bad["status"] = 0;
  expectRefused(bad, "status", "must be a string");
  bad = good_;
  bad["model"] = json::object();
  expectRefused(bad, "model", "must be a string");
}

TEST_F(MalformedSolution, FootholdsAndTheTerrainAreCheckedToo) {
  json bad = good_;
  bad["footholds"][0]["leg"] = 4;
  expectRefused(bad, "footholds[0].leg", "must be a leg's index, 0 to 3");
  bad = good_;
  bad["footholds"][1]["position"] = "here";
  expectRefused(bad, "footholds[1].position", "expected an array of 3");
  bad = good_;
  bad["terrain"]["samples"]["height"].erase(bad["terrain"]["samples"]["height"].begin());
  expectRefused(bad, "terrain.samples.height", "expected an array of 50");
  bad = good_;
  bad["terrain"]["samples"]["foothold_allowed"][0][0] = "yes";
  expectRefused(bad, "terrain.samples.foothold_allowed[0][0]", "must be true or false", false);  // no figure reads it
  bad = good_;
  bad["terrain"]["no_go"] = json::array({json::object({{"circle", {0.5, 0.5, -0.1}}})});
  expectRefused(bad, "terrain.no_go[0].circle[2]", "the radius must be positive");
  bad = good_;
  bad["mass"] = -30.0;
  expectRefused(bad, "mass", "must be a positive number");
}

TEST_F(MalformedSolution, DeepNestingIsRefusedAsItIsRead) {
  const fs::path file = folder_ / "deep.json";
  std::string text = good_.dump();
  text.insert(text.size() - 1, ",\"deep\":" + std::string(100000, '[') + std::string(100000, ']'));
  std::ofstream(file) << text;
  const RunResult view = launchKleg({"view", file.string(), "--out", (folder_ / "never.html").string()});
  EXPECT_EQ(view.exit_status, 2) << view.how();
  EXPECT_EQ(view.err, "kleg: " + file.string() + ": nested more than 16 deep, unlike a solution of kleg plan\n");
  const RunResult script = runPlotScript(file, folder_ / "never");
  EXPECT_EQ(script.exit_status, 2) << script.how();
  EXPECT_EQ(lines(script.err).size(), 1u) << script.err;
  EXPECT_NE(script.err.find("kleg: " + file.string() + ": not valid JSON: nested too deep"), std::string::npos)
      << script.err;
}

}  // namespace
}  // namespace kleg::test

namespace kleg::test {
namespace {

/// A solution of the small trot in joint space: robot.urdf a small URDF
/// written here, with its mesh files, and joints of its two joints.
class RobotPage : public MalformedSolution {
 protected:
  void SetUp() override {
    MalformedSolution::SetUp();
    fs::create_directories(folder_ / "robot" / "meshes");
    urdf_ = folder_ / "robot" / "small.urdf";
    writeUrdf({"meshes/body.stl", (folder_ / "robot" / "meshes" / "leg.obj").string(), "meshes/body.stl",
               "meshes/gone.dae", "meshes/leg.ply"});
    std::ofstream(folder_ / "robot" / "meshes" / "body.stl") << "solid body\nendsolid body\n";
    std::ofstream(folder_ / "robot" / "meshes" / "leg.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const std::size_t knots = good_["time"].size();
    // Every key the schema asks for; the page reads urdf, names, q and base.
    json legs = json::array();
    for (const auto& leg : good_["legs"])
      legs.push_back({{"name", leg}, {"frame", "link1"}, {"nominal", {0.0, 0.0, -0.3}}, {"range", {0.1, 0.1, 0.1}},
                      {"max_normal_force", nullptr}, {"foot_radius", 0.0}});
    good_["robot"] = {{"mass", good_["mass"]}, {"inertia", {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}},
                      {"com", {0.0, 0.0, 0.0}}, {"nominal_height", 0.3}, {"legs", legs},
                      {"urdf", urdf_.string()}, {"sha256", sha256Hex(readText(urdf_))}};
    const json pair = {0.0, 0.0}, limits = {nullptr, nullptr};
    json& joints = good_["joints"];
    joints = {{"names", {"hip", "knee"}}, {"leg", {nullptr, nullptr}}, {"lower", limits}, {"upper", limits},
              {"velocity", limits}, {"effort", limits}, {"ik_tolerance", 1e-6},
              {"checks", {{"position", nullptr}, {"velocity", nullptr}, {"torque", nullptr}, {"ik_residual", 0.0},
                          {"base_force", 0.0}, {"base_moment", 0.0}, {"momentum_mismatch", 0.0},
                          {"warnings", json::array()}}}};
    for (const char* key : {"q", "dq", "ddq", "tau", "base", "ik_residual", "ik_leg_residual", "base_wrench_residual",
                            "momentum_mismatch"})
      joints[key] = json::array();
    for (std::size_t i = 0; i < knots; ++i) {
      joints["q"].push_back({0.1, -0.2});
      joints["dq"].push_back(pair);
      joints["ddq"].push_back(pair);
      joints["base"].push_back({0.01 * i, 0.0, 0.3, 0.0, 0.0, 0.0, 1.0});
      joints["ik_residual"].push_back(0.0);
      joints["ik_leg_residual"].push_back(json::array());
      for (std::size_t leg = 0; leg < legs.size(); ++leg) joints["ik_leg_residual"].back().push_back(0.0);
      joints["momentum_mismatch"].push_back(0.0);
      if (i + 1 < knots) {
        joints["tau"].push_back(pair);
        joints["base_wrench_residual"].push_back({0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
      }
    }
  }

  /// The URDF: a link per mesh file, each under <visual>, and a collision mesh that is not embedded.
  void writeUrdf(const std::vector<std::string>& meshes) {
    std::ofstream urdf(urdf_);
    urdf << "<?xml version=\"1.0\"?>\n<robot name=\"small\">\n";
    for (std::size_t j = 0; j < meshes.size(); ++j)
      urdf << "  <link name=\"link" << j << "\">\n    <visual>\n      <geometry>\n        <mesh filename=\""
           << meshes[j] << "\"/>\n      </geometry>\n    </visual>\n"
           << "    <collision><geometry><mesh filename=\"meshes/collision.stl\"/></geometry></collision>\n  </link>\n";
    urdf << "</robot>\n";
    urdf.close();
    if (good_.contains("robot")) good_["robot"]["sha256"] = sha256Hex(readText(urdf_));
  }

  RunResult view(const json& solution) {
    const fs::path file = folder_ / "robot.json";
    std::ofstream(file) << solution.dump();
    return launchKleg({"view", file.string(), "--out", (folder_ / "robot.html").string()});
  }

  fs::path urdf_;
};

std::string fromBase64(const std::string& text) {
  static const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  unsigned value = 0;
  int bits = 0;
  for (const char c : text) {
    if (c == '=') break;
    value = value << 6 | static_cast<unsigned>(digits.find(c));
    if ((bits += 6) >= 8) bytes += static_cast<char>((value >> (bits -= 8)) & 0xFF);
  }
  return bytes;
}

/// A gzip member's header (1f 8b, deflate) and its trailer's size of the inflated bytes.
std::size_t gzipSize(const std::string& member) {
  EXPECT_GE(member.size(), 18u);
  EXPECT_EQ(member.substr(0, 3), std::string("\x1f\x8b\x08"));
  std::size_t size = 0;
  for (int b = 3; b >= 0; --b) size = size << 8 | static_cast<unsigned char>(member[member.size() - 4 + b]);
  return size;
}

TEST_F(RobotPage, ThePageCarriesTheUrdfAndEachVisualMeshOnceGzipped) {
  const RunResult run = view(good_);
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const json robot = plansOf(folder_ / "robot.html")[0]["robot"];
  EXPECT_EQ(robot["urdf"]["name"], "small.urdf");
  EXPECT_EQ(gzipSize(fromBase64(robot["urdf"]["gzip"])), fs::file_size(urdf_));
  // The relative path against the URDF's folder, the absolute one as it is; each file once, no collision mesh.
  ASSERT_EQ(robot["meshes"].size(), 2u) << robot["meshes"].dump();
  EXPECT_EQ(robot["meshes"][0]["name"], "meshes/body.stl");
  EXPECT_EQ(gzipSize(fromBase64(robot["meshes"][0]["gzip"])), fs::file_size(folder_ / "robot/meshes/body.stl"));
  EXPECT_EQ(robot["meshes"][1]["name"], (folder_ / "robot/meshes/leg.obj").string());
  ASSERT_EQ(robot["missing"].size(), 2u);
  EXPECT_EQ(robot["missing"][0]["name"], "meshes/gone.dae");
  EXPECT_EQ(robot["missing"][1]["problem"], "not STL, COLLADA or OBJ");
  EXPECT_EQ(run.err, "kleg: " + urdf_.string() + ": 2 mesh files cannot be drawn (the first: meshes/gone.dae: " +
                         (folder_ / "robot/meshes/gone.dae").string() +
                         " does not exist): the page draws those links as simple shapes\n");
  // The joints the page poses the robot by.
  const json shown = plansOf(folder_ / "robot.html")[0]["solution"];
  EXPECT_EQ(shown["joints"]["names"], good_["joints"]["names"]);
  EXPECT_EQ(shown["joints"]["q"].size(), good_["time"].size());
  EXPECT_FALSE(shown.contains("robot")) << "the page reads robot.urdf's files, not the key";
}

TEST_F(RobotPage, AUrdfChangedSinceThePlanIsSaidAndStillDrawn) {
  writeUrdf({"meshes/body.stl"});
  EXPECT_EQ(view(good_).err, "");
  std::ofstream(urdf_, std::ios::app) << "<!-- edited after the plan -->\n";
  const RunResult run = view(good_);
  EXPECT_EQ(run.exit_status, 0);
  EXPECT_EQ(run.err, "kleg: " + urdf_.string() + " is not the URDF the plan was made for (its SHA-256 is not the "
                     "solution's): the page poses its links all the same\n");
  EXPECT_EQ(plansOf(folder_ / "robot.html")[0]["robot"]["meshes"].size(), 1u);
}

TEST_F(RobotPage, PackagePathsResolveThroughRosPackagePath) {
  writeUrdf({"package://small_description/meshes/body.stl", "package://nowhere/meshes/body.stl"});
  const fs::path file = folder_ / "robot.json";
  std::ofstream(file) << good_.dump();
  RunOptions options;
  options.environment = {"ROS_PACKAGE_PATH=/nonexistent:" + (folder_ / "packages").string()};
  const RunResult run = launchKleg({"view", file.string(), "--out", (folder_ / "robot.html").string()}, options);
  fs::create_directories(folder_ / "packages");
  ASSERT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(run.err.find("2 mesh files cannot be drawn (the first: package://small_description/meshes/body.stl: "
                         "package 'small_description' has no file meshes/body.stl in ROS_PACKAGE_PATH, AMENT_PREFIX_PATH"),
            std::string::npos)
      << run.err;
  // A folder of packages on the path, or the package itself.
  fs::create_symlink(folder_ / "robot", folder_ / "packages" / "small_description");
  for (const std::string& path : {(folder_ / "packages").string(), (folder_ / "packages/small_description").string()}) {
    options.environment = {"ROS_PACKAGE_PATH=" + path};
    const RunResult found = launchKleg({"view", file.string(), "--out", (folder_ / "robot.html").string()}, options);
    ASSERT_EQ(found.exit_status, 0) << found.output();
    const json robot = plansOf(folder_ / "robot.html")[0]["robot"];
    ASSERT_EQ(robot["meshes"].size(), 1u) << path;
    EXPECT_EQ(robot["meshes"][0]["name"], "package://small_description/meshes/body.stl");
    EXPECT_EQ(robot["missing"][0]["name"], "package://nowhere/meshes/body.stl");
  }
}

TEST_F(RobotPage, AUrdfThatCannotBeFoundLeavesTheCentroidalPlan) {
  json solution = good_;
  solution["robot"]["urdf"] = (folder_ / "copied.urdf").string();
  const RunResult run = view(solution);
  ASSERT_EQ(run.exit_status, 0) << run.output();
  EXPECT_EQ(run.err, "kleg: " + (folder_ / "copied.urdf").string() +
                         " does not exist: the page draws the centroidal plan alone\n");
  EXPECT_EQ(plansOf(folder_ / "robot.html")[0]["robot"]["problem"], (folder_ / "copied.urdf").string() + " does not exist");
  // Without joints the URDF is not read at all.
  solution.erase("joints");
  const RunResult plain = view(solution);
  ASSERT_EQ(plain.exit_status, 0) << plain.output();
  EXPECT_EQ(plain.err, "");
  EXPECT_FALSE(plansOf(folder_ / "robot.html")[0].contains("robot"));
}

TEST_F(RobotPage, AUrdfThatIsNotXmlIsRefusedWithItsLine) {
  std::ofstream(urdf_) << "<robot name=\"small\">\n  <link name=\"a\">\n</robot>\n";
  const RunResult run = view(good_);
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_EQ(run.err, "kleg: " + urdf_.string() + ":3: not a URDF: the XML is malformed (mismatched tag)\n");
  EXPECT_FALSE(fs::exists(folder_ / "robot.html"));
}

TEST_F(RobotPage, AUrdfOrAMeshOverItsLimitIsRefusedBeforeItIsRead) {
  // Sparse files: their size is what stat says, and nothing of them is read.
  fs::resize_file(folder_ / "robot/meshes/body.stl", limits::kMeshBytes + 1);
  const RunResult mesh = view(good_);
  EXPECT_EQ(mesh.exit_status, 2);
  EXPECT_EQ(mesh.err, "kleg: " + urdf_.string() + ":6: mesh filename: " +
                          (folder_ / "robot/meshes/body.stl").string() + " is " +
                          std::to_string(limits::kMeshBytes + 1) + " bytes, more than the " +
                          std::to_string(limits::kMeshBytes) + " bytes kleg reads\n");
  EXPECT_FALSE(fs::exists(folder_ / "robot.html"));
  fs::resize_file(urdf_, limits::kRobotFileBytes + 1);
  const RunResult urdf = view(good_);
  EXPECT_EQ(urdf.exit_status, 2);
  EXPECT_EQ(urdf.err, "kleg: " + (folder_ / "robot.json").string() + ": robot.urdf: " + urdf_.string() + " is " +
                          std::to_string(limits::kRobotFileBytes + 1) + " bytes, more than the " +
                          std::to_string(limits::kRobotFileBytes) + " bytes kleg reads\n");
  EXPECT_FALSE(fs::exists(folder_ / "robot.html"));
}

TEST_F(RobotPage, JointsMustMatchTheTimeAxis) {
  json bad = good_;
  bad["joints"]["q"].erase(bad["joints"]["q"].begin());
  expectRefused(bad, "joints.q", "expected an array of 21", false);
  bad = good_;
  bad["joints"]["q"][3] = {0.1};
  expectRefused(bad, "joints.q[3]", "expected an array of 2", false);
  bad = good_;
  bad["joints"]["base"][0] = {0.0, 0.0, 0.3, 0.0, 0.0, 1.0};
  expectRefused(bad, "joints.base[0]", "expected an array of 7", false);
  bad = good_;
  bad["joints"]["names"][1] = 2;
  expectRefused(bad, "joints.names[1]", "must be a string", false);
  bad = good_;
  bad["joints"].erase("base");
  expectRefused(bad, "joints.base", "missing (a solution.json of kleg plan has it)", false);
  bad = good_;
  bad["robot"]["urdf"] = 3;
  expectRefused(bad, "robot.urdf", "must be a string", false);
}

}  // namespace
}  // namespace kleg::test
