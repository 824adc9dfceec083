#include "kleg/core/input/screened_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string_view>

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

/// Whether yaml-cpp reads `text` as UTF-8 with lines where they seem and
/// none starts with what could end a document or begin another ("---",
/// "..." or a directive's "%"). A NUL byte or a byte-order mark could make
/// yaml-cpp read the text as UTF-16 or UTF-32; a lone '\r' counts as a line
/// break here, though yaml-cpp reads it as none.
bool plainLines(std::string_view text) {
  if (text.find('\0') != std::string_view::npos || text.rfind("\xEF\xBB\xBF", 0) == 0) return false;
  for (std::size_t line = 0; line < text.size();) {
    const std::string_view rest = text.substr(line);
    if (rest.front() == '%' || rest.rfind("---", 0) == 0 || rest.rfind("...", 0) == 0) return false;
    const std::size_t end = text.find_first_of("\n\r", line);
    if (end == std::string_view::npos) break;
    line = end + 1;
  }
  return true;
}

/// Whether yaml-cpp's load of a text of plainLines read all of it: its top
/// is a block mapping whose keys start in the first column, which only the
/// end of the text or a document marker or directive at a line's start closes.
bool loadedWhole(const YAML::Node& root) {
  return root.IsMap() && root.Style() == YAML::EmitterStyle::Block && !root.Mark().is_null() &&
         root.Mark().column == 0;
}

/// The text's one document, when it was read whole and the screen would
/// pass it; otherwise false.
bool loadClean(const std::string& text, YAML::Node& loaded) {
  if (invalidUtf8(text) != std::string::npos || !plainLines(text)) return false;
  YAML::Node root;
  try {
    root = YAML::Load(text);  // yaml-cpp's own depth guard bounds its recursion
  } catch (const YAML::Exception&) {
    return false;
  }
  if (!loadedWhole(root)) return false;
  // Every node the screen sees takes a byte of the text or is an entry's
  // missing value: more visits than that means aliases repeat nodes.
  std::size_t visits = 2 * text.size() + 2;
  if (!passesScreen(root, 0, visits)) return false;
  loaded = root;
  return true;
}

}  // namespace

YAML::Node loadScreenedYaml(const std::string& text, const std::string& file) {
  YAML::Node node;
  if (loadClean(text, node)) return node;
  screenYaml(text, file, "", true);
  return YAML::Load(text);
}

}  // namespace kleg
