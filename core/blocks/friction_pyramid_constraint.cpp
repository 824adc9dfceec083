#include "kleg/core/blocks/friction_pyramid_constraint.h"

#include "kleg/core/scenario/robot.h"

namespace kleg {

using Eigen::Map;
using Eigen::Vector3d;

namespace {
/// n·F ≤ f_max is a fifth row per contact when it is given and not a bound.
bool hasLimitRow(const std::optional<double>& max_normal_force, const Terrain& terrain) {
  return max_normal_force && !FrictionPyramidConstraint::normalLimitIsBound(terrain);
}
}  // namespace

bool FrictionPyramidConstraint::normalLimitIsBound(const Terrain& terrain) { return terrain.isLevel(); }

FrictionPyramidConstraint::FrictionPyramidConstraint(const Layout& layout, double mu,
                                                     std::optional<double> max_normal_force,
                                                     std::shared_ptr<const Terrain> terrain, int first, int end,
                                                     const std::vector<int>& legs)
    : IntervalConstraint("friction", first, end,
                         (hasLimitRow(max_normal_force, *terrain) ? 5 : 4) * static_cast<int>(legs.size())),
      terrain_(std::move(terrain)),
      frame_varies_(!terrain_->hasConstantNormal()),
      constant_frame_(frame_varies_ ? SurfaceFrame{} : terrain_->frame(0.0, 0.0)),
      legs_(legs) {
  rows_ = {Vector3d(-1, 0, mu), Vector3d(1, 0, mu), Vector3d(0, -1, mu), Vector3d(0, 1, mu)};
  if (hasLimitRow(max_normal_force, *terrain_)) rows_.emplace_back(0, 0, 1);
  const int per = static_cast<int>(rows_.size());
  contacts_.reserve(static_cast<std::size_t>(end - first));
  for (int i = first; i < end; ++i) {
    std::vector<Contact> at;
    at.reserve(legs.size());
    for (std::size_t c = 0; c < legs.size(); ++c) {
      at.push_back(layout.contactIndex(i, legs[c]));
      for (int k = 0; k < 4; ++k) setBounds(i, per * static_cast<int>(c) + k, 0.0, kInfinity);
      if (per == 5) setBounds(i, per * static_cast<int>(c) + 4, -kInfinity, *max_normal_force);
    }
    contacts_.push_back(std::move(at));
  }
}

SurfaceFrame FrictionPyramidConstraint::frameAt(const double* x, int foothold) const {
  return frame_varies_ ? terrain_->frame(x[foothold], x[foothold + 1]) : constant_frame_;
}

void FrictionPyramidConstraint::valuesAt(int interval, const double* x, double* g) const {
  const auto& contacts = contacts_[static_cast<std::size_t>(interval - first())];
  int r = 0;
  for (const Contact& c : contacts) {
    const Vector3d local = frameAt(x, c.foothold).R.transpose() * Map<const Vector3d>(x + c.force);
    for (const Vector3d& a : rows_) g[r++] = a.dot(local);
  }
}

void FrictionPyramidConstraint::jacobianAt(int interval, const double* x, int row, SparseWriter& J) const {
  const auto& contacts = contacts_[static_cast<std::size_t>(interval - first())];
  int r = row;
  for (const Contact& c : contacts) {
    const SurfaceFrame frame = frameAt(x, c.foothold);
    const Map<const Vector3d> F(x + c.force);
    for (const Vector3d& a : rows_) {
      if (frame_varies_) {
        J.addBlock(r, c.force, (frame.R * a).transpose());
        J.add(r, c.foothold, F.dot(frame.dR[0] * a));
        J.add(r, c.foothold + 1, F.dot(frame.dR[1] * a));
      } else {
        // R is constant, so are the zeros of R a (on level ground R = I and R a = a).
        const Vector3d row_of_force = frame.R * a;
        for (int k = 0; k < 3; ++k)
          if (row_of_force[k] != 0.0) J.add(r, c.force + k, row_of_force[k]);
      }
      ++r;
    }
  }
}

void FrictionPyramidConstraint::hessianAt(int interval, const double* x, const double* multipliers,
                                          SparseWriter& H) const {
  if (!frame_varies_) return;  // linear in F when R is constant
  const auto& contacts = contacts_[static_cast<std::size_t>(interval - first())];
  const int per = static_cast<int>(rows_.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Contact& c = contacts[k];
    // Σ_r μ_r a_rᵀ Rᵀ F = wᵀ Rᵀ F with w = Σ_r μ_r a_r.
    Vector3d w = Vector3d::Zero();
    for (int r = 0; r < per; ++r) w += multipliers[per * static_cast<int>(k) + r] * rows_[static_cast<std::size_t>(r)];
    const SurfaceFrame frame = frameAt(x, c.foothold);
    const Map<const Vector3d> F(x + c.force);
    H.addBlock(c.foothold, c.force, (frame.dR[0] * w).transpose());
    H.addBlock(c.foothold + 1, c.force, (frame.dR[1] * w).transpose());
    H.add(c.foothold, c.foothold, F.dot(frame.d2R[0] * w));
    H.add(c.foothold + 1, c.foothold, F.dot(frame.d2R[1] * w));
    H.add(c.foothold + 1, c.foothold + 1, F.dot(frame.d2R[2] * w));
  }
}

RowMeaning FrictionPyramidConstraint::describeRowAt(int, int r) const {
  // f_n = n·F, f_t = t·F: the rows a_k of the constructor, in order.
  static const char* const kFace[] = {"μ f_n ≥ f_t1", "μ f_n ≥ −f_t1", "μ f_n ≥ f_t2", "μ f_n ≥ −f_t2",
                                      "f_n ≤ f_max"};
  const int per = static_cast<int>(rows_.size());
  RowMeaning meaning;
  meaning.leg = legs_[static_cast<std::size_t>(r / per)];
  meaning.what = kFace[r % per];
  meaning.unit = "N";
  return meaning;
}

}  // namespace kleg
