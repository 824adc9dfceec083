/// Outputs are written whole or not at all (core/atomic_file.h): a write that
/// fails leaves an existing solution.json as it was and no temporary files.
/// Tests run as root, which file permissions do not stop, so writes are made
/// to fail by a folder whose parent is a regular file and by a file-size
/// limit (RLIMIT_FSIZE), which binds root too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kleg/core/output/atomic_file.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

const std::string kTrot = (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string();
const std::string kOldContent = "{\"status\": \"the previous run\"}\n";

/// The trot on a coarse grid: a plan in a fraction of a second.
std::vector<std::string> planTrot(const fs::path& out) {
  return {"plan", kTrot, "--out", out.string(), "--no-plots", "--quiet", "--set", "gait.dt=0.05"};
}

std::vector<std::string> temporaryFiles(const fs::path& folder) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.path().filename().string().find(".tmp.") != std::string::npos) found.push_back(entry.path().string());
  return found;
}

TEST(AtomicFile, WritesTheWholeFile) {
  const fs::path folder = freshFolder("kleg_atomic");
  writeFileAtomically((folder / "a.json").string(), "first");
  writeFileAtomically((folder / "a.json").string(), "second");
  EXPECT_EQ(readText(folder / "a.json"), "second");
  EXPECT_TRUE(temporaryFiles(folder).empty());
  fs::remove_all(folder);
}

TEST(AtomicFile, FailsWhenTheFolderIsAFile) {
  const fs::path folder = freshFolder("kleg_atomic");
  std::ofstream(folder / "not_a_folder") << "a regular file";
  EXPECT_THROW(writeFileAtomically((folder / "not_a_folder" / "solution.json").string(), "{}"), std::runtime_error);
  EXPECT_THROW(makeDirectories((folder / "not_a_folder" / "out").string()), std::runtime_error);
  EXPECT_EQ(readText(folder / "not_a_folder"), "a regular file");
  EXPECT_TRUE(temporaryFiles(folder).empty());
  fs::remove_all(folder);
}

TEST(AtomicOutputs, PlanLeavesNoTemporaryFiles) {
  const fs::path folder = freshFolder("kleg_atomic");
  const RunResult run = launchKleg(planTrot(folder / "out"));
  ASSERT_EQ(run.exit_status, 0) << run.how() << run.out << run.err;
  for (const char* name : {"solution.json", "trajectory.csv", "summary.txt", "layout.json"})
    EXPECT_TRUE(fs::exists(folder / "out" / name)) << name;
  EXPECT_TRUE(temporaryFiles(folder).empty()) << temporaryFiles(folder).front();
  fs::remove_all(folder);
}

TEST(AtomicOutputs, OutputFolderUnderARegularFile) {
  const fs::path folder = freshFolder("kleg_atomic");
  std::ofstream(folder / "file") << "a regular file";
  const RunResult run = launchKleg(planTrot(folder / "file" / "out"));
  EXPECT_TRUE(run.exited) << run.how();
  EXPECT_EQ(run.exit_status, 2) << run.out << run.err;
  EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find((folder / "file").string()), std::string::npos) << run.err;
  EXPECT_EQ(readText(folder / "file"), "a regular file");
  EXPECT_TRUE(temporaryFiles(folder).empty());
  fs::remove_all(folder);
}

/// A plan whose solution.json cannot be written in full: the limit lets the
/// smaller files through and stops the larger solution.json part-way. The
/// solution.json of the previous run must survive unchanged.
TEST(AtomicOutputs, FailedWriteKeepsThePreviousSolution) {
  const fs::path folder = freshFolder("kleg_atomic");
  const fs::path out = folder / "out";
  ASSERT_EQ(launchKleg(planTrot(out)).exit_status, 0);
  const auto solution_size = static_cast<long long>(fs::file_size(out / "solution.json"));
  long long others = 0;
  for (const char* name : {"trajectory.csv", "summary.txt", "layout.json"})
    others = std::max(others, static_cast<long long>(fs::file_size(out / name)));

  // Past every other file, short of solution.json: only its write fails.
  const long long between = others + 1;
  ASSERT_LT(between, solution_size) << "solution.json is no longer the largest output; pick another limit";
  // Short of every file: the first write fails, solution.json is not reached.
  const long long tiny = 1024;
  for (const long long limit : {between, tiny}) {
    SCOPED_TRACE("file size limit " + std::to_string(limit) + " bytes");
    { std::ofstream(out / "solution.json") << kOldContent; }
    RunOptions options;
    options.file_size_limit = limit;
    const RunResult run = launchKleg(planTrot(out), options);
    EXPECT_TRUE(run.exited) << run.how();
    EXPECT_NE(run.exit_status, 0) << "a failed write must not report success";
    EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
    if (limit == between) {
      EXPECT_NE(run.err.find("solution.json"), std::string::npos) << run.err;
    }
    EXPECT_EQ(readText(out / "solution.json"), kOldContent);
    EXPECT_TRUE(temporaryFiles(folder).empty()) << temporaryFiles(folder).front();
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace kleg::test
