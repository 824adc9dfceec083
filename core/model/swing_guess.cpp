#include "kleg/core/model/swing_guess.h"

#include <algorithm>

namespace kleg {

std::vector<Eigen::Vector3d> straightSwingGuess(const AirRun& run, const Eigen::Vector3d& lift,
                                                const Eigen::Vector3d& touch, double clearance,
                                                const Terrain& terrain) {
  std::vector<Eigen::Vector3d> positions;
  const int n = run.intervalCount();
  for (int j = run.first; j <= run.last + 1; ++j) {
    const double s = static_cast<double>(j - run.first) / n;
    Eigen::Vector3d p = lift + s * (touch - lift);
    p.z() = std::max(p.z(), terrain.height(p.x(), p.y())) + clearance;
    positions.push_back(p);
  }
  return positions;
}

}  // namespace kleg
