#include "kleg/core/input/config_node.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "kleg/core/input/input_file.h"
#include "kleg/core/input/limits.h"

namespace kleg {

struct ConfigNode::Data {
  std::string file;
  YAML::Node root;
  std::set<std::string> overridden;  // dotted keys set from the command line
};

namespace {

/// What a ConfigNode holds: the YAML node and, for a mapping entry, where its
/// key stands. Errors about a whole value name the key's line, which for a
/// block mapping or list is the line above its first entry.
struct Handle {
  YAML::Node node;
  YAML::Mark key_mark = YAML::Mark::null_mark();
};

const YAML::Node& yaml(const std::shared_ptr<void>& node) { return static_cast<const Handle*>(node.get())->node; }

const YAML::Mark& keyMark(const std::shared_ptr<void>& node) { return static_cast<const Handle*>(node.get())->key_mark; }

std::shared_ptr<void> wrap(const YAML::Node& node, const YAML::Mark& key_mark = YAML::Mark::null_mark()) {
  return std::make_shared<Handle>(Handle{node, key_mark});
}

/// The mark of the first key `name` of a mapping (the entry yaml-cpp's
/// lookup returns).
YAML::Mark markOfKey(const YAML::Node& map, const std::string& name) {
  for (const auto& entry : map)
    if (entry.first.IsScalar() && entry.first.Scalar() == name) return entry.first.Mark();
  return YAML::Mark::null_mark();
}

/// A quoted scalar ("30", '1') is text, whatever it spells: yaml-cpp tags it "!".
bool quoted(const YAML::Node& scalar) { return scalar.Tag() == "!"; }

int lineOf(const YAML::Mark& mark) { return mark.is_null() ? 0 : mark.line + 1; }

constexpr double kLargestInteger = 1e9;  ///< |whole numbers| a scenario may give

std::string childKey(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<Data> document, std::shared_ptr<void> node, std::string key)
    : document_(std::move(document)), node_(std::move(node)), key_(std::move(key)) {}

ConfigNode ConfigNode::loadString(const std::string& text, const std::string& file) {
  auto document = std::make_shared<Data>();
  document->file = file;
  try {
    document->root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({file, std::max(lineOf(e.mark), 1)}, "", "not valid YAML: " + e.msg);
  }
  if (!document->root.IsDefined() || document->root.IsNull())
    throw InputError({file, std::max(lineOf(document->root.Mark()), 1)}, "",
                     "the scenario is empty: it must be a YAML mapping (robot, task, gait, ...)");
  if (!document->root.IsMap())
    throw InputError({file, std::max(lineOf(document->root.Mark()), 1)}, "",
                     "the scenario must be a YAML mapping (robot, task, gait, ...), not a " +
                         std::string(document->root.IsSequence() ? "list" : "single value"));
  return ConfigNode(document, wrap(document->root), "");
}

ConfigNode ConfigNode::loadFile(const std::string& path) {
  const InputFile file = readInputFile(path, limits::kScenarioBytes);
  if (!file.problem.empty()) throw InputError({path, 0}, "", "the scenario file " + file.problem);
  return loadString(file.text, path);
}

void ConfigNode::override(const std::string& dotted_path, const std::string& yaml_value) {
  const SourceLocation where{"--set " + dotted_path, 0};
  YAML::Node value;
  try {
    value = YAML::Load(yaml_value);
  } catch (const YAML::Exception& e) {
    throw InputError(where, dotted_path, "not a valid YAML value: " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream stream(dotted_path);
  for (std::string part; std::getline(stream, part, '.');) {
    if (part.empty()) throw InputError(where, dotted_path, "empty component in the key");
    parts.push_back(part);
  }
  if (parts.empty()) throw InputError(where, dotted_path, "empty key");

  // Walk with copies of YAML::Node handles: they refer to the same document.
  YAML::Node current = yaml(node_);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (current.IsSequence()) {
      char* end = nullptr;
      const long index = std::strtol(part.c_str(), &end, 10);
      if (*end != '\0' || index < 0 || static_cast<std::size_t>(index) >= current.size())
        throw InputError(where, dotted_path, "'" + part + "' is not an index of the list");
      if (last) {
        current[static_cast<std::size_t>(index)] = value;
      } else {
        YAML::Node next = current[static_cast<std::size_t>(index)];
        current.reset(next);
      }
    } else {
      if (!current.IsMap() && !current.IsNull())
        throw InputError(where, dotted_path, "'" + part + "' is inside a value that is not a mapping");
      if (last) {
        current[part] = value;
      } else {
        if (!current[part]) current[part] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = current[part];
        current.reset(next);
      }
    }
  }
  // Record the normalised key so errors point at the command line.
  std::string key;
  YAML::Node walk = yaml(node_);
  for (const std::string& part : parts) {
    if (walk.IsSequence()) {
      key += "[" + part + "]";
      YAML::Node next = walk[static_cast<std::size_t>(std::stoul(part))];
      walk.reset(next);
    } else {
      key = childKey(key, part);
      YAML::Node next = walk[part];
      walk.reset(next);
    }
  }
  document_->overridden.insert(key);
}

const std::string& ConfigNode::file() const { return document_->file; }

std::string ConfigNode::directory() const {
  const std::string& f = document_->file;
  const auto slash = f.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : f.substr(0, slash == 0 ? 1 : slash);
}

SourceLocation ConfigNode::where() const {
  for (const std::string& set : document_->overridden) {
    if (key_ == set || key_.rfind(set + ".", 0) == 0 || key_.rfind(set + "[", 0) == 0)
      return {"--set " + set, 0};
  }
  const YAML::Mark& key_mark = keyMark(node_);
  const YAML::Mark mark = key_mark.is_null() ? yaml(node_).Mark() : key_mark;
  return {document_->file, lineOf(mark)};
}

SourceLocation ConfigNode::locate(const std::string& dotted_key) const {
  ConfigNode node = *this;
  std::stringstream stream(dotted_key);
  for (std::string part; std::getline(stream, part, '.');) {
    if (node.isMap() && node.has(part)) {
      node = node[part];
    } else if (node.isSequence() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos &&
               std::stoul(part) < node.size()) {
      node = node[static_cast<std::size_t>(std::stoul(part))];
    } else {
      break;
    }
  }
  return node.where();
}

bool ConfigNode::isMap() const { return yaml(node_).IsMap(); }
bool ConfigNode::isSequence() const { return yaml(node_).IsSequence(); }
bool ConfigNode::isScalar() const { return yaml(node_).IsScalar(); }
bool ConfigNode::isNull() const { return !yaml(node_).IsDefined() || yaml(node_).IsNull(); }

bool ConfigNode::has(const std::string& name) const {
  if (!isMap()) return false;
  const YAML::Node child = yaml(node_)[name];
  return child.IsDefined() && !child.IsNull();
}

ConfigNode ConfigNode::operator[](const std::string& name) const {
  if (!isMap()) fail("must be a mapping");
  const YAML::Node child = yaml(node_)[name];
  if (!child.IsDefined() || child.IsNull())
    throw InputError(where(), childKey(key_, name), "missing");
  return ConfigNode(document_, wrap(child, markOfKey(yaml(node_), name)), childKey(key_, name));
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> names;
  if (!isMap()) return names;
  for (const auto& entry : yaml(node_)) {
    if (!entry.first.IsScalar())
      throw InputError(where(), key_, "keys must be plain names");
    names.push_back(entry.first.Scalar());
  }
  return names;
}

void ConfigNode::allowOnly(std::initializer_list<const char*> allowed) const {
  allowOnly(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void ConfigNode::allowOnly(const std::vector<std::string>& allowed) const {
  if (!isMap()) fail("must be a mapping");
  std::set<std::string> seen;
  for (const auto& entry : yaml(node_)) {
    if (!entry.first.IsScalar()) throw InputError(where(), key_, "keys must be plain names");
    const std::string& name = entry.first.Scalar();
    const SourceLocation at{document_->file, lineOf(entry.first.Mark())};
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(at, childKey(key_, name), "unknown key (expected one of: " + list + ")");
    }
    // yaml-cpp keeps both entries and reads the first: a second one is a mistake.
    if (!seen.insert(name).second) throw InputError(at, childKey(key_, name), "given twice");
  }
}

std::size_t ConfigNode::size() const {
  if (!isSequence()) fail("must be a list");
  return yaml(node_).size();
}

ConfigNode ConfigNode::operator[](std::size_t index) const {
  if (!isSequence()) fail("must be a list");
  if (index >= yaml(node_).size()) fail("has no entry " + std::to_string(index));
  return ConfigNode(document_, wrap(yaml(node_)[index]), key_ + "[" + std::to_string(index) + "]");
}

double ConfigNode::asNumber() const {
  if (!isScalar()) fail("must be a number");
  if (quoted(yaml(node_))) fail("must be a number, not the text \"" + yaml(node_).Scalar() + "\"");
  double value = 0.0;
  try {
    value = yaml(node_).as<double>();
  } catch (const YAML::Exception&) {
    fail("must be a number, not '" + yaml(node_).Scalar() + "'");
  }
  if (!std::isfinite(value)) fail("must be a finite number");
  return value;
}

int ConfigNode::asInteger() const {
  const double value = asNumber();
  if (value != std::floor(value)) fail("must be a whole number");
  if (std::abs(value) > kLargestInteger) fail("is too large (at most 1e9 in magnitude)");
  return static_cast<int>(value);
}

bool ConfigNode::asBool() const {
  if (!isScalar()) fail("must be true or false");
  if (quoted(yaml(node_))) fail("must be true or false, not the text \"" + yaml(node_).Scalar() + "\"");
  try {
    return yaml(node_).as<bool>();
  } catch (const YAML::Exception&) {
    fail("must be true or false, not '" + yaml(node_).Scalar() + "'");
  }
}

std::string ConfigNode::asText() const {
  if (!isScalar()) fail("must be a text value");
  return yaml(node_).Scalar();
}

Eigen::VectorXd ConfigNode::asVector(int expected_size) const {
  if (!isSequence()) fail("must be a list of numbers");
  const int n = static_cast<int>(size());
  if (expected_size >= 0 && n != expected_size)
    fail("must have " + std::to_string(expected_size) + " numbers, not " + std::to_string(n));
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = (*this)[static_cast<std::size_t>(i)].asNumber();
  return v;
}

std::vector<int> ConfigNode::asIntegers() const {
  if (!isSequence()) fail("must be a list of whole numbers");
  std::vector<int> v;
  for (std::size_t i = 0; i < size(); ++i) v.push_back((*this)[i].asInteger());
  return v;
}

double ConfigNode::number(const std::string& name, double fallback) const {
  return has(name) ? (*this)[name].asNumber() : fallback;
}
int ConfigNode::integer(const std::string& name, int fallback) const {
  return has(name) ? (*this)[name].asInteger() : fallback;
}
bool ConfigNode::boolean(const std::string& name, bool fallback) const {
  return has(name) ? (*this)[name].asBool() : fallback;
}
std::string ConfigNode::text(const std::string& name, const std::string& fallback) const {
  return has(name) ? (*this)[name].asText() : fallback;
}

double ConfigNode::positive() const {
  const double value = asNumber();
  if (value <= 0.0) fail("must be positive");
  return value;
}

double ConfigNode::nonNegative() const {
  const double value = asNumber();
  if (value < 0.0) fail("must not be negative");
  return value;
}

namespace {

std::string quantity(double value, const std::string& unit) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return unit.empty() ? text : std::string(text) + " " + unit;
}

}  // namespace

double ConfigNode::positive(double most, const std::string& unit) const {
  const double value = positive();
  if (value > most) fail("must be at most " + quantity(most, unit));
  return value;
}

double ConfigNode::nonNegative(double most, const std::string& unit) const {
  const double value = nonNegative();
  if (value > most) fail("must be at most " + quantity(most, unit));
  return value;
}

double ConfigNode::within(double least, double most, const std::string& unit) const {
  const double value = asNumber();
  if (value < least || value > most)
    fail("must be between " + quantity(least, "") + " and " + quantity(most, unit));
  return value;
}

double ConfigNode::magnitude(double most, const std::string& unit) const {
  const double value = asNumber();
  if (std::abs(value) > most) fail("must be within ±" + quantity(most, unit));
  return value;
}

Eigen::VectorXd ConfigNode::asVector(int expected_size, double most, const std::string& unit) const {
  const Eigen::VectorXd v = asVector(expected_size);
  for (int i = 0; i < v.size(); ++i) (*this)[static_cast<std::size_t>(i)].magnitude(most, unit);
  return v;
}

void ConfigNode::fail(const std::string& message) const { throw InputError(where(), key_, message); }

}  // namespace kleg
