#include "kleg/core/problem/elastic_start.h"

#include <algorithm>

namespace kleg {

StartSlack startSlackOf(const Layout& layout, const Eigen::VectorXd& x, double tolerance) {
  StartSlack slack;
  if (x.size() == 0) return slack;
  for (const StartSlackIndex& pair : layout.start_slacks) {
    const double used = x[pair.plus] + x[pair.minus];
    if (used <= tolerance) continue;
    slack.largest = std::max(slack.largest, used);
    ++slack.rows;
  }
  return slack;
}

}  // namespace kleg
