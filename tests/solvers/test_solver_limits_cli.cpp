/// The limits of a solve through the real binary: a tolerance below
/// SolverOptions::kMinTolerance is refused for every solver with one line
/// naming the key, the floor and why, and docs/scenario.md states that floor;
/// an iteration limit on the infeasible flight writes outputs marked with it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

#include "kleg/core/solve/solver_options.h"
#include "kleg/solvers/solver_registry.h"
#include "support/json_file.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = KLEG_SOURCE_DIR;
const fs::path kTrot = kSource / "examples" / "quadruped_trot.yaml";
const fs::path kFlight = kSource / "tests" / "corpus" / "infeasible_flight.yaml";

/// A number as the messages and the docs print it ("1e-12").
std::string shortNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

TEST(ToleranceFloor, TheFloorItselfValidatesAndAnythingBelowIsRefused) {
  SolverOptions options;
  options.tolerance = SolverOptions::kMinTolerance;
  EXPECT_EQ(options.validate(), "");
  options.tolerance = 0.99 * SolverOptions::kMinTolerance;
  const std::string why = options.validate();
  EXPECT_EQ(why.rfind("tolerance: must be at least " + shortNumber(SolverOptions::kMinTolerance), 0), 0u) << why;
}

TEST(ToleranceFloor, BelowItEverySolverIsRefusedWithOneLineSayingWhy) {
  for (const std::string& solver : solverNames()) {
    for (const char* tolerance : {"1e-14", "1e-15", "9.9e-13"}) {
      SCOPED_TRACE(solver + " at " + tolerance);
      const fs::path out = freshFolder("kleg_floor");
      const RunResult run = launchKleg({"plan", kTrot.string(), "--set", "solver.name=" + solver, "--set",
                                        std::string("solver.tolerance=") + tolerance, "--out", (out / "plan").string(),
                                        "--no-plots", "--quiet"});
      EXPECT_TRUE(run.exited) << run.how();
      EXPECT_EQ(run.exit_status, 2) << run.out << run.err;
      const std::vector<std::string> err = lines(run.err);
      ASSERT_EQ(err.size(), 1u) << run.err;
      EXPECT_EQ(err[0].rfind("kleg: --set solver.tolerance: solver.tolerance: must be at least " +
                                 shortNumber(SolverOptions::kMinTolerance) + ", not " +
                                 shortNumber(std::stod(tolerance)) + ":",
                             0),
                0u)
          << err[0];
      EXPECT_NE(err[0].find("16 digits"), std::string::npos) << err[0];
      EXPECT_NE(err[0].find("cannot be verified"), std::string::npos) << err[0];
      EXPECT_TRUE(fs::is_empty(out)) << "a refused plan wrote into " << out;
      fs::remove_all(out);
    }
  }
}

TEST(ToleranceFloor, ScenarioMdStatesTheFloorOfTheCode) {
  const std::string doc = readText(kSource / "docs" / "scenario.md");
  const std::string row = "| `tolerance` |";
  const auto at = doc.find(row);
  ASSERT_NE(at, std::string::npos) << "docs/scenario.md has no row for solver.tolerance";
  const std::string line = doc.substr(at, doc.find('\n', at) - at);
  EXPECT_NE(line.find("at least " + shortNumber(SolverOptions::kMinTolerance)), std::string::npos)
      << "the row of `tolerance` in docs/scenario.md does not give the floor "
      << shortNumber(SolverOptions::kMinTolerance) << ":\n"
      << line;
}

TEST(IterationLimit, TheInfeasibleFlightWritesOutputsMarkedWithIt) {
  for (const char* solver : {"kleg-ipm", "ipopt"}) {
    if (!hasSolver(solver)) continue;  // a build without Ipopt still checks kleg-ipm
    for (const int limit : {1, 3, 10}) {
      SCOPED_TRACE(std::string(solver) + ", max_iterations " + std::to_string(limit));
      const fs::path out = freshFolder("kleg_limit");
      const RunResult run = launchKleg({"plan", kFlight.string(), "--set", std::string("solver.name=") + solver,
                                        "--set", "solver.max_iterations=" + std::to_string(limit), "--out",
                                        out.string(), "--no-plots", "--quiet"});
      EXPECT_TRUE(run.exited) << run.how() << "\n" << run.err;
      EXPECT_EQ(run.exit_status, 1) << run.out << run.err;
      ASSERT_TRUE(fs::exists(out / "solution.json")) << run.out << run.err;
      const nlohmann::json solution = readJson(out / "solution.json");
      EXPECT_EQ(solution.at("status").get<std::string>(), "max_iterations");
      EXPECT_EQ(solution.at("converged").get<bool>(), false);
      EXPECT_LE(solution.at("iterations").get<int>(), limit);
      EXPECT_NE(run.out.find("NOT CONVERGED (max_iterations)"), std::string::npos) << run.out;
      fs::remove_all(out);
    }
  }
}

}  // namespace
}  // namespace kleg::test
