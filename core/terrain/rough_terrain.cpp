#include "kleg/core/terrain/rough_terrain.h"

#include <cmath>
#include <random>

#include "kleg/core/input/limits.h"

namespace kleg {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;

/// Uniform in (0, 1) from one 32-bit draw: (n + ½)/2³², the same on every platform.
double uniform(std::mt19937& generator) {
  constexpr double kTwoTo32 = 4294967296.0;
  return (static_cast<double>(generator()) + 0.5) / kTwoTo32;
}

}  // namespace

RoughTerrain::RoughTerrain(double amplitude, double wavelength, std::uint32_t seed)
    : weight_(amplitude * std::sqrt(2.0 / kRoughComponents)) {
  std::mt19937 generator(seed);
  waves_.reserve(kRoughComponents);
  for (int i = 0; i < kRoughComponents; ++i) {
    const double lambda = wavelength * std::exp2((uniform(generator) - 0.5) * kRoughWavelengthOctaves);
    const double direction = kTwoPi * uniform(generator);
    const double phase = kTwoPi * uniform(generator);
    const double kappa = kTwoPi / lambda;
    waves_.push_back({kappa * Eigen::Vector2d(std::cos(direction), std::sin(direction)), phase});
  }
}

std::unique_ptr<Terrain> RoughTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "amplitude", "wavelength", "seed"});
  const double amplitude = node["amplitude"].nonNegative(limits::kCoordinate, "m");
  const double wavelength = node["wavelength"].within(limits::kShortestWavelength, limits::kCoordinate, "m");
  const int seed = node.integer("seed", 1);
  if (seed < 0) node["seed"].fail("must not be negative");
  return std::make_unique<RoughTerrain>(amplitude, wavelength, static_cast<std::uint32_t>(seed));
}

double RoughTerrain::height(double x, double y) const {
  double h = 0.0;
  for (const Wave& w : waves_) h += std::sin(w.k.x() * x + w.k.y() * y + w.phase);
  return weight_ * h;
}

Eigen::Vector2d RoughTerrain::gradient(double x, double y) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  for (const Wave& w : waves_) g += w.k * std::cos(w.k.x() * x + w.k.y() * y + w.phase);
  return weight_ * g;
}

Eigen::Matrix2d RoughTerrain::hessian(double x, double y) const {
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  for (const Wave& w : waves_) H -= (w.k * w.k.transpose()) * std::sin(w.k.x() * x + w.k.y() * y + w.phase);
  return weight_ * H;
}

Eigen::Vector4d RoughTerrain::thirdDerivatives(double x, double y) const {
  Eigen::Vector4d T = Eigen::Vector4d::Zero();
  for (const Wave& w : waves_) {
    const double kx = w.k.x();
    const double ky = w.k.y();
    const double c = std::cos(kx * x + ky * y + w.phase);
    T -= Eigen::Vector4d(kx * kx * kx, kx * kx * ky, kx * ky * ky, ky * ky * ky) * c;
  }
  return weight_ * T;
}

}  // namespace kleg
