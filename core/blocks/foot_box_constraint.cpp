#include "kleg/core/blocks/foot_box_constraint.h"

#include <algorithm>

namespace kleg {

std::vector<KnotFeet> stanceFeet(const Layout& layout, int first, int end, const std::vector<int>& legs) {
  std::vector<KnotFeet> samples;
  for (int i = first; i < end; ++i) {
    KnotFeet sample{i, legs, {}};
    for (int leg : legs) sample.feet.push_back(layout.footholdIndex(i, leg));
    samples.push_back(std::move(sample));
  }
  return samples;
}

std::vector<KnotFeet> airFeet(const Layout& layout) {
  std::vector<KnotFeet> samples(static_cast<std::size_t>(layout.knot_count));
  for (int i = 0; i < layout.knot_count; ++i) samples[static_cast<std::size_t>(i)].knot = i;
  for (const AirRun& run : layout.air_runs) {
    const int last = run.touch >= 0 ? run.last : run.last + 1;
    for (int j = run.first; j <= last; ++j) {
      const int foot = layout.airFootIndex(run, j);
      if (foot < 0) continue;
      KnotFeet& sample = samples[static_cast<std::size_t>(j)];
      sample.legs.push_back(run.leg);
      sample.feet.push_back(foot);
    }
  }
  samples.erase(std::remove_if(samples.begin(), samples.end(), [](const KnotFeet& s) { return s.feet.empty(); }),
                samples.end());
  return samples;
}

namespace {

int rowCount(const std::vector<KnotFeet>& samples) {
  int rows = 0;
  for (const KnotFeet& s : samples) rows += 3 * static_cast<int>(s.feet.size());
  return rows;
}

}  // namespace

FootBoxConstraint::FootBoxConstraint(std::string name, const std::vector<Leg>& robot_legs,
                                     std::vector<KnotFeet> samples, Sampling sampling, const char* frame)
    : ConstraintBlock(std::move(name), rowCount(samples)), samples_(std::move(samples)), sampling_(sampling),
      frame_(frame) {
  int row = 0;
  for (const KnotFeet& s : samples_) {
    first_row_.push_back(row);
    for (int leg : s.legs) {
      const Leg& l = robot_legs[static_cast<std::size_t>(leg)];
      for (int a = 0; a < 3; ++a, ++row) {
        lower_[row] = l.nominal[a] - l.range[a];
        upper_[row] = l.nominal[a] + l.range[a];
      }
    }
  }
}

void FootBoxConstraint::values(const double* x, double* g) const {
  for (std::size_t s = 0; s < samples_.size(); ++s) valuesAt(s, x, g + first_row_[s]);
}

void FootBoxConstraint::jacobian(const double* x, SparseWriter& jacobian) const {
  for (std::size_t s = 0; s < samples_.size(); ++s) jacobianAt(s, x, first_row_[s], jacobian);
}

void FootBoxConstraint::hessian(const double* x, const double* multipliers, SparseWriter& hessian) const {
  for (std::size_t s = 0; s < samples_.size(); ++s) hessianAt(s, x, multipliers + first_row_[s], hessian);
}

RowMeaning FootBoxConstraint::describeRow(int row) const {
  const auto after = std::upper_bound(first_row_.begin(), first_row_.end(), row);
  const std::size_t s = static_cast<std::size_t>(after - first_row_.begin()) - 1;
  const KnotFeet& sample = samples_[s];
  const int r = row - first_row_[s];
  RowMeaning meaning;
  meaning.leg = sample.legs[static_cast<std::size_t>(r / 3)];
  meaning.what = std::string(sampling_ == Sampling::knot ? "swing " : "") + "reach box " + "xyz"[r % 3] + " (" +
                 frame_ + " frame)";
  meaning.unit = "m";
  (sampling_ == Sampling::interval ? meaning.interval : meaning.knot) = sample.knot;
  return meaning;
}

}  // namespace kleg
