/// An output folder is replaced whole (core/output/output_folder.h): after a
/// second run into it, two runs at once, a file-size limit, or a signal at any
/// step of the write, it holds one run's complete outputs, never a mix, and
/// the next run leaves no temporaries. Tests run as root, which file
/// permissions do not stop, so writes are made to fail by a file-size limit
/// (RLIMIT_FSIZE binds root too), by a regular file in the way, or by running
/// the child as nobody.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "kleg/core/output/output_folder.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

const std::string kTrot = (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string();
const char* const kPlanFiles[] = {"solution.json", "trajectory.csv", "summary.txt", "layout.json"};

/// The trot on a coarse grid: a plan in a fraction of a second. Two grids
/// give two plans whose files differ in every one of them.
std::vector<std::string> planTrot(const fs::path& out, const std::string& dt = "0.05") {
  return {"plan", kTrot, "--out", out.string(), "--no-plots", "--quiet", "--set", "gait.dt=" + dt};
}

using Snapshot = std::map<std::string, std::string>;  ///< path in the folder → contents

Snapshot snapshot(const fs::path& folder) {
  Snapshot files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (!entry.is_directory()) files[entry.path().lexically_relative(folder).string()] = readText(entry);
  return files;
}

/// "" when the files are one plan's, complete; else what is wrong.
std::string planProblem(const Snapshot& files) {
  if (files.size() != std::size(kPlanFiles)) return std::to_string(files.size()) + " files";
  for (const char* name : kPlanFiles)
    if (!files.count(name)) return std::string("no ") + name;
  try {
    const auto solution = nlohmann::json::parse(files.at("solution.json"));
    const auto layout = nlohmann::json::parse(files.at("layout.json"));
    const std::size_t knots = solution.at("time").size();
    if (lines(files.at("trajectory.csv")).size() != knots + 1) return "trajectory.csv of another plan";
    if (files.at("summary.txt").find(" " + std::to_string(knots - 1) + " intervals") == std::string::npos)
      return "summary.txt of another plan";
    if (layout.at("variable_count") != solution.at("problem").at("variables")) return "layout.json of another plan";
  } catch (const std::exception& e) {
    return std::string("unreadable: ") + e.what();
  }
  return "";
}

/// What a run left in `scratch` beside the output folder `out` and inside it.
std::vector<std::string> leftovers(const fs::path& scratch, const fs::path& out) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(scratch))
    if (entry.path() != out) found.push_back(entry.path().string());
  if (fs::is_directory(out))
    for (const auto& entry : fs::directory_iterator(out)) {
      const std::string name = entry.path().filename().string();
      if (std::find(std::begin(kPlanFiles), std::end(kPlanFiles), name) == std::end(kPlanFiles))
        found.push_back(entry.path().string());
    }
  return found;
}

TEST(OutputFolder, CommitReplacesTheWholeFolder) {
  const fs::path scratch = freshFolder("kleg_output_folder");
  const fs::path out = scratch / "out";
  fs::create_directory(out);
  std::ofstream(out / "solution.json") << "old";
  std::ofstream(out / "com.png") << "an old figure";
  {
    OutputFolder folder(out.string());
    folder.write("solution.json", "new");
    EXPECT_EQ(readText(out / "solution.json"), "old") << "written before the commit";
    EXPECT_EQ(folder.commit(), std::vector<std::string>{(out / "solution.json").string()});
  }
  EXPECT_EQ(snapshot(out), (Snapshot{{"solution.json", "new"}}));
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
  fs::remove_all(scratch);
}

TEST(OutputFolder, UncommittedLeavesThePreviousOutputs) {
  const fs::path scratch = freshFolder("kleg_output_folder");
  const fs::path out = scratch / "out";
  fs::create_directory(out);
  std::ofstream(out / "solution.json") << "old";
  {
    OutputFolder folder(out.string());
    folder.write("solution.json", "new");
    folder.write("summary.txt", "new");
  }
  EXPECT_EQ(snapshot(out), (Snapshot{{"solution.json", "old"}}));
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
  fs::remove_all(scratch);
}

TEST(OutputFolder, KeepOnlyWrittenDropsWhatOthersAdded) {
  const fs::path scratch = freshFolder("kleg_output_folder");
  const fs::path out = scratch / "out";
  OutputFolder folder(out.string());
  folder.write("solution.json", "new");
  std::ofstream(fs::path(folder.staging()) / "com.png") << "half a figure";
  folder.keepOnlyWritten();
  folder.commit();
  EXPECT_EQ(snapshot(out), (Snapshot{{"solution.json", "new"}}));
  fs::remove_all(scratch);
}

TEST(OutputFolder, RemovesWhatKilledWritersLeft) {
  const fs::path scratch = freshFolder("kleg_output_folder");
  const fs::path out = scratch / "out";
  for (const char* left : {".out.kleg-new-99999", ".out.kleg-old-12"}) {
    fs::create_directory(scratch / left);
    std::ofstream(scratch / left / "solution.json") << "a killed run's";
  }
  std::ofstream(scratch / ".out.kleg-lock");
  fs::create_directory(scratch / ".out.kleg-newer-1");  // not one of ours
  {
    OutputFolder folder(out.string());
    folder.write("solution.json", "new");
    folder.commit();
  }
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{(scratch / ".out.kleg-newer-1").string()});
  fs::remove_all(scratch);
}

TEST(OutputFolder, RefusesFoldersItMustNotReplace) {
  const fs::path scratch = freshFolder("kleg_output_folder");
  std::ofstream(scratch / "file") << "a regular file";
  fs::create_directory(scratch / "notes");
  std::ofstream(scratch / "notes" / "mine.txt") << "mine";
  for (const fs::path& bad : {scratch / "file", scratch / "file" / "out", scratch / "notes", fs::current_path(),
                              fs::current_path().parent_path(), fs::path("/")}) {
    SCOPED_TRACE(bad.string());
    try {
      checkOutputFolder(bad.string());
      ADD_FAILURE() << "accepted";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(OutputFolder{(scratch / "notes").string()}, OutputError);
  EXPECT_EQ(readText(scratch / "notes" / "mine.txt"), "mine");
  EXPECT_EQ(readText(scratch / "file"), "a regular file");
  EXPECT_NO_THROW(checkOutputFolder((scratch / "new" / "out").string()));
  EXPECT_FALSE(fs::exists(scratch / "new")) << "a check creates nothing";
  fs::remove_all(scratch);
}

TEST(OutputFolder, SubfoldersHoldPlansAndAForeignOneIsRefused) {
  const fs::path scratch = freshFolder("kleg_output_folder");
  const fs::path out = scratch / "out";
  {
    OutputFolder folder(out.string());
    folder.write("compare.json", "[]");
    folder.write("ipopt/solution.json", "{}");
    folder.write("ipopt/summary.txt", "text");
    // What a figure drew beside them and a failed drawing leaves behind.
    std::ofstream(folder.staging() + "/models.png") << "half";
    fs::create_directory(folder.staging() + "/ceres");
    std::ofstream(folder.staging() + "/ceres/com.png") << "half";
    folder.keepOnlyWritten();
    const std::vector<std::string> paths = folder.commit();
    EXPECT_EQ(paths, (std::vector<std::string>{out.string() + "/compare.json", out.string() + "/ipopt/solution.json",
                                               out.string() + "/ipopt/summary.txt"}));
  }
  EXPECT_EQ(readText(out / "ipopt" / "solution.json"), "{}");
  EXPECT_FALSE(fs::exists(out / "models.png"));
  EXPECT_FALSE(fs::exists(out / "ceres"));
  EXPECT_NO_THROW(checkOutputFolder(out.string()));  // kleg's own subfolder

  std::ofstream(out / "ipopt" / "mine.txt") << "mine";
  try {
    checkOutputFolder(out.string());
    ADD_FAILURE() << "accepted";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("it holds ipopt/mine.txt"), std::string::npos) << e.what();
  }
  fs::remove(out / "ipopt" / "mine.txt");
  fs::create_directory(out / "empty");
  EXPECT_THROW(checkOutputFolder(out.string()), OutputError) << "an empty folder kleg did not make";
  fs::remove_all(scratch);
}

TEST(OutputFolder, KnowsTheNamesKlegWrites) {
  for (const char* name : {"solution.json", "plan.gif", "compare.csv", "layout.png", "solution.json.tmp.123",
                           ".com.k3j_x9.png"})
    EXPECT_TRUE(isOutputFileName(name)) << name;
  for (const char* name : {"notes.txt", "solution.json.bak", "solution.json.tmp.", ".com.png", "com.png.tmp.1x"})
    EXPECT_FALSE(isOutputFileName(name)) << name;
}

TEST(AtomicOutputs, SecondPlanReplacesTheFirstWholeAndLeavesNothingBeside) {
  const fs::path scratch = freshFolder("kleg_atomic");
  const fs::path out = scratch / "out";
  ASSERT_EQ(launchKleg(planTrot(out, "0.1")).exit_status, 0);
  std::ofstream(out / "com.png") << "a figure of the first plan";
  const RunResult run = launchKleg(planTrot(out));
  ASSERT_EQ(run.exit_status, 0) << run.how() << run.out << run.err;
  const Snapshot files = snapshot(out);
  EXPECT_EQ(planProblem(files), "");
  EXPECT_EQ(nlohmann::json::parse(files.at("solution.json")).at("dt"), 0.05);
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
  for (const char* name : kPlanFiles) EXPECT_NE(run.out.find("wrote " + (out / name).string()), std::string::npos);
  fs::remove_all(scratch);
}

/// `kleg compare` and `kleg inspect --out` replace the folder the same way.
TEST(AtomicOutputs, CompareAndInspectReplaceTheFolderWhole) {
  const fs::path scratch = freshFolder("kleg_atomic");
  const fs::path out = scratch / "out";
  ASSERT_EQ(launchKleg(planTrot(out, "0.1")).exit_status, 0);
  const RunResult compare =
      launchKleg({"compare", kTrot, "--solvers", "ipopt", "--out", out.string(), "--set", "gait.dt=0.1"});
  ASSERT_EQ(compare.exit_status, 0) << compare.how() << compare.err;
  Snapshot files = snapshot(out);
  EXPECT_EQ(files.size(), 6u);  // the tables and the plan of the one solver
  EXPECT_EQ(nlohmann::json::parse(files.at("compare.json")).size(), 1u);
  EXPECT_EQ(lines(files.at("compare.csv")).size(), 2u);
  for (const char* name : kPlanFiles) EXPECT_TRUE(files.count(std::string("ipopt/") + name)) << name;
  // A comparison replaces one with subfolders as well.
  const RunResult again =
      launchKleg({"compare", kTrot, "--solvers", "ceres", "--out", out.string(), "--set", "gait.dt=0.1"});
  ASSERT_EQ(again.exit_status, 0) << again.how() << again.err;
  files = snapshot(out);
  EXPECT_EQ(files.size(), 6u);
  EXPECT_TRUE(files.count("ceres/solution.json"));
  EXPECT_FALSE(fs::exists(out / "ipopt"));
  const RunResult inspect = launchKleg({"inspect", kTrot, "--out", out.string(), "--no-plots", "--set", "gait.dt=0.1"});
  ASSERT_EQ(inspect.exit_status, 0) << inspect.how() << inspect.err;
  files = snapshot(out);
  EXPECT_EQ(files.size(), 1u);
  EXPECT_TRUE(files.count("layout.json"));
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
  fs::remove_all(scratch);
}

/// Checked before the scenario is solved: exit 2, one line naming the path,
/// nothing printed on stdout, nothing written.
void expectRefusedBeforeSolving(const RunResult& run, const fs::path& named) {
  EXPECT_TRUE(run.exited) << run.how();
  EXPECT_EQ(run.exit_status, 2) << run.out << run.err;
  ASSERT_EQ(lines(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find(named.string()), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "") << "solved before the output folder was checked";
}

TEST(AtomicOutputs, OutputFolderInTheWayIsReportedBeforeSolving) {
  const fs::path scratch = freshFolder("kleg_atomic");
  std::ofstream(scratch / "file") << "a regular file";
  for (const fs::path& out : {scratch / "file", scratch / "file" / "out"}) {
    SCOPED_TRACE(out.string());
    expectRefusedBeforeSolving(launchKleg(planTrot(out)), out);
    expectRefusedBeforeSolving(launchKleg({"compare", kTrot, "--solvers", "ipopt", "--out", out.string()}), out);
    expectRefusedBeforeSolving(launchKleg({"inspect", kTrot, "--out", out.string(), "--no-plots"}), out);
  }
  EXPECT_EQ(readText(scratch / "file"), "a regular file");
  EXPECT_EQ(leftovers(scratch, scratch / "file"), std::vector<std::string>{});
  fs::remove_all(scratch);
}

TEST(AtomicOutputs, ReadOnlyOutputFolderIsReportedBeforeSolving) {
  const fs::path scratch = freshFolder("kleg_atomic");
  const fs::path out = scratch / "out";
  ASSERT_EQ(launchKleg(planTrot(out)).exit_status, 0);
  const Snapshot before = snapshot(out);
  RunOptions nobody;
  nobody.as_nobody = true;
  // A read-only folder to replace, and a writable one inside a read-only parent.
  fs::permissions(scratch, fs::perms::all);
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                           fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  expectRefusedBeforeSolving(launchKleg(planTrot(out), nobody), out);
  fs::permissions(out, fs::perms::all);
  fs::permissions(scratch, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                               fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  expectRefusedBeforeSolving(launchKleg(planTrot(out), nobody), out);
  expectRefusedBeforeSolving(launchKleg(planTrot(scratch / "new"), nobody), scratch / "new");
  fs::permissions(scratch, fs::perms::owner_all);
  EXPECT_EQ(snapshot(out), before);
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
  fs::remove_all(scratch);
}

/// A plan whose files cannot all be written: the limit lets the smaller files
/// through and stops the larger solution.json part-way, or stops the first.
/// With SIGXFSZ ignored the write fails and kleg says so in one line; at its
/// default the signal kills kleg. Either way the previous plan stays whole,
/// and the next run leaves no temporaries.
TEST(AtomicOutputs, FileSizeLimitKeepsThePreviousPlan) {
  const fs::path scratch = freshFolder("kleg_atomic");
  const fs::path out = scratch / "out";
  ASSERT_EQ(launchKleg(planTrot(scratch / "sizes")).exit_status, 0);
  const Snapshot sizes = snapshot(scratch / "sizes");
  fs::remove_all(scratch / "sizes");
  ASSERT_EQ(launchKleg(planTrot(out, "0.1")).exit_status, 0);
  const Snapshot before = snapshot(out);
  ASSERT_EQ(planProblem(before), "");
  long long others = 0;
  for (const char* name : {"trajectory.csv", "summary.txt", "layout.json"})
    others = std::max(others, static_cast<long long>(sizes.at(name).size()));
  // Past every other file, short of solution.json, the last one written.
  const long long between = others + 1;
  ASSERT_LT(between, static_cast<long long>(sizes.at("solution.json").size()))
      << "solution.json is no longer the largest output; pick another limit";
  const long long tiny = 1024;
  for (const bool default_sigxfsz : {false, true})
    for (const long long limit : {between, tiny}) {
      SCOPED_TRACE((default_sigxfsz ? "SIGXFSZ default, " : "SIGXFSZ ignored, ") + std::to_string(limit) + " bytes");
      RunOptions options;
      options.file_size_limit = limit;
      options.default_sigxfsz = default_sigxfsz;
      const RunResult run = launchKleg(planTrot(out), options);
      if (default_sigxfsz) {
        EXPECT_EQ(run.signal, SIGXFSZ) << run.how() << run.err;
      } else {
        EXPECT_TRUE(run.exited) << run.how();
        EXPECT_EQ(run.exit_status, 2) << "a failed write must not report success";
        EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
        EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
      }
      EXPECT_EQ(snapshot(out), before);
    }
  const RunResult next = launchKleg(planTrot(out));
  ASSERT_EQ(next.exit_status, 0) << next.how() << next.err;
  EXPECT_EQ(planProblem(snapshot(out)), "");
  EXPECT_NE(snapshot(out), before);
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
  fs::remove_all(scratch);
}

/// The writer stops (KLEG_TEST_OUTPUT_FAULT) at its k-th step, for every k
/// until a run gets past its last step, each run on another grid than the
/// one before: the folder always holds the previous plan or the new one.
TEST(AtomicOutputs, SignalAtEveryStepLeavesOnePlanWhole) {
  constexpr int kMostSteps = 30;
  const fs::path scratch = freshFolder("kleg_atomic");
  const fs::path out = scratch / "out";
  ASSERT_EQ(launchKleg(planTrot(out, "0.2")).exit_status, 0);
  for (const int signal : {SIGKILL, SIGTERM}) {
    int step = 1;
    for (; step <= kMostSteps; ++step) {
      SCOPED_TRACE("signal " + std::to_string(signal) + " at step " + std::to_string(step));
      const Snapshot before = snapshot(out);
      const std::string dt =
          nlohmann::json::parse(before.at("solution.json")).at("dt").get<double>() == 0.2 ? "0.1" : "0.2";
      RunOptions options;
      options.environment = {"KLEG_TEST_OUTPUT_FAULT=" + std::to_string(step) + ":" + std::to_string(signal)};
      const RunResult run = launchKleg(planTrot(out, dt), options);
      const Snapshot after = snapshot(out);
      ASSERT_EQ(planProblem(after), "") << run.how();
      const double written = nlohmann::json::parse(after.at("solution.json")).at("dt").get<double>();
      if (run.exited) {
        EXPECT_EQ(run.exit_status, 0) << run.err;
        EXPECT_EQ(written, std::stod(dt));
        break;  // past the writer's last step
      }
      EXPECT_EQ(run.signal, signal);
      EXPECT_TRUE(after == before || written == std::stod(dt));
    }
    EXPECT_GT(step, 8) << "the writer has fewer steps than expected";
    EXPECT_LE(step, kMostSteps) << "never got past the writer's last step";
  }
  ASSERT_EQ(launchKleg(planTrot(out)).exit_status, 0);
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
  fs::remove_all(scratch);
}

/// The first writer pauses with its files staged and the lock held; the
/// second must wait for it, so the second's plan is the one left.
TEST(AtomicOutputs, ConcurrentPlansTakeTurns) {
  const fs::path scratch = freshFolder("kleg_atomic");
  const fs::path out = scratch / "out";
  ASSERT_EQ(launchKleg(planTrot(out, "0.1")).exit_status, 0);
  RunOptions pause;
  pause.environment = {"KLEG_TEST_OUTPUT_FAULT=7:-1500"};  // after the four files
  const Started first = startKleg(planTrot(out, "0.05"), pause);
  const fs::path staged = scratch / (".out.kleg-new-" + std::to_string(first.pid));
  for (int k = 0; k < 1000 && !fs::exists(staged / "layout.json"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(fs::exists(staged / "layout.json")) << "the first run never staged its files";
  const RunResult second = launchKleg(planTrot(out, "0.1"));
  const RunResult first_run = finishKleg(first);
  EXPECT_EQ(first_run.exit_status, 0) << first_run.how() << first_run.err;
  EXPECT_EQ(second.exit_status, 0) << second.how() << second.err;
  const Snapshot after = snapshot(out);
  ASSERT_EQ(planProblem(after), "");
  EXPECT_EQ(nlohmann::json::parse(after.at("solution.json")).at("dt"), 0.1) << "the second run did not wait";
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});

  // And started together, a few times: one of them whole, nothing beside.
  for (int round = 0; round < 3; ++round) {
    const Started a = startKleg(planTrot(out, "0.05")), b = startKleg(planTrot(out, "0.1"));
    EXPECT_EQ(finishKleg(a).exit_status, 0);
    EXPECT_EQ(finishKleg(b).exit_status, 0);
    EXPECT_EQ(planProblem(snapshot(out)), "");
    EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
  }
  fs::remove_all(scratch);
}

TEST(AtomicOutputs, FiguresThatFailAreNotKept) {
  const fs::path scratch = freshFolder("kleg_atomic");
  const fs::path out = scratch / "out";
  const fs::path python = fakePython(freshFolder("kleg_fake_python"), "exit 1");
  std::vector<std::string> arguments = planTrot(out);
  arguments.erase(std::find(arguments.begin(), arguments.end(), "--no-plots"));
  const RunResult run = launchKleg(arguments, {-1, {"KLEG_PYTHON=" + python.string()}});
  EXPECT_EQ(run.exit_status, 0) << run.how() << run.err;
  // The viewer page needs no Python: it is kept, the matplotlib figures are not.
  Snapshot files = snapshot(out);
  EXPECT_EQ(files.erase("plan.html"), 1u);
  EXPECT_EQ(planProblem(files), "");
  fs::remove(out / "plan.html");
  EXPECT_EQ(leftovers(scratch, out), std::vector<std::string>{});
  fs::remove_all(python.parent_path());
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace kleg::test
