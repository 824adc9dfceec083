/// The CSV files kleg writes, read back by real CSV readers: a field through
/// csvField (core/output/csv_field.h) comes back from Python's csv module as
/// it went in, quotes, commas and line breaks included; and trajectory.csv of
/// a robot whose leg names are as long and as varied as allowed loads with
/// numpy.loadtxt(skiprows=1), one column per header entry.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "kleg/core/output/csv_field.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

/// The longest name allowed, with every kind of character allowed.
const std::string kLongestLegName = "LF_1.a-b_0123456789abcdefghijklm";
constexpr int kColumnsPerLeg = 7;   ///< contact, force x y z, foot x y z
constexpr int kCommonColumns = 10;  ///< t, com, linear and angular momentum

/// Runs the system Python with `script` on `csv` and returns what it printed
/// (JSON); the test fails when it cannot run.
nlohmann::json pythonReads(const std::string& script, const fs::path& csv) {
#ifndef KLEG_TEST_PYTHON
  ADD_FAILURE() << "the build found no /usr/bin/python3 to read the CSV back with";
  return nullptr;
#else
  const fs::path printed = csv.parent_path() / "read.json";
  const std::string command = std::string(KLEG_TEST_PYTHON) + " -c '" + script + "' '" + csv.string() + "' > '" +
                              printed.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return nlohmann::json::parse(readText(printed), nullptr, false);
#endif
}

TEST(CsvField, LeavesAFieldWithoutCommaQuoteOrLineBreakAsItIs) {
  for (const std::string text : {"LF_force_x [N]", "", "kleg-ipm: optimal solution found", " spaced ", "Ré"})
    EXPECT_EQ(csvField(text), text);
}

TEST(CsvField, QuotesACommaAQuoteOrALineBreakAndDoublesTheQuotes) {
  EXPECT_EQ(csvField("L,F"), "\"L,F\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("L,F\nX"), "\"L,F\nX\"");
  EXPECT_EQ(csvField("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csvField("\""), "\"\"\"\"");
}

TEST(CsvField, PythonsCsvModuleReadsEveryFieldBackAsWritten) {
  const std::vector<std::string> fields = {"plain", "L,F\nX", "say \"hi\", twice", "\"", ",", "",
                                           "cr\r\nlf", " spaced ", "Ré", "kleg-ipm: stopped, at x"};
  const fs::path folder = freshFolder("kleg_csv_field");
  const fs::path csv = folder / "fields.csv";
  {
    std::ofstream out(csv, std::ios::binary);
    for (int row = 0; row < 2; ++row) {
      for (std::size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << csvField(fields[i]);
      out << "\n";
    }
  }
  const nlohmann::json rows = pythonReads(
      "import csv, json, sys; print(json.dumps(list(csv.reader(open(sys.argv[1], newline=\"\", encoding=\"utf-8\")))))",
      csv);
  ASSERT_TRUE(rows.is_array()) << readText(csv);
  ASSERT_EQ(rows.size(), 2u) << rows.dump();
  for (const auto& row : rows) EXPECT_EQ(row.get<std::vector<std::string>>(), fields);
  fs::remove_all(folder);
}

TEST(TrajectoryCsv, TheLongestLegNameAllowedGivesAHeaderNumpyLoadsUnder) {
  const fs::path folder = freshFolder("kleg_csv_leg_names");
  const fs::path out = folder / "out";
  const RunResult run = launchKleg({"plan", (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string(), "--set",
                                    "robot.legs.0.name=" + kLongestLegName, "--out", out.string(), "--quiet",
                                    "--no-plots"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const nlohmann::json read = pythonReads(
      "import csv, json, sys, numpy; header = next(csv.reader(open(sys.argv[1], newline=\"\")));"
      " table = numpy.loadtxt(sys.argv[1], delimiter=\",\", skiprows=1);"
      " print(json.dumps({\"header\": header, \"shape\": list(table.shape)}))",
      out / "trajectory.csv");
  ASSERT_TRUE(read.is_object()) << readText(out / "trajectory.csv").substr(0, 400);
  const auto header = read.at("header").get<std::vector<std::string>>();
  ASSERT_EQ(header.size(), static_cast<std::size_t>(kCommonColumns + 4 * kColumnsPerLeg));
  EXPECT_EQ(header[kCommonColumns], kLongestLegName + "_contact");
  EXPECT_EQ(header[kCommonColumns + kColumnsPerLeg], "RF_contact");
  EXPECT_EQ(read.at("shape").at(1).get<std::size_t>(), header.size());
  EXPECT_GT(read.at("shape").at(0).get<int>(), 1);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace kleg::test
