#pragma once
/// Pinocchio's model of a URDF, read in urdf_model.cpp alone: its parser's
/// headers are the heaviest of Pinocchio's, and only this source needs them.

#include <pinocchio/multibody/fwd.hpp>
#include <string>

#include "kleg/core/input/error.h"

namespace kleg::simulate {

/// The URDF at `urdf_path` with a free flyer on its root link into `model`;
/// a file Pinocchio cannot read is an InputError at `where`, key robot.urdf.
void buildUrdfModel(const std::string& urdf_path, const SourceLocation& where, pinocchio::Model& model);

}  // namespace kleg::simulate
