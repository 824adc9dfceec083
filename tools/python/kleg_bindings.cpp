/// kleg._core: the C++ library seen from Python. A scenario is loaded and a
/// plan prepared and solved by the same functions as `kleg plan` (the session layer, tools/session/),
/// so that a plan made here is the plan the command line makes; the GIL is
/// released while a scenario loads, its problem assembles and it solves.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/function.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/input/error.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/output/solution_writer.h"
#include "kleg/core/output/warm_start.h"
#include "kleg/core/terrain/terrain_registry.h"
#include "kleg/core/terrain_pass/planner_catalogue.h"
#include "kleg/phases/gait_builder.h"
#include "kleg/phases/gait_pattern.h"
#include "kleg/phases/phase_registry.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "kleg/replan/closed_loop.h"
#include "kleg/replan/replanner.h"
#include "kleg/tools/session/deadline.h"
#include "kleg/tools/session/prepared_problem.h"
#include "kleg/tools/session/solves.h"
#include "kleg/tools/schema/schema_check.h"

namespace nb = nanobind;
using namespace nb::literals;

namespace kleg::python {
namespace {

/// A validated scenario and the document it was read from (overrides applied).
struct LoadedScenario {
  std::shared_ptr<const Scenario> scenario;
  ConfigNode root;
};

/// A solved plan and what it was solved from, so that it can be written later.
struct Solution {
  std::shared_ptr<session::PreparedProblem> prepared;
  session::Solves solves;
  Plan plan;
  /// The plan in joint space of a robot read from its URDF; none otherwise.
  std::optional<JointSpacePlan> joints;
  double resimulation_error = 0.0;
  /// solution.json, made when a property that only it holds is first read.
  mutable std::shared_ptr<const nlohmann::json> document;
};

LoadedScenario finishLoading(ConfigNode root) {
  session::installRobotLayer();
  auto scenario = std::make_shared<Scenario>(loadScenario(root));
  session::checkSolverName(*scenario);
  return LoadedScenario{std::move(scenario), std::move(root)};
}

LoadedScenario loadFile(const std::string& path, const std::vector<std::string>& overrides,
                        const std::vector<std::string>& plugins) {
  nb::gil_scoped_release released;
  for (const std::string& plugin : plugins) loadPhasePlugin(plugin, SourceLocation{"--plugin", 0});
  return finishLoading(readScenarioFile(path, overrides));
}

LoadedScenario loadText(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  nb::gil_scoped_release released;
  ConfigNode root = ConfigNode::loadString(text, file);
  applyOverrides(root, overrides);
  return finishLoading(std::move(root));
}

/// A YAML scalar as Python reads it: null, true/false, a whole number, a number, else text.
nb::object scalarValue(const std::string& text) {
  if (text == "true" || text == "True" || text == "TRUE") return nb::bool_(true);
  if (text == "false" || text == "False" || text == "FALSE") return nb::bool_(false);
  if (text == "~" || text == "null" || text == "Null" || text == "NULL") return nb::none();
  if (!text.empty()) {
    char* end = nullptr;
    errno = 0;
    const long long whole = std::strtoll(text.c_str(), &end, 10);
    if (*end == '\0' && errno == 0) return nb::int_(whole);
    const double number = std::strtod(text.c_str(), &end);
    if (*end == '\0') return nb::float_(number);
  }
  return nb::str(text.c_str());
}

nb::object nodeValue(const ConfigNode& node) {
  if (node.isNull()) return nb::none();
  if (node.isMap()) {
    nb::dict mapping;
    for (const std::string& key : node.keys()) {
      try {
        mapping[key.c_str()] = nodeValue(node[key]);
      } catch (const InputError&) {
        mapping[key.c_str()] = nb::none();  // a key written without a value
      }
    }
    return std::move(mapping);
  }
  if (node.isSequence()) {
    nb::list items;
    for (std::size_t i = 0; i < node.size(); ++i) items.append(nodeValue(node[i]));
    return std::move(items);
  }
  return scalarValue(node.asText());
}

/// A dict of named values.
nb::dict record(std::initializer_list<std::pair<const char*, nb::object>> items) {
  nb::dict mapping;
  for (const auto& [key, value] : items) mapping[key] = value;
  return mapping;
}

using Doubles = nb::ndarray<nb::numpy, double>;
using Flags = nb::ndarray<nb::numpy, bool>;

/// A NumPy array that owns a copy of `values`, of shape `shape`.
Doubles doubles(std::vector<double> values, std::vector<std::size_t> shape) {
  auto* owned = new std::vector<double>(std::move(values));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
  return Doubles(owned->data(), shape.size(), shape.data(), owner);
}

Flags flags(const std::vector<std::vector<bool>>& rows, std::size_t width) {
  auto* bytes = new bool[rows.size() * width]();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < width && k < rows[i].size(); ++k) bytes[i * width + k] = rows[i][k];
  nb::capsule owner(bytes, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
  const std::size_t shape[2] = {rows.size(), width};
  return Flags(bytes, 2, shape, owner);
}

Doubles vector(const Eigen::Vector3d& v) { return doubles({v.x(), v.y(), v.z()}, {3}); }

Doubles vectors(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> values;
  values.reserve(points.size() * 3);
  for (const auto& p : points) values.insert(values.end(), {p.x(), p.y(), p.z()});
  return doubles(std::move(values), {points.size(), 3});
}

Doubles perLeg(const std::vector<std::vector<Eigen::Vector3d>>& rows, std::size_t legs) {
  std::vector<double> values(rows.size() * legs * 3, 0.0);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < legs && k < rows[i].size(); ++k)
      for (int c = 0; c < 3; ++c) values[(i * legs + k) * 3 + c] = rows[i][k][c];
  return doubles(std::move(values), {rows.size(), legs, 3});
}

/// `swing` as an array [N+1][K][3], NaN where the leg is in contact (JSON's null).
Doubles swingArray(const Plan& plan) {
  const auto swing = swingFeet(plan);
  const std::size_t legs = plan.final_foot.size();
  std::vector<double> values(swing.size() * legs * 3, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < swing.size(); ++i)
    for (std::size_t k = 0; k < legs; ++k)
      if (swing[i][k])
        for (int c = 0; c < 3; ++c) values[(i * legs + k) * 3 + c] = (*swing[i][k])[c];
  return doubles(std::move(values), {swing.size(), legs, 3});
}

std::vector<std::string> legNames(const Scenario& scenario) {
  std::vector<std::string> names;
  for (const auto& leg : scenario.robot.legs) names.push_back(leg.name);
  return names;
}

/// The shape of nested arrays whose leaves are all numbers (or all flags);
/// nothing when they are ragged, mixed or hold anything else.
std::optional<std::vector<std::size_t>> shapeOf(const nlohmann::json& value, bool flags) {
  if (!value.is_array()) {
    if (flags ? value.is_boolean() : value.is_number()) return std::vector<std::size_t>{};
    return std::nullopt;
  }
  std::optional<std::vector<std::size_t>> inner;
  for (const auto& item : value) {
    auto shape = shapeOf(item, flags);
    if (!shape || (inner && *shape != *inner)) return std::nullopt;
    inner = std::move(shape);
  }
  if (!inner) return std::nullopt;  // empty: no leaf to tell the type by
  inner->insert(inner->begin(), value.size());
  return inner;
}

void flatten(const nlohmann::json& value, std::vector<double>& numbers, std::vector<bool>& bits) {
  if (value.is_array()) {
    for (const auto& item : value) flatten(item, numbers, bits);
  } else if (value.is_boolean()) {
    bits.push_back(value.get<bool>());
  } else {
    numbers.push_back(value.get<double>());
  }
}

/// A part of solution.json in Python: arrays of numbers (or flags) of one
/// shape as NumPy arrays, objects as dicts, other arrays as lists.
nb::object pythonValue(const nlohmann::json& value) {
  if (value.is_object()) {
    nb::dict mapping;
    for (const auto& [key, item] : value.items()) mapping[key.c_str()] = pythonValue(item);
    return std::move(mapping);
  }
  if (value.is_array()) {
    if (const auto shape = shapeOf(value, false)) {
      std::vector<double> numbers;
      std::vector<bool> bits;
      flatten(value, numbers, bits);
      return nb::cast(doubles(std::move(numbers), *shape));
    }
    if (const auto shape = shapeOf(value, true)) {
      std::vector<double> numbers;
      std::vector<bool> bits;
      flatten(value, numbers, bits);
      auto* owned = new bool[bits.size()]();
      for (std::size_t i = 0; i < bits.size(); ++i) owned[i] = bits[i];
      nb::capsule owner(owned, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
      return nb::cast(Flags(owned, shape->size(), shape->data(), owner));
    }
    nb::list items;
    for (const auto& item : value) items.append(pythonValue(item));
    return std::move(items);
  }
  if (value.is_null()) return nb::none();
  if (value.is_boolean()) return nb::bool_(value.get<bool>());
  if (value.is_number_integer()) return nb::int_(value.get<long long>());
  if (value.is_number()) return nb::float_(value.get<double>());
  return nb::str(value.get<std::string>().c_str());
}

/// terrain of solution.json: as pythonValue, with `gaps` an array [gaps][2]
/// even when there are none.
nb::dict terrainValue(const nlohmann::json& terrain) {
  nb::dict value = nb::cast<nb::dict>(pythonValue(terrain));
  if (terrain["gaps"].empty()) value["gaps"] = doubles({}, {0, 2});
  return value;
}

const nlohmann::json& documentOf(const Solution& s) {
  if (!s.document) {
    const SolverResult* relaxed = s.solves.relaxed ? &*s.solves.relaxed : nullptr;
    s.document = std::make_shared<const nlohmann::json>(nlohmann::json::parse(
        solutionJson(*s.prepared->problem, s.plan, s.solves.result, s.prepared->setup_seconds, relaxed,
                     s.joints ? &*s.joints : nullptr, s.solves.diagnosis ? &*s.solves.diagnosis : nullptr)));
  }
  return *s.document;
}

/// The description docs/schema/solution.schema.json gives the key `key`;
/// kept for the module's life, as nanobind keeps the pointer.
const char* solutionKeyDoc(const std::string& key) {
  static const nlohmann::json properties =
      nlohmann::json::parse(schema::schemaText("solution"))["properties"];
  static std::map<std::string, std::string> docs;
  auto it = docs.find(key);
  if (it == docs.end()) {
    // A key the schema lacks fails the import, and so every test of the module.
    it = docs.emplace(key, properties.at(key).value("description", std::string())).first;
  }
  return it->second.c_str();
}

/// A block of solution.json that only some plans have, else None.
std::optional<nb::dict> optionalBlock(const Solution& s, const char* key) {
  const nlohmann::json& document = documentOf(s);
  if (!document.contains(key)) return std::nullopt;
  return nb::cast<nb::dict>(pythonValue(document[key]));
}

nb::object trajectoryFrame(const Solution& s) {
  nb::object text = nb::cast(trajectoryCsv(*s.prepared->problem, s.plan));
  nb::object frame =
      nb::module_::import_("pandas").attr("read_csv")(nb::module_::import_("io").attr("StringIO")(text));
  frame.attr("index").attr("name") = "knot";
  return frame;
}

std::string solutionRepr(const Solution& s) {
  std::string legs;
  for (const std::string& name : legNames(*s.prepared->scenario)) legs += (legs.empty() ? "'" : ", '") + name + "'";
  char objective[32];
  std::snprintf(objective, sizeof objective, "%.10g", s.solves.result.objective);
  return "Solution(status='" + std::string(statusName(s.solves.result.status)) + "', solver='" +
         s.solves.result.solver + "', iterations=" + std::to_string(s.solves.result.iterations) +
         ", objective=" + objective + ", knots=" + std::to_string(s.plan.time.size()) + ", legs=[" + legs + "])";
}

Eigen::Vector3d vector3(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 3)
    throw nb::value_error((what + " must have 3 entries, not " + std::to_string(v.size())).c_str());
  const Eigen::Vector3d x(v[0], v[1], v[2]);
  if (!x.allFinite())
    throw nb::value_error((what + " [" + quantityText(v[0]) + ", " + quantityText(v[1]) + ", " + quantityText(v[2]) +
                           "] must be finite").c_str());
  return x;
}

std::vector<double> list3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// What acts on the robot over a step, as a dict of lists.
nb::dict inputRecord(const PlantInput& input) {
  std::vector<std::vector<double>> force, foothold;
  for (const auto& f : input.force) force.push_back(list3(f));
  for (const auto& p : input.foothold) foothold.push_back(list3(p));
  return record({{"contact", nb::cast(input.contact)},
                 {"force", nb::cast(force)},
                 {"foothold", nb::cast(foothold)},
                 {"external", nb::cast(list3(input.external))}});
}

/// A BodyState from Python: com and lin_mom given, ang_mom and θ 0 unless given.
void makeBodyState(BodyState* self, const std::optional<std::vector<double>>& com,
                   const std::optional<std::vector<double>>& lin_mom, const std::vector<double>& ang_mom,
                   const std::vector<double>& orientation) {
  for (const auto& [name, given] : {std::pair{"com", com.has_value()}, std::pair{"lin_mom", lin_mom.has_value()}})
    if (!given)
      throw nb::type_error((std::string("BodyState needs ") + name +
                            ": BodyState(com=[x, y, z] m, lin_mom=[x, y, z] kg m/s, ang_mom=[0, 0, 0], "
                            "orientation=[0, 0, 0]), the state the window starts from")
                               .c_str());
  new (self) BodyState{vector3(*com, "com"), vector3(*lin_mom, "lin_mom"), vector3(ang_mom, "ang_mom"),
                       vector3(orientation, "orientation")};
}

/// The closed loop of a scenario as `kleg mpc` runs it, set up and checked
/// before anything is solved.
struct ClosedLoopSetup {
  std::shared_ptr<const Scenario> plan;
  SolverOptions options;
  ClosedLoopSettings settings;
};

/// A Python int as a C++ index; one no int holds is out of every range.
int indexOf(long long index, const char* what) {
  if (index < std::numeric_limits<int>::min() || index > std::numeric_limits<int>::max())
    throw nb::index_error((std::string(what) + " " + std::to_string(index) + " is outside the window").c_str());
  return static_cast<int>(index);
}

std::shared_ptr<Solution> solve(const LoadedScenario& loaded, bool verbose) {
  auto solution = std::make_shared<Solution>();
  {
    nb::gil_scoped_release released;
    const auto start = session::Deadline::Clock::now();
    auto scenario = std::make_shared<Scenario>(*loaded.scenario);
    scenario->solver.verbose = verbose;
    const session::Deadline deadline(scenario->solver.time_limit, start);
    solution->prepared = std::make_shared<session::PreparedProblem>(session::prepare(scenario, deadline, start));
    session::PreparedProblem& prepared = *solution->prepared;
    SolverOptions options = prepared.scenario->solver;
    options.time_limit = deadline.solverLimit();
    const auto before_final = [&](SolverOptions& final_options) { final_options.time_limit = deadline.solverLimit(); };
    solution->solves = session::solvePrepared(prepared, options.name, options, before_final);
    before_final(options);
    session::diagnoseSolve(prepared, solution->solves, options.name, options);
    solution->plan = extractPlan(*prepared.problem, solution->solves.result.x);
    solution->joints = session::planJointSpace(*prepared.problem, solution->plan);
    solution->resimulation_error = resimulationError(*prepared.problem, solution->plan);
  }
  return solution;
}

std::vector<std::string> save(const Solution& solution, const std::string& folder_path) {
  nb::gil_scoped_release released;
  const session::PreparedProblem& prepared = *solution.prepared;
  OutputFolder folder(folder_path);
  const SolverResult* relaxed = solution.solves.relaxed ? &*solution.solves.relaxed : nullptr;
  writePlanFiles(folder, *prepared.problem, solution.plan, solution.solves.result, prepared.setup_seconds, relaxed, "",
                 solution.joints ? &*solution.joints : nullptr,
                 solution.solves.diagnosis ? &*solution.solves.diagnosis : nullptr);
  return folder.commit();
}

nb::dict catalogue() {
  nb::dict names;
  nb::dict phases;
  for (const auto& entry : PhaseRegistry::instance().entries()) phases[entry.type.c_str()] = entry.summary;
  names["phase_types"] = phases;
  nb::dict patterns;
  for (const auto& pattern : gaitPatterns())
    patterns[pattern.name.c_str()] =
        record({{"legs", nb::cast(pattern.legs)}, {"summary", nb::cast(pattern.summary)}});
  names["gait_patterns"] = patterns;
  names["terrains"] = nb::cast(terrainTypes());
  names["planners"] = nb::cast(terrainPassPlanners());
  names["solvers"] = nb::cast(solverNames());
  return names;
}

/// The Python class kleg.errors.<name>, raised from C++.
void raise(const char* name, const nb::tuple& arguments) {
  nb::object type = nb::module_::import_("kleg.errors").attr(name);
  nb::object error = nb::steal(PyObject_CallObject(type.ptr(), arguments.ptr()));
  if (error.is_valid()) PyErr_SetObject(type.ptr(), error.ptr());
}

}  // namespace
}  // namespace kleg::python

NB_MODULE(_core, m) {
  using namespace kleg;
  using namespace kleg::python;
  m.doc() = "The kleg C++ library: loading, planning and replanning (the kleg package wraps it).";

  nb::register_exception_translator([](const std::exception_ptr& thrown, void*) {
    try {
      std::rethrow_exception(thrown);
    } catch (const InputError& e) {
      raise("InputError", nb::make_tuple(e.what(), e.where().file, e.where().line, e.key()));
    } catch (const OutputError& e) {
      raise("OutputError", nb::make_tuple(e.what()));
    }
  });

  nb::class_<LoadedScenario>(m, "LoadedScenario", "A validated scenario.")
      .def_prop_ro("name", [](const LoadedScenario& s) { return s.scenario->name; })
      .def_prop_ro("model", [](const LoadedScenario& s) { return std::string(modelName(s.scenario->model)); })
      .def_prop_ro("solver", [](const LoadedScenario& s) { return s.scenario->solver.name; })
      .def_prop_ro("dt", [](const LoadedScenario& s) { return s.scenario->gait.dt; })
      .def_prop_ro("legs", [](const LoadedScenario& s) { return legNames(*s.scenario); },
                   "The leg names, in index order.")
      .def_prop_ro("leg_count", [](const LoadedScenario& s) { return s.scenario->robot.legCount(); },
                   "The number of legs.")
      .def("to_dict", [](const LoadedScenario& s) { return nodeValue(s.root); },
           "The scenario document, overrides applied, as dicts, lists and scalars.");

  m.def("load_file", &loadFile, "path"_a, "overrides"_a, "plugins"_a,
        "Reads and validates a scenario file as kleg plan does, with key=value overrides.");
  m.def("load_text", &loadText, "text"_a, "file"_a, "overrides"_a,
        "Validates scenario YAML (or JSON) text as if read from `file`.");

  // Each property is the key of solution.json of its name, documented by
  // the schema's description of it (docs/schema/solution.schema.json). An
  // array is returned with rv_policy::move: a new array Python owns, not a
  // view into the Solution.
  const auto doc = [](const char* key) { return solutionKeyDoc(key); };
  const auto legCount = [](const Solution& s) {
    return static_cast<std::size_t>(s.prepared->scenario->robot.legCount());
  };
  nb::class_<Solution>(m, "Solution", "A solved plan: the keys of solution.json as properties, arrays as NumPy arrays.")
      .def_prop_ro("scenario", [](const Solution& s) { return s.prepared->scenario->name; }, doc("scenario"))
      .def_prop_ro("status", [](const Solution& s) { return std::string(statusName(s.solves.result.status)); },
                   doc("status"))
      .def_prop_ro("converged", [](const Solution& s) { return s.solves.result.converged(); }, doc("converged"))
      .def_prop_ro("message", [](const Solution& s) { return s.solves.result.message; }, doc("message"))
      .def_prop_ro("solver", [](const Solution& s) { return s.solves.result.solver; }, doc("solver"))
      .def_prop_ro("model",
                   [](const Solution& s) { return std::string(modelName(s.prepared->problem->scenario->model)); },
                   doc("model"))
      .def_prop_ro("iterations", [](const Solution& s) { return s.solves.result.iterations; }, doc("iterations"))
      .def_prop_ro("solve_seconds", [](const Solution& s) { return s.solves.result.seconds; }, doc("solve_seconds"))
      .def_prop_ro("setup_seconds", [](const Solution& s) { return s.prepared->setup_seconds; }, doc("setup_seconds"))
      .def_prop_ro("objective", [](const Solution& s) { return s.solves.result.objective; }, doc("objective"))
      .def_prop_ro("objective_terms", [](const Solution& s) { return s.plan.objective_terms; }, doc("objective_terms"))
      .def_prop_ro("max_violation", [](const Solution& s) { return s.solves.result.max_violation; },
                   doc("max_violation"))
      .def_prop_ro("violations",
                   [](const Solution& s) { return nb::cast<nb::list>(pythonValue(documentOf(s)["violations"])); },
                   doc("violations"))
      .def_prop_ro("diagnosis",
                   [](const Solution& s) -> std::optional<nb::list> {
                     const nlohmann::json& findings = documentOf(s)["diagnosis"];
                     if (findings.is_null()) return std::nullopt;
                     return nb::cast<nb::list>(pythonValue(findings));
                   },
                   doc("diagnosis"))
      .def_prop_ro("diagnosis_solve",
                   [](const Solution& s) -> std::optional<nb::dict> {
                     const nlohmann::json& solve = documentOf(s)["diagnosis_solve"];
                     if (solve.is_null()) return std::nullopt;
                     return nb::cast<nb::dict>(pythonValue(solve));
                   },
                   doc("diagnosis_solve"))
      .def_prop_ro("resimulation_error", [](const Solution& s) { return s.resimulation_error; },
                   doc("resimulation_error"))
      .def_prop_ro("warm_start", [](const Solution& s) -> std::optional<nb::dict> {
        if (!s.solves.relaxed) return std::nullopt;
        const SolverResult& r = *s.solves.relaxed;
        const Scenario& scenario = *s.prepared->scenario;
        return record({{"model", nb::cast(modelName(warmStartModel(scenario)))},
                       {"swing", nb::cast(warmStartSwing(scenario))},
                       {"status", nb::cast(statusName(r.status))},
                       {"iterations", nb::cast(r.iterations)},
                       {"seconds", nb::cast(r.seconds)},
                       {"objective", nb::cast(r.objective)}});
      }, doc("warm_start"))
      .def_prop_ro("problem",
                   [](const Solution& s) { return nb::cast<nb::dict>(pythonValue(documentOf(s)["problem"])); },
                   doc("problem"))
      .def_prop_ro("dt", [](const Solution& s) { return s.prepared->problem->layout.dt; }, doc("dt"))
      .def_prop_ro("mass", [](const Solution& s) { return s.prepared->scenario->robot.mass; }, doc("mass"))
      .def_prop_ro("gravity",
                   [](const Solution& s) { return vector(s.prepared->scenario->environment.gravityVector()); },
                   doc("gravity"), nb::rv_policy::move)
      .def_prop_ro("friction", [](const Solution& s) { return s.prepared->scenario->environment.friction; },
                   doc("friction"))
      .def_prop_ro("max_normal_force", [](const Solution& s) -> std::optional<double> {
        const Robot& robot = s.prepared->scenario->robot;
        if (!robot.hasMaxNormalForce()) return std::nullopt;
        return robot.max_normal_force;
      }, doc("max_normal_force"))
      .def_prop_ro("legs", [](const Solution& s) { return legNames(*s.prepared->scenario); }, doc("legs"))
      .def_prop_ro("reach", [](const Solution& s) { return nb::cast<nb::list>(pythonValue(documentOf(s)["reach"])); },
                   doc("reach"))
      .def_prop_ro("time", [](const Solution& s) { return doubles(s.plan.time, {s.plan.time.size()}); }, doc("time"),
                   nb::rv_policy::move)
      .def_prop_ro("durations", [](const Solution& s) -> std::optional<Doubles> {
        if (s.plan.durations.empty()) return std::nullopt;
        return doubles(s.plan.durations, {s.plan.durations.size()});
      }, doc("durations"), nb::rv_policy::move)
      .def_prop_ro("written_durations", [](const Solution& s) -> std::optional<Doubles> {
        if (s.plan.written_durations.empty()) return std::nullopt;
        return doubles(s.plan.written_durations, {s.plan.written_durations.size()});
      }, doc("written_durations"), nb::rv_policy::move)
      .def_prop_ro("com", [](const Solution& s) { return vectors(s.plan.com); }, doc("com"), nb::rv_policy::move)
      .def_prop_ro("lin_mom", [](const Solution& s) { return vectors(s.plan.lin_mom); }, doc("lin_mom"),
                   nb::rv_policy::move)
      .def_prop_ro("ang_mom", [](const Solution& s) { return vectors(s.plan.ang_mom); }, doc("ang_mom"),
                   nb::rv_policy::move)
      .def_prop_ro("orientation", [](const Solution& s) -> std::optional<Doubles> {
        if (s.plan.orientation.empty()) return std::nullopt;
        return vectors(s.plan.orientation);
      }, doc("orientation"), nb::rv_policy::move)
      .def_prop_ro("contact", [legCount](const Solution& s) { return flags(s.plan.contact, legCount(s)); },
                   doc("contact"), nb::rv_policy::move)
      .def_prop_ro("force", [legCount](const Solution& s) { return perLeg(s.plan.force, legCount(s)); }, doc("force"),
                   nb::rv_policy::move)
      .def_prop_ro("foot", [legCount](const Solution& s) { return perLeg(s.plan.foot, legCount(s)); }, doc("foot"),
                   nb::rv_policy::move)
      .def_prop_ro("swing", [](const Solution& s) { return swingArray(s.plan); }, doc("swing"), nb::rv_policy::move)
      .def_prop_ro("external_force", [](const Solution& s) { return vectors(s.plan.external_force); },
                   doc("external_force"), nb::rv_policy::move)
      .def_prop_ro("footholds", [](const Solution& s) {
        std::vector<nb::dict> rows;
        for (const auto& f : s.plan.footholds)
          rows.push_back(record({{"leg", nb::cast(f.leg)},
                                 {"first_interval", nb::cast(f.first_interval)},
                                 {"last_interval", nb::cast(f.last_interval)},
                                 {"position", nb::cast(vector(f.position))},
                                 {"desired", nb::cast(vector(f.desired))}}));
        return rows;
      }, doc("footholds"))
      .def_prop_ro("reference",
                   [](const Solution& s) { return nb::cast<nb::dict>(pythonValue(documentOf(s)["reference"])); },
                   doc("reference"))
      .def_prop_ro("terrain", [](const Solution& s) { return terrainValue(documentOf(s)["terrain"]); }, doc("terrain"))
      .def_prop_ro("robot", [](const Solution& s) { return optionalBlock(s, "robot"); }, doc("robot"))
      .def_prop_ro("joints", [](const Solution& s) { return optionalBlock(s, "joints"); }, doc("joints"))
      .def("to_pandas", &trajectoryFrame,
           "The plan as a pandas DataFrame, one row per knot (index `knot`), with the columns of trajectory.csv.")
      .def("__repr__", &solutionRepr)
      .def("save", &save, "folder"_a, "Writes solution.json, trajectory.csv, summary.txt and layout.json.");

  m.def("plan", &solve, "scenario"_a, "verbose"_a = false, "Prepares and solves a scenario as kleg plan does.");
  m.def("catalogue", &catalogue, "What this build knows by name.");
  m.def("load_plugin", [](const std::string& path) { loadPhasePlugin(path, SourceLocation{"--plugin", 0}); },
        "path"_a, "Loads a phase-type plugin library.");

  nb::class_<BodyState>(m, "BodyState", "The centroidal state c, l, k (and θ for rigid_body).")
      .def("__init__", &makeBodyState, "com"_a = nb::none(), "lin_mom"_a = nb::none(),
           "ang_mom"_a = std::vector<double>{0.0, 0.0, 0.0}, "orientation"_a = std::vector<double>{0.0, 0.0, 0.0},
           "c [m] and l [kg m/s], required; k [kg m²/s] and θ = (roll, pitch, yaw) [rad], 0 unless given.")
      .def_prop_rw("com", [](const BodyState& b) { return list3(b.com); },
                   [](BodyState& b, const std::vector<double>& v) { b.com = vector3(v, "com"); })
      .def_prop_rw("lin_mom", [](const BodyState& b) { return list3(b.lin_mom); },
                   [](BodyState& b, const std::vector<double>& v) { b.lin_mom = vector3(v, "lin_mom"); })
      .def_prop_rw("ang_mom", [](const BodyState& b) { return list3(b.ang_mom); },
                   [](BodyState& b, const std::vector<double>& v) { b.ang_mom = vector3(v, "ang_mom"); })
      .def_prop_rw("orientation", [](const BodyState& b) { return list3(b.orientation); },
                   [](BodyState& b, const std::vector<double>& v) { b.orientation = vector3(v, "orientation"); })
      .def("__repr__", [](const BodyState& b) {
        const auto text = [](const Eigen::Vector3d& v) {
          return "[" + quantityText(v.x()) + ", " + quantityText(v.y()) + ", " + quantityText(v.z()) + "]";
        };
        return "BodyState(com=" + text(b.com) + ", lin_mom=" + text(b.lin_mom) + ", ang_mom=" + text(b.ang_mom) +
               ", orientation=" + text(b.orientation) + ")";
      });

  nb::class_<WindowSolve>(m, "WindowSolve", "One solve of a receding window.")
      .def_ro("first", &WindowSolve::first)
      .def_ro("setup_seconds", &WindowSolve::setup_seconds)
      .def_ro("warm", &WindowSolve::warm)
      .def_prop_ro("status", [](const WindowSolve& w) { return std::string(statusName(w.result.status)); })
      .def_prop_ro("message", [](const WindowSolve& w) { return w.result.message; })
      .def_prop_ro("iterations", [](const WindowSolve& w) { return w.result.iterations; })
      .def_prop_ro("seconds", [](const WindowSolve& w) { return w.result.seconds; })
      .def_prop_ro("objective", [](const WindowSolve& w) { return w.result.objective; })
      .def_prop_ro("max_violation", [](const WindowSolve& w) { return w.result.max_violation; })
      .def("com_at", [](const WindowSolve& w, long long knot) { return list3(w.comAt(indexOf(knot, "knot"))); },
           "knot"_a, "The CoM at knot `knot` of the window (IndexError outside it).")
      .def("input_on", [](const WindowSolve& w, long long interval) {
        return inputRecord(w.inputOn(indexOf(interval, "interval")));
      }, "interval"_a,
      "Contacts, forces and footholds the window applies on its interval `interval` (IndexError outside it).");

  nb::class_<Replanner>(m, "Replanner", "Receding-horizon replanning of a scenario's plan.")
      .def("__init__",
           [](Replanner* self, const LoadedScenario& plan, std::optional<double> horizon, bool warm_start,
              const std::string& solver) {
             SolverOptions options = plan.scenario->solver;
             options.verbose = false;
             if (!solver.empty()) options.name = solver;
             ReplanSettings settings;
             settings.horizon = horizon;
             settings.warm_start = warm_start;
             new (self) Replanner(plan.scenario, settings, options);  // std::invalid_argument: ValueError
           },
           "plan"_a, "horizon"_a = nb::none(), "warm_start"_a = true, "solver"_a = "")
      .def("solve",
           [](Replanner& r, long long first, const BodyState& state,
              const std::map<long long, std::vector<double>>& stance) {
             std::map<int, Eigen::Vector3d> feet;
             for (const auto& [leg, p] : stance) {
               if (leg < 0 || leg >= r.plan().robot.legCount())
                 throw nb::value_error(("stance foot of leg " + std::to_string(leg) + ": the robot's legs are 0.." +
                                        std::to_string(r.plan().robot.legCount() - 1)).c_str());
               feet[static_cast<int>(leg)] = vector3(p, "stance foot of leg " + std::to_string(leg));
             }
             if (first < std::numeric_limits<int>::min() || first > std::numeric_limits<int>::max())
               throw nb::index_error(("first " + std::to_string(first) + ": the window must start on an interval "
                                      "of the plan, which no int holds").c_str());
             nb::gil_scoped_release released;
             // std::out_of_range (first): IndexError; std::invalid_argument: ValueError.
             return r.solve(static_cast<int>(first), state, feet);
           },
           "first"_a, "state"_a, "stance_feet"_a, "Solves the window from interval `first` on.")
      .def("reset", &Replanner::reset, "The next solve starts cold.")
      .def_prop_ro("window_intervals", &Replanner::windowIntervals);

  nb::class_<TickRecord>(m, "Tick", "One tick of the closed loop: what was solved, what the plant got, where it was.")
      .def_ro("time", &TickRecord::time)
      .def_ro("solve_seconds", &TickRecord::solve_seconds)
      .def_ro("setup_seconds", &TickRecord::setup_seconds)
      .def_ro("iterations", &TickRecord::iterations)
      .def_prop_ro("status", [](const TickRecord& t) { return std::string(statusName(t.status)); })
      .def_ro("warm", &TickRecord::warm)
      .def_ro("assembled", &TickRecord::assembled)
      .def_ro("missed_deadline", &TickRecord::missed_deadline)
      .def_ro("held", &TickRecord::held)
      .def_ro("state", &TickRecord::state)
      .def_prop_ro("planned_com", [](const TickRecord& t) { return list3(t.planned_com); })
      .def_prop_ro("input", [](const TickRecord& t) { return inputRecord(t.input); })
      .def_prop_ro("push", [](const TickRecord& t) { return list3(t.push); });

  nb::class_<ClosedLoopRun>(m, "ClosedLoopRun", "A run of the closed loop.")
      .def_prop_ro("first_plan_status",
                   [](const ClosedLoopRun& r) { return std::string(statusName(r.first_plan.status)); })
      .def_prop_ro("first_plan_message", [](const ClosedLoopRun& r) { return r.first_plan.message; })
      .def_ro("ticks", &ClosedLoopRun::ticks)
      .def_ro("final_state", &ClosedLoopRun::final_state)
      .def_ro("open_loop", &ClosedLoopRun::open_loop)
      .def_ro("tick_seconds", &ClosedLoopRun::tick_seconds)
      .def_prop_ro("missed_deadlines", &ClosedLoopRun::missedDeadlines)
      .def_prop_ro("assembled_windows", &ClosedLoopRun::assembledWindows)
      .def_prop_ro("failed_solves", &ClosedLoopRun::failedSolves);

  nb::class_<ClosedLoopSetup>(m, "ClosedLoop", "The closed loop of kleg mpc over a scenario's plan.")
      .def("__init__",
           [](ClosedLoopSetup* self, const LoadedScenario& plan, std::optional<double> horizon,
              std::optional<double> rate, const std::string& solver, bool warm_start, double deadline,
              double plant_step) {
             const Scenario& s = *plan.scenario;
             ClosedLoopSetup setup{plan.scenario, s.solver, {}};
             setup.options.verbose = false;
             if (!solver.empty()) setup.options.name = solver;
             const double ticks_per_second = rate.value_or(1.0 / s.gait.dt);
             if (const std::string fault = rateFault(s, ticks_per_second); !fault.empty())
               throw nb::value_error(("rate " + quantityText(ticks_per_second) + ": " + fault).c_str());
             setup.settings.replan.horizon = horizon;
             setup.settings.replan.warm_start = warm_start;
             setup.settings.tick_intervals = tickIntervalsOf(s, ticks_per_second);
             setup.settings.deadline = deadline;
             setup.settings.plant_step = plant_step;
             checkClosedLoop(s, setup.settings);  // std::invalid_argument: ValueError
             new (self) ClosedLoopSetup(std::move(setup));
           },
           "plan"_a, "horizon"_a = nb::none(), "rate"_a = nb::none(), "solver"_a = "", "warm_start"_a = true,
           "deadline"_a = 0.0, "plant_step"_a = 1e-3)
      .def_prop_ro("tick_intervals", [](const ClosedLoopSetup& c) { return c.settings.tick_intervals; })
      .def("run",
           [](const ClosedLoopSetup& c, nb::object progress) {
             std::function<void(const TickRecord&, int)> report;
             if (!progress.is_none())
               report = [&progress](const TickRecord& tick, int count) {
                 nb::gil_scoped_acquire held;
                 progress(tick, count);
               };
             nb::gil_scoped_release released;
             return runClosedLoop(c.plan, c.options, c.settings, report);
           },
           "progress"_a = nb::none(), "Runs the loop; progress(tick, tick_count) after every tick.");
}
