/// The console transcripts of the docs are what the build prints now. A
/// transcript is a ```console block whose first line is `$ kleg ...`; its
/// command is run (in a folder where examples/ and tests/ are the
/// repository's), and every line it shows must be a line of the output:
/// the same text, except the seconds a run takes; a line ending in "…"
/// is a line's beginning, and a line of "…" alone stands for lines left out.
/// The excerpt of solution.json in docs/outputs.md is held to a real plan
/// of the default example the same way.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "docs/doc_reading.h"
#include "support/run_kleg.h"
#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

struct Transcript {
  std::string where;                  ///< "docs/cli.md:71"
  std::vector<std::string> command;   ///< the arguments after `kleg`
  std::vector<std::string> shown;     ///< the lines under the command
};

std::vector<Transcript> transcripts(const std::string& relative) {
  std::vector<Transcript> found;
  const std::vector<std::string> text = lines(readDoc(relative));
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != "```console") continue;
    Transcript transcript;
    transcript.where = relative + ":" + std::to_string(i + 2);
    std::size_t end = i + 1;
    for (; end < text.size() && text[end] != "```"; ++end) transcript.shown.push_back(text[end]);
    i = end;
    if (transcript.shown.empty() || transcript.shown.front().rfind("$ kleg ", 0) != 0) {
      ADD_FAILURE() << transcript.where << ": a console block must start with `$ kleg ...`";
      continue;
    }
    std::istringstream words(transcript.shown.front().substr(7));
    for (std::string word; words >> word;) transcript.command.push_back(word);
    transcript.shown.erase(transcript.shown.begin());
    found.push_back(transcript);
  }
  return found;
}

/// A line with the seconds a run takes replaced, and a `kleg compare`
/// table row's columns joined by one space, so that only what a run
/// repeats is compared.
std::string comparable(const std::string& line) {
  static const std::regex seconds(R"re(\b(in|setup) \d+\.\d+ s\b)re");
  static const std::regex compare_row(
      R"re(^(\S+) +(converged|acceptable|max_iterations|infeasible|diverged|error|time_limit|refused) +(\d+|-) +\d+\.\d+ +(.*)$)re");
  static const std::regex spaces(" {2,}");
  std::smatch m;
  if (std::regex_match(line, m, compare_row))
    return m[1].str() + " " + m[2].str() + " " + m[3].str() + " <seconds> " + std::regex_replace(m[4].str(), spaces, " ");
  return std::regex_replace(line, seconds, "$1 <seconds> s");
}

/// Whether the output has the shown line (its beginning, when it ends in "…").
bool shows(const std::vector<std::string>& output, const std::string& shown) {
  const std::string ellipsis = "…";
  const bool beginning = shown.size() >= ellipsis.size() &&
                         shown.compare(shown.size() - ellipsis.size(), ellipsis.size(), ellipsis) == 0;
  const std::string wanted = comparable(beginning ? shown.substr(0, shown.size() - ellipsis.size()) : shown);
  for (const std::string& line : output) {
    const std::string have = comparable(line);
    if (beginning ? have.rfind(wanted, 0) == 0 : have == wanted) return true;
  }
  return false;
}

/// A folder whose examples/ and tests/ are the repository's, the current
/// folder while it lives.
class ExampleFolder {
 public:
  ExampleFolder() : folder_(freshFolder("kleg_transcripts")), previous_(fs::current_path()) {
    fs::create_directory_symlink(kRoot / "examples", folder_ / "examples");
    fs::create_directory_symlink(kRoot / "tests", folder_ / "tests");
    fs::current_path(folder_);
  }
  ~ExampleFolder() {
    fs::current_path(previous_);
    fs::remove_all(folder_);
  }
  ExampleFolder(const ExampleFolder&) = delete;
  ExampleFolder& operator=(const ExampleFolder&) = delete;

 private:
  fs::path folder_, previous_;
};

void expectTranscriptsHold(const std::string& relative, std::size_t at_least) {
  const std::vector<Transcript> found = transcripts(relative);
  EXPECT_GE(found.size(), at_least) << "the console blocks of " << relative << " were not found";
  const ExampleFolder folder;
  for (const Transcript& transcript : found) {
    const RunResult run = launchKleg(transcript.command);
    ASSERT_TRUE(run.exited) << transcript.where << ": " << run.how();
    const std::vector<std::string> output = lines(run.output());
    for (const std::string& shown : transcript.shown) {
      const std::size_t text = shown.find_first_not_of(' ');
      if (text == std::string::npos || shown.substr(text) == "…") continue;
      EXPECT_TRUE(shows(output, shown)) << transcript.where << " shows\n  " << shown
                                        << "\nwhich the command no longer prints; it prints:\n" << run.output();
    }
  }
}

TEST(Transcripts, CliMdTranscriptsAreWhatTheCommandsPrint) { expectTranscriptsHold("docs/cli.md", 5); }

TEST(Transcripts, ReadmeAndOtherDocsTranscriptsAreWhatTheCommandsPrint) {
  for (const char* relative : {"README.md", "docs/outputs.md", "docs/scenario.md", "docs/architecture.md",
                               "docs/model.md", "docs/solvers.md", "docs/python.md"})
    expectTranscriptsHold(relative, 0);
}

TEST(Transcripts, ComparisonIgnoresOnlySecondsAndColumnWidths) {
  const std::vector<std::string> output{
      "kleg-ipm: converged after 3 iterations in 0.039 s, objective 242.2859273, max violation 9.570e-08",
      "kleg-ipm     converged            3     0.0363        242.2859273    9.570e-08   2.177e-07    kleg-ipm: optimal",
      "  dynamics, phase 2 stance, t = 1.45 s: 0.325 m (c_z)"};
  EXPECT_TRUE(shows(output, "kleg-ipm: converged after 3 iterations in 1.5 s, objective 242.2859273, max violation 9.570e-08"));
  EXPECT_FALSE(shows(output, "kleg-ipm: converged after 5 iterations in 0.039 s, objective 242.2859273, max violation 9.570e-08"));
  EXPECT_FALSE(shows(output, "kleg-ipm: converged after 3 iterations in 0.039 s, objective 242.285927, max violation 9.570e-08"));
  EXPECT_TRUE(shows(output, "kleg-ipm  converged  3  0.0060  242.2859273  9.570e-08  2.177e-07  kleg-ipm: optimal"));
  EXPECT_TRUE(shows(output, "kleg-ipm  converged  3  0.0060  242.2859273  9.570e-08  2.177e-07  kleg-ipm: …"));
  EXPECT_FALSE(shows(output, "kleg-ipm  converged  3  0.0060  242.2859273  9.570e-08  2.177e-07  Ipopt: optimal"));
  EXPECT_FALSE(shows(output, "  dynamics, phase 2 stance, t = 1.5 s: 0.325 m (c_z)"));  // not a run's seconds
}

/// The value of `"key": value` in the excerpt, as written; empty if absent.
std::string excerptValue(const std::string& excerpt, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(excerpt, m, std::regex("\n \"" + key + "\": (\"[^\"]*\"|[^,\n]+),?\n"))) return "";
  return m[1];
}

/// Whether `value` rounds to the number written, at the digits written.
bool roundsTo(double value, const std::string& written) {
  const std::size_t point = written.find('.');
  const int decimals = point == std::string::npos ? 0 : static_cast<int>(written.size() - point - 1);
  return std::abs(value - std::stod(written)) <= 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9);
}

TEST(Transcripts, OutputsMdExcerptIsThePlanOfTheDefaultExample) {
  std::string excerpt;
  bool inside = false;
  for (const std::string& line : lines(readDoc("docs/outputs.md"))) {
    if (line == "### An excerpt") inside = true;
    else if (inside && line == "```json") excerpt = "\n";
    else if (inside && !excerpt.empty() && line == "```") break;
    else if (inside && !excerpt.empty()) excerpt += line + "\n";
  }
  ASSERT_GT(excerpt.size(), 500u) << "no ```json block under '### An excerpt' in docs/outputs.md";
  const fs::path folder = freshFolder("kleg_excerpt");
  const RunResult run = launchKleg({"plan", (kRoot / "examples/quadruped_trot.yaml").string(), "--out",
                                    (folder / "out").string(), "--no-plots", "--quiet"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const nlohmann::json solution = readJson(folder / "out" / "solution.json");
  fs::remove_all(folder);
  for (const char* key : {"solver", "status", "message", "scenario"})
    EXPECT_EQ(excerptValue(excerpt, key), solution[key].dump()) << "docs/outputs.md's excerpt, " << key;
  EXPECT_EQ(excerptValue(excerpt, "iterations"), solution["iterations"].dump());
  const std::string objective = excerptValue(excerpt, "objective");
  ASSERT_FALSE(objective.empty());
  EXPECT_TRUE(roundsTo(solution["objective"], objective))
      << "docs/outputs.md's excerpt gives the objective " << objective << ", a plan " << solution["objective"];
}

}  // namespace
}  // namespace kleg::test
