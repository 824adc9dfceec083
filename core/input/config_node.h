#pragma once
/// A read-only view of one node of a scenario file that knows where it came
/// from. Every accessor validates (type, finiteness, vector length) and throws
/// InputError naming file, line and the dotted key, so loaders stay short and
/// every message has the same shape. yaml-cpp stays out of this header so that
/// plugins and users need not see it.

#include <Eigen/Core>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/input/error.h"

namespace kleg {

class ConfigNode {
 public:
  /// Parses a YAML file of at most limits::kScenarioBytes; its root must be a mapping.
  static ConfigNode loadFile(const std::string& path);
  /// Parses YAML text as if it were the file `file`: one document, UTF-8,
  /// nested at most limits::kYamlDepth deep.
  static ConfigNode loadString(const std::string& text, const std::string& file);

  /// Replaces (or adds) the value at a dotted path below this node (the
  /// root), e.g. "solver.name", "robot.legs[0].range" (as messages print
  /// keys) or "robot.legs.0.range", with `yaml_value`
  /// parsed as YAML (at most limits::kScenarioBytes of it). The mappings and
  /// lists on the path are copied first, so that a node shared through an
  /// alias changes in this place only. Errors in what it wrote are reported
  /// against "--set path".
  void override(const std::string& dotted_path, const std::string& yaml_value);

  const std::string& file() const;
  /// The folder of the file, for resolving relative file names.
  std::string directory() const;
  /// The dotted key of this node, e.g. "robot.legs[2].range".
  const std::string& key() const { return key_; }
  SourceLocation where() const;
  /// Where a dotted key below this node is ("planner.planner",
  /// "robot.legs[0].range", "robot.legs.0.range"): the deepest part of it
  /// that the file has.
  SourceLocation locate(const std::string& dotted_key) const;

  bool isMap() const;
  bool isSequence() const;
  bool isScalar() const;
  bool isNull() const;  ///< missing, or written without a value

  // Mappings.
  /// Whether the key is written, even without a value.
  bool has(const std::string& name) const;
  /// The keys of a mapping, in the order written.
  std::vector<std::string> keys() const;
  /// The child; an error when it is missing or has no value (at its own line).
  ConfigNode operator[](const std::string& name) const;
  /// The same mapping without the entries `names`, for a reader that
  /// handles those keys itself before passing the rest on; every entry kept
  /// still names its own line.
  ConfigNode without(std::initializer_list<const char*> names) const;
  /// The same mapping without the entries whose values are mappings: its
  /// plain keys, for allowOnly when the sections are read apart.
  ConfigNode withoutMappings() const;
  /// Rejects any key not in `allowed`.
  void allowOnly(std::initializer_list<const char*> allowed) const;
  void allowOnly(const std::vector<std::string>& allowed) const;

  // Sequences.
  std::size_t size() const;
  ConfigNode operator[](std::size_t index) const;

  // Scalars.
  double asNumber() const;  ///< finite
  int asInteger() const;
  bool asBool() const;
  std::string asText() const;
  Eigen::VectorXd asVector(int expected_size = -1) const;  ///< finite entries
  std::vector<int> asIntegers() const;

  // Shorthands for an optional child with a default.
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;
  bool boolean(const std::string& name, bool fallback) const;
  std::string text(const std::string& name, const std::string& fallback) const;

  // Value checks that name this node; `unit` ("m", "N") is for the message.
  double positive() const;     ///< asNumber() > 0
  double nonNegative() const;  ///< asNumber() >= 0
  double positive(double most, const std::string& unit) const;     ///< 0 < asNumber() <= most
  double nonNegative(double most, const std::string& unit) const;  ///< 0 <= asNumber() <= most
  double within(double least, double most, const std::string& unit) const;  ///< least <= asNumber() <= most
  double magnitude(double most, const std::string& unit) const;    ///< |asNumber()| <= most
  /// asVector with every entry's magnitude at most `most`.
  Eigen::VectorXd asVector(int expected_size, double most, const std::string& unit) const;

  [[noreturn]] void fail(const std::string& message) const;

  struct Data;  // the parsed document (yaml-cpp); defined in the .cpp

 private:
  ConfigNode(std::shared_ptr<Data> document, std::shared_ptr<void> node, std::string key);
  /// The mapping without the entries for which dropped(key, value) holds.
  template <typename Dropped>
  ConfigNode keptUnless(Dropped&& dropped) const;
  /// The child `name`, null or not; false when there is no such key.
  bool child(const std::string& name, ConfigNode& out) const;

  std::shared_ptr<Data> document_;
  std::shared_ptr<void> node_;  // a YAML::Node
  std::string key_;
};

}  // namespace kleg
