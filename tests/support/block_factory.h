#pragma once
/// Every constraint and cost block the NLP is made of, in each of its
/// variants, alone on a small problem of its own, for the tests that check
/// blocks by type (tests/core/test_blocks.cpp). A new block, or a new case of
/// one, is tested by adding one line to the list in block_factory.cpp.

#include <Eigen/Core>
#include <functional>
#include <iosfwd>
#include <random>
#include <string>
#include <vector>

#include "kleg/core/nlp/problem.h"

namespace kleg::test {

/// One block and the variables it reads. The problem holds exactly one block,
/// a constraint or a cost, and records its patterns at the initial guess.
struct BlockUnderTest {
  Problem problem;
  Eigen::VectorXd spread;  ///< random points are initialGuess ± spread, per variable
  double step = 1e-6;      ///< central-difference step

  const ConstraintBlock* constraint() const;  ///< null for a cost
  const QuadraticCost* cost() const;          ///< null for a constraint
  /// A point uniform in the box initialGuess ± spread.
  Eigen::VectorXd randomPoint(std::mt19937& rng) const;
};

struct BlockVariant {
  std::string name;
  std::function<BlockUnderTest()> make;
};

/// Every variant, each name unique.
const std::vector<BlockVariant>& blockVariants();

void PrintTo(const BlockVariant& variant, std::ostream* os);

}  // namespace kleg::test
