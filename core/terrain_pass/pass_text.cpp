#include "kleg/core/terrain_pass/pass_text.h"

#include <iomanip>
#include <sstream>

namespace kleg {

namespace {

std::string significant(double value, int digits) {
  std::ostringstream out;
  out << std::setprecision(digits) << value;
  return out.str();
}

}  // namespace

std::string shortNumber(double value) { return significant(value, 3); }

std::string numberBeside(double value, double limit) {
  int digits = 3;
  while (digits < kMostDigitsBeside && significant(value, digits) == significant(limit, digits)) ++digits;
  if (significant(value, digits) != significant(limit, digits)) return significant(value, digits);
  return (value < limit ? "just under " : "just over ") + significant(limit, 3);
}

std::string groundPoint(const Eigen::Vector2d& p) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "(" << p.x() + 0.0 << ", " << p.y() + 0.0 << ")";
  return out.str();
}

}  // namespace kleg
