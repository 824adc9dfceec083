#include "kleg/core/input/config_node.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "kleg/core/input/decimal_number.h"
#include "kleg/core/input/did_you_mean.h"
#include "kleg/core/input/input_file.h"
#include "kleg/core/input/limits.h"
#include "kleg/core/input/screened_yaml.h"
#include "kleg/core/input/yaml_screen.h"

namespace kleg {

struct ConfigNode::Data {
  std::string file;
  YAML::Node root;
  /// Dotted keys written from the command line, with the --set path that wrote them.
  std::map<std::string, std::string> overridden;
  /// Where the mappings and lists that a --set copied stood in the file.
  std::map<std::string, YAML::Mark> copied_marks;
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

/// A quoted scalar ("30", '1') is text, whatever it spells (yaml-cpp tags it
/// "!"), and so is one tagged !!str.
bool isText(const YAML::Node& scalar) { return scalar.Tag() == "!" || scalar.Tag() == "tag:yaml.org,2002:str"; }

/// Whether a scalar's tag lets it be read as a number or a boolean: none
/// ("?"), or the YAML core tag of that type.
bool tagAllows(const YAML::Node& scalar, std::initializer_list<const char*> core_tags) {
  if (scalar.Tag() == "?") return true;
  for (const char* tag : core_tags)
    if (scalar.Tag() == std::string("tag:yaml.org,2002:") + tag) return true;
  return false;
}

/// The first entry of a mapping named `name` (the one yaml-cpp's lookup
/// returns); false when there is none.
bool findEntry(const YAML::Node& map, const std::string& name, YAML::Node& value, YAML::Mark& key_mark) {
  for (const auto& entry : map) {
    if (entry.first.IsScalar() && entry.first.Scalar() == name) {
      value.reset(entry.second);
      key_mark = entry.first.Mark();
      return true;
    }
  }
  return false;
}

int lineOf(const YAML::Mark& mark) { return mark.is_null() ? 0 : mark.line + 1; }

constexpr double kLargestInteger = 1e9;  ///< |whole numbers| a scenario may give

std::string childKey(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

/// Where `key` was written: the most specific --set that wrote it or a key
/// above it, else its mark in the file (or, for a mapping or list a --set
/// copied, where the original stood).
SourceLocation locationOf(const ConfigNode::Data& document, const std::string& key, const YAML::Mark& mark) {
  const std::string* set = nullptr;
  std::size_t longest = 0;
  for (const auto& [written, path] : document.overridden) {
    const bool covers = key == written || key.rfind(written + ".", 0) == 0 || key.rfind(written + "[", 0) == 0;
    if (covers && (set == nullptr || written.size() >= longest)) {
      set = &path;
      longest = written.size();
    }
  }
  if (set != nullptr) return {"--set " + *set, 0};
  if (mark.is_null()) {
    const auto copied = document.copied_marks.find(key);
    if (copied != document.copied_marks.end()) return {document.file, lineOf(copied->second)};
  }
  return {document.file, lineOf(mark)};
}

/// One part of a --set key: a name, or a list index written `[i]`.
struct KeyPart {
  std::string text;
  bool bracketed = false;
};

bool isIndex(const std::string& text) {
  return !text.empty() && text.size() < 10 && text.find_first_not_of("0123456789") == std::string::npos;
}

/// The parts of a --set key, as messages print it ("robot.legs[0].range")
/// or dotted ("robot.legs.0.range"): names between dots, each followed by
/// any number of `[digits]`; no part may be empty.
std::vector<KeyPart> keyParts(const std::string& path, const SourceLocation& where) {
  const auto refuse = [&](const std::string& why) { throw InputError(where, path, why); };
  if (path.empty()) refuse("empty key");
  std::vector<KeyPart> parts;
  std::size_t at = 0;
  while (true) {
    const std::size_t end = std::min(path.find_first_of(".[]", at), path.size());
    if (end == at) refuse(path[at] == ']' ? "']' without its '['" : "empty part in the key");
    if (path[end] == ']') refuse("']' without its '['");
    parts.push_back({path.substr(at, end - at)});
    at = end;
    while (at < path.size() && path[at] == '[') {
      const std::size_t close = path.find_first_of("[]", at + 1);
      if (close == std::string::npos || path[close] != ']') refuse("'[' without its ']'");
      const std::string index = path.substr(at + 1, close - at - 1);
      if (!isIndex(index)) refuse("'[" + index + "]' is not a list index: write its digits, as [0]");
      parts.push_back({index, true});
      at = close + 1;
    }
    if (at == path.size()) return parts;
    if (path[at] != '.') refuse("'" + path.substr(at) + "' follows ']' without a '.'");
    if (++at == path.size()) refuse("empty part in the key");
  }
}

/// The entry `part` names in a list: digits, within its size.
std::size_t listIndex(const YAML::Node& list, const KeyPart& part, const SourceLocation& where,
                      const std::string& dotted_path) {
  const std::string written = part.bracketed ? "[" + part.text + "]" : part.text;
  if (!isIndex(part.text) || std::stoul(part.text) >= list.size())
    throw InputError(where, dotted_path,
                     "'" + written + "' is not an index of the list (0.." + std::to_string(list.size()) + " excluded)");
  return std::stoul(part.text);
}

/// A new mapping or list with the entries of `original` but `part` set to
/// `value`: the original may be shared through an alias, which must not change.
YAML::Node withEntry(const YAML::Node& original, const std::string& part, const YAML::Node& value) {
  if (original.IsSequence()) {
    YAML::Node copy(YAML::NodeType::Sequence);
    const std::size_t index = std::stoul(part);
    for (std::size_t i = 0; i < original.size(); ++i) copy.push_back(i == index ? value : original[i]);
    return copy;
  }
  YAML::Node copy(YAML::NodeType::Map);
  bool replaced = false;
  if (original.IsMap()) {
    for (const auto& entry : original) {
      const bool target = !replaced && entry.first.IsScalar() && entry.first.Scalar() == part;
      copy.force_insert(entry.first, target ? value : entry.second);
      replaced = replaced || target;
    }
  }
  if (!replaced) copy.force_insert(part, value);
  return copy;
}

}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<Data> document, std::shared_ptr<void> node, std::string key)
    : document_(std::move(document)), node_(std::move(node)), key_(std::move(key)) {}

ConfigNode ConfigNode::loadString(const std::string& text, const std::string& file) {
  auto document = std::make_shared<Data>();
  document->file = file;
  try {
    document->root = loadScreenedYaml(text, file);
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
  const std::vector<KeyPart> parts = keyParts(dotted_path, where);

  // The mappings and lists from this node down to the one that gets the
  // value (a missing one is null), with their dotted keys.
  std::vector<YAML::Node> path{yaml(node_)};
  std::vector<std::string> keys{key_};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const YAML::Node& node = path.back();
    const std::string& part = parts[i].text;
    YAML::Node next;
    if (parts[i].bracketed && !node.IsSequence()) {
      throw InputError(where, dotted_path,
                       "'[" + part + "]' indexes a list, but " + (keys.back().empty() ? "the scenario" : keys.back()) +
                           (node.IsDefined() && !node.IsNull() ? " is not one" : " is not written"));
    } else if (node.IsSequence()) {
      const std::size_t index = listIndex(node, parts[i], where, dotted_path);
      keys.push_back(keys.back() + "[" + std::to_string(index) + "]");
      next.reset(node[index]);
    } else if (node.IsMap() || !node.IsDefined() || node.IsNull()) {
      keys.push_back(childKey(keys.back(), part));
      YAML::Mark ignored;
      if (node.IsMap()) findEntry(node, part, next, ignored);
    } else {
      throw InputError(where, dotted_path, "'" + part + "' is inside a value that is not a mapping");
    }
    if (i + 1 < parts.size()) path.push_back(next);
  }
  const std::string& key = keys.back();

  if (yaml_value.size() > limits::kScenarioBytes)
    throw InputError(where, key, "the value has " + std::to_string(yaml_value.size()) + " bytes, more than the " +
                                     std::to_string(limits::kScenarioBytes) + " a scenario file may have");
  screenYaml(yaml_value, where.file, key, false);
  YAML::Node value;
  try {
    value.reset(YAML::Load(yaml_value));
  } catch (const YAML::Exception& e) {
    throw InputError(where, key, "not valid YAML: " + e.msg);
  }

  // Rebuild the path from copies, bottom up, keeping where each stood.
  for (std::size_t i = path.size(); i-- > 0;) {
    const YAML::Node& original = path[i];
    if (original.IsDefined() && !original.IsNull()) {
      if (!original.Mark().is_null()) document_->copied_marks.emplace(keys[i], original.Mark());
    } else {
      document_->overridden.emplace(keys[i], dotted_path);  // made for this --set
    }
    value.reset(withEntry(original, parts[i].text, value));  // reset: assigning a Node rewrites the node it refers to
  }
  static_cast<Handle*>(node_.get())->node.reset(value);
  if (key_.empty()) document_->root.reset(value);
  document_->overridden[key] = dotted_path;
}

const std::string& ConfigNode::file() const { return document_->file; }

std::string ConfigNode::directory() const {
  const std::string& f = document_->file;
  const auto slash = f.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : f.substr(0, slash == 0 ? 1 : slash);
}

SourceLocation ConfigNode::where() const {
  const YAML::Mark& key_mark = keyMark(node_);
  const YAML::Mark mark = key_mark.is_null() ? yaml(node_).Mark() : key_mark;
  return locationOf(*document_, key_, mark);
}

bool ConfigNode::child(const std::string& name, ConfigNode& out) const {
  if (!isMap()) return false;
  YAML::Node value;
  YAML::Mark key_mark;
  if (!findEntry(yaml(node_), name, value, key_mark)) return false;
  out = ConfigNode(document_, wrap(value, key_mark), childKey(key_, name));
  return true;
}

SourceLocation ConfigNode::locate(const std::string& dotted_key) const {
  ConfigNode node = *this;
  std::vector<KeyPart> parts;
  try {
    parts = keyParts(dotted_key, where());
  } catch (const InputError&) {
    return where();
  }
  for (const KeyPart& part : parts) {
    if (!part.bracketed && node.isMap() && node.child(part.text, node)) continue;
    if (node.isSequence() && isIndex(part.text) && std::stoul(part.text) < node.size()) {
      node = node[static_cast<std::size_t>(std::stoul(part.text))];
      continue;
    }
    break;
  }
  return node.where();
}

bool ConfigNode::isMap() const { return yaml(node_).IsMap(); }
bool ConfigNode::isSequence() const { return yaml(node_).IsSequence(); }
bool ConfigNode::isScalar() const { return yaml(node_).IsScalar(); }

bool ConfigNode::isNull() const { return !yaml(node_).IsDefined() || yaml(node_).IsNull(); }

bool ConfigNode::has(const std::string& name) const {
  ConfigNode ignored = *this;
  return child(name, ignored);
}

ConfigNode ConfigNode::operator[](const std::string& name) const {
  if (!isMap()) fail("must be a mapping");
  ConfigNode found = *this;
  if (!child(name, found)) throw InputError(where(), childKey(key_, name), "missing");
  if (found.isNull()) found.fail("has no value");
  return found;
}

template <typename Dropped>
ConfigNode ConfigNode::keptUnless(Dropped&& dropped) const {
  if (!isMap()) return *this;
  YAML::Node kept(YAML::NodeType::Map);
  for (const auto& entry : yaml(node_))
    if (!dropped(entry.first, entry.second)) kept.force_insert(entry.first, entry.second);
  // The new mapping has no place in the file; it stands where this one does.
  const YAML::Mark& key_mark = keyMark(node_);
  return ConfigNode(document_, wrap(kept, key_mark.is_null() ? yaml(node_).Mark() : key_mark), key_);
}

ConfigNode ConfigNode::without(std::initializer_list<const char*> names) const {
  return keptUnless([&](const YAML::Node& key, const YAML::Node&) {
    return key.IsScalar() &&
           std::any_of(names.begin(), names.end(), [&](const char* name) { return key.Scalar() == name; });
  });
}

ConfigNode ConfigNode::withoutMappings() const {
  return keptUnless([](const YAML::Node&, const YAML::Node& value) { return value.IsMap(); });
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
    const YAML::Mark mark = entry.first.Mark();
    const SourceLocation at = locationOf(*document_, childKey(key_, name), mark);
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const std::string nearest = nearestName(name, allowed);
      throw InputError(at, childKey(key_, name),
                       "unknown key" + (nearest.empty() ? "" : ", did you mean " + nearest + "?") +
                           " (expected one of: " + list + ")");
    }
    // yaml-cpp keeps both entries and reads the first: a second one is a mistake.
    if (!seen.insert(name).second) throw InputError(at, childKey(key_, name), "given twice");
  }
}

std::vector<std::string> ConfigNode::keys() const {
  if (!isMap()) fail("must be a mapping");
  std::vector<std::string> names;
  for (const auto& entry : yaml(node_)) {
    if (!entry.first.IsScalar()) throw InputError(where(), key_, "keys must be plain names");
    names.push_back(entry.first.Scalar());
  }
  return names;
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
  if (isText(yaml(node_))) fail("must be a number, not the text \"" + yaml(node_).Scalar() + "\"");
  if (!tagAllows(yaml(node_), {"int", "float"})) fail("must be a number, not a value tagged " + yaml(node_).Tag());
  double value = 0.0;
  if (const std::optional<double> decimal = decimalNumber(yaml(node_).Scalar())) {
    value = *decimal;
  } else {
    try {
      value = yaml(node_).as<double>();
    } catch (const YAML::Exception&) {
      fail("must be a number, not '" + yaml(node_).Scalar() + "'");
    }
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
  if (isText(yaml(node_))) fail("must be true or false, not the text \"" + yaml(node_).Scalar() + "\"");
  if (!tagAllows(yaml(node_), {"bool"})) fail("must be true or false, not a value tagged " + yaml(node_).Tag());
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

double ConfigNode::positive(double most, const std::string& unit) const {
  const double value = positive();
  if (value > most) fail("must be at most " + quantityText(most, unit));
  return value;
}

double ConfigNode::nonNegative(double most, const std::string& unit) const {
  const double value = nonNegative();
  if (value > most) fail("must be at most " + quantityText(most, unit));
  return value;
}

double ConfigNode::within(double least, double most, const std::string& unit) const {
  const double value = asNumber();
  if (value < least || value > most)
    fail("must be between " + quantityText(least, "") + " and " + quantityText(most, unit));
  return value;
}

double ConfigNode::magnitude(double most, const std::string& unit) const {
  const double value = asNumber();
  if (std::abs(value) > most) fail("must be within ±" + quantityText(most, unit));
  return value;
}

Eigen::VectorXd ConfigNode::asVector(int expected_size, double most, const std::string& unit) const {
  const Eigen::VectorXd v = asVector(expected_size);
  for (int i = 0; i < v.size(); ++i) (*this)[static_cast<std::size_t>(i)].magnitude(most, unit);
  return v;
}

void ConfigNode::fail(const std::string& message) const { throw InputError(where(), key_, message); }

}  // namespace kleg
