#pragma once
/// A YAML text built into nodes only once the checks of yaml_screen.h pass.
/// A text they would pass is parsed once: it is loaded, and the loaded nodes
/// are checked for what the screen checks. Any other text is screened
/// after that load, as a pass of its own, so that its first problem in
/// reading order is the one reported. The load before the screen recurses
/// as deep as the text nests, up to yaml-cpp's own guard (about 500
/// levels, under 256 KB of stack).

#include <yaml-cpp/node/node.h>

#include <string>

namespace kleg {

/// The node of `text` (null for an empty text). Throws screenYaml's
/// InputError, or YAML::Exception where the screen passes and yaml-cpp
/// still refuses the text.
YAML::Node loadScreenedYaml(const std::string& text, const std::string& source, const std::string& key, bool lines);

}  // namespace kleg
