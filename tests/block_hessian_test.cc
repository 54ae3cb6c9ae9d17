#include "block_hessian.h"

#include <cmath>
#include <limits>
#include <vector>

#include "Eigen/Core"
#include "gtest/gtest.h"
#include "proxnlp/second_order_function.h"

namespace proxnlp::internal {
namespace {

using RowMajor =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Σ_k w_k ∇²c_k = w₀·M for a fixed symmetric M over the stacked ambient
// coordinates; NaN when `fail` is set.
class FixedHessian final : public SecondOrderFunction {
 public:
  explicit FixedHessian(RowMajor m) : m_(std::move(m)) {}
  bool EvaluateWeightedHessian(double const* const*, const double* weights,
                               double* hessian) const override {
    Eigen::Map<RowMajor>(hessian, m_.rows(), m_.cols()) = weights[0] * m_;
    if (fail) hessian[0] = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  bool fail = false;

 private:
  RowMajor m_;
};

// Two Euclidean variables of sizes 2 and 1, one block on both (one row),
// its pairs (0, 0), (1, 0), (1, 1) laid out one after the other.
class BlockHessianTest : public ::testing::Test {
 protected:
  BlockHessianTest() : function_(Symmetric()) {
    variables_.resize(2);
    variables_[0].ambient_size = variables_[0].tangent_size = 2;
    variables_[1].ambient_size = variables_[1].tangent_size = 1;
    block_.num_rows = 1;
    block_.second_order = &function_;
    block_.parameters = {{0, nullptr, 2}, {1, nullptr, 1}};
    pairs_ = {{0, 0, 0, 0}, {1, 1, 0, 4}, {2, 1, 1, 6}};
    jacobian_ = {1.0, 2.0, 3.0};  // J₀ = [1 2], J₁ = [3]
    input_.block = &block_;
    input_.variables = &variables_;
    input_.pairs_begin = pairs_.data();
    input_.pairs_end = pairs_.data() + pairs_.size();
    input_.parameters = parameters_;
    input_.jacobians = jacobian_.data();
    input_.jacobian_offsets = jacobian_offsets_;
    input_.plus_jacobians = nullptr;
    input_.plus_jacobian_offsets = nullptr;
    input_.weights = &weight_;
  }

  static RowMajor Symmetric() {
    RowMajor m(3, 3);
    m << 4, 1, 2,  //
        1, 5, 3,   //
        2, 3, 6;
    return m;
  }

  // The pairs from a garbage start, so that every entry must be written.
  std::vector<double> Write(bool* ok) {
    std::vector<double> values(7, 1e9);
    *ok = WriteBlockHessian(input_, values.data(), &scratch_);
    return values;
  }

  FixedHessian function_;
  std::vector<VariableBlock> variables_;
  FunctionBlock block_;
  std::vector<HessianPair> pairs_;
  std::vector<double> jacobian_;
  const double* parameters_[2] = {nullptr, nullptr};
  int jacobian_offsets_[2] = {0, 2};
  double weight_ = 2.0;
  BlockHessianInput input_;
  BlockHessianScratch scratch_;
};

TEST_F(BlockHessianTest, AConstraintsPairsAreItsWeightedHessian) {
  block_.kind = FunctionKind::kConstraint;
  bool ok = false;
  const std::vector<double> values = Write(&ok);
  ASSERT_TRUE(ok);
  // w·M by blocks: rows 0–1 × columns 0–1, row 2 × columns 0–1, (2, 2).
  EXPECT_EQ(values, (std::vector<double>{8, 2, 2, 10, 4, 6, 12}));
}

TEST_F(BlockHessianTest, AResidualBlockAddsJtJ) {
  block_.kind = FunctionKind::kResidual;
  bool ok = false;
  const std::vector<double> values = Write(&ok);
  ASSERT_TRUE(ok);
  // JᵀJ = [1 2 3]ᵀ[1 2 3] plus w·M.
  EXPECT_EQ(values, (std::vector<double>{9, 4, 4, 14, 7, 12, 21}));
}

TEST_F(BlockHessianTest, ZeroWeightsLeaveZeroOrJtJ) {
  weight_ = 0.0;
  bool ok = false;
  block_.kind = FunctionKind::kObjectiveTerm;
  EXPECT_EQ(Write(&ok), std::vector<double>(7, 0.0));
  EXPECT_TRUE(ok);
  block_.kind = FunctionKind::kResidual;
  EXPECT_EQ(Write(&ok), (std::vector<double>{1, 2, 2, 4, 3, 6, 9}));
  EXPECT_TRUE(ok);
}

// One parameter: the function writes its pair in place.
TEST_F(BlockHessianTest, OneEuclideanParameterIsWrittenInPlace) {
  RowMajor m(2, 2);
  m << 1, 2, 2, 3;
  FixedHessian one(m);
  block_.kind = FunctionKind::kObjectiveTerm;
  block_.second_order = &one;
  block_.parameters = {{0, nullptr, 2}};
  pairs_ = {{0, 0, 0, 0}};
  input_.pairs_begin = pairs_.data();
  input_.pairs_end = pairs_.data() + 1;
  std::vector<double> values(4, 1e9);
  ASSERT_TRUE(WriteBlockHessian(input_, values.data(), &scratch_));
  EXPECT_EQ(values, (std::vector<double>{2, 4, 4, 6}));
  one.fail = true;
  EXPECT_FALSE(WriteBlockHessian(input_, values.data(), &scratch_));
}

TEST_F(BlockHessianTest, ANonFiniteHessianFails) {
  block_.kind = FunctionKind::kConstraint;
  function_.fail = true;
  bool ok = true;
  Write(&ok);
  EXPECT_FALSE(ok);
}

}  // namespace
}  // namespace proxnlp::internal
