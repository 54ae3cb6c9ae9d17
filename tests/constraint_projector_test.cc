#include "constraint_projector.h"

#include <limits>
#include <vector>

#include "ceres/problem.h"
#include "ceres/sized_cost_function.h"
#include "gtest/gtest.h"
#include "program.h"
#include "proxnlp/problem.h"

namespace proxnlp::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// c(x) = x, two outputs: the constraint sets alone decide the numbers.
class Identity2 final : public ceres::SizedCostFunction<2, 2> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = parameters[0][0];
    residuals[1] = parameters[0][1];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = 1.0;
      jacobians[0][1] = 0.0;
      jacobians[0][2] = 0.0;
      jacobians[0][3] = 1.0;
    }
    return true;
  }
};

// Rows: equality (2), orthant (2), box [-1, 1] × [0, +∞) (2), then the
// bound 0 ≤ y[0] ≤ 2 of the ceres::Problem (1).
class ConstraintProjectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    problem_.AddEqualityConstraintBlock(new Identity2, x_);
    problem_.AddInequalityConstraintBlock(new Identity2, x_);
    problem_.AddConstraintBlock(new Identity2,
                                new BoxSet({-1.0, 0.0}, {1.0, kInfinity}), y_);
    problem_.objective()->SetParameterLowerBound(y_, 0, 0.0);
    problem_.objective()->SetParameterUpperBound(y_, 0, 2.0);
    std::string error;
    ASSERT_TRUE(BuildProgram(&problem_, &program_, &error)) << error;
    ASSERT_EQ(program_.num_constraints, 7);
  }

  double x_[2] = {0.0, 0.0};
  double y_[2] = {0.0, 0.0};
  Problem problem_;
  Program program_;
};

TEST_F(ConstraintProjectorTest, ProjectsEachBlockOnItsOwnSet) {
  ConstraintProjector projector(program_);
  Eigen::VectorXd z(7);
  z << 3.0, -4.0, 2.0, -5.0, -3.0, -0.5, 2.5;
  Eigen::VectorXd projection, normal;
  projector.Project(z, &projection);
  projector.ProjectOnNormalCone(z, &normal);
  Eigen::VectorXd expected(7);
  expected << 0.0, 0.0, 0.0, -5.0, -1.0, 0.0, 2.0;
  EXPECT_EQ(projection, expected);
  EXPECT_EQ(normal, z - expected);
  EXPECT_DOUBLE_EQ(projector.Violation(z), 4.0);  // the equality row −4
}

TEST_F(ConstraintProjectorTest, ActiveSetFollowsEachSet) {
  ConstraintProjector projector(program_);
  Eigen::VectorXd z(7);
  z << 0.0, 1.0, 2.0, -5.0, 0.5, -0.5, 1.0;
  std::vector<bool> active;
  projector.ComputeActiveSet(z, &active);
  const std::vector<bool> expected = {true,  true,  true, false,
                                      false, true,  false};
  EXPECT_EQ(active, expected);
}

TEST_F(ConstraintProjectorTest, FeasiblePointHasNoViolation) {
  ConstraintProjector projector(program_);
  Eigen::VectorXd z(7);
  z << 0.0, 0.0, -1.0, 0.0, 0.5, 3.0, 1.0;
  EXPECT_EQ(projector.Violation(z), 0.0);
}

}  // namespace
}  // namespace proxnlp::internal
