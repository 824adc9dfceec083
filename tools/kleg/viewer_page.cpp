#include "viewer_page.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "kleg/core/input/error.h"
#include "kleg/core/input/input_file.h"
#include "kleg/core/input/limits.h"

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

int lineOf(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
}

/// Arrays and objects in a solution nest 5 deep (terrain.no_go[j].polygon[v]);
/// deeper ones are refused as they are read, since what the page holds of
/// a solution is copied and written out recursively.
constexpr int kDeepestNesting = 16;

/// Any size, for Checker::nested.
constexpr std::size_t kAny = static_cast<std::size_t>(-1);

/// What the leaves of an array must be; `vector_or_null`: null, or 3 finite numbers.
enum class Leaf { number, boolean, vector_or_null };

/// Checks a solution against what the page reads of it (docs/outputs.md);
/// each failure throws an InputError naming the key, "legs[1]" or
/// "terrain.samples.height[3][7]".
class Checker {
 public:
  explicit Checker(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(SourceLocation{path_, 0}, key, message);
  }

  /// The value at `key` of an object: missing is an error when `required`,
  /// else (or null) gives nullptr.
  const json* field(const json& object, const std::string& name, const std::string& key, bool required) const {
    const auto it = object.find(name);
    if (it == object.end() || it->is_null()) {
      if (required) fail(key, "missing (a solution.json of kleg plan has it)");
      return nullptr;
    }
    return &*it;
  }

  /// Nested arrays of the sizes `dims` (kAny: any size) whose leaves are `leaf`.
  void nested(const json& value, const std::string& key, const std::vector<std::size_t>& dims, Leaf leaf) const {
    std::vector<std::size_t> at;
    walk(value, key, dims, leaf, at);
  }

  /// An array of at least two finite numbers, each above the one before.
  void increasing(const json& value, const std::string& key) const {
    nested(value, key, {kAny}, Leaf::number);
    if (value.size() < 2) fail(key, "expected at least 2 values");
    for (std::size_t i = 1; i < value.size(); ++i)
      if (!(value[i].get<double>() > value[i - 1].get<double>()))
        fail(key + "[" + std::to_string(i) + "]", "must be greater than the value before it");
  }

  void array(const json& value, const std::string& key) const {
    if (!value.is_array()) fail(key, "expected an array");
  }

  void text(const json& value, const std::string& key) const {
    if (!value.is_string()) fail(key, "must be a string");
  }

  void object(const json& value, const std::string& key) const {
    if (!value.is_object()) fail(key, "expected an object");
  }

  static bool finite(const json& value) { return value.is_number() && std::isfinite(value.get<double>()); }

 private:
  /// `at` holds the indices down to `value`: spelled out only for a failure,
  /// since a plan has millions of leaves.
  void walk(const json& value, const std::string& key, const std::vector<std::size_t>& dims, Leaf leaf,
            std::vector<std::size_t>& at) const {
    const auto where = [&] {
      std::string text = key;
      for (const std::size_t i : at) text += "[" + std::to_string(i) + "]";
      return text;
    };
    const std::size_t depth = at.size();
    if (depth == dims.size()) {
      if (leaf == Leaf::boolean && !value.is_boolean()) fail(where(), "must be true or false");
      if (leaf == Leaf::number && !finite(value)) fail(where(), "must be a finite number");
      if (leaf == Leaf::vector_or_null && !value.is_null()) nested(value, where(), {3}, Leaf::number);
      return;
    }
    const std::size_t size = dims[depth];
    if (!value.is_array() || (size != kAny && value.size() != size))
      fail(where(), size == kAny ? "expected an array" : "expected an array of " + std::to_string(size));
    for (std::size_t i = 0; i < value.size(); ++i) {
      at.push_back(i);
      walk(value[i], key, dims, leaf, at);
      at.pop_back();
    }
  }

  std::string path_;
};

void checkTerrain(const Checker& check, const json& terrain) {
  check.object(terrain, "terrain");
  if (const json* type = check.field(terrain, "type", "terrain.type", false)) check.text(*type, "terrain.type");
  if (const json* samples = check.field(terrain, "samples", "terrain.samples", false)) {
    check.object(*samples, "terrain.samples");
    const json& x = *check.field(*samples, "x", "terrain.samples.x", true);
    const json& y = *check.field(*samples, "y", "terrain.samples.y", true);
    check.increasing(x, "terrain.samples.x");
    check.increasing(y, "terrain.samples.y");
    check.nested(*check.field(*samples, "height", "terrain.samples.height", true), "terrain.samples.height",
                 {y.size(), x.size()}, Leaf::number);
    if (const json* allowed = check.field(*samples, "foothold_allowed", "terrain.samples.foothold_allowed", false))
      check.nested(*allowed, "terrain.samples.foothold_allowed", {y.size(), x.size()}, Leaf::boolean);
  }
  const json* no_go = check.field(terrain, "no_go", "terrain.no_go", false);
  if (no_go == nullptr) return;
  check.array(*no_go, "terrain.no_go");
  for (std::size_t j = 0; j < no_go->size(); ++j) {
    const std::string key = "terrain.no_go[" + std::to_string(j) + "]";
    const json& region = (*no_go)[j];
    check.object(region, key);
    if (const json* circle = check.field(region, "circle", key + ".circle", false)) {
      check.nested(*circle, key + ".circle", {3}, Leaf::number);
      if (!((*circle)[2].get<double>() > 0.0)) check.fail(key + ".circle[2]", "the radius must be positive");
    } else if (const json* polygon = check.field(region, "polygon", key + ".polygon", false)) {
      check.nested(*polygon, key + ".polygon", {kAny, 2}, Leaf::number);
      if (polygon->size() < 3) check.fail(key + ".polygon", "expected at least 3 vertices");
    } else {
      check.fail(key, "expected {\"circle\": [x, y, r]} or {\"polygon\": [[x, y], ...]}");
    }
  }
}

/// robot.urdf and joints (names, q, base), which pose the robot's links.
void checkJoints(const Checker& check, const json& solution, std::size_t knots) {
  if (const json* robot = check.field(solution, "robot", "robot", false)) {
    check.object(*robot, "robot");
    if (const json* urdf = check.field(*robot, "urdf", "robot.urdf", false)) check.text(*urdf, "robot.urdf");
  }
  const json* joints = check.field(solution, "joints", "joints", false);
  if (joints == nullptr) return;
  check.object(*joints, "joints");
  const json& names = *check.field(*joints, "names", "joints.names", true);
  check.array(names, "joints.names");
  for (std::size_t j = 0; j < names.size(); ++j) check.text(names[j], "joints.names[" + std::to_string(j) + "]");
  check.nested(*check.field(*joints, "q", "joints.q", true), "joints.q", {knots, names.size()}, Leaf::number);
  check.nested(*check.field(*joints, "base", "joints.base", true), "joints.base", {knots, 7}, Leaf::number);
}

/// Every key the page reads, with its type and shape: the time axis, the
/// legs, and per knot and per interval arrays of matching lengths.
void checkViewed(const std::string& path, const json& solution) {
  const Checker check(path);
  if (!solution.is_object()) check.fail("", "expected a JSON object, a solution of kleg plan");
  for (const char* key : {"scenario", "solver", "model", "status"})
    if (const json* value = check.field(solution, key, key, false)) check.text(*value, key);
  const json& time = *check.field(solution, "time", "time", true);
  check.increasing(time, "time");
  const std::size_t knots = time.size();
  const json& legs = *check.field(solution, "legs", "legs", true);
  check.array(legs, "legs");
  if (legs.empty()) check.fail("legs", "expected at least one leg");
  for (std::size_t leg = 0; leg < legs.size(); ++leg) check.text(legs[leg], "legs[" + std::to_string(leg) + "]");
  const std::size_t k = legs.size();
  check.nested(*check.field(solution, "com", "com", true), "com", {knots, 3}, Leaf::number);
  check.nested(*check.field(solution, "foot", "foot", true), "foot", {knots - 1, k, 3}, Leaf::number);
  check.nested(*check.field(solution, "force", "force", true), "force", {knots - 1, k, 3}, Leaf::number);
  if (const json* swing = check.field(solution, "swing", "swing", false))
    check.nested(*swing, "swing", {knots, k}, Leaf::vector_or_null);
  check.nested(*check.field(solution, "contact", "contact", true), "contact", {knots - 1, k}, Leaf::boolean);
  if (const json* orientation = check.field(solution, "orientation", "orientation", false))
    check.nested(*orientation, "orientation", {knots, 3}, Leaf::number);
  if (const json* reference = check.field(solution, "reference", "reference", false)) {
    check.object(*reference, "reference");
    if (const json* com = check.field(*reference, "com", "reference.com", false))
      check.nested(*com, "reference.com", {knots, 3}, Leaf::number);
    if (const json* yaw = check.field(*reference, "yaw", "reference.yaw", false))
      check.nested(*yaw, "reference.yaw", {knots}, Leaf::number);
  }
  if (const json* mass = check.field(solution, "mass", "mass", false))
    if (!Checker::finite(*mass) || !(mass->get<double>() > 0.0)) check.fail("mass", "must be a positive number");
  if (const json* gravity = check.field(solution, "gravity", "gravity", false))
    check.nested(*gravity, "gravity", {3}, Leaf::number);
  if (const json* footholds = check.field(solution, "footholds", "footholds", false)) {
    check.array(*footholds, "footholds");
    for (std::size_t j = 0; j < footholds->size(); ++j) {
      const std::string key = "footholds[" + std::to_string(j) + "]";
      const json& foothold = (*footholds)[j];
      check.object(foothold, key);
      const json& leg = *check.field(foothold, "leg", key + ".leg", true);
      if (!leg.is_number_integer() || leg.get<long long>() < 0 || leg.get<long long>() >= static_cast<long long>(k))
        check.fail(key + ".leg", "must be a leg's index, 0 to " + std::to_string(k - 1));
      check.nested(*check.field(foothold, "position", key + ".position", true), key + ".position", {3}, Leaf::number);
      if (const json* desired = check.field(foothold, "desired", key + ".desired", false))
        check.nested(*desired, key + ".desired", {3}, Leaf::number);
    }
  }
  if (const json* terrain = check.field(solution, "terrain", "terrain", false)) checkTerrain(check, *terrain);
  checkJoints(check, solution, knots);
}

/// What the page draws of a solution, numbers to 6 significant digits (a
/// micrometre on a metre, a milli-newton on a hundred newtons): a third of
/// the size, so that a long plan's page loads fast.
const char* const kViewedKeys[] = {"time",      "legs",        "com",     "foot", "swing",   "force",
                                   "contact",   "footholds",   "orientation", "terrain", "mass", "gravity",
                                   "scenario",  "solver",      "model",   "status"};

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

/// Of an object, the keys the page reads.
void viewedKeys(const json& solution, const char* object, std::initializer_list<const char*> keys, json& out) {
  if (const auto it = solution.find(object); it != solution.end() && it->is_object())
    for (const char* key : keys)
      if (const auto value = it->find(key); value != it->end()) out[object][key] = rounded(*value);
}

json viewed(const json& solution) {
  json out = json::object();
  for (const char* key : kViewedKeys)
    if (const auto it = solution.find(key); it != solution.end()) out[key] = rounded(*it);
  viewedKeys(solution, "reference", {"com", "yaw"}, out);
  viewedKeys(solution, "joints", {"names", "q", "base"}, out);
  return out;
}

/// The robot's files as the page reads them: each {name, gzip: base64}, and
/// the mesh files it cannot draw (the page names the first and the count).
json robotEntry(const RobotFiles& files) {
  const auto embedded = [](const EmbeddedFile& file) { return json{{"name", file.name}, {"gzip", base64(file.gzip)}}; };
  if (!files.problem.empty()) return {{"problem", files.problem}};
  json meshes = json::array();
  for (const EmbeddedFile& mesh : files.meshes) meshes.push_back(embedded(mesh));
  json missing = json::array();
  for (const MissingMesh& mesh : files.missing) missing.push_back({{"name", mesh.name}, {"problem", mesh.problem}});
  return {{"urdf", embedded(files.urdf)}, {"meshes", meshes}, {"missing", missing}};
}

/// What the page cannot draw of the robot, in one line; empty when it draws all.
std::string robotNote(const RobotFiles& files) {
  if (!files.problem.empty()) return files.problem + ": the page draws the centroidal plan alone";
  if (files.missing.empty()) return "";
  const std::size_t count = files.missing.size();
  const MissingMesh& first = files.missing.front();
  return files.urdf_path + ": " + std::to_string(count) + " mesh file" + (count == 1 ? "" : "s") +
         " cannot be drawn (the first: " + first.name + ": " + first.problem +
         "): the page draws those links as simple shapes";
}

/// JSON as the text of a script element: "<", ">" and "&" as \u003c, \u003e,
/// \u0026, so that no string ends the element ("</script>"), opens a comment
/// that swallows the next one ("<!--<script>") or reads as markup; U+2028 and
/// U+2029 as \u2028 and \u2029, line ends to JavaScript. Outside its strings
/// JSON has none of these, and within them the escapes read the same. Bytes
/// that are not UTF-8 (in a path) become U+FFFD.
std::string scriptText(const json& value) {
  const std::string raw = value.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string text;
  text.reserve(raw.size() + raw.size() / 16);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    const bool separator = c == '\xE2' && i + 2 < raw.size() && raw[i + 1] == '\x80' &&
                           (raw[i + 2] == '\xA8' || raw[i + 2] == '\xA9');
    if (c == '<') text += "\\u003c";
    else if (c == '>') text += "\\u003e";
    else if (c == '&') text += "\\u0026";
    else if (separator) text += raw[i += 2] == '\xA8' ? "\\u2028" : "\\u2029";
    else text += c;
  }
  return text;
}

}  // namespace

ViewedPlan readViewedPlan(const std::string& path) {
  const InputFile file = readInputFile(path, limits::kSolutionBytes);
  if (!file.problem.empty()) throw InputError(SourceLocation{path, 0}, "", "the solution " + file.problem);
  ViewedPlan plan{path, json(), std::nullopt, std::nullopt};
  const auto shallow = [&](int depth, json::parse_event_t, json&) {
    if (depth > kDeepestNesting)
      throw InputError(SourceLocation{path, 0}, "", "nested more than " + std::to_string(kDeepestNesting) +
                                                        " deep, unlike a solution of kleg plan");
    return true;
  };
  try {
    plan.solution = json::parse(file.text, shallow);
  } catch (const json::parse_error& e) {
    throw InputError(SourceLocation{path, lineOf(file.text, e.byte)}, "", "not valid JSON");
  } catch (const json::out_of_range&) {  // 1e999
    throw InputError(SourceLocation{path, 0}, "", "not valid JSON: a number beyond the range of a double");
  }
  checkViewed(path, plan.solution);
  const auto robot = plan.solution.find("robot");
  if (robot != plan.solution.end() && robot->contains("urdf") && plan.solution.contains("joints")) {
    plan.robot = readRobotFiles(path, (*robot)["urdf"].get<std::string>());
    if (const std::string note = robotNote(*plan.robot); !note.empty()) std::fprintf(stderr, "kleg: %s\n", note.c_str());
    const auto planned = robot->find("sha256");
    if (plan.robot->problem.empty() && planned != robot->end() && planned->is_string() &&
        planned->get<std::string>() != plan.robot->sha256)
      std::fprintf(stderr, "kleg: %s is not the URDF the plan was made for (its SHA-256 is not the solution's): "
                   "the page poses its links all the same\n", plan.robot->urdf_path.c_str());
  }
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
  for (const ViewedPlan& plan : plans) {
    json entry = {{"path", plan.path}, {"solution", viewed(plan.solution)}};
    if (plan.robot) entry["robot"] = robotEntry(*plan.robot);
    if (plan.simulation) entry["simulation"] = rounded(*plan.simulation);
    entries.push_back(std::move(entry));
  }
  page.replace(at, std::string(kPlansMarker).size(), scriptText(entries));
  return page;
}

void writePageFile(const std::string& out, const std::string& page, std::size_t plans) {
  const std::string partial = out + ".kleg-tmp-" + std::to_string(::getpid());
  {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    file << page;
    file.flush();
    if (!file) {
      std::filesystem::remove(partial);
      throw std::runtime_error("cannot write " + out);
    }
  }
  std::error_code error;
  std::filesystem::rename(partial, out, error);
  if (error) {
    std::filesystem::remove(partial);
    throw std::runtime_error("cannot write " + out + ": " + error.message());
  }
  std::printf("wrote %s (%zu plan%s, %.1f MB): open it in a browser\n", out.c_str(), plans, plans == 1 ? "" : "s",
              page.size() / 1e6);
}

}  // namespace kleg::cli
