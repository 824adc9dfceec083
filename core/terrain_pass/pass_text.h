#pragma once
/// Numbers and places as the terrain pass's messages write them.

#include <Eigen/Core>
#include <string>

namespace kleg {

/// Three significant digits: "0.52", "2.5e+05".
std::string shortNumber(double value);
/// `value` to three significant digits, or as many more (up to 17) as it
/// takes to tell it from `limit`: "0.4005" beside 0.4, not "0.4".
std::string numberBeside(double value, double limit);
/// A point of the ground plane to the centimetre: "(1.20, 0.00)".
std::string groundPoint(const Eigen::Vector2d& p);

}  // namespace kleg
