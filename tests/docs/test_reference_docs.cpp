/// The reference documentation stays true to the code: no Markdown file
/// links outside the repository and every relative link (and anchor) it
/// makes resolves; every key a real plan writes is in docs/outputs.md, with
/// the per-knot and per-interval arrays where they really are; every key the
/// scenario loader accepts, every name it knows and the defaults it fills
/// are in docs/scenario.md; the complete example there is a valid scenario;
/// every subcommand, option and environment variable of the command line is
/// in docs/cli.md. A key added to the code and not to the docs fails here.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "kleg/core/output/output_folder.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/solve/solver_status.h"
#include "kleg/core/terrain/terrain_registry.h"
#include "kleg/core/terrain_pass/planner_catalogue.h"
#include "kleg/phases/gait_pattern.h"
#include "kleg/phases/phase_registry.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "docs/doc_reading.h"
#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;


// ---------------------------------------------------------------------------
// Markdown: fences, code spans, links, headings, sections, tables
// ---------------------------------------------------------------------------

/// The line without its `code spans`, which hold no links.
std::string withoutCodeSpans(const std::string& line) {
  static const std::regex span("`+[^`]*`+");
  return std::regex_replace(line, span, "code");
}

/// Every link and image target of the text: inline [text](target "title")
/// and reference definitions [name]: target, outside code.
std::vector<std::string> linkTargets(const std::string& markdown) {
  static const std::regex inline_link(R"re(\[[^\]]*\]\(\s*<?([^)\s>]*)>?(?:\s+"[^"]*")?\s*\))re");
  static const std::regex definition(R"re(^\s{0,3}\[[^\]]+\]:\s*<?([^\s>]+)>?)re");
  std::vector<std::string> targets;
  for (const std::string& raw : proseLines(markdown)) {
    const std::string line = withoutCodeSpans(raw);
    for (std::sregex_iterator it(line.begin(), line.end(), inline_link), end; it != end; ++it)
      targets.push_back((*it)[1]);
    std::smatch m;
    if (std::regex_search(line, m, definition)) targets.push_back(m[1]);
  }
  return targets;
}

/// The anchor GitHub gives a heading: lower case, punctuation dropped,
/// spaces to hyphens.
std::string slug(const std::string& heading) {
  std::string text;
  for (unsigned char c : heading) {
    if (c >= 0x80 || std::isalnum(c) || c == '-' || c == '_') text += static_cast<char>(std::tolower(c));
    else if (c == ' ') text += '-';
  }
  return text;
}

/// The anchors of a Markdown file's headings, with GitHub's -1, -2 for repeats.
std::set<std::string> anchors(const std::string& markdown) {
  static const std::regex heading(R"re(^#{1,6}\s+(.*?)\s*#*\s*$)re");
  std::set<std::string> found;
  std::map<std::string, int> seen;
  for (const std::string& line : proseLines(markdown)) {
    std::smatch m;
    if (!std::regex_match(line, m, heading)) continue;
    const std::string base = slug(m[1]);
    const int n = seen[base]++;
    found.insert(n == 0 ? base : base + "-" + std::to_string(n));
  }
  return found;
}

/// The `keys` in the first column of the section's tables.
std::set<std::string> firstColumnKeys(const std::vector<std::string>& body) {
  static const std::regex key("^`([^`]+)`$");
  std::set<std::string> keys;
  for (const std::string& line : body) {
    const std::vector<std::string> row = cells(line);
    std::smatch m;
    if (!row.empty() && std::regex_match(row[0], m, key)) keys.insert(m[1]);
  }
  return keys;
}

/// Whether `name` is written as code on its own: `name`.
bool documentsName(const std::string& markdown, const std::string& name) {
  return markdown.find("`" + name + "`") != std::string::npos;
}

/// Whether `name` is a word inside some code span (`{name, offset, size}`).
bool mentionsInCode(const std::string& markdown, const std::string& name) {
  static const std::regex span("`([^`\n]+)`");
  const std::regex word("(^|[^A-Za-z0-9_])" + name + "($|[^A-Za-z0-9_])");
  for (std::sregex_iterator it(markdown.begin(), markdown.end(), span), end; it != end; ++it)
    if (std::regex_search((*it)[1].str(), word)) return true;
  return false;
}

/// The Markdown files of the repository: every *.md below the root, not in
/// hidden folders or build trees.
std::vector<fs::path> markdownFiles() {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(kRoot); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& path = it->path();
    if (it->is_directory()) {
      const std::string name = path.filename().string();
      if (it->is_symlink() || (!name.empty() && name[0] == '.') || fs::exists(path / "CMakeCache.txt"))
        it.disable_recursion_pending();
      continue;
    }
    if (path.extension() == ".md") files.push_back(path);
  }
  return files;
}

bool isUrl(const std::string& target) {
  static const std::regex scheme("^[A-Za-z][A-Za-z0-9+.-]*:");
  return std::regex_search(target, scheme);
}

// ---------------------------------------------------------------------------
// What the code accepts, read from its sources
// ---------------------------------------------------------------------------

struct SourceKeys {
  std::set<std::string> keys;
  std::vector<std::string> unread;  ///< allowOnly calls whose keys the test cannot see
};

std::set<std::string> quotedNames(const std::string& text) {
  static const std::regex quoted("\"([A-Za-z_][A-Za-z0-9_]*)\"");
  std::set<std::string> names;
  for (std::sregex_iterator it(text.begin(), text.end(), quoted), end; it != end; ++it) names.insert((*it)[1]);
  return names;
}

/// Every key a `.allowOnly(...)` call under core/ and phases/ lets through:
/// a literal list, or a `keys{...}` vector of the same file grown from a
/// table of {"key", &PlannerSettings::field} entries.
SourceKeys scenarioKeysInSources() {
  static const std::regex literal_call(R"re(\.allowOnly\(\{([^}]*)\}\))re");
  static const std::regex any_call(R"re(\.allowOnly\(([^)]*)\))re");
  static const std::regex keys_vector(R"re(std::vector<std::string>\s+keys\{([^}]*)\})re");
  static const std::regex planner_entry(R"re(\{"(\w+)",\s*&PlannerSettings::\w+\})re");
  SourceKeys found;
  for (const char* layer : {"core", "phases"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / layer)) {
      if (entry.path().extension() != ".cpp") continue;
      const std::string text = readText(entry.path());
      for (std::sregex_iterator it(text.begin(), text.end(), literal_call), end; it != end; ++it)
        for (const std::string& key : quotedNames((*it)[1])) found.keys.insert(key);
      for (std::sregex_iterator it(text.begin(), text.end(), any_call), end; it != end; ++it) {
        const std::string argument = (*it)[1];
        if (!argument.empty() && argument[0] == '{') continue;
        std::smatch vector;
        if (argument == "keys" && std::regex_search(text, vector, keys_vector)) {
          for (const std::string& key : quotedNames(vector[1])) found.keys.insert(key);
          for (std::sregex_iterator e(text.begin(), text.end(), planner_entry), end; e != end; ++e)
            found.keys.insert((*e)[1]);
          continue;
        }
        found.unread.push_back(fs::relative(entry.path(), kRoot).string() + ": allowOnly(" + argument + ")");
      }
    }
  }
  return found;
}

/// Phase types that plugins under phases/plugins/ add: registry.add("name", ...).
std::set<std::string> pluginPhaseTypes() {
  static const std::regex add(R"re(registry\.add\(\s*"(\w+)")re");
  std::set<std::string> types;
  for (const auto& entry : fs::directory_iterator(kRoot / "phases" / "plugins")) {
    if (entry.path().extension() != ".cpp") continue;
    const std::string text = readText(entry.path());
    for (std::sregex_iterator it(text.begin(), text.end(), add), end; it != end; ++it) types.insert((*it)[1]);
  }
  return types;
}

// ---------------------------------------------------------------------------
// A real plan and a real comparison of a small scenario
// ---------------------------------------------------------------------------

class WrittenOutputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new fs::path(freshFolder("kleg_docs"));
    const fs::path scenario = *folder_ / "small.yaml";
    std::ofstream(scenario) << "name: small_trot\n" << smallTrot(0.05);
    plan_ = new RunResult(launchKleg({"plan", scenario.string(), "--out", (*folder_ / "plan").string(), "--no-plots",
                                      "--quiet"}));
    compare_ = new RunResult(launchKleg({"compare", scenario.string(), "--solvers", "ipopt", "--out",
                                         (*folder_ / "compare").string()}));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*folder_);
    delete folder_;
    delete plan_;
    delete compare_;
  }

  static fs::path* folder_;
  static RunResult* plan_;
  static RunResult* compare_;
};

fs::path* WrittenOutputs::folder_ = nullptr;
RunResult* WrittenOutputs::plan_ = nullptr;
RunResult* WrittenOutputs::compare_ = nullptr;

/// Every key of an object, and of the objects inside it (in objects and in
/// lists), with its dotted path.
void nestedKeys(const json& value, const std::string& path, std::vector<std::pair<std::string, std::string>>& out) {
  if (value.is_object()) {
    for (const auto& [key, child] : value.items()) {
      out.emplace_back(path.empty() ? key : path + "." + key, key);
      nestedKeys(child, path.empty() ? key : path + "." + key, out);
    }
  } else if (value.is_array() && !value.empty()) {
    nestedKeys(value.front(), path + "[]", out);
  }
}

// ---------------------------------------------------------------------------
// Links
// ---------------------------------------------------------------------------

TEST(ReferenceDocs, NoMarkdownFileLinksOutsideTheRepository) {
  const std::vector<fs::path> files = markdownFiles();
  ASSERT_GE(files.size(), 6u) << "README.md and docs/*.md were not found under " << kRoot;
  for (const fs::path& file : files) {
    const std::string text = readText(file);
    const std::string name = fs::relative(file, kRoot).string();
    EXPECT_EQ(text.find("../shared"), std::string::npos) << name << " refers to ../shared, which a clone has not";
    EXPECT_EQ(text.find("SPEC.md"), std::string::npos) << name << " refers to SPEC.md, which a clone has not";
    EXPECT_FALSE(std::regex_search(text, std::regex(R"re(\bSPEC\b)re")))
        << name << " refers to the SPEC, which a clone has not: link the docs/ page instead";
    for (const std::string& target : linkTargets(text)) {
      if (isUrl(target) || target.empty() || target[0] == '#') continue;
      const std::string path = target.substr(0, target.find('#'));
      if (path.empty()) continue;
      EXPECT_NE(path[0], '/') << name << " links to the absolute path " << target;
      const fs::path resolved = (file.parent_path() / path).lexically_normal();
      const std::string relative = resolved.lexically_relative(kRoot).string();
      EXPECT_FALSE(relative.empty() || relative.rfind("..", 0) == 0)
          << name << " links to " << target << ", outside the repository";
    }
  }
}

TEST(ReferenceDocs, NoSourceCommentCitesADocumentOutsideTheRepository) {
  const std::regex outside(R"re(\bSPEC\b|\.\./shared)re");
  int files = 0;
  for (const char* folder : {"core", "phases", "solvers", "tools", "tests"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder)) {
      const std::string extension = entry.path().extension().string();
      if (extension != ".h" && extension != ".cpp" && extension != ".py" && extension != ".sh") continue;
      if (entry.path().filename() == "test_reference_docs.cpp") continue;  // it names what it looks for
      ++files;
      EXPECT_FALSE(std::regex_search(readText(entry.path()), outside))
          << fs::relative(entry.path(), kRoot).string() << " cites a document a clone has not: cite docs/ instead";
    }
  }
  EXPECT_GT(files, 100);
}

TEST(ReferenceDocs, EveryRelativeLinkTargetExists) {
  std::vector<fs::path> files{kRoot / "README.md"};
  for (const auto& entry : fs::directory_iterator(kRoot / "docs"))
    if (entry.path().extension() == ".md") files.push_back(entry.path());
  ASSERT_GE(files.size(), 6u);
  int links = 0;
  for (const fs::path& file : files) {
    const std::string name = fs::relative(file, kRoot).string();
    for (const std::string& target : linkTargets(readText(file))) {
      if (isUrl(target)) continue;
      ++links;
      const std::size_t hash = target.find('#');
      const std::string path = target.substr(0, hash);
      const fs::path resolved = path.empty() ? file : (file.parent_path() / path).lexically_normal();
      if (!fs::exists(resolved)) {
        ADD_FAILURE() << name << " links to " << target << ": " << resolved << " does not exist";
        continue;
      }
      if (hash == std::string::npos || resolved.extension() != ".md") continue;
      const std::string anchor = target.substr(hash + 1);
      EXPECT_TRUE(anchors(readText(resolved)).count(anchor))
          << name << " links to " << target << ", but " << fs::relative(resolved, kRoot).string()
          << " has no heading with the anchor #" << anchor;
    }
  }
  EXPECT_GE(links, 30) << "the links of README.md and docs/*.md were not found";
}

// ---------------------------------------------------------------------------
// Outputs
// ---------------------------------------------------------------------------

TEST_F(WrittenOutputs, EverySolutionKeyIsInOutputsMd) {
  ASSERT_EQ(plan_->exit_status, 0) << plan_->output();
  const json solution = readJson(*folder_ / "plan" / "solution.json");
  const std::string doc = readDoc("docs/outputs.md");
  ASSERT_GE(solution.size(), 25u);
  for (const auto& [key, value] : solution.items())
    EXPECT_TRUE(documentsName(doc, key)) << "solution.json key `" << key << "` is not in docs/outputs.md";
  std::vector<std::pair<std::string, std::string>> nested;
  nestedKeys(solution, "", nested);
  for (const auto& [path, key] : nested)
    EXPECT_TRUE(mentionsInCode(doc, key)) << "solution.json key " << path << " is not in docs/outputs.md";
}

TEST_F(WrittenOutputs, PerKnotAndPerIntervalArraysAreWhereOutputsMdSays) {
  ASSERT_EQ(plan_->exit_status, 0) << plan_->output();
  const json solution = readJson(*folder_ / "plan" / "solution.json");
  const std::size_t N = solution["contact"].size();
  ASSERT_EQ(N, 20u);  // smallTrot at dt 0.05: 1 s
  std::set<std::string> per_knot, per_interval;
  for (const auto& [key, value] : solution.items()) {
    if (!value.is_array()) continue;
    if (value.size() == N + 1) per_knot.insert(key);
    if (value.size() == N) per_interval.insert(key);
  }
  const std::string doc = readDoc("docs/outputs.md");
  EXPECT_EQ(firstColumnKeys(section(doc, "### Per knot: N + 1 rows")), per_knot);
  EXPECT_EQ(firstColumnKeys(section(doc, "### Per interval: N rows")), per_interval);
  EXPECT_EQ(per_knot, (std::set<std::string>{"time", "com", "lin_mom", "ang_mom", "swing"}));
  EXPECT_EQ(per_interval, (std::set<std::string>{"contact", "force", "foot", "external_force"}));

  // The footholds' and the reference's keys are listed in their own sections.
  std::set<std::string> foothold_keys, reference_keys;
  for (const auto& [key, value] : solution["footholds"].front().items()) foothold_keys.insert(key);
  for (const auto& [key, value] : solution["reference"].items()) reference_keys.insert(key);
  EXPECT_EQ(firstColumnKeys(section(doc, "### Footholds")), foothold_keys);
  EXPECT_EQ(firstColumnKeys(section(doc, "### The reference")), reference_keys);
}

TEST_F(WrittenOutputs, EveryFileKeyAndColumnIsInOutputsMd) {
  ASSERT_EQ(plan_->exit_status, 0) << plan_->output();
  ASSERT_EQ(compare_->exit_status, 0) << compare_->output();
  const std::string doc = readDoc("docs/outputs.md");
  for (const fs::path& file : fs::directory_iterator(*folder_ / "plan"))
    EXPECT_TRUE(documentsName(doc, file.filename().string())) << file.filename() << " is not in docs/outputs.md";
  for (const fs::path& file : fs::directory_iterator(*folder_ / "compare"))
    EXPECT_TRUE(documentsName(doc, file.filename().string())) << file.filename() << " is not in docs/outputs.md";

  std::vector<std::pair<std::string, std::string>> keys;
  nestedKeys(readJson(*folder_ / "plan" / "layout.json"), "layout.json:", keys);
  nestedKeys(readJson(*folder_ / "compare" / "compare.json"), "compare.json:", keys);
  ASSERT_GE(keys.size(), 15u);
  for (const auto& [path, key] : keys) EXPECT_TRUE(mentionsInCode(doc, key)) << path << " is not in docs/outputs.md";

  // trajectory.csv: the fixed columns by name, a leg's columns as LF_….
  const std::vector<std::string> rows = lines(readText(*folder_ / "plan" / "trajectory.csv"));
  ASSERT_FALSE(rows.empty());
  std::stringstream header(rows.front());
  const std::set<std::string> legs{"LF", "RF", "LH", "RH"};
  for (std::string column; std::getline(header, column, ',');) {
    const std::string leg = column.substr(0, column.find('_'));
    const std::string documented = legs.count(leg) ? "LF" + column.substr(leg.size()) : column;
    EXPECT_TRUE(documentsName(doc, documented)) << "trajectory.csv column " << column << " is not in docs/outputs.md";
  }
  // compare.csv's header is quoted whole.
  EXPECT_TRUE(documentsName(doc, lines(readText(*folder_ / "compare" / "compare.csv")).front()));
}

// An output folder is replaced only when it holds nothing but kleg's own
// files (core/output/output_folder.h): a file the docs say kleg writes and
// the folder check does not know makes the next run into that folder fail.
TEST(ReferenceDocs, EveryFileTheDocsSayKlegWritesIsOneItMayReplace) {
  const std::regex file_table_row("^\\| (`[^|]+)\\|"), figure("(?:^|[\\s`*])([a-z_]+\\.png)\\b"),
      file_name("`([a-z_]+\\.(json|csv|txt|png|gif|html))`");
  std::set<std::string> written;
  std::istringstream outputs(readDoc("docs/outputs.md"));
  for (std::string line; std::getline(outputs, line);) {
    std::smatch row;
    if (!std::regex_search(line, row, file_table_row)) continue;
    const std::string cell = row[1];
    for (std::sregex_iterator it(cell.begin(), cell.end(), file_name), end; it != end; ++it) written.insert((*it)[1]);
  }
  for (const char* doc : {"docs/outputs.md", "docs/cli.md", "docs/simulate.md"}) {
    const std::string text = readDoc(doc);
    for (std::sregex_iterator it(text.begin(), text.end(), figure), end; it != end; ++it) written.insert((*it)[1]);
  }
  for (const char* expected : {"solution.json", "joints.csv", "joints.png", "mpc_tracking.png", "simulate.png"})
    EXPECT_TRUE(written.count(expected)) << expected << " is not read from the docs";
  for (const std::string& name : written) EXPECT_TRUE(isOutputFileName(name)) << name;
}

TEST(ReferenceDocs, EveryStatusValueIsInOutputsMd) {
  const std::string doc = readDoc("docs/outputs.md");
  const std::set<std::string> listed = firstColumnKeys(section(doc, "## Status values and exit statuses"));
  for (SolverStatus status : {SolverStatus::kConverged, SolverStatus::kAcceptable, SolverStatus::kMaxIterations,
                              SolverStatus::kInfeasible, SolverStatus::kDiverged, SolverStatus::kError,
                              SolverStatus::kTimeLimit})
    EXPECT_TRUE(listed.count(statusName(status))) << "status " << statusName(status) << " is not in docs/outputs.md";
}

// ---------------------------------------------------------------------------
// Scenario
// ---------------------------------------------------------------------------

TEST(ReferenceDocs, EveryScenarioKeyIsInScenarioMd) {
  const SourceKeys found = scenarioKeysInSources();
  for (const std::string& call : found.unread)
    ADD_FAILURE() << call << ": the test cannot read which keys this call allows; write them as a literal list";
  // The extraction must see the keys of every section, or it proves nothing.
  for (const char* known : {"robot", "mass", "legs", "nominal", "gravity", "no_go", "circle", "polygon", "force",
                            "start", "com_xy", "dt", "pattern", "order", "settle", "k", "enabled", "max_ground_cells",
                            "body_clearance", "hessian", "verbose", "wavelength", "resolution", "steps", "leg", "apex"})
    EXPECT_TRUE(found.keys.count(known)) << "the key " << known << " was not found in the sources";
  const std::string doc = readDoc("docs/scenario.md");
  for (const std::string& key : found.keys)
    EXPECT_TRUE(documentsName(doc, key)) << "the scenario key `" << key << "` is not in docs/scenario.md";
}

TEST(ReferenceDocs, EveryScenarioKeyArchitectureMdNamesIsInScenarioMd) {
  const std::string scenario = readDoc("docs/scenario.md");
  const std::set<std::string> sections = firstColumnKeys(section(scenario, "## Top level"));
  ASSERT_TRUE(sections.count("task") && sections.count("solver")) << "docs/scenario.md's top-level table was not read";
  // The heading of each section: "## task", "## planner (the terrain pass)".
  std::map<std::string, std::string> headings;
  for (const std::string& line : proseLines(scenario))
    for (const std::string& name : sections)
      if (line == "## " + name || line.rfind("## " + name + " (", 0) == 0) headings[name] = line;
  static const std::regex dotted(R"re(`([a-z_]+)\.([a-z_]+)[^`]*`)re");
  const std::string architecture = readDoc("docs/architecture.md");
  int named = 0;
  for (std::sregex_iterator it(architecture.begin(), architecture.end(), dotted), end; it != end; ++it) {
    const std::string first = (*it)[1], key = (*it)[2];
    static const std::regex file(R"re(`\w+\.(h|cpp|py|md|json|csv|html|txt|yaml|png|gif)`)re");
    // A file (`solver.h`) or a module (`kleg.plan`), not a scenario key.
    if (!headings.count(first) || std::regex_match((*it)[0].str(), file)) continue;
    ++named;
    EXPECT_TRUE(firstColumnKeys(section(scenario, headings[first])).count(key))
        << "docs/architecture.md names " << (*it)[0] << ", which is not a key of " << headings[first]
        << " in docs/scenario.md";
  }
  EXPECT_GE(named, 3) << "the scenario keys of docs/architecture.md were not found";
}

TEST(ReferenceDocs, EveryNameTheLoaderKnowsIsInScenarioMd) {
  const std::string doc = readDoc("docs/scenario.md");
  // Types named test_* are the ones other tests register when they share
  // this process (a sharded run): not the loader's.
  const auto registeredByATest = [](const std::string& type) { return type.rfind("test_", 0) == 0; };
  for (const std::string& type : terrainTypes())
    EXPECT_TRUE(registeredByATest(type) || documentsName(doc, type))
        << "terrain type " << type << " is not in docs/scenario.md";
  for (const auto& entry : PhaseRegistry::instance().entries())
    EXPECT_TRUE(registeredByATest(entry.type) || documentsName(doc, entry.type))
        << "phase type " << entry.type << " is not in docs/scenario.md";
  for (const std::string& type : pluginPhaseTypes())
    EXPECT_TRUE(documentsName(doc, type)) << "plugin phase type " << type << " is not in docs/scenario.md";
  for (const std::string& name : terrainPassPlanners())
    EXPECT_TRUE(documentsName(doc, name)) << "planner " << name << " is not in docs/scenario.md";
  for (const std::string& name : solverNames())
    EXPECT_TRUE(documentsName(doc, name)) << "solver " << name << " is not in docs/scenario.md";

  // Each gait pattern with the legs it fits, in the patterns table.
  std::map<std::string, std::string> fits;
  for (const std::string& line : section(doc, "### Generated patterns")) {
    const std::vector<std::string> row = cells(line);
    if (row.size() >= 2 && row[0].size() > 2 && row[0].front() == '`') fits[row[0].substr(1, row[0].size() - 2)] = row[1];
  }
  for (const GaitPatternInfo& pattern : gaitPatterns()) {
    const auto row = fits.find(pattern.name);
    if (row == fits.end()) {
      ADD_FAILURE() << "gait pattern " << pattern.name << " is not in the patterns table of docs/scenario.md";
      continue;
    }
    const std::string expected = pattern.legs == "any" ? "any K" : pattern.legs == "even" ? "any even K"
                                                                                            : "K = " + pattern.legs;
    EXPECT_EQ(row->second.rfind(expected, 0), 0u)
        << "docs/scenario.md says " << pattern.name << " fits '" << row->second << "', the code: " << expected;
  }
}

/// The number in a table cell ("250 000", "1e-4"), or NaN.
double cellNumber(std::string cell) {
  cell.erase(std::remove(cell.begin(), cell.end(), ' '), cell.end());
  if (cell.empty()) return std::nan("");
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  return *end == '\0' ? value : std::nan("");
}

/// Whether the row of `key` in the section lists `value` in one of its cells.
bool listsDefault(const std::vector<std::string>& body, const std::string& key, double value) {
  for (const std::string& line : body) {
    const std::vector<std::string> row = cells(line);
    if (row.empty() || row[0] != "`" + key + "`") continue;
    for (std::size_t c = 1; c < row.size(); ++c)
      if (std::abs(cellNumber(row[c]) - value) <= 1e-12 * std::abs(value)) return true;
  }
  return false;
}

TEST(ReferenceDocs, DocumentedDefaultsAreTheCodes) {
  const std::string doc = readDoc("docs/scenario.md");
  const Robot robot;
  const Environment environment;
  const Weights weights;
  const PlannerSettings planner;
  const SolverOptions solver;
  const std::vector<std::tuple<std::string, std::string, double>> defaults = {
      {"## robot", "swing_height", robot.swing_height},
      {"## robot", "swing_clearance", robot.swing_clearance},
      {"## environment", "gravity", environment.gravity},
      {"## environment", "friction", environment.friction},
      {"## weights", "k", weights.k},
      {"## weights", "F", weights.F},
      {"## weights", "S", weights.S},
      {"## weights", "swing", weights.swing},
      {"## planner (the terrain pass)", "time_limit", planner.time_limit},
      {"## planner (the terrain pass)", "seed", planner.seed},
      {"## planner (the terrain pass)", "max_body_slope", planner.max_body_slope},
      {"## planner (the terrain pass)", "max_foothold_slope", planner.max_foothold_slope},
      {"## planner (the terrain pass)", "step_reach_share", planner.step_reach_share},
      {"## planner (the terrain pass)", "body_clearance", planner.body_clearance},
      {"## planner (the terrain pass)", "foot_clearance", planner.foot_clearance},
      {"## planner (the terrain pass)", "area_margin", planner.area_margin},
      {"## planner (the terrain pass)", "max_detour", planner.max_detour},
      {"## planner (the terrain pass)", "max_ground_cells", planner.max_ground_cells},
      {"## planner (the terrain pass)", "stone_margin", planner.stone_margin},
      {"## solver", "max_iterations", solver.max_iterations},
      {"## solver", "tolerance", solver.tolerance},
      {"### Generated patterns", "settle", sourceConstant("phases/gait_pattern.cpp", "kDefaultSettle")},
      {"### Generated patterns", "cycles", sourceConstant("phases/gait_pattern.cpp", "kDefaultCycles")},
  };
  for (const auto& [title, key, value] : defaults) {
    const std::vector<std::string> body = section(doc, title);
    ASSERT_FALSE(body.empty()) << "docs/scenario.md has no section " << title;
    EXPECT_TRUE(listsDefault(body, key, value))
        << "docs/scenario.md, " << title << ": the row of `" << key << "` does not give the default " << value;
  }
  // The names that are defaults.
  EXPECT_NE(doc.find("| `name` | text | | `" + solver.name + "` |"), std::string::npos)
      << "docs/scenario.md does not give solver.name's default " << solver.name;
  EXPECT_NE(doc.find("| `planner` | text | | `" + planner.planner + "` |"), std::string::npos)
      << "docs/scenario.md does not give planner.planner's default " << planner.planner;
}

/// Every `name` a pattern's first group captures in the text, in order.
std::vector<std::string> captured(const std::string& text, const std::regex& pattern) {
  std::vector<std::string> names;
  for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it) names.push_back((*it)[1]);
  return names;
}

TEST(ReferenceDocs, EveryPlaceThatNamesTheDefaultSolverNamesTheCodes) {
  const std::string name = SolverOptions{}.name;
  // scenario.md: the top-level table's `solver` row and the solver table's `name` row.
  const std::string scenario = readDoc("docs/scenario.md");
  EXPECT_EQ(captured(scenario, std::regex(R"re(\| `solver` \| mapping \|[^\n]*default: `([\w-]+)` \|)re")),
            std::vector<std::string>{name})
      << "docs/scenario.md's top-level table does not give the default solver " << name;
  // README.md: the paragraph on the default and the solvers table's row marked "the default".
  const std::string readme = readDoc("README.md");
  EXPECT_EQ(captured(readme, std::regex(R"re(\*\*The default solver\*\* is `([\w-]+)`)re")),
            std::vector<std::string>{name})
      << "README.md does not say that the default solver is " << name;
  EXPECT_EQ(captured(readme, std::regex(R"re(\n\| `([\w-]+)` \|[^\n]*\| the default\b)re")),
            std::vector<std::string>{name})
      << "README.md's solvers table marks another row as the default";
  EXPECT_EQ(readme.find("Ipopt stays the default"), std::string::npos);
  // solvers.md: the section on the default.
  const std::vector<std::string> body = section(readDoc("docs/solvers.md"), "## Which solver is the default");
  ASSERT_FALSE(body.empty()) << "docs/solvers.md has no section '## Which solver is the default'";
  std::string first;
  for (const std::string& line : body)
    if (first.empty() && !line.empty()) first = line;
  EXPECT_EQ(first.rfind("`" + name + "` is the default", 0), 0u) << "docs/solvers.md: " << first;
}

TEST(ReferenceDocs, TheCompleteExampleIsAValidScenario) {
  std::string yaml;
  bool inside = false;
  for (const std::string& line : lines(readDoc("docs/scenario.md"))) {
    if (!inside && line == "## A complete example") inside = true;
    else if (inside && line == "```yaml") yaml = "\n";
    else if (inside && !yaml.empty() && line == "```") break;
    else if (inside && !yaml.empty()) yaml += line + "\n";
  }
  ASSERT_GT(yaml.size(), 500u) << "no ```yaml block under '## A complete example' in docs/scenario.md";
  const auto scenario = std::make_shared<const Scenario>(
      loadScenario(ConfigNode::loadString(yaml, (kRoot / "docs" / "scenario.md").string())));
  EXPECT_TRUE(scenario->planner.enabled);
  const PlanningProblem problem = assemble(scenario);  // the terrain pass finds a path
  EXPECT_GT(problem.problem.variableCount(), 0);
  // Every top-level section but plugins is in it.
  for (const char* key : {"name", "robot", "environment", "task", "gait", "weights", "planner", "solver"})
    EXPECT_NE(yaml.find("\n" + std::string(key) + ":"), std::string::npos) << key;
}

// ---------------------------------------------------------------------------
// Command line
// ---------------------------------------------------------------------------

TEST(ReferenceDocs, EveryCommandOptionAndVariableIsInCliMd) {
  const std::string doc = readDoc("docs/cli.md");
  // Each command declares its options in its own file.
  std::string sources;
  for (const auto& entry : fs::directory_iterator(kRoot / "tools" / "kleg"))
    if (entry.path().extension() == ".cpp") sources += readText(entry.path());
  static const std::regex subcommand(R"re(add_subcommand\(\s*"(\w+)")re");
  static const std::regex option(
      R"re((?:add_option|add_option_function<[\w:]+>|add_flag|add_flag_callback|set_version_flag)\(\s*"!?(--[\w-]+)")re");
  int subcommands = 0, options = 0;
  for (std::sregex_iterator it(sources.begin(), sources.end(), subcommand), end; it != end; ++it, ++subcommands)
    EXPECT_NE(doc.find("\n## kleg " + (*it)[1].str() + "\n"), std::string::npos)
        << "docs/cli.md has no section '## kleg " << (*it)[1] << "'";
  for (std::sregex_iterator it(sources.begin(), sources.end(), option), end; it != end; ++it, ++options)
    EXPECT_TRUE(std::regex_search(doc, std::regex("`" + (*it)[1].str() + "[` ]")))
        << "the option " << (*it)[1] << " is not in docs/cli.md";
  EXPECT_EQ(subcommands, 11);
  EXPECT_GE(options, 10);

  static const std::regex getenv_call(R"re(getenv\(\s*"(\w+)"\s*\))re");
  int variables = 0;
  for (const auto& entry : fs::directory_iterator(kRoot / "tools" / "kleg")) {
    const std::string text = readText(entry.path());
    for (std::sregex_iterator it(text.begin(), text.end(), getenv_call), end; it != end; ++it, ++variables)
      EXPECT_TRUE(documentsName(doc, (*it)[1])) << "the environment variable " << (*it)[1] << " is not in docs/cli.md";
  }
  EXPECT_GE(variables, 2);
}

// ---------------------------------------------------------------------------
// The helpers themselves
// ---------------------------------------------------------------------------

TEST(ReferenceDocs, HelpersSeeLinksAnchorsSectionsAndKeys) {
  const std::string text =
      "# Top\n"
      "See [a](docs/a.md#the-b-section), ![img](x.png \"title\") and `[not](a/link.md)`.\n"
      "```\n[inside](fence.md)\n# not a heading\n```\n"
      "[ref]: ../outside.md\n"
      "## The B section\n"
      "| key | what |\n|---|---|\n| `alpha` | 1e-4 |\n| `beta` | 250 000 |\n"
      "### Sub\n| `gamma` | x |\n"
      "## Overrides with --set\n"
      "## planner (the terrain pass)\n"
      "## Top\n";
  EXPECT_EQ(linkTargets(text), (std::vector<std::string>{"docs/a.md#the-b-section", "x.png", "../outside.md"}));
  EXPECT_EQ(anchors(text), (std::set<std::string>{"top", "the-b-section", "sub", "overrides-with---set",
                                                  "planner-the-terrain-pass", "top-1"}));
  const std::vector<std::string> b = section(text, "## The B section");
  EXPECT_EQ(firstColumnKeys(b), (std::set<std::string>{"alpha", "beta", "gamma"}));
  EXPECT_TRUE(listsDefault(b, "alpha", 1e-4));
  EXPECT_TRUE(listsDefault(b, "beta", 250000));
  EXPECT_FALSE(listsDefault(b, "gamma", 0.0));
  EXPECT_TRUE(mentionsInCode("`{name, offset, size}`", "offset"));
  EXPECT_FALSE(mentionsInCode("`{name, offsets}`", "offset"));
}

}  // namespace
}  // namespace kleg::test
