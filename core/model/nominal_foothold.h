#pragma once
/// Where a contact run's foot goes on the reference: the leg's nominal
/// position beside the CoM at the middle of the run,
///   c_ref(t_mid) + R(ψ(t_mid)) r_λ,
/// the nominal S_d of docs/model.md before its z is put on the terrain. The assembler
/// takes it as S_d; the terrain pass snaps it to good ground.

#include <Eigen/Core>

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/model/reference_path.h"

namespace kleg {

/// [m]; `nominal` is r_λ in the body frame.
Eigen::Vector3d nominalFoothold(const ReferencePath& path, const ContactRun& run, double dt,
                                const Eigen::Vector3d& nominal);

}  // namespace kleg
