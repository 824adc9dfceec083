#pragma once
/// Numbers and places as the terrain pass's messages write them.

#include <Eigen/Core>
#include <string>

namespace kleg {

/// Three significant digits: "0.52", "2.5e+05".
std::string shortNumber(double value);
/// A point of the ground plane to the centimetre: "(1.20, 0.00)".
std::string groundPoint(const Eigen::Vector2d& p);

}  // namespace kleg
