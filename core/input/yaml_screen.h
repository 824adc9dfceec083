#pragma once
/// Checks on YAML text before it is built into nodes, for what yaml-cpp
/// would accept silently or report only as "bad file": more than one
/// document, nesting deeper than limits::kYamlDepth (refused before the
/// parser recurses further), text that is not UTF-8, and syntax errors.

#include <string>

namespace kleg {

/// Throws InputError naming `source` (the file, or "--set key"), the line
/// when `lines`, and the dotted key, which is `key` at the top of the text.
void screenYaml(const std::string& text, const std::string& source, const std::string& key, bool lines);

}  // namespace kleg
