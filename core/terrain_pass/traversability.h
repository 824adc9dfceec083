#pragma once
/// Where the body may stand: the test a planner's state validity checker asks
/// for a pose (x, y, ψ) of the CoM. The body is the box the legs can reach
/// around it (each leg's nominal ± range, in the body frame), and a pose is
/// traversable when
/// - no point of that box comes within planner.body_clearance of a no-go region,
/// - the plane fitted to the ground under the box is no steeper than
///   planner.max_body_slope,
/// - the ground under the feet (the rectangle of the nominal foot positions)
///   varies by no more than planner.step_reach_share of the vertical reach all
///   legs share, 2·min_λ b_λ^z (a step taller than that leaves some foot out
///   of reach whatever the CoM height: the reach box is upright, R(ψ) turns
///   only about z),
/// - every leg's reach box holds at least one foothold cell (the body may pass
///   over a gap, but each foot needs ground) or, once the contact timing is
///   given (useContactTiming), every leg the gait has down on some interval
///   around the time the walk reaches the pose (contact_timing.h): a leg in
///   the air may pass over a gap wider than its reach.
/// At the start and the goal the robot stands where it is given: there the
/// trunk (the rectangle of the CoM and the nominal feet, the feet its
/// corners) must only stay out of every region, without a clearance. A walk
/// from a start whose reach box comes within the clearance of a region (or
/// to such a goal) tests the trunk instead within reachRadius of it, against
/// the clearance the end itself keeps (body_clearance at most), so that it
/// can leave the end.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kleg/core/scenario/robot.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain/no_go_region.h"
#include "kleg/core/terrain_pass/contact_timing.h"
#include "kleg/core/terrain_pass/ground_cells.h"

namespace kleg {

/// Spacing of the height samples under the body box and the feet [m]: fine
/// enough to see both sides of every step under a body, coarse enough that a
/// planner may check tens of thousands of poses.
constexpr double kBodySampleSpacing = 0.1;

/// Why a pose is not traversable.
enum class PoseProblem { none, no_go, slope, step, no_foothold };

/// What keeps planner.body_clearance from the no-go regions.
enum class BodyExtent {
  reach,  ///< the legs' reach box: wherever the feet may go
  trunk,  ///< the rectangle of the CoM and the nominal feet: the body standing on them
};

struct PoseCheck {
  PoseProblem problem = PoseProblem::none;
  int leg = -1;        ///< the leg without a foothold (no_foothold)
  double value = 0.0;  ///< the offending distance [m], slope [m/m] or height difference [m]
  BodyExtent extent = BodyExtent::reach;  ///< what came too close (no_go)
  double clearance = 0.0;  ///< the clearance it had to keep (no_go) [m]

  bool ok() const { return problem == PoseProblem::none; }
};

/// The farthest any point of a leg's reach box is from the CoM in the ground
/// plane, at most max_λ |r_λ| + |b_λ| [m].
double reachRadius(const Robot& robot);

/// A pose that is not traversable, and where.
struct RefusedPose {
  Eigen::Vector2d where;
  double yaw = 0.0;
  PoseCheck check;
};

class Traversability {
 public:
  Traversability(const Robot& robot, const PlannerSettings& limits, std::vector<NoGoRegion> no_go,
                 std::shared_ptr<const GroundCells> cells);

  /// The test a planner asks: the reach box keeps the clearance, the trunk
  /// only near an end passed to relaxNear().
  PoseCheck check(double x, double y, double yaw) const;
  /// The test of a pose the walk starts or ends at: the trunk stays out of
  /// every region (the footholds keep off the regions by themselves).
  PoseCheck checkEnd(double x, double y, double yaw) const;
  /// From now on check() tests the trunk of the poses within reachRadius of
  /// the end (x, y, yaw), against the clearance the trunk keeps there
  /// (body_clearance at most), so that a walk can leave (or reach) an end
  /// whose reach box meets a region: its reach box overlaps the one at the end.
  void relaxNear(double x, double y, double yaw);
  /// From now on check() asks footholds only of the legs the gait has down
  /// around the time the walk reaches a pose (checkEnd() still of every leg).
  void useContactTiming(std::shared_ptr<const ContactTiming> timing) { timing_ = std::move(timing); }
  /// A sentence for an error message naming the limit that refused the pose
  /// at `where` (heading `yaw`) and its key, with the value found: "the body
  /// slope 0.52 at (1.20, 0.00) exceeds planner.max_body_slope 0.4".
  std::string describe(const PoseCheck& check, const Eigen::Vector2d& where, double yaw) const;
  /// Why check() refuses the segment from `from` to `to` (a pose every cell
  /// length, its heading turning evenly from `from_yaw` to `to_yaw`): of the
  /// kind of problem met first, the worst pose (the steepest, the tallest
  /// step, the deepest into a region), so an error names the value a limit
  /// must allow; nothing when every pose passes.
  std::optional<RefusedPose> worstRefused(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double from_yaw,
                                          double to_yaw) const;

  /// Mean ground height under the feet (over the rectangle of the nominal
  /// foot positions) at the pose [m], from the cells.
  double meanFootHeight(double x, double y, double yaw) const;

 private:
  PoseCheck checkWith(double x, double y, double yaw, BodyExtent extent, double clearance, bool timed) const;
  /// The distance from the box of `extent` at the pose to the nearest region [m].
  double regionDistance(const Eigen::Vector2d& com, const Eigen::Matrix2d& R, BodyExtent extent) const;
  /// Whether leg's reach box holds a foothold cell at the pose.
  bool hasFoothold(std::size_t leg, const Eigen::Vector2d& com, const Eigen::Matrix2d& R) const;

  /// Sample points of a box in the body frame, at most `spacing` apart.
  static std::vector<Eigen::Vector2d> samples(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper,
                                              double spacing);

  std::vector<std::string> leg_names_;
  PlannerSettings limits_;
  std::vector<NoGoRegion> no_go_;
  std::shared_ptr<const GroundCells> cells_;
  Eigen::Vector2d box_lower_, box_upper_;
  double vertical_reach_ = 0.0;  ///< 2·min_λ b_λ^z [m]
  double max_step_ = 0.0;
  std::vector<Eigen::Vector2d> body_samples_;  ///< body box, centred on its own middle
  Eigen::Vector2d body_middle_;
  Eigen::Vector2d trunk_lower_, trunk_upper_;  ///< the CoM and the nominal feet, body frame [m]
  double reach_radius_ = 0.0;                  ///< [m]
  struct RelaxedEnd {
    Eigen::Vector2d where;
    double clearance;  ///< what the trunk keeps there, at most body_clearance [m]
  };
  std::vector<RelaxedEnd> relaxed_ends_;
  std::vector<Eigen::Vector2d> foot_samples_;  ///< rectangle of the nominal feet
  std::vector<std::vector<Eigen::Vector2d>> reach_samples_;  ///< per leg
  std::shared_ptr<const ContactTiming> timing_;
};

}  // namespace kleg
