#include "kleg/tools/simulate/urdf_model.h"

#include <pinocchio/parsers/urdf.hpp>

namespace kleg::simulate {

void buildUrdfModel(const std::string& urdf_path, const SourceLocation& where, pinocchio::Model& model) {
  try {
    pinocchio::urdf::buildModel(urdf_path, pinocchio::JointModelFreeFlyer(), model);
  } catch (const std::exception& error) {
    throw InputError(where, "robot.urdf", urdf_path + ": " + error.what());
  }
}

}  // namespace kleg::simulate
