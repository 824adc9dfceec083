/// An output is never one of its command's inputs: every command that writes
/// refuses, with one line naming both paths and before it writes or solves
/// anything, an output file that is an input (the same path, a symlink or a
/// hard link to it) and an output folder that holds one.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

class OutputsNotInputs : public SmallTrotFolder {
 protected:
  /// A folder of kleg plan's outputs.
  fs::path plan(const std::string& name) {
    const fs::path out = folder_ / name;
    const RunResult run = launchKleg({"plan", scenario_, "--quiet", "--no-plots", "--out", out.string()});
    EXPECT_EQ(run.exit_status, 0) << run.output();
    return out;
  }

  /// `arguments` exits 2 with exactly `message` and leaves `kept` as it was.
  static void expectRefused(const std::vector<std::string>& arguments, const std::string& message,
                            const fs::path& kept) {
    const std::string before = readText(kept);
    const RunResult run = launchKleg(arguments);
    EXPECT_EQ(run.exit_status, 2) << arguments[0] << ": " << run.output();
    EXPECT_EQ(run.err, "kleg: " + message + "\n") << arguments[0];
    EXPECT_EQ(run.out.find("kleg plan"), std::string::npos) << "it began to plan: " << run.out;
    EXPECT_EQ(readText(kept), before) << kept << " changed";
  }
};

TEST_F(OutputsNotInputs, ViewRefusesAPageThatIsTheSolution) {
  const std::string solution = (plan("a") / "solution.json").string();
  expectRefused({"view", solution, "--out", solution}, "cannot write " + solution + ": it is the input " + solution,
                solution);

  const fs::path symlink = folder_ / "link.html";
  fs::create_symlink(solution, symlink);
  expectRefused({"view", solution, "--out", symlink.string()},
                "cannot write " + symlink.string() + ": it is the input " + solution, solution);
  EXPECT_TRUE(fs::is_symlink(symlink));

  const fs::path hard = folder_ / "hard.html";
  fs::create_hard_link(solution, hard);
  expectRefused({"view", solution, "--out", hard.string()},
                "cannot write " + hard.string() + ": it is the input " + solution, solution);

  // The second of several, and the default page when the solution is named plan.html.
  const std::string other = (plan("b") / "solution.json").string();
  expectRefused({"view", other, solution, "--out", solution},
                "cannot write " + solution + ": it is the input " + solution, solution);
  const fs::path named = folder_ / "b" / "plan.html";
  fs::copy_file(solution, named);
  expectRefused({"view", named.string()}, "cannot write " + named.string() + ": it is the input " + named.string(),
                named);
}

TEST_F(OutputsNotInputs, EveryFolderCommandRefusesAFolderHoldingTheScenario) {
  const std::string out = folder_.string();
  const std::string message = "cannot write outputs to " + out + ": it holds the input " + scenario_ +
                              ", which they would replace";
  for (const std::string command : {"plan", "compare", "mpc", "inspect"})
    expectRefused({command, scenario_, "--out", out}, message, scenario_);
  // Through a symlink to the folder, and a folder above it.
  const fs::path link = folder_.parent_path() / (folder_.filename().string() + "-link");
  fs::create_directory_symlink(folder_, link);
  expectRefused({"plan", scenario_, "--out", link.string()},
                "cannot write outputs to " + link.string() + ": it holds the input " + scenario_ +
                    ", which they would replace",
                scenario_);
  fs::remove(link);
}

TEST_F(OutputsNotInputs, AScenarioNamedLikeAnOutputIsNotReplaced) {
  // A folder of kleg's own names passes the foreign-file check: only this one refuses.
  const fs::path out = plan("a");
  const fs::path scenario = out / "summary.txt";
  fs::copy_file(scenario_, scenario, fs::copy_options::overwrite_existing);
  for (const std::string command : {"plan", "compare", "mpc", "inspect"})
    expectRefused({command, scenario.string(), "--out", out.string()},
                  "cannot write outputs to " + out.string() + ": it holds the input " + scenario.string() +
                      ", which they would replace",
                  scenario);
}

TEST_F(OutputsNotInputs, AHardLinkToTheScenarioInTheFolderIsRefused) {
  const fs::path out = plan("a");
  fs::remove(out / "summary.txt");
  fs::create_hard_link(scenario_, out / "summary.txt");
  expectRefused({"plan", scenario_, "--out", out.string()},
                "cannot write outputs to " + out.string() + ": it holds " + out.string() +
                    "/summary.txt, a hard link to the input " + scenario_ + ", which they would replace",
                scenario_);
}

TEST_F(OutputsNotInputs, AHeightmapInTheFolderIsRefusedOnceTheScenarioNamesIt) {
  const fs::path out = plan("a");
  const fs::path heightmap = out / "trajectory.csv";
  {
    std::ofstream grid(heightmap);
    for (int row = 0; row < 40; ++row)
      for (int col = 0; col < 40; ++col) grid << (col ? "," : "") << "0" << (col == 39 ? "\n" : "");
  }
  const std::string terrain = "environment.terrain={type: heightmap, file: a/trajectory.csv, resolution: 0.1, "
                              "origin: [-1.5, -2.0]}";
  const std::string pass = "planner.enabled=true";  // a heightmap is followed through the terrain pass
  expectRefused({"plan", scenario_, "--set", terrain, "--set", pass, "--out", out.string()},
                "cannot write outputs to " + out.string() + ": it holds the input " + folder_.string() +
                    "/a/trajectory.csv, which they would replace",
                heightmap);
  // Elsewhere it plans.
  const RunResult run = launchKleg({"plan", scenario_, "--quiet", "--no-plots", "--set", terrain, "--set", pass,
                                    "--out", (folder_ / "b").string()});
  EXPECT_EQ(run.exit_status, 0) << run.output();
}

TEST_F(OutputsNotInputs, PlotRefusesAFigureThatIsAnInput) {
  const fs::path out = plan("a");
  const std::string solution = (out / "solution.json").string();
  const fs::path link = out / "side_view.png";
  fs::create_hard_link(solution, link);
  expectRefused({"plot", solution}, "cannot write " + link.string() + ": it is the input " + solution, solution);
  EXPECT_FALSE(fs::exists(out / "com.png"));
  EXPECT_FALSE(fs::exists(out / "plan.html"));
  fs::remove(link);

  // A solution named like a figure, drawn beside itself.
  const fs::path named = folder_ / "b" / "com.png";
  fs::create_directory(named.parent_path());
  fs::copy_file(solution, named);
  expectRefused({"plot", named.string()}, "cannot write " + named.string() + ": it is the input " + named.string(),
                named);
  // layout.json beside the solution is an input too; plot writes layout.png, not it.
  const RunResult run = launchKleg({"plot", solution, "--out", out.string()});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_TRUE(fs::exists(out / "layout.png"));
}

}  // namespace
}  // namespace kleg::test
