#pragma once
/// The highest ground within a disc, sampled on 1 mm rings: the reference
/// the swing terrain h̄ and the swing guess are checked against.

#include <algorithm>
#include <cmath>

#include "kleg/core/terrain/terrain.h"

namespace kleg::test {

inline double highestWithin(const Terrain& terrain, double x, double y, double radius) {
  double highest = terrain.height(x, y);
  for (double rho = 0.001; rho <= radius + 1e-12; rho += 0.001) {
    const int around = std::max(8, static_cast<int>(std::ceil(2.0 * M_PI * rho / 0.001)));
    for (int k = 0; k < around; ++k) {
      const double phi = 2.0 * M_PI * k / around;
      highest = std::max(highest, terrain.height(x + rho * std::cos(phi), y + rho * std::sin(phi)));
    }
  }
  return highest;
}

}  // namespace kleg::test
