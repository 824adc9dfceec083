/// The evaluation path of the assembled Problem reports instead of throwing:
/// a block that throws, writes a value that is not finite, or breaks its
/// recorded pattern yields a failed status that names it.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "support/faulty_block.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

using Fault = FaultyBlock::Fault;
using Kind = EvaluationStatus::Kind;
using Where = FaultyBlock::Where;

/// Past the threshold of faultyProblem.
const Eigen::Vector2d kBroken(0.8, 0.3);

EvaluationStatus evaluate(const Problem& problem, Where where, const Eigen::VectorXd& x) {
  std::vector<double> out(64);
  const double multipliers[1] = {1.0};
  switch (where) {
    case Where::kValues: return problem.constraints(x.data(), out.data());
    case Where::kJacobian: return problem.jacobianValues(x.data(), out.data());
    case Where::kHessian: return problem.hessianValues(x.data(), 1.0, multipliers, out.data());
  }
  return {};
}

struct Case {
  Fault fault;
  Where where;
  Kind kind;
  const char* says;  ///< part of the message
  const char* name;
};

class ProblemEvaluation : public ::testing::TestWithParam<Case> {};

TEST_P(ProblemEvaluation, AFaultyBlockIsAFailedStatusThatNamesIt) {
  const Case c = GetParam();
  const Problem problem = faultyProblem(c.fault, c.where);
  const EvaluationStatus fine = evaluate(problem, c.where, problem.initialGuess());
  EXPECT_TRUE(fine.ok()) << fine.message();
  EXPECT_TRUE(fine.message().empty());

  EvaluationStatus status;
  EXPECT_NO_THROW(status = evaluate(problem, c.where, kBroken));
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.kind(), c.kind) << status.message();
  EXPECT_EQ(status.message().rfind("evaluation failed: ", 0), 0u) << status.message();
  EXPECT_NE(status.message().find(c.says), std::string::npos) << status.message();
}

INSTANTIATE_TEST_SUITE_P(
    Faults, ProblemEvaluation,
    ::testing::Values(
        Case{Fault::kThrow, Where::kValues, Kind::kThrew, "the values of block 'faulty' threw: faulty block out",
             "ValuesThrow"},
        Case{Fault::kThrow, Where::kJacobian, Kind::kThrew, "the Jacobian of block 'faulty' threw", "JacobianThrows"},
        Case{Fault::kThrow, Where::kHessian, Kind::kThrew, "the Hessian of block 'faulty' threw", "HessianThrows"},
        Case{Fault::kNaN, Where::kValues, Kind::kNotFinite, "row 0 of block 'faulty' is NaN", "ValuesNaN"},
        Case{Fault::kNaN, Where::kJacobian, Kind::kNotFinite, "the Jacobian of block 'faulty' in x[1] is NaN",
             "JacobianNaN"},
        Case{Fault::kNaN, Where::kHessian, Kind::kNotFinite, "the Hessian of the Lagrangian in (x[1], x[1]) is NaN",
             "HessianNaN"},
        Case{Fault::kExtraEntry, Where::kJacobian, Kind::kEntryCount,
             "block 'faulty' emitted 2 Jacobian entries where its pattern has 1", "JacobianEntryTooMany"},
        Case{Fault::kExtraEntry, Where::kHessian, Kind::kEntryCount,
             "block 'faulty' emitted 2 Hessian entries where its pattern has 1", "HessianEntryTooMany"}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(SparseWriter, EntriesPastTheLimitAreCountedButNotWritten) {
  // The third entry would land in a slot of the next block.
  std::vector<double> values(3, 0.0);
  const int slots[3] = {0, 1, 2};
  SparseWriter writer = SparseWriter::filler(values.data(), slots, false);
  writer.limitEntries(2);
  for (int k = 0; k < 3; ++k) writer.add(0, k, 1.0);
  EXPECT_EQ(writer.count(), 3);
  EXPECT_EQ(values, (std::vector<double>{1.0, 1.0, 0.0}));
}

TEST(SparseWriter, CompressedPatternIsSortedUniqueAndEachEntryFindsItsSlot) {
  // Entries in any order, repeated, as blocks record them: rows of a few
  // entries each (sorted by insertion), and rows of hundreds (merge-sorted).
  std::mt19937 random(7);
  for (const auto& [rows, cols] : {std::pair{40, 25}, std::pair{3, 400}}) {
    std::uniform_int_distribution<int> row(0, rows), col(0, cols);
    std::vector<std::pair<int, int>> recorded(600);
    for (auto& entry : recorded) entry = {row(random), col(random)};
    std::vector<int> slots;
    const SparsityPattern pattern = compressPattern(recorded, &slots);
    const std::set<std::pair<int, int>> unique(recorded.begin(), recorded.end());
    ASSERT_EQ(static_cast<std::size_t>(pattern.nonZeros()), unique.size());
    std::size_t k = 0;
    for (const auto& entry : unique) {  // (row, col) ascending
      EXPECT_EQ(pattern.rows[k], entry.first);
      EXPECT_EQ(pattern.cols[k], entry.second);
      ++k;
    }
    ASSERT_EQ(slots.size(), recorded.size());
    for (std::size_t e = 0; e < recorded.size(); ++e) {
      const auto slot = static_cast<std::size_t>(slots[e]);
      EXPECT_EQ(std::make_pair(pattern.rows[slot], pattern.cols[slot]), recorded[e]);
    }
  }
}

TEST(ProblemEvaluation, ANonFiniteOrFailedPointHasNoObjectiveAndAnInfiniteViolation) {
  const Problem problem = faultyProblem(Fault::kThrow, Where::kValues);
  const Eigen::Vector2d nan(std::numeric_limits<double>::quiet_NaN(), 0.0);
  double f = 0.0;
  const EvaluationStatus status = problem.objective(nan.data(), &f);
  EXPECT_EQ(status.kind(), Kind::kNotFinite);
  EXPECT_NE(status.message().find("cost 'pull' is NaN"), std::string::npos) << status.message();
  EXPECT_TRUE(std::isnan(problem.objective(nan.data())));
  std::vector<double> gradient(2), residuals(2);
  EXPECT_EQ(problem.objectiveGradient(nan.data(), gradient.data()).kind(), Kind::kNotFinite);
  EXPECT_EQ(problem.residuals(nan.data(), residuals.data()).kind(), Kind::kNotFinite);

  EXPECT_EQ(problem.maxViolation(kBroken.data()), std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(problem.objective(kBroken.data()), 0.5 * (0.2 * 0.2 + 0.2 * 0.2));
  EXPECT_EQ(problem.maxViolation(problem.initialGuess().data()), 0.0);
}

TEST(ProblemPartition, BlocksTileTheVariablesAndEveryIndexFindsItsBlock) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  const std::vector<VariableBlock>& blocks = pp.problem.variableBlocks();
  ASSERT_GT(blocks.size(), 3u);
  int next = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    EXPECT_EQ(blocks[b].offset, next) << blocks[b].name;
    EXPECT_GT(blocks[b].size, 0) << blocks[b].name;
    for (int j = blocks[b].offset; j < blocks[b].offset + blocks[b].size; ++j)
      ASSERT_EQ(pp.problem.variableBlockOf(j), b) << "x[" << j << "]";
    next += blocks[b].size;
  }
  EXPECT_EQ(next, pp.problem.variableCount());
}

TEST(ProblemPartition, ElementsCutEveryBlockIntoItsThreeVectorsAndTileTheVariables) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  const Problem& problem = pp.problem;
  const std::vector<VariableRange>& elements = problem.variableElements();
  // c, l, k per knot, F per interval and leg in contact, S per contact run.
  EXPECT_EQ(static_cast<int>(elements.size()), problem.variableCount() / 3);
  int next = 0;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    EXPECT_EQ(elements[e].offset, next);
    EXPECT_EQ(elements[e].size, 3);
    for (int j = elements[e].offset; j < elements[e].offset + elements[e].size; ++j)
      ASSERT_EQ(problem.variableElementOf(j), e) << "x[" << j << "]";
    const VariableBlock& block = problem.variableBlocks()[problem.variableBlockOf(elements[e].offset)];
    EXPECT_LE(elements[e].offset + elements[e].size, block.offset + block.size) << block.name;
    next += elements[e].size;
  }
  EXPECT_EQ(next, problem.variableCount());
  EXPECT_EQ(problem.variableElementOf(pp.layout.comIndex(2) + 1), problem.variableElementOf(pp.layout.comIndex(2)));
  EXPECT_NE(problem.variableElementOf(pp.layout.comIndex(2)), problem.variableElementOf(pp.layout.comIndex(3)));
}

TEST(ProblemPartition, ABlockThatIsNotAWholeNumberOfElementsIsRefused) {
  VariableBlock block;
  block.name = "odd";
  block.size = 4;
  block.element_size = 3;
  block.lower = block.upper = block.initial = Eigen::VectorXd::Zero(4);
  std::vector<VariableBlock> blocks{block};
  EXPECT_THROW(Problem(std::move(blocks), {}, {}), std::logic_error);
}

}  // namespace
}  // namespace kleg::test
