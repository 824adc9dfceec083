#include "viewer_page.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "kleg/core/input/error.h"

#ifndef KLEG_VIEWER_TEMPLATE_BUILT
#define KLEG_VIEWER_TEMPLATE_BUILT ""
#endif
#ifndef KLEG_VIEWER_TEMPLATE_INSTALLED
#define KLEG_VIEWER_TEMPLATE_INSTALLED ""
#endif

namespace kleg::cli {
namespace {

using nlohmann::json;

/// Where the page takes the plans: a JSON script element's text.
constexpr const char* kPlansMarker = "@KLEG_PLANS@";

std::string readFile(const std::string& path, std::ios::openmode mode = std::ios::in) {
  std::ifstream in(path, mode);
  if (!in) throw InputError(SourceLocation{path, 0}, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int lineOf(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
}

class Checker {
 public:
  Checker(std::string path, const json& document) : path_(std::move(path)), document_(document) {}

  const json& array(const std::string& key, std::size_t size) const {
    const json& value = field(key);
    if (!value.is_array() || (size != kAny && value.size() != size))
      fail(key, size == kAny ? "expected an array" : "expected an array of " + std::to_string(size));
    return value;
  }

  /// An array [outer][inner][3] of numbers, or [outer][inner] of booleans for depth 2.
  void grid(const std::string& key, std::size_t outer, std::size_t inner, bool vectors) const {
    const json& rows = array(key, outer);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string at = key + "[" + std::to_string(i) + "]";
      if (!rows[i].is_array() || rows[i].size() != inner) fail(at, "expected an array of " + std::to_string(inner));
      for (std::size_t j = 0; j < inner; ++j) {
        const json& leaf = rows[i][j];
        const bool good = vectors ? leaf.is_array() && leaf.size() == 3 && leaf[0].is_number() &&
                                        leaf[1].is_number() && leaf[2].is_number()
                                  : leaf.is_boolean();
        if (!good) fail(at + "[" + std::to_string(j) + "]", vectors ? "expected 3 numbers" : "expected true or false");
      }
    }
  }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(SourceLocation{path_, 0}, key, message);
  }

  static constexpr std::size_t kAny = static_cast<std::size_t>(-1);

 private:
  const json& field(const std::string& key) const {
    const auto it = document_.find(key);
    if (it == document_.end()) fail(key, "missing (a solution.json of kleg plan has it)");
    return *it;
  }

  std::string path_;
  const json& document_;
};

/// What the page draws of a solution, numbers to 6 significant digits (a
/// micrometre on a metre, a milli-newton on a hundred newtons): a third of
/// the size, so that a long plan's page loads fast.
const char* const kViewedKeys[] = {"time",    "legs",  "com",    "foot",     "force",    "contact",
                                   "footholds", "orientation", "terrain", "mass", "gravity", "scenario",
                                   "solver",  "model", "status"};

json rounded(const json& value) {
  if (value.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value.get<double>());
    return std::strtod(text, nullptr);
  }
  if (value.is_array() || value.is_object()) {
    json out = value;
    for (auto& item : out) item = rounded(item);
    return out;
  }
  return value;
}

json viewed(const json& solution) {
  json out = json::object();
  for (const char* key : kViewedKeys)
    if (const auto it = solution.find(key); it != solution.end()) out[key] = rounded(*it);
  if (const auto reference = solution.find("reference"); reference != solution.end() && reference->is_object())
    for (const char* key : {"com", "yaw"})
      if (const auto it = reference->find(key); it != reference->end()) out["reference"][key] = rounded(*it);
  return out;
}

}  // namespace

ViewedPlan readViewedPlan(const std::string& path) {
  const std::string text = readFile(path);
  ViewedPlan plan{path, json()};
  try {
    plan.solution = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(SourceLocation{path, lineOf(text, e.byte)}, "", "not valid JSON");
  }
  if (!plan.solution.is_object()) throw InputError(SourceLocation{path, 1}, "", "expected a JSON object, a solution of kleg plan");
  const Checker check(path, plan.solution);
  const json& time = check.array("time", Checker::kAny);
  if (time.size() < 2) check.fail("time", "expected at least 2 knots");
  for (const json& t : time)
    if (!t.is_number()) check.fail("time", "expected numbers");
  const std::size_t knots = time.size();
  const std::size_t legs = check.array("legs", Checker::kAny).size();
  const json& com = check.array("com", knots);
  for (std::size_t i = 0; i < com.size(); ++i)
    if (!com[i].is_array() || com[i].size() != 3) check.fail("com[" + std::to_string(i) + "]", "expected 3 numbers");
  check.grid("foot", knots - 1, legs, true);
  check.grid("force", knots - 1, legs, true);
  check.grid("contact", knots - 1, legs, false);
  return plan;
}

std::string viewerTemplatePath() {
  if (const char* env = std::getenv("KLEG_VIEWER_TEMPLATE")) return env;
  for (const char* candidate : {KLEG_VIEWER_TEMPLATE_BUILT, KLEG_VIEWER_TEMPLATE_INSTALLED})
    if (*candidate && std::filesystem::exists(candidate)) return candidate;
  return "";
}

std::string viewerPage(const std::vector<ViewedPlan>& plans) {
  const std::string path = viewerTemplatePath();
  if (path.empty())
    throw std::runtime_error(
        "the viewer's template kleg_viewer.html was not found (it is built with node and npm: "
        "tools/install-deps.sh installs them; then rebuild)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read the viewer's template " + path);
  std::ostringstream read;
  read << in.rdbuf();
  std::string page = read.str();
  const std::size_t at = page.find(kPlansMarker);
  if (at == std::string::npos) throw std::runtime_error("the viewer's template " + path + " has no " + kPlansMarker);

  json entries = json::array();
  for (const ViewedPlan& plan : plans) entries.push_back({{"path", plan.path}, {"solution", viewed(plan.solution)}});
  std::string data = entries.dump();
  // Inside a script element "</" could close it; "<\/" reads the same in JSON.
  for (std::size_t slash = data.find("</"); slash != std::string::npos; slash = data.find("</", slash + 3))
    data.replace(slash, 2, "<\\/");
  page.replace(at, std::string(kPlansMarker).size(), data);
  return page;
}

}  // namespace kleg::cli
