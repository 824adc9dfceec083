#pragma once
/// The ground under the robot: a height field h(x, y) with exact derivatives.
/// The NLP needs the height (feet on the surface), its gradient and Hessian
/// (the Jacobian and Hessian of that constraint), and the surface frame with
/// its first and second derivatives (the friction pyramid in the normal frame
/// at the foothold), which in turn need h up to third order.

#include <Eigen/Core>
#include <array>
#include <string>

namespace kleg {

/// Orthonormal frame of the surface at a point: columns t1, t2, n.
/// t1 = (1, 0, h_x)/|·| is the tangent along x, n the upward unit normal,
/// t2 = n × t1. On flat ground it is the identity.
struct SurfaceFrame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  std::array<Eigen::Matrix3d, 2> dR{};   ///< ∂R/∂x, ∂R/∂y
  std::array<Eigen::Matrix3d, 3> d2R{};  ///< ∂²R/∂x², ∂²R/∂x∂y, ∂²R/∂y²
};

class Terrain {
 public:
  virtual ~Terrain() = default;

  /// The registered name (flat, slope, step, ...).
  virtual std::string type() const = 0;

  virtual double height(double x, double y) const = 0;                ///< [m]
  virtual Eigen::Vector2d gradient(double x, double y) const = 0;     ///< (h_x, h_y)
  virtual Eigen::Matrix2d hessian(double x, double y) const = 0;      ///< [[h_xx, h_xy], [h_xy, h_yy]]
  /// (h_xxx, h_xxy, h_xyy, h_yyy).
  virtual Eigen::Vector4d thirdDerivatives(double x, double y) const = 0;

  /// Whether a foot may stand at (x, y): false over a gap, for instance. The
  /// height there is still defined (the body may pass over it).
  virtual bool footholdAllowed(double /*x*/, double /*y*/) const { return true; }
  /// Whether footholdAllowed is false anywhere: then only the terrain pass
  /// keeps the feet off that ground (the NLP sees a height field).
  virtual bool refusesFootholds() const { return false; }
  /// The height of the ground the robot stands on near (x, y), as the body's
  /// reference reads it: the height, except on a terrain whose refused ground
  /// lies far below the ground a foot uses (between stepping stones).
  virtual double standingHeight(double x, double y) const { return height(x, y); }

  /// Whether the normal is the same at every (x, y), so that the surface frame
  /// is a constant and the friction rows are linear in F. False unless that
  /// holds everywhere (a slope bends at its smoothed edge): false is always
  /// correct, only slower.
  virtual bool hasConstantNormal() const { return false; }

  /// Whether the normal is e_z everywhere: then F_z is the normal force.
  bool isLevel() const;

  /// The surface frame and its derivatives, from the derivatives of h.
  SurfaceFrame frame(double x, double y) const;
};

}  // namespace kleg
