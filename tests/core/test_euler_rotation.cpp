/// The roll-pitch-yaw rotation R(θ) and the rate map T(θ): their first and
/// second partials against central differences at random angles, R a proper
/// rotation (alone, as the values take it, and with its partials), the
/// factor order R_z R_y R_x, and ω = T θ̇ against the angular
/// velocity that R itself implies, [ω]× = Ṙ Rᵀ.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "kleg/core/model/euler_rate_map.h"
#include "kleg/core/model/euler_rotation.h"

namespace kleg {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kStep = 1e-5;
constexpr double kTolerance = 1e-8;

std::vector<Vector3d> randomAngles(unsigned seed, int count = 20) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), pitch(-1.4, 1.4);
  std::vector<Vector3d> angles;
  for (int k = 0; k < count; ++k) angles.emplace_back(angle(rng), pitch(rng), angle(rng));
  return angles;
}

Vector3d unit(int j) { return Vector3d::Unit(j); }

TEST(EulerRotation, IsAProperRotationInTheOrderZYX) {
  for (const Vector3d& theta : randomAngles(1)) {
    const Matrix3d R = EulerRotation(theta).matrix();
    EXPECT_LT((R.transpose() * R - Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    const Matrix3d expected = (Eigen::AngleAxisd(theta[2], Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(theta[1], Vector3d::UnitY()) *
                               Eigen::AngleAxisd(theta[0], Vector3d::UnitX()))
                                  .toRotationMatrix();
    EXPECT_LT((R - expected).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(EulerRotation, TheMatrixAloneIsTheOneWithItsPartials) {
  for (const Vector3d& theta : randomAngles(4)) {
    const Matrix3d alone = EulerRotation::matrixOf(theta);
    EXPECT_LT((alone - EulerRotation(theta).matrix()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((alone.transpose() * alone - Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(EulerRotation, AYawAloneTurnsEastToNorth) {
  const Matrix3d R = EulerRotation(Vector3d(0.0, 0.0, M_PI / 2)).matrix();
  EXPECT_LT((R * Vector3d::UnitX() - Vector3d::UnitY()).norm(), 1e-15);
}

TEST(EulerRotation, PartialsMatchCentralDifferences) {
  for (const Vector3d& theta : randomAngles(2)) {
    const EulerRotation rotation(theta);
    for (int j = 0; j < 3; ++j) {
      const Matrix3d fd = (EulerRotation(theta + kStep * unit(j)).matrix() -
                           EulerRotation(theta - kStep * unit(j)).matrix()) / (2 * kStep);
      EXPECT_LT((rotation.partial(j) - fd).cwiseAbs().maxCoeff(), kTolerance) << "j = " << j;
      for (int k = 0; k < 3; ++k) {
        const Matrix3d fd2 = (EulerRotation(theta + kStep * unit(k)).partial(j) -
                              EulerRotation(theta - kStep * unit(k)).partial(j)) / (2 * kStep);
        EXPECT_LT((rotation.secondPartial(j, k) - fd2).cwiseAbs().maxCoeff(), kTolerance) << j << k;
      }
    }
  }
}

TEST(EulerRateMap, PartialsMatchCentralDifferences) {
  for (const Vector3d& theta : randomAngles(3)) {
    const EulerRateMap map(theta);
    for (int j = 0; j < 3; ++j) {
      const Matrix3d fd = (EulerRateMap(theta + kStep * unit(j)).matrix() -
                           EulerRateMap(theta - kStep * unit(j)).matrix()) / (2 * kStep);
      EXPECT_LT((map.partial(j) - fd).cwiseAbs().maxCoeff(), kTolerance) << "j = " << j;
      for (int k = 0; k < 3; ++k) {
        const Matrix3d fd2 = (EulerRateMap(theta + kStep * unit(k)).partial(j) -
                              EulerRateMap(theta - kStep * unit(k)).partial(j)) / (2 * kStep);
        EXPECT_LT((map.secondPartial(j, k) - fd2).cwiseAbs().maxCoeff(), kTolerance) << j << k;
      }
    }
  }
}

TEST(EulerRateMap, GivesTheAngularVelocityOfTheRotation) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  for (const Vector3d& theta : randomAngles(5)) {
    const Vector3d theta_dot(rate(rng), rate(rng), rate(rng));
    const EulerRotation rotation(theta);
    Matrix3d R_dot = Matrix3d::Zero();
    for (int j = 0; j < 3; ++j) R_dot += rotation.partial(j) * theta_dot[j];
    const Matrix3d omega_cross = R_dot * rotation.matrix().transpose();
    const Vector3d omega(omega_cross(2, 1), omega_cross(0, 2), omega_cross(1, 0));
    EXPECT_LT((omega_cross + omega_cross.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((EulerRateMap(theta).matrix() * theta_dot - omega).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace kleg
