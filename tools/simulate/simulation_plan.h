#pragma once
/// What `kleg simulate` reads of a solution.json (docs/outputs.md): the plan
/// in joint space of a URDF robot, its centroidal references and contacts.
/// Plain data, read once; the simulation refers to it by index.

#include <array>
#include <string>
#include <vector>

#include "kleg/core/terrain/level_pieces.h"

namespace kleg {
struct Scenario;
struct Plan;
struct JointSpacePlan;
}  // namespace kleg

namespace kleg::simulate {

/// A leg: its foot frame in the URDF and the sphere that stands for the foot.
struct SimulatedLeg {
  std::string name;
  std::string frame;
  double foot_radius = 0.0;  ///< [m] as robot.legs[].foot_radius wrote it (0: a point foot)
  double max_normal_force = 0.0;  ///< [N] robot.legs[].max_normal_force; 0 where it is null (no limit)
};

struct SimulationPlan {
  std::string path;  ///< the solution.json read, for messages
  std::string urdf;  ///< robot.urdf as written
  std::string urdf_sha256;  ///< robot.sha256: of the URDF the plan was made for, hex
  std::string terrain;  ///< terrain.type
  LevelPieces ground;   ///< terrain.levels; no heights: a terrain that is not level pieces (refused)
  double friction = 0.0;  ///< μ the plan was made with
  std::array<double, 3> gravity{0.0, 0.0, -9.81};  ///< [m/s²]
  double mass = 0.0;  ///< [kg]
  double nominal_height = 0.0;  ///< [m] robot.nominal_height: the base's standing height above the feet
  std::vector<SimulatedLeg> legs;  ///< [K]
  std::vector<double> time;        ///< [N+1] t_i [s]
  std::vector<std::string> joints; ///< [nj] joint names, v order
  std::vector<double> effort;      ///< [nj] [N m]; 0 or less: no limit
  std::vector<std::vector<double>> q, dq;       ///< [N+1][nj]
  std::vector<std::vector<double>> tau;         ///< [N][nj] τ_i on interval i
  std::vector<std::array<double, 7>> base;      ///< [N+1] position, quaternion x y z w
  std::vector<std::array<double, 3>> com;       ///< [N+1] [m]
  std::vector<std::vector<bool>> contact;       ///< [N][K]
  std::vector<std::vector<std::array<double, 3>>> force;  ///< [N][K] the planned contact forces [N], world frame

  int intervals() const { return static_cast<int>(tau.size()); }
};

/// The same from a solve in memory: `plan` and its pass in joint space
/// `joints`, of `scenario`'s URDF robot (robot.urdf), as solution.json
/// would hold them. Throws std::invalid_argument for a scenario without a
/// URDF robot.
SimulationPlan simulationPlanOf(const Scenario& scenario, const Plan& plan, const JointSpacePlan& joints);

/// Reads `path`. Throws InputError naming the file and the key for a file
/// that is not a solution kleg wrote, a solution without `joints` (a plan of
/// a robot written by hand: no URDF to simulate) and rows of the wrong size.
SimulationPlan readSimulationPlan(const std::string& path);

}  // namespace kleg::simulate
