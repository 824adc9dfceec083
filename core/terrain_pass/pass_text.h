#pragma once
/// Numbers and places as the terrain pass's messages write them.

#include <Eigen/Core>
#include <string>

namespace kleg {

/// Three significant digits: "0.52", "2.5e+05".
std::string shortNumber(double value);
/// The most significant digits numberBeside writes.
constexpr int kMostDigitsBeside = 5;

/// `value` to three significant digits, or as many more (up to
/// kMostDigitsBeside) as it takes to tell it from `limit`: "0.4004" beside
/// 0.4, not "0.4"; closer than that, "just under 0.05" (or "just over"), never
/// the rounding noise of "0.04999999999999996".
std::string numberBeside(double value, double limit);
/// A point of the ground plane to the centimetre: "(1.20, 0.00)".
std::string groundPoint(const Eigen::Vector2d& p);

}  // namespace kleg
