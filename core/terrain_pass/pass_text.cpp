#include "kleg/core/terrain_pass/pass_text.h"

#include <iomanip>
#include <sstream>

namespace kleg {

std::string shortNumber(double value) {
  std::ostringstream out;
  out << std::setprecision(3) << value;
  return out.str();
}

std::string groundPoint(const Eigen::Vector2d& p) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "(" << p.x() + 0.0 << ", " << p.y() + 0.0 << ")";
  return out.str();
}

}  // namespace kleg
