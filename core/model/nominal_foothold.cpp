#include "kleg/core/model/nominal_foothold.h"

#include "kleg/core/model/rotation.h"

namespace kleg {

Eigen::Vector3d nominalFoothold(const ReferencePath& path, const ContactRun& run, double dt,
                                const Eigen::Vector3d& nominal) {
  const double t_mid = run.middleTime(dt);
  return path.position(t_mid) + yawRotation(path.yaw(t_mid)) * nominal;
}

}  // namespace kleg
