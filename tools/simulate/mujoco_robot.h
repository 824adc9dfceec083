#pragma once
/// The simulated robot: MuJoCo's model of a plan's URDF, with a floating
/// base, a sphere at each foot frame, the plan's ground (a plane and boxes)
/// and its gravity and friction (docs/simulate.md, the model). Built with MuJoCo's model
/// editing API (mjSpec): the URDF parsed, edited, compiled. The one header of
/// kleg that includes MuJoCo's; only tools/simulate's sources include it.

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace kleg::simulate {

struct SimulationPlan;
struct SimulateOptions;

/// The contact parameters kleg sets (the rest are MuJoCo's defaults).
struct ContactModel {
  static constexpr int kCone = mjCONE_ELLIPTIC;
  static constexpr double kImpratio = 100.0;   ///< friction-to-normal impedance: little creep in stance
  static constexpr double kPointFootRadius = 0.01;  ///< [m] the sphere of a foot whose radius is 0
  static constexpr double kArmature = 0.0;    ///< [kg m²] the plan's torques carry no rotor inertia
};

class MujocoRobot {
 public:
  /// Parses `urdf_path` (robot.urdf resolved), edits and compiles it. Throws
  /// InputError naming the solution's key (robot.urdf, robot.legs[i].frame)
  /// for a URDF MuJoCo cannot read or a foot frame it does not have, and for
  /// a plan joint the model lacks (joints.names[j]).
  MujocoRobot(const SimulationPlan& plan, const std::string& urdf_path, const SimulateOptions& options);
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;
  ~MujocoRobot();

  mjModel* model = nullptr;
  mjData* data = nullptr;
  int base_body = -1;             ///< the URDF's root link, on the free joint
  int floor_geom = -1;            ///< the plane under the lowest level piece
  std::vector<int> ground_geoms;  ///< the plane and the boxes of the higher pieces (stairs' treads)
  std::vector<int> qpos, dof;     ///< [nj] each plan joint's address in qpos and qvel
  std::vector<int> foot_geom;     ///< [K] the foot spheres
  std::vector<double> foot_radius;  ///< [K] [m] as simulated
  std::vector<std::string> dropped_meshes;  ///< collision meshes MuJoCo cannot read (not STL, OBJ or MSH), dropped
  int collision_geoms = 0;        ///< the URDF's collision geometry kept (not the feet): it detects a fall
  int shank_geoms = 0;            ///< geometry of the links the foot frames are fixed to: it touches nothing

  bool isGround(int geom) const;

 private:
  /// The ids of the root body, the floor, the feet and the plan's joints in the compiled model.
  void resolveIndices(const SimulationPlan& plan, const std::string& urdf_path, const std::string& root_name,
                      const std::vector<std::string>& foot_names);
};

}  // namespace kleg::simulate
