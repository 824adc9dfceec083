/// The limits tables of docs/scenario.md ("## Size limits") and README.md
/// ("### Limits") give the numbers core/input/limits.h (and the few limits
/// kept beside the code they guard) holds: every row of each table is
/// checked, and a row the test does not know fails until it is given its
/// constants here.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "docs/doc_reading.h"
#include "kleg/core/input/limits.h"
#include "kleg/core/scenario/scenario.h"

namespace kleg::test {
namespace {

/// A whole number as the docs write it: "1000", "16 000", "4 194 304".
std::string grouped(double value) {
  std::string digits = std::to_string(std::llround(value));
  if (digits.size() <= 4) return digits;
  for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3) digits.insert(static_cast<std::size_t>(at), " ");
  return digits;
}

/// A size in bytes as the docs write it: "64 MiB".
std::string mebibytes(double bytes) { return grouped(bytes / (1 << 20)) + " MiB"; }

/// A power of ten with its leading digit as the docs write it: "10⁹", "5·10⁶".
std::string powerOfTen(double value) {
  static const char* const kSuperscripts[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  const int exponent = static_cast<int>(std::floor(std::log10(value)));
  const long long lead = std::llround(value / std::pow(10.0, exponent));
  std::string power = "10";
  for (char digit : std::to_string(exponent)) power += kSuperscripts[digit - '0'];
  return lead == 1 ? power : std::to_string(lead) + "·" + power;
}

/// The rows of the section's table number `table` (0: the first), below
/// its header: first cell → second cell.
std::map<std::string, std::string> tableRows(const std::string& doc, const std::string& title, int table) {
  std::map<std::string, std::string> rows;
  int row_number = 0;
  for (const std::string& line : section(doc, title)) {
    const std::vector<std::string> row = cells(line);
    if (row.empty() && row_number > 0) {  // a table ended
      if (table-- == 0) break;
      row_number = 0;
    }
    if (row.size() >= 2 && ++row_number > 2 && table == 0) rows[row[0]] = row[1];  // rows 1 and 2: the header
  }
  return rows;
}

/// Every row of the table is a row the test knows, each of its value
/// cells holds every text the code's constants give, and the reverse.
void expectRows(const std::string& file, const std::string& title, int table,
                const std::map<std::string, std::vector<std::string>>& expected) {
  const std::map<std::string, std::string> rows = tableRows(readDoc(file), title, table);
  ASSERT_FALSE(rows.empty()) << file << " has no table under " << title;
  for (const auto& [label, value] : rows) {
    const auto known = expected.find(label);
    if (known == expected.end()) {
      ADD_FAILURE() << file << ", " << title << ": the row '" << label << "' is not checked against the code";
      continue;
    }
    for (const std::string& text : known->second)
      EXPECT_NE(value.find(text), std::string::npos)
          << file << ", " << title << ", row '" << label << "': '" << value << "' does not give the code's " << text;
  }
  for (const auto& [label, texts] : expected)
    EXPECT_TRUE(rows.count(label)) << file << ", " << title << " has no row '" << label << "'";
}

const double kSide = std::sqrt(static_cast<double>(limits::kGridSamples));
const std::string kGrid = grouped(limits::kGridSamples) + " (" + grouped(kSide) + " × " + grouped(kSide) + ")";

TEST(LimitsDocs, ScenarioMdSizeLimitsAreTheCodes) {
  const double pgm_side = sourceConstant("core/terrain/height_grid_file.cpp", "kMaxPgmSide");
  const double largest_integer = sourceConstant("core/input/config_node.cpp", "kLargestInteger");
  const double slsqp_variables = sourceConstant("solvers/nlopt/nlopt_slsqp_solver.h", "kMaxVariables");
  const double slsqp_entries = sourceConstant("solvers/nlopt/nlopt_slsqp_solver.h", "kMaxJacobianEntries");
  ASSERT_FALSE(std::isnan(pgm_side) || std::isnan(largest_integer) || std::isnan(slsqp_variables) ||
               std::isnan(slsqp_entries));
  expectRows("docs/scenario.md", "## Size limits", 0,
             {
                 {"intervals N = T/Δt", {"at most " + grouped(limits::kIntervals)}},
                 {"decision variables, 9(N + 1) + 3 per leg on the ground per interval",
                  {"at most " + grouped(limits::kVariables)}},
                 {"a pattern's phases, 2 + `cycles` × its steps per cycle (× 2 with a positive `stance`)",
                  {"at most " + grouped(limits::kPhases)}},
                 {"any whole number", {"at most " + powerOfTen(largest_integer)}},
                 {"a leg's name", {"1 to " + grouped(limits::kLegName) + " characters"}},
                 {"heightmap samples", {"2 × 2 to " + kGrid}},
                 {"heightmap file", {"at most " + mebibytes(limits::kHeightmapBytes), "at most " + grouped(pgm_side)}},
                 {"URDF or SRDF file", {"at most " + mebibytes(limits::kRobotFileBytes)}},
                 {"terrain-pass ground cells (2.5 cm)",
                  {"default " + grouped(static_cast<double>(PlannerSettings{}.max_ground_cells))}},
                 {"`nlopt-slsqp`",
                  {"at most " + grouped(slsqp_variables) + " variables", powerOfTen(slsqp_entries) + " dense"}},
             });
}

TEST(LimitsDocs, ScenarioMdHeightmapParagraphGivesTheCodesLimits) {
  const std::string doc = readDoc("docs/scenario.md");
  EXPECT_NE(doc.find("most " + kGrid + " of them, in a file of at most " + mebibytes(limits::kHeightmapBytes)),
            std::string::npos)
      << "docs/scenario.md's heightmap paragraph does not give " << kGrid << " samples and "
      << mebibytes(limits::kHeightmapBytes);
}

TEST(LimitsDocs, ReadmeLimitsAreTheCodes) {
  const double solution_depth = sourceConstant("tools/kleg/viewer_page.cpp", "kDeepestNesting");
  ASSERT_FALSE(std::isnan(solution_depth));
  expectRows("README.md", "### Limits", 0,
             {
                 {"scenario file, `--set` value",
                  {mebibytes(limits::kScenarioBytes), "nested " + grouped(limits::kYamlDepth) + " deep"}},
                 {"heightmap file", {mebibytes(limits::kHeightmapBytes), kGrid + " samples"}},
                 {"`solution.json` read by `kleg view` and `kleg plot`",
                  {mebibytes(limits::kSolutionBytes), "nested " + grouped(solution_depth) + " deep"}},
                 {"a robot's files that `kleg view` puts in its page",
                  {"the URDF " + mebibytes(limits::kRobotFileBytes), "each mesh file " + mebibytes(limits::kMeshBytes),
                   "all of them " + mebibytes(limits::kMeshesBytes), grouped(limits::kMeshFiles) + " files"}},
                 {"legs", {grouped(limits::kLegs)}},
                 {"a leg's name", {grouped(limits::kLegName) + " characters"}},
                 {"phases", {grouped(limits::kPhases)}},
                 {"pushes (`environment.external_force`)", {grouped(limits::kPushes)}},
                 {"no-go regions", {grouped(limits::kNoGoVertices) + " vertices"}},
                 {"stepping stones (`stones` terrain)", {grouped(limits::kStoneVertices) + " vertices"}},
                 {"horizon",
                  {grouped(limits::kIntervals) + " intervals", grouped(limits::kVariables) + " variables"}},
             });
}

/// A length as the docs write it: "1 mm", "1 cm", "10 m", "10 km".
std::string length(double meters) {
  if (meters >= 1000) return grouped(meters / 1000) + " km";
  if (meters >= 1) return grouped(meters) + " m";
  if (meters >= 0.01) return grouped(meters * 100) + " cm";
  return grouped(meters * 1000) + " mm";
}

TEST(LimitsDocs, ReadmeValueBoundsAreTheCodes) {
  using namespace limits;
  const std::string within = "within ±" + length(kCoordinate);
  expectRows("README.md", "### Limits", 1,
             {
                 {"`environment.friction`", {"μ ≤ " + grouped(kFriction)}},
                 {"`environment.gravity`", {"≤ " + grouped(kGravity) + " m/s²"}},
                 {"`robot.mass`", {"≤ " + powerOfTen(kMass) + " kg"}},
                 {"`robot.nominal_height`, each entry of a leg's `nominal` and `range`", {"≤ " + length(kRobotSize)}},
                 {"`robot.swing_height`", {"≤ `robot.nominal_height`"}},
                 {"each entry of `robot.inertia`", {"≤ " + powerOfTen(kInertia) + " kg m²"}},
                 {"each component of an `external_force`", {"≤ " + powerOfTen(kForce) + " N"}},
                 {"each component of `task.start_state`'s `lin_mom` and `ang_mom`",
                  {"≤ " + powerOfTen(kMomentum) + " kg m/s, kg m²/s"}},
                 {"each component of `task.start_state`'s `orientation`", {"≤ " + grouped(kAngle) + " rad"}},
                 {"`task.start`, `task.goal`, no-go centres, radii and vertices, terrain `x`, heightmap `origin`",
                  {within}},
                 {"ground heights: flat and step `height`, stairs `rise` × `steps`, rough `amplitude`, heightmap "
                  "samples × `scale`",
                  {within}},
                 {"slope `grade`", {"≤ " + grouped(kGrade) + " (84°)"}},
                 {"rough `wavelength`", {length(kShortestWavelength) + " to " + length(kCoordinate)}},
                 {"heightmap `resolution`", {length(kFinestResolution) + " to " + length(kCoordinate)}},
                 {"`planner.time_limit`", {"≤ " + grouped(kPlannerSeconds) + " s"}},
             });
  EXPECT_NEAR(std::atan(kGrade) * 180 / M_PI, 84.0, 0.5) << "README.md gives the steepest grade as 84°";
}

TEST(LimitsDocs, NumbersAreWrittenAsTheDocsWriteThem) {
  EXPECT_EQ(length(1e4), "10 km");
  EXPECT_EQ(length(10.0), "10 m");
  EXPECT_EQ(length(0.01), "1 cm");
  EXPECT_EQ(length(1e-3), "1 mm");
  EXPECT_EQ(grouped(1000), "1000");
  EXPECT_EQ(grouped(16000), "16 000");
  EXPECT_EQ(grouped(4194304), "4 194 304");
  EXPECT_EQ(mebibytes(64 << 20), "64 MiB");
  EXPECT_EQ(powerOfTen(1e9), "10⁹");
  EXPECT_EQ(powerOfTen(5e6), "5·10⁶");
  EXPECT_EQ(powerOfTen(1e10), "10¹⁰");
}

}  // namespace
}  // namespace kleg::test
