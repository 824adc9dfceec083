#pragma once
/// Uneven ground: a seeded smooth random field, the sum of M sinusoids
///   h(x, y) = a Σ_k sin(κ_k · (x, y) + φ_k),   a = amplitude·√(2/M),
/// with random directions, phases and wavelengths 2π/|κ_k| spread over
/// kRoughWavelengthOctaves around `wavelength`. Distinct wave vectors make the
/// mean height 0 and the RMS height exactly `amplitude` over the plane. The
/// draws use std::mt19937 and a hand-written uniform (std distributions differ
/// between standard libraries), so a seed gives the same ground everywhere.

#include <cstdint>
#include <memory>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

/// Number of sinusoids in the field.
constexpr int kRoughComponents = 32;
/// The wavelengths are log-uniform over this many octaves centred on the
/// nominal wavelength: λ_k = wavelength·2^((u − ½)·octaves), u uniform in (0, 1).
constexpr double kRoughWavelengthOctaves = 1.0;

class RoughTerrain : public Terrain {
 public:
  /// amplitude ≥ 0 is the RMS height [m], wavelength > 0 the typical bump
  /// spacing [m].
  RoughTerrain(double amplitude, double wavelength, std::uint32_t seed);

  /// {type: rough, amplitude, wavelength, seed (1)}.
  static std::unique_ptr<Terrain> fromConfig(const ConfigNode& node);

  std::string type() const override { return "rough"; }
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  Eigen::Matrix2d hessian(double x, double y) const override;
  Eigen::Vector4d thirdDerivatives(double x, double y) const override;

 private:
  struct Wave {
    Eigen::Vector2d k;  ///< wave vector κ [rad/m]
    double phase;       ///< φ [rad]
  };

  double weight_;  ///< a, the amplitude of each sinusoid [m]
  std::vector<Wave> waves_;
};

}  // namespace kleg
