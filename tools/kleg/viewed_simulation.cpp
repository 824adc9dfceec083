#include "viewed_simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "kleg/core/input/error.h"
#include "kleg/core/input/input_file.h"
#include "kleg/core/input/limits.h"

namespace kleg::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// A CSV record: its fields and the line it starts on.
struct CsvRecord {
  std::vector<std::string> fields;
  int line = 0;
};

/// The records of a CSV file as RFC 4180 writes them (core/output/csv_field.h):
/// a field in double quotes may hold commas, line breaks and doubled quotes.
std::vector<CsvRecord> csvRecords(const std::string& text) {
  std::vector<CsvRecord> records;
  CsvRecord record{{}, 1};
  std::string field;
  bool quoted = false;
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (quoted) {
      if (c != '"') field += c;
      else if (i + 1 < text.size() && text[i + 1] == '"') field += text[++i];
      else quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      record.fields.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      record.fields.push_back(std::move(field));
      field.clear();
      records.push_back(std::move(record));
      record = CsvRecord{{}, line};
    } else if (c != '\r') {
      field += c;
    }
  }
  if (!field.empty() || !record.fields.empty()) {
    record.fields.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

/// The columns kleg simulate writes for a plan of these joints and legs
/// (docs/simulate.md, Outputs).
std::vector<std::string> expectedColumns(const json& solution) {
  std::vector<std::string> columns{"time",   "base_x", "base_y", "base_z", "base_qx", "base_qy", "base_qz",
                                   "base_qw", "com_x", "com_y",  "com_z",  "planned_com_x", "planned_com_y",
                                   "planned_com_z"};
  for (const json& joint : solution["joints"]["names"]) columns.push_back("q_" + joint.get<std::string>());
  for (const json& leg : solution["legs"])
    for (const char* axis : {"_x", "_y", "_z"}) columns.push_back("force_" + leg.get<std::string>() + axis);
  for (const json& leg : solution["legs"]) columns.push_back("slip_" + leg.get<std::string>());
  return columns;
}

std::string readWhole(const fs::path& path, const std::string& what) {
  const InputFile file = readInputFile(path.string(), limits::kSolutionBytes);
  if (!file.problem.empty())
    throw InputError(SourceLocation{path.string(), 0}, "", "the simulation's " + what + " " + file.problem +
                                                               " (kleg simulate writes it)");
  return file.text;
}

/// What the page says of the run, from simulate.json.
json runSummary(const fs::path& path) {
  const std::string text = readWhole(path, "summary");
  json summary;
  try {
    summary = json::parse(text);
  } catch (const json::exception&) {
    throw InputError(SourceLocation{path.string(), 0}, "", "not valid JSON");
  }
  const auto fail = [&](const std::string& key, const std::string& message) {
    throw InputError(SourceLocation{path.string(), 0}, key, message);
  };
  if (!summary.is_object()) fail("", "expected a JSON object, a summary of kleg simulate");
  const auto name = summary.find("controller");
  if (name == summary.end() || !name->is_object() || !name->contains("name") || !(*name)["name"].is_string())
    fail("controller.name", "missing (a simulate.json of kleg simulate has it)");
  json out = {{"controller", (*name)["name"]}};
  for (const char* key : {"completed", "fell"}) {
    const auto value = summary.find(key);
    if (value == summary.end() || !value->is_boolean()) fail(key, "must be true or false");
    out[key] = *value;
  }
  for (const char* key : {"fall_time", "com_error_max"})
    if (const auto value = summary.find(key); value != summary.end() && value->is_number()) out[key] = *value;
  if (const auto value = summary.find("fall_reason"); value != summary.end() && value->is_string())
    out["fall_reason"] = *value;
  return out;
}

/// A time for a message, to the microsecond: "0.02", not "3.33e-16".
std::string timeText(double t) { return roundedText(std::round(t * 1e6) / 1e6, 9) + " s"; }

/// The index of the plan's knot at `t`, or −1 when none is within 10⁻⁶ s.
int knotAt(const json& time, double t) {
  const auto knots = time.get<std::vector<double>>();
  const auto at = std::lower_bound(knots.begin(), knots.end(), t - 1e-6);
  if (at == knots.end() || std::abs(*at - t) > 1e-6) return -1;
  return static_cast<int>(at - knots.begin());
}

/// Every `stride`-th of `count` rows, the last one too.
std::vector<std::size_t> thinned(std::size_t count, std::size_t most) {
  const std::size_t stride = (count + most - 1) / std::max<std::size_t>(most, 1);
  std::vector<std::size_t> kept;
  for (std::size_t r = 0; r < count; r += std::max<std::size_t>(stride, 1)) kept.push_back(r);
  if (!kept.empty() && kept.back() + 1 != count) {
    if (kept.size() == most) kept.pop_back();
    kept.push_back(count - 1);
  }
  return kept;
}

}  // namespace

std::optional<std::string> simulationBeside(const std::string& solution) {
  const fs::path folder = fs::path(solution).parent_path() / "simulate";
  std::error_code error;
  if (!fs::is_regular_file(folder / "simulate.csv", error)) return std::nullopt;
  return folder.string();
}

json readViewedSimulation(const std::string& folder, const std::string& solution_path, const json& solution) {
  std::error_code error;
  if (!fs::is_directory(folder, error))
    throw InputError(SourceLocation{folder, 0}, "", "not a folder of kleg simulate (no such folder)");
  if (!solution.contains("joints") || !solution.contains("robot"))
    throw InputError(SourceLocation{solution_path, 0}, "joints",
                     "missing: a simulation poses the robot's joints, so it is shown over a plan of a robot from "
                     "its URDF only");
  const fs::path csv_path = fs::path(folder) / "simulate.csv";
  const std::string csv = csv_path.string();
  const std::vector<CsvRecord> records = csvRecords(readWhole(csv_path, "table"));
  json out = runSummary(fs::path(folder) / "simulate.json");
  out["folder"] = folder;

  const std::vector<std::string> columns = expectedColumns(solution);
  const std::vector<std::string> header = records.empty() ? std::vector<std::string>{} : records.front().fields;
  for (std::size_t c = 0; c < std::max(columns.size(), header.size()); ++c) {
    if (c < columns.size() && c < header.size() && columns[c] == header[c]) continue;
    const std::string found = c < header.size() ? header[c] : "none";
    const std::string expected = c < columns.size() ? columns[c] : "none";
    throw InputError(SourceLocation{csv, 1}, "", "column " + std::to_string(c + 1) + " is " + found + ", not " +
                                                     expected + ": a simulation of another robot than " +
                                                     solution_path + "'s");
  }

  const json& time = solution["time"];
  const json& com = solution["com"];
  const std::size_t joints = solution["joints"]["names"].size();
  const std::size_t legs = solution["legs"].size();
  std::vector<std::vector<double>> rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& record = records[r];
    const SourceLocation where{csv, record.line};
    if (record.fields.size() != columns.size())
      throw InputError(where, "", "expected " + std::to_string(columns.size()) + " values, found " +
                                      std::to_string(record.fields.size()));
    std::vector<double> row;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& text = record.fields[c];
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(value)) throw InputError(where, columns[c], "must be a finite number");
      row.push_back(value);
    }
    if (row[0] < 0.0) continue;  // the settle, before the plan starts
    const int knot = knotAt(time, row[0]);
    if (knot < 0)
      throw InputError(where, "time", timeText(row[0]) + " is not a knot of " + solution_path +
                                          ": a simulation of another plan");
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(row[11 + axis] - com[knot][axis].get<double>()) > 1e-6)
        throw InputError(where, columns[11 + axis], "is not the CoM of " + solution_path + " at t = " +
                                                        timeText(row[0]) + ": a simulation of another plan");
    if (!rows.empty() && !(row[0] > rows.back()[0]))
      throw InputError(where, "time", "must be greater than the time before it");
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(SourceLocation{csv, 0}, "", "no row of the plan (kleg simulate writes one per knot)");

  json times = json::array(), base = json::array(), com_path = json::array(), q = json::array(),
       force = json::array();
  for (const std::size_t r : thinned(rows.size(), kMostViewedSimulationRows)) {
    const std::vector<double>& row = rows[r];
    const auto span = [&](std::size_t from, std::size_t count) {
      return json(std::vector<double>(row.begin() + static_cast<std::ptrdiff_t>(from),
                                      row.begin() + static_cast<std::ptrdiff_t>(from + count)));
    };
    times.push_back(row[0]);
    base.push_back(span(1, 7));
    com_path.push_back(span(8, 3));
    q.push_back(span(14, joints));
    json feet = json::array();
    for (std::size_t leg = 0; leg < legs; ++leg) feet.push_back(span(14 + joints + 3 * leg, 3));
    force.push_back(std::move(feet));
  }
  out["time"] = std::move(times);
  out["base"] = std::move(base);
  out["com"] = std::move(com_path);
  out["q"] = std::move(q);
  out["force"] = std::move(force);
  out["rows"] = rows.size();

  // The foot frames, where the measured forces are drawn.
  json frames = json::array();
  const json* robot_legs = solution["robot"].contains("legs") ? &solution["robot"]["legs"] : nullptr;
  for (std::size_t leg = 0; leg < legs; ++leg) {
    const std::string key = "robot.legs[" + std::to_string(leg) + "].frame";
    if (robot_legs == nullptr || !robot_legs->is_array() || leg >= robot_legs->size() ||
        !(*robot_legs)[leg].is_object() || !(*robot_legs)[leg].contains("frame") || !(*robot_legs)[leg]["frame"].is_string())
      throw InputError(SourceLocation{solution_path, 0}, key, "missing: the simulated forces are drawn at the foot frames");
    frames.push_back((*robot_legs)[leg]["frame"]);
  }
  out["frames"] = std::move(frames);
  return out;
}

}  // namespace kleg::cli
