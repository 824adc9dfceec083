#pragma once
/// "Did you mean ...?": the known name nearest to one mistyped.

#include <string>
#include <vector>

namespace kleg::session {

/// The name of `names` at most two edits from `name` (the nearest), or ""
/// when none is.
std::string nearestName(const std::string& name, const std::vector<std::string>& names);

}  // namespace kleg::session
