#pragma once
/// The name a misspelt one most likely meant: "did you mean nominal_height?"
/// for nominal_heigth.

#include <string>
#include <vector>

namespace kleg {

/// The edits (insert, delete, replace, swap two neighbours) from `a` to `b`.
int editDistance(const std::string& a, const std::string& b);

/// The nearest of `known` to `name`, within two edits, or empty; the first
/// listed among equally near ones.
std::string nearestName(const std::string& name, const std::vector<std::string>& known);

}  // namespace kleg
