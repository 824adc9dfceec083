/// The README's measured parts are what tools/docs/refresh_readme.py makes
/// from the current code: each sits between its markers and names the
/// machine and day it was measured on, the problem sizes it states are the
/// sizes the code assembles, its Ipopt objectives are the optima the code
/// finds, and every figure it shows is in examples/figures/ and the reverse.
/// A change that moves a size or an optimum fails here until the README is
/// regenerated.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "docs/doc_reading.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

/// The text between `<!-- refresh_readme: name -->` and its end marker.
std::string generatedPart(const std::string& readme, const std::string& name) {
  const std::string begin = "<!-- refresh_readme: " + name + " -->\n";
  const std::size_t start = readme.find(begin);
  if (start == std::string::npos) return "";
  const std::size_t end = readme.find("<!-- /refresh_readme -->", start);
  return end == std::string::npos ? "" : readme.substr(start + begin.size(), end - start - begin.size());
}

PlanningProblem trotAt(const std::string& dt) {
  std::vector<std::string> overrides;
  if (!dt.empty()) overrides.push_back("gait.dt=" + dt);
  auto scenario =
      std::make_shared<Scenario>(loadScenarioFile((kRoot / "examples/quadruped_trot.yaml").string(), overrides));
  return assemble(scenario);
}

class ReadmeMeasurements : public ::testing::Test {
 protected:
  const std::string readme = readText(kRoot / "README.md");
};

TEST_F(ReadmeMeasurements, EveryPartIsGeneratedAndNamesItsMachineAndDay) {
  const std::regex machine(R"(\d+-core .*, on \d{4}-\d{2}-\d{2})");
  for (const std::string name : {"timing", "compare", "speed"}) {
    const std::string part = generatedPart(readme, name);
    ASSERT_FALSE(part.empty()) << "README.md has no generated part '" << name << "'";
    EXPECT_TRUE(std::regex_search(part, machine)) << "the '" << name << "' part names no machine and day:\n" << part;
  }
  EXPECT_FALSE(generatedPart(readme, "figures").empty());
  EXPECT_TRUE(std::regex_search(generatedPart(readme, "robots"), machine)) << "the 'robots' part names no machine and day";
}

TEST_F(ReadmeMeasurements, SpeedTableSizesAreTheAssembledSizes) {
  int rows = 0;
  for (const std::string& line : lines(generatedPart(readme, "speed"))) {
    const std::vector<std::string> row = cells(line);
    if (row.size() < 4 || !std::regex_match(row[0], std::regex(R"(0\.\d+)"))) continue;
    const PlanningProblem pp = trotAt(row[0]);
    EXPECT_EQ(std::stoi(row[1]), pp.layout.knot_count) << "dt " << row[0];
    EXPECT_EQ(std::stoi(row[2]), pp.problem.variableCount()) << "dt " << row[0];
    EXPECT_EQ(std::stoi(row[3]), pp.problem.constraintCount()) << "dt " << row[0];
    ++rows;
  }
  EXPECT_GE(rows, 2);
}

TEST_F(ReadmeMeasurements, TimingNamesTheDefaultExamplesIntervals) {
  const std::string part = generatedPart(readme, "timing");
  std::smatch found;
  ASSERT_TRUE(std::regex_search(part, found, std::regex(R"((\d+) intervals)")));
  EXPECT_EQ(std::stoi(found[1]), trotAt("").layout.interval_count);
}

TEST_F(ReadmeMeasurements, IpoptObjectivesOfTheDefaultTrotAreTheOptimum) {
  // The rows of one scenario follow its first row, which names it.
  std::string scenario;
  int checked = 0;
  for (const std::string& line : lines(generatedPart(readme, "compare"))) {
    const std::vector<std::string> row = cells(line);
    if (row.size() < 6) continue;
    if (!row[0].empty()) scenario = row[0];
    if (row[1] != "ipopt" || scenario.rfind("quadruped_trot, dt 0.02", 0) != 0) continue;
    const PlanningProblem pp = trotAt("");
    SolverOptions options = pp.scenario->solver;
    options.verbose = false;
    const SolverResult result = makeSolver("ipopt")->solve(pp.problem, options);
    ASSERT_TRUE(result.converged());
    const double stated = std::stod(row[5]);
    EXPECT_NEAR(stated, result.objective, 1e-8 * std::abs(result.objective)) << line;
    ++checked;
  }
  EXPECT_EQ(checked, 1);
}

TEST_F(ReadmeMeasurements, EveryFigureShownIsThereAndEveryFigureThereIsShown) {
  // The default example's figures, and the robots part's own.
  const std::string part = generatedPart(readme, "figures") + generatedPart(readme, "robots");
  std::set<std::string> shown;
  const std::regex image(R"(\]\(examples/figures/([^)]+)\))");
  for (std::sregex_iterator it(part.begin(), part.end(), image), end; it != end; ++it) shown.insert((*it)[1]);
  std::set<std::string> present;
  for (const auto& entry : fs::directory_iterator(kRoot / "examples/figures")) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".png" || ext == ".gif") present.insert(entry.path().filename().string());
  }
  EXPECT_FALSE(shown.empty());
  EXPECT_EQ(shown, present);
}

}  // namespace
}  // namespace kleg::test
