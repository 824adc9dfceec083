#include "kleg/core/terrain_pass/least_acceleration_profile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace kleg {
namespace {

constexpr int kBand = 2;  // the second difference joins knots two apart

/// A symmetric positive definite matrix of half-bandwidth kBand, row k
/// holding the entries (k, k − kBand) … (k, k).
using BandRow = std::array<double, kBand + 1>;

/// Solves A z = b in place by Cholesky, A given by its lower band.
void solveBand(std::vector<BandRow>& a, std::vector<double>& b) {
  const int n = static_cast<int>(a.size());
  for (int k = 0; k < n; ++k) {
    for (int d = kBand; d >= 0; --d) {
      const int j = k - d;  // entry (k, j), j ≤ k
      if (j < 0) continue;
      double v = a[k][kBand - d];
      for (int i = std::max(0, k - kBand); i < j; ++i) v -= a[k][kBand - (k - i)] * a[j][kBand - (j - i)];
      a[k][kBand - d] = d == 0 ? std::sqrt(v) : v / a[j][kBand];
    }
  }
  for (int k = 0; k < n; ++k) {
    for (int i = std::max(0, k - kBand); i < k; ++i) b[k] -= a[k][kBand - (k - i)] * b[i];
    b[k] /= a[k][kBand];
  }
  for (int k = n - 1; k >= 0; --k) {
    for (int i = k + 1; i <= std::min(n - 1, k + kBand); ++i) b[k] -= a[i][kBand - (i - k)] * b[i];
    b[k] /= a[k][kBand];
  }
}

}  // namespace

std::vector<double> leastAccelerationProfile(const std::vector<std::optional<double>>& given,
                                             const std::vector<double>& floor, const std::vector<double>& ceiling) {
  const int n = static_cast<int>(given.size());
  if (static_cast<int>(floor.size()) != n || static_cast<int>(ceiling.size()) != n)
    throw std::invalid_argument("least acceleration profile: sizes differ");
  if (std::none_of(given.begin(), given.end(), [](const auto& g) { return g.has_value(); }))
    throw std::invalid_argument("least acceleration profile: no knot is given");

  // The normal matrix H = DᵀD of the second differences, the ghost knots
  // folded into the ends: the row of knot k is (k+1, 1), (k, −2), (k−1, 1).
  std::vector<BandRow> h(static_cast<std::size_t>(n), BandRow{});
  for (int k = 0; k < n; ++k) {
    std::array<int, 3> at{};
    std::array<double, 3> c{};
    int terms = 0;
    for (const auto& [knot, coefficient] : {std::pair{k - 1, 1.0}, std::pair{k, -2.0}, std::pair{k + 1, 1.0}}) {
      const int i = std::clamp(knot, 0, n - 1);
      int t = 0;
      while (t < terms && at[t] != i) ++t;
      if (t == terms) at[terms] = i, c[terms++] = 0.0;
      c[t] += coefficient;
    }
    for (int p = 0; p < terms; ++p)
      for (int q = 0; q < terms; ++q)
        if (at[q] <= at[p]) h[at[p]][kBand - (at[p] - at[q])] += c[p] * c[q];
  }

  // Primal–dual active set: a bound is held where its multiplier would
  // have the right sign or the knot passes it, until the set repeats.
  enum Held : char { kFree, kFloor, kCeiling };
  std::vector<Held> held(static_cast<std::size_t>(n), kFree);
  std::vector<double> z(static_cast<std::size_t>(n), 0.0);
  const auto fixedValue = [&](int k) -> std::optional<double> {
    if (given[k]) return given[k];
    if (held[k] == kFloor || floor[k] >= ceiling[k]) return floor[k];
    if (held[k] == kCeiling) return ceiling[k];
    return std::nullopt;
  };
  for (int pass = 0; pass <= n + 1; ++pass) {
    std::vector<BandRow> a = h;
    std::vector<double> b(static_cast<std::size_t>(n), 0.0);
    for (int k = 0; k < n; ++k) {
      const std::optional<double> v = fixedValue(k);
      if (!v) continue;
      // z_k = v: its column moves to the right-hand side, its row is the identity.
      for (int i = std::max(0, k - kBand); i <= std::min(n - 1, k + kBand); ++i) {
        if (i == k || fixedValue(i)) continue;
        b[i] -= (i > k ? a[i][kBand - (i - k)] : a[k][kBand - (k - i)]) * *v;
      }
      for (int i = std::max(0, k - kBand); i < k; ++i) a[k][kBand - (k - i)] = 0.0;
      for (int i = k + 1; i <= std::min(n - 1, k + kBand); ++i) a[i][kBand - (i - k)] = 0.0;
      a[k][kBand] = 1.0;
      b[k] = *v;
    }
    solveBand(a, b);
    z = b;
    // A held bound's multiplier is the gradient of ½ zᵀHz there: ≥ 0 on a
    // floor, ≤ 0 on a ceiling.
    bool changed = false;
    for (int k = 0; k < n; ++k) {
      if (given[k] || floor[k] >= ceiling[k]) continue;
      double gradient = 0.0;
      for (int i = std::max(0, k - kBand); i <= std::min(n - 1, k + kBand); ++i)
        gradient += (i > k ? h[i][kBand - (i - k)] : h[k][kBand - (k - i)]) * z[i];
      Held next = held[k];
      if (held[k] == kFloor && gradient <= 0.0) next = kFree;
      if (held[k] == kCeiling && gradient >= 0.0) next = kFree;
      if (held[k] == kFree) next = z[k] < floor[k] ? kFloor : z[k] > ceiling[k] ? kCeiling : kFree;
      changed |= next != held[k];
      held[k] = next;
    }
    if (!changed) break;
  }
  // Should the set not settle, the bounds still hold.
  for (int k = 0; k < n; ++k)
    if (!given[k]) z[k] = std::max(std::min(z[k], ceiling[k]), floor[k]);
  return z;
}

}  // namespace kleg
