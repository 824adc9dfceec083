#pragma once
/// A scenario file's YAML built into nodes once the checks of yaml_screen.h
/// pass, in one parse where the text allows it: a text whose top is a block
/// mapping from the first column, with no document marker or directive at
/// the start of any line, holds one document that yaml-cpp's load reads to
/// its end, so the loaded nodes are checked for what the screen checks
/// instead of screening the text as a parse of its own. Any other text, and
/// one that fails a check, is screened first, as before, so that every
/// message and its order stay the screen's. The load before the screen
/// recurses as deep as the text nests, up to yaml-cpp's own guard (about
/// 500 levels, under 256 KB of stack).

#include <yaml-cpp/node/node.h>

#include <string>

namespace kleg {

/// The node of a scenario file's `text` (null for an empty text). Throws
/// screenYaml's InputError naming `file`, or YAML::Exception where the screen
/// passes and yaml-cpp still refuses the text.
YAML::Node loadScreenedYaml(const std::string& text, const std::string& file);

}  // namespace kleg
