/// `kleg compare` end to end: the table with each solver's message, refused
/// solvers (left out of the default list, saying why), the re-simulation
/// mark, a plan per solver, and the comparison of models with its figure.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kTrot = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
const char* const kPlanFiles[] = {"solution.json", "trajectory.csv", "summary.txt", "layout.json"};

class Compare : public SmallTrotFolder {
 protected:

  /// The printed line that starts with `start`, or "".
  static std::string lineStarting(const std::string& text, const std::string& start) {
    for (const std::string& line : lines(text))
      if (line.rfind(start, 0) == 0) return line;
    return "";
  }

  /// A plotting script that records its arguments (one a line) in
  /// `record`, with whether each path it names exists, and writes the
  /// models figure into its --out folder; it then exits with `status`.
  fs::path recordingPlotScript(const fs::path& record, int status) {
    const fs::path script = folder_ / "kleg_plot.py";
    std::ofstream(script) << "import os, sys\n"
                             "args = sys.argv[1:]\n"
                             "with open(" << record << ", 'w') as f:\n"
                             "    for a in args:\n"
                             "        f.write(a + ('\\texists' if os.path.exists(a) else '') + '\\n')\n"
                             "out = args[args.index('--out') + 1]\n"
                             "open(os.path.join(out, 'models.png'), 'w').write('figure')\n"
                             "if " << status << ":\n"
                             "    sys.stderr.write('kleg_plot.py: no such figure\\n')\n"
                             "sys.exit(" << status << ")\n";
    return script;
  }
};

TEST_F(Compare, TheTableShowsEachSolversMessageAndARefusedSolverGetsNoPlan) {
  // 120 intervals, 2001 variables: beyond what SLSQP's dense QP takes.
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"compare", kTrot, "--solvers", "nlopt-slsqp,ipopt", "--out", out.string()});
  EXPECT_EQ(run.exit_status, 1) << run.output();  // a refused solver did not converge

  const std::string refused = lineStarting(run.out, "nlopt-slsqp ");
  EXPECT_NE(refused.find(" refused "), std::string::npos) << run.out;
  EXPECT_NE(refused.find("too large for a dense solver"), std::string::npos) << run.out;
  const json records = readJson(out / "compare.json");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["status"], "refused");
  EXPECT_NE(records[0]["message"].get<std::string>().find("too large"), std::string::npos);
  EXPECT_TRUE(records[0]["objective"].is_null());
  EXPECT_TRUE(records[0]["solution"].is_null());
  EXPECT_FALSE(fs::exists(out / "nlopt-slsqp")) << "a refused solver's initial guess written as a plan";

  const std::string solved = lineStarting(run.out, "ipopt ");
  EXPECT_NE(solved.find(" converged "), std::string::npos) << run.out;
  const std::string message = records[1]["message"];
  ASSERT_FALSE(message.empty());
  EXPECT_NE(solved.find(message), std::string::npos) << solved;
  EXPECT_EQ(records[1]["solution"], "ipopt/solution.json");

  // Each name once in the progress line and once in the table, not in
  // lines of its own that repeat the table (SLSQP's message names ipopt too).
  int naming = 0;
  for (const std::string& line : lines(run.out))
    if (line.find("ipopt") != std::string::npos && line.rfind("wrote ", 0) != 0 && line != refused) ++naming;
  EXPECT_EQ(naming, 2) << run.out;
  EXPECT_EQ(run.out.find("ipopt: converged"), std::string::npos) << run.out;

  const std::vector<std::string> csv = lines(readText(out / "compare.csv"));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0], "solver,status,message,iterations,solve_seconds,objective,max_violation,resimulation_error");
  EXPECT_EQ(csv[1].rfind("nlopt-slsqp,refused,\"NLopt SLSQP: the problem is too large", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("ipopt,converged," + message + ",", 0), 0u) << csv[2];
}

TEST_F(Compare, WithoutSolversASolverThatRefusesTheProblemIsLeftOutSayingWhy) {
  // SLSQP refuses the 2001 variables; the other solvers converge, so the exit status is 0.
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"compare", kTrot, "--out", out.string()});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  const std::string left_out = lineStarting(run.out, "left out nlopt-slsqp: ");
  EXPECT_NE(left_out.find("too large for a dense solver"), std::string::npos) << run.out;
  EXPECT_EQ(lineStarting(run.out, "nlopt-slsqp "), "") << "a left-out solver has a row:\n" << run.out;
  const json records = readJson(out / "compare.json");
  ASSERT_EQ(records.size(), 3u) << records.dump(1);
  for (const json& record : records) {
    EXPECT_NE(record["solver"], "nlopt-slsqp");
    EXPECT_EQ(record["status"], "converged") << record.dump();
  }
  EXPECT_EQ(lines(readText(out / "compare.csv")).size(), 4u);
  EXPECT_FALSE(fs::exists(out / "nlopt-slsqp"));
}

TEST_F(Compare, WithoutSolversASolverThatRefusesTheSettingsIsLeftOutSayingWhy) {
  // solver.ipm is kleg-ipm's section: every other solver refuses it.
  const fs::path out = folder_ / "out";
  const RunResult run =
      launchKleg({"compare", scenario_, "--set", "solver.ipm.max_soc=2", "--out", out.string()});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  for (const char* solver : {"ceres", "ipopt", "nlopt-slsqp"}) {
    const std::string left_out = lineStarting(run.out, std::string("left out ") + solver + ": ");
    EXPECT_NE(left_out.find("solver.ipm.max_soc: the solver is " + std::string(solver) + ", which reads no solver.ipm"),
              std::string::npos)
        << run.out;
  }
  const json records = readJson(out / "compare.json");
  ASSERT_EQ(records.size(), 1u) << records.dump(1);
  EXPECT_EQ(records[0]["solver"], "kleg-ipm");
  EXPECT_TRUE(fs::exists(out / "kleg-ipm" / "solution.json"));
  EXPECT_FALSE(fs::exists(out / "ipopt"));
}

TEST_F(Compare, NamedSolversAreAllRunOrRefusedAsBefore) {
  // The first named solver refusing the settings stops the comparison before anything is solved.
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg(
      {"compare", scenario_, "--solvers", "ipopt,kleg-ipm", "--set", "solver.ipm.max_soc=2", "--out", out.string()});
  EXPECT_EQ(run.exit_status, 2) << run.output();
  EXPECT_NE(run.err.find("solver.ipm.max_soc"), std::string::npos) << run.err;
  EXPECT_EQ(run.out.find("left out"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Compare, EachSolversPlanIsWhatPlanWrites) {
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"compare", scenario_, "--solvers", "ipopt,ceres", "--out", out.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  for (const char* solver : {"ipopt", "ceres"})
    for (const char* file : kPlanFiles) EXPECT_TRUE(fs::exists(out / solver / file)) << solver << "/" << file;

  const fs::path planned = folder_ / "plan";
  const RunResult plan =
      launchKleg({"plan", scenario_, "--solver", "ceres", "--out", planned.string(), "--no-plots", "--quiet"});
  ASSERT_EQ(plan.exit_status, 0) << plan.output();
  const json from_compare = readJson(out / "ceres" / "solution.json");
  const json from_plan = readJson(planned / "solution.json");
  EXPECT_EQ(from_compare["solver"], "ceres");
  EXPECT_EQ(from_compare["iterations"], from_plan["iterations"]);
  EXPECT_EQ(from_compare["objective"], from_plan["objective"]);
  EXPECT_EQ(from_compare["com"], from_plan["com"]);
  EXPECT_EQ(readText(out / "ceres" / "trajectory.csv"), readText(planned / "trajectory.csv"));
  EXPECT_EQ(readText(out / "ceres" / "layout.json"), readText(planned / "layout.json"));
}

TEST_F(Compare, AReSimulationErrorAboveTheToleranceIsMarked) {
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"compare", scenario_, "--solvers", "ipopt,ceres", "--out", out.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const json records = readJson(out / "compare.json");
  ASSERT_EQ(records.size(), 2u);
  const double tolerance = 1e-6;  // solver.tolerance's default
  // Ipopt meets the dynamics rows exactly enough; Ceres' soft constraints
  // leave a per-row residue that the re-simulation accumulates.
  ASSERT_LE(records[0]["resimulation_error"].get<double>(), tolerance);
  ASSERT_GT(records[1]["resimulation_error"].get<double>(), tolerance);
  EXPECT_EQ(records[0]["resimulation_within_tolerance"], true);
  EXPECT_EQ(records[1]["resimulation_within_tolerance"], false);
  EXPECT_EQ(lineStarting(run.out, "ipopt ").find(" *"), std::string::npos) << run.out;
  EXPECT_NE(lineStarting(run.out, "ceres ").find(" *  "), std::string::npos) << run.out;
  EXPECT_NE(lineStarting(run.out, "* re-simulation error above solver.tolerance 1e-06"), "") << run.out;

  const RunResult alone = launchKleg({"compare", scenario_, "--solvers", "ipopt", "--out", out.string()});
  ASSERT_EQ(alone.exit_status, 0) << alone.output();
  EXPECT_EQ(alone.out.find("re-simulation error above"), std::string::npos) << alone.out;
}

TEST_F(Compare, ModelsAreSolvedWithOneSolverAndDrawnTogether) {
  const fs::path out = folder_ / "out";
  const fs::path record = folder_ / "arguments.txt";
  const RunResult run = launchKleg(
      {"compare", scenario_, "--models", "point_mass,centroidal", "--solvers", "ceres", "--out", out.string()},
      {-1, {"KLEG_PLOT_SCRIPT=" + recordingPlotScript(record, 0).string()}});
  ASSERT_EQ(run.exit_status, 0) << run.output();

  EXPECT_EQ(lineStarting(run.out, "model ").rfind("model        status", 0), 0u) << run.out;
  EXPECT_NE(lineStarting(run.out, "point_mass "), "") << run.out;
  EXPECT_NE(lineStarting(run.out, "centroidal "), "") << run.out;
  const json records = readJson(out / "compare.json");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["model"], "point_mass");
  EXPECT_EQ(records[1]["model"], "centroidal");
  for (const auto& r : records) {
    EXPECT_EQ(r["solver"], "ceres");
    EXPECT_EQ(r["status"], "converged");
    for (const char* key : {"message", "iterations", "solve_seconds", "objective", "max_violation", "resimulation_error"})
      EXPECT_TRUE(r.contains(key)) << key;
  }
  const std::vector<std::string> csv = lines(readText(out / "compare.csv"));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0], "model,status,message,iterations,solve_seconds,objective,max_violation,resimulation_error");
  EXPECT_EQ(csv[1].rfind("point_mass,converged,", 0), 0u) << csv[1];
  for (const char* model : {"point_mass", "centroidal"})
    for (const char* file : kPlanFiles) EXPECT_TRUE(fs::exists(out / model / file)) << model << "/" << file;

  // models --out OUT --labels point_mass,centroidal OUT/point_mass/solution.json OUT/centroidal/solution.json,
  // OUT being where the outputs are staged, the solutions already there.
  const std::vector<std::string> arguments = lines(readText(record));
  ASSERT_EQ(arguments.size(), 7u) << readText(record);
  EXPECT_EQ(arguments[0], "models");
  EXPECT_EQ(arguments[1], "--out");
  const std::string staged = arguments[2].substr(0, arguments[2].find('\t'));
  EXPECT_EQ(arguments[2], staged + "\texists");
  EXPECT_EQ(arguments[3], "--labels");
  EXPECT_EQ(arguments[4], "point_mass,centroidal");
  EXPECT_EQ(arguments[5], staged + "/point_mass/solution.json\texists");
  EXPECT_EQ(arguments[6], staged + "/centroidal/solution.json\texists");
  EXPECT_EQ(readText(out / "models.png"), "figure");
}

TEST_F(Compare, AFigureThatIsNotDrawnLeavesTheTableAndTheExitStatus) {
  const fs::path out = folder_ / "out";
  const fs::path record = folder_ / "arguments.txt";
  const std::string failing = "KLEG_PLOT_SCRIPT=" + recordingPlotScript(record, 2).string();
  const RunResult run =
      launchKleg({"compare", scenario_, "--models", "point_mass,centroidal", "--out", out.string()}, {-1, {failing}});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(run.err.find("kleg_plot.py: no such figure"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("the models figure was not drawn"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(record));
  EXPECT_FALSE(fs::exists(out / "models.png")) << "a figure kept from a run that failed";
  EXPECT_EQ(readJson(out / "compare.json").size(), 2u);
  EXPECT_TRUE(fs::exists(out / "centroidal" / "solution.json"));

  fs::remove(record);
  const RunResult skipped = launchKleg(
      {"compare", scenario_, "--models", "point_mass,centroidal", "--out", out.string(), "--no-plots"}, {-1, {failing}});
  EXPECT_EQ(skipped.exit_status, 0) << skipped.output();
  EXPECT_FALSE(fs::exists(record)) << "--no-plots ran the script";
  EXPECT_EQ(skipped.err, "");
}

TEST_F(Compare, SeveralSolversAndSeveralModelsAreRefused) {
  const fs::path out = folder_ / "out";
  const RunResult both =
      launchKleg({"compare", scenario_, "--models", "point_mass,centroidal", "--solvers", "ipopt,ceres", "--out",
                  out.string()});
  EXPECT_EQ(both.exit_status, 2) << both.output();
  EXPECT_NE(both.err.find("--solvers and --models"), std::string::npos) << both.err;
  EXPECT_EQ(both.out, "");
  EXPECT_FALSE(fs::exists(out));

  const RunResult unknown = launchKleg({"compare", scenario_, "--models", "point_mass,pointmass", "--out", out.string()});
  EXPECT_EQ(unknown.exit_status, 2) << unknown.output();
  EXPECT_EQ(unknown.err.rfind("kleg: --models: pointmass: unknown model", 0), 0u) << unknown.err;
  EXPECT_FALSE(fs::exists(out));

  // One model and several solvers: a solver comparison under that model.
  const RunResult one_model =
      launchKleg({"compare", scenario_, "--models", "point_mass", "--solvers", "ipopt,ceres", "--out", out.string()});
  ASSERT_EQ(one_model.exit_status, 0) << one_model.output();
  const json records = readJson(out / "compare.json");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1]["solver"], "ceres");
  for (const auto& r : records) EXPECT_EQ(r["model"], "point_mass");
  EXPECT_TRUE(fs::exists(out / "ceres" / "solution.json"));
  EXPECT_NE(one_model.out.find("point_mass model"), std::string::npos) << one_model.out;
}

}  // namespace
}  // namespace kleg::test
