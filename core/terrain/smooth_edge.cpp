#include "kleg/core/terrain/smooth_edge.h"

namespace kleg {

EdgeProfile smoothUnitStep(double d, double width) {
  const double s = d / width + 0.5;
  if (s <= 0.0) return {0.0, 0.0, 0.0, 0.0};
  if (s >= 1.0) return {1.0, 0.0, 0.0, 0.0};
  const double r = 1.0 - s;
  const double s2 = s * s;
  EdgeProfile e;
  e.value = s2 * s2 * (35.0 + s * (-84.0 + s * (70.0 - 20.0 * s)));
  e.d1 = 140.0 * s2 * s * r * r * r / width;
  e.d2 = 420.0 * s2 * r * r * (1.0 - 2.0 * s) / (width * width);
  e.d3 = 840.0 * s * r * (1.0 + s * (-5.0 + 5.0 * s)) / (width * width * width);
  return e;
}

EdgeProfile smoothRamp(double d, double width) {
  const double s = d / width + 0.5;
  if (s <= 0.0) return {0.0, 0.0, 0.0, 0.0};
  if (s >= 1.0) return {d, 1.0, 0.0, 0.0};
  const EdgeProfile step = smoothUnitStep(d, width);
  const double s2 = s * s;
  EdgeProfile e;
  e.value = width * s2 * s2 * s * (7.0 + s * (-14.0 + s * (10.0 - 2.5 * s)));
  e.d1 = step.value;
  e.d2 = step.d1;
  e.d3 = step.d2;
  return e;
}

}  // namespace kleg
