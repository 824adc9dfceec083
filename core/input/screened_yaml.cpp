#include "kleg/core/input/screened_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <vector>

#include "kleg/core/input/limits.h"
#include "kleg/core/input/utf8.h"
#include "kleg/core/input/yaml_screen.h"

namespace kleg {
namespace {

/// Whether the loaded `node`, `depth` mappings and lists deep, holds nothing
/// the screen refuses: no mapping or list deeper than limits::kYamlDepth and
/// no scalar that is not UTF-8. Aliases are followed, so a shared node is
/// visited once per use; `visits` bounds the walk (false when it runs out).
bool passesScreen(const YAML::Node& node, int depth, std::size_t& visits) {
  if (visits == 0) return false;
  --visits;
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return invalidUtf8(node.Scalar()) == std::string::npos;
    case YAML::NodeType::Sequence:
      if (depth >= limits::kYamlDepth) return false;
      for (const YAML::Node& entry : node)
        if (!passesScreen(entry, depth + 1, visits)) return false;
      return true;
    case YAML::NodeType::Map:
      if (depth >= limits::kYamlDepth) return false;
      for (const auto& entry : node)
        if (!passesScreen(entry.first, depth + 1, visits) || !passesScreen(entry.second, depth + 1, visits))
          return false;
      return true;
    default:
      return true;
  }
}

/// The text's one document, when the screen would pass it; otherwise false.
bool loadClean(const std::string& text, YAML::Node& loaded) {
  if (invalidUtf8(text) != std::string::npos) return false;
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);  // yaml-cpp's own depth guard bounds its recursion
  } catch (const YAML::Exception&) {
    return false;
  }
  if (documents.size() > 1) return false;
  if (documents.empty()) return true;  // loaded stays null, as YAML::Load gives
  // Every node the screen sees takes a byte of the text or is an entry's
  // missing value: more visits than that means aliases repeat nodes.
  std::size_t visits = 2 * text.size() + 2;
  if (!passesScreen(documents.front(), 0, visits)) return false;
  loaded = documents.front();
  return true;
}

}  // namespace

YAML::Node loadScreenedYaml(const std::string& text, const std::string& source, const std::string& key, bool lines) {
  YAML::Node node;
  if (loadClean(text, node)) return node;
  screenYaml(text, source, key, lines);
  return YAML::Load(text);
}

}  // namespace kleg
