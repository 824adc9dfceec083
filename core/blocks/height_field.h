#pragma once
/// A height field the swing clearance rows measure a foot against: the
/// terrain h, or the swing terrain h̄ of one air run. Any type with these
/// three functions serves, through HeightFieldOf.

#include <Eigen/Core>
#include <memory>

namespace kleg {

class HeightField {
 public:
  virtual ~HeightField() = default;
  virtual double height(double x, double y) const = 0;             ///< [m]
  virtual Eigen::Vector2d gradient(double x, double y) const = 0;  ///< (h_x, h_y)
  virtual Eigen::Matrix2d hessian(double x, double y) const = 0;   ///< [[h_xx, h_xy], [h_xy, h_yy]]
};

/// The HeightField of a shared `Field` with height, gradient and hessian (a Terrain, say).
template <class Field>
class HeightFieldOf final : public HeightField {
 public:
  explicit HeightFieldOf(std::shared_ptr<const Field> field) : field_(std::move(field)) {}
  double height(double x, double y) const override { return field_->height(x, y); }
  Eigen::Vector2d gradient(double x, double y) const override { return field_->gradient(x, y); }
  Eigen::Matrix2d hessian(double x, double y) const override { return field_->hessian(x, y); }

 private:
  std::shared_ptr<const Field> field_;
};

template <class Field>
std::shared_ptr<const HeightField> heightFieldOf(std::shared_ptr<const Field> field) {
  return std::make_shared<HeightFieldOf<Field>>(std::move(field));
}

}  // namespace kleg
