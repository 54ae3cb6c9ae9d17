// HessianApproximation::EXACT on blocks of every kind of ceres::CostFunction:
// the rope of tests/rope_problem.h written with AutoDiffFunction,
// DynamicAutoDiffFunction, ceres::AutoDiffCostFunction,
// ceres::DynamicAutoDiffCostFunction, NumericDiffCostFunction and
// hand-written derivatives converges in as many iterations (±2) to the same
// rope; the Summary says which Hessian each block got; plain residual blocks
// get finite differences only when asked.

#include <cmath>
#include <string>
#include <vector>

#include "ceres/autodiff_cost_function.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/autodiff_function.h"
#include "proxnlp/problem.h"
#include "proxnlp/solver.h"
#include "rope_problem.h"
#include "test_problems.h"

namespace proxnlp {
namespace {

using testing::BrownDennis;
using testing::kBrownDennisStart;
using testing::Rope;
using testing::RopeConstraints;

struct Outcome {
  Solver::Summary summary;
  std::vector<std::vector<double>> points;
  double violation = 0.0;
};

Outcome SolveRope(int num_points, RopeConstraints kind,
                  HessianApproximation hessian = HessianApproximation::EXACT) {
  Rope rope(num_points, kind);
  Solver::Options options;
  options.hessian_approximation = hessian;
  Outcome outcome;
  Solve(options, rope.problem(), &outcome.summary);
  outcome.points = rope.points();
  outcome.violation = rope.MaxViolation();
  return outcome;
}

class EightPointRope : public ::testing::TestWithParam<RopeConstraints> {};

// Every kind of constraint function converges within 2 iterations of
// AutoDiffFunction (17 iterations; measured: all kinds 17), to the same rope.
// Under EXACT before second derivatives of plain functions existed, and
// still under GAUSS_NEWTON, the same problem ends at the 200-iteration
// limit.
TEST_P(EightPointRope, ConvergesAsWithAutoDiffFunction) {
  const Outcome reference = SolveRope(8, RopeConstraints::kAutoDiffFunction);
  ASSERT_EQ(reference.summary.termination_type, TerminationType::CONVERGENCE)
      << reference.summary.message;
  const Outcome outcome = SolveRope(8, GetParam());
  EXPECT_EQ(outcome.summary.termination_type, TerminationType::CONVERGENCE)
      << outcome.summary.message;
  EXPECT_LE(std::abs(outcome.summary.num_iterations -
                     reference.summary.num_iterations),
            2)
      << outcome.summary.num_iterations << " against "
      << reference.summary.num_iterations;
  EXPECT_NEAR(outcome.summary.final_cost, reference.summary.final_cost, 1e-7);
  EXPECT_LT(outcome.violation, 1e-6);
  for (size_t i = 0; i < outcome.points.size(); ++i) {
    EXPECT_NEAR(outcome.points[i][0], reference.points[i][0], 1e-5);
    EXPECT_NEAR(outcome.points[i][1], reference.points[i][1], 1e-5);
  }
  const Outcome gauss_newton =
      SolveRope(8, GetParam(), HessianApproximation::GAUSS_NEWTON);
  EXPECT_EQ(gauss_newton.summary.termination_type,
            TerminationType::NO_CONVERGENCE);
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, EightPointRope,
    ::testing::Values(RopeConstraints::kDynamicAutoDiffFunction,
                      RopeConstraints::kCeresAutoDiff,
                      RopeConstraints::kCeresDynamicAutoDiff,
                      RopeConstraints::kNumericDiff,
                      RopeConstraints::kAnalytic),
    [](const ::testing::TestParamInfo<RopeConstraints>& info) {
      return testing::ToString(info.param);
    });

// A ceres::DynamicAutoDiffCostFunction over 30 blocks (finite differences)
// and the same functor in a DynamicAutoDiffFunction (exact) converge where
// Gauss–Newton does not. The iteration counts are not compared: on this
// rope even a 1e-12 relative perturbation of the exact Hessian moves them
// between 14 and 25 (docs/algorithm.md, tuning history); measured 26 and 14.
TEST(ThirtyPointRope, DynamicAutoDiffConstraintsConverge) {
  for (RopeConstraints kind : {RopeConstraints::kCeresDynamicAutoDiff,
                               RopeConstraints::kDynamicAutoDiffFunction}) {
    SCOPED_TRACE(testing::ToString(kind));
    const Outcome outcome = SolveRope(30, kind);
    EXPECT_EQ(outcome.summary.termination_type, TerminationType::CONVERGENCE)
        << outcome.summary.message;
    EXPECT_LE(outcome.summary.num_iterations, 60);
    EXPECT_LT(outcome.violation, 1e-6);
    EXPECT_NEAR(outcome.summary.final_cost, -170.05292336, 1e-6);
  }
  const Outcome gauss_newton =
      SolveRope(30, RopeConstraints::kCeresDynamicAutoDiff,
                HessianApproximation::GAUSS_NEWTON);
  EXPECT_EQ(gauss_newton.summary.termination_type,
            TerminationType::NO_CONVERGENCE);
  // Still infeasible at the limit (above 0.1 before issue 22's
  // refactorisation of failed active-set rounds, 0.011 after).
  EXPECT_GT(gauss_newton.violation, Solver::Options().primal_tolerance);
}

// --- What the Summary says ---------------------------------------------------

TEST(ExactHessianSummary, CountsTheHessianOfEachBlock) {
  // Rope of 8: 7 segment and 1 total-length constraint blocks, 6 objective
  // terms (AutoDiffFunction); with plain Ceres functions for the
  // constraints, 8 blocks by finite differences.
  for (HessianApproximation hessian :
       {HessianApproximation::EXACT, HessianApproximation::GAUSS_NEWTON}) {
    SCOPED_TRACE(ToString(hessian));
    const Outcome outcome =
        SolveRope(8, RopeConstraints::kCeresAutoDiff, hessian);
    const Solver::Summary& s = outcome.summary;
    const bool exact = hessian == HessianApproximation::EXACT;
    EXPECT_EQ(s.num_exact_hessian_blocks, exact ? 6 : 0);
    EXPECT_EQ(s.num_finite_difference_hessian_blocks, exact ? 8 : 0);
    EXPECT_EQ(s.num_gauss_newton_hessian_blocks, exact ? 0 : 14);
    const std::string report = s.FullReport();
    EXPECT_THAT(report,
                ::testing::ContainsRegex("  Exact block Hessians +" +
                                         std::to_string(exact ? 6 : 0) + "\n"));
    EXPECT_THAT(report,
                ::testing::ContainsRegex("  Finite-difference Hessians +" +
                                         std::to_string(exact ? 8 : 0) + "\n"));
    EXPECT_THAT(report, ::testing::ContainsRegex(
                            "  Gauss-Newton blocks +" +
                            std::to_string(exact ? 0 : 14) + "\n"));
  }
  // BFGS models the whole Hessian: no block has a term of its own.
  const Outcome bfgs =
      SolveRope(8, RopeConstraints::kCeresAutoDiff, HessianApproximation::BFGS);
  EXPECT_EQ(bfgs.summary.num_exact_hessian_blocks, 0);
  EXPECT_EQ(bfgs.summary.num_finite_difference_hessian_blocks, 0);
  EXPECT_EQ(bfgs.summary.num_gauss_newton_hessian_blocks, 0);
  EXPECT_THAT(bfgs.summary.FullReport(),
              ::testing::Not(::testing::HasSubstr("block Hessians")));
}

// --- Objective terms and residual blocks -------------------------------------

// HS71's objective as a plain ceres::AutoDiffCostFunction objective term:
// before, it contributed no curvature at all under EXACT; now as many
// iterations (±2) as with AutoDiffFunction.
TEST(ExactHessianObjectiveTerm, PlainObjectiveTermConvergesAsAutoDiff) {
  auto solve = [](bool plain) {
    double x[4];
    std::copy(testing::kHs71Start, testing::kHs71Start + 4, x);
    Problem problem;
    using Objective = testing::Hs71Objective;
    problem.AddObjectiveTerm(
        plain ? static_cast<ceres::CostFunction*>(
                    new ceres::AutoDiffCostFunction<Objective, 1, 4>(
                        new Objective))
              : new AutoDiffFunction<Objective, 1, 4>(new Objective),
        {x});
    problem.AddInequalityConstraintBlock(
        new AutoDiffFunction<testing::Hs71Inequality, 1, 4>(
            new testing::Hs71Inequality),
        {x});
    problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<testing::Hs71Equality, 1, 4>(
            new testing::Hs71Equality),
        {x});
    for (int i = 0; i < 4; ++i) {
      problem.objective()->SetParameterLowerBound(x, i, 1.0);
      problem.objective()->SetParameterUpperBound(x, i, 5.0);
    }
    Solver::Options options;
    Solver::Summary summary;
    Solve(options, &problem, &summary);
    return summary;
  };
  const Solver::Summary exact = solve(false);
  const Solver::Summary plain = solve(true);
  ASSERT_EQ(exact.termination_type, TerminationType::CONVERGENCE);
  EXPECT_EQ(plain.termination_type, TerminationType::CONVERGENCE);
  EXPECT_EQ(plain.num_finite_difference_hessian_blocks, 1);
  EXPECT_LE(std::abs(plain.num_iterations - exact.num_iterations), 2)
      << plain.num_iterations << " against " << exact.num_iterations;
  EXPECT_NEAR(plain.final_cost, testing::kHs71OptimalCost, 1e-6);
}

// Brown and Dennis's function (test_problems.h): a plain
// ceres::AutoDiffCostFunction residual block is Gauss–Newton under EXACT by
// default, and gets the full second-order term with
// expert.finite_difference_residual_hessians, which then converges like
// AutoDiffFunction's exact one.
TEST(ExactHessianResidualBlocks, FiniteDifferencesOnlyWhenAsked) {
  auto solve = [](bool plain, bool differences) {
    double x[4] = {kBrownDennisStart[0], kBrownDennisStart[1],
                  kBrownDennisStart[2], kBrownDennisStart[3]};
    ceres::Problem objective;
    objective.AddResidualBlock(
        plain ? static_cast<ceres::CostFunction*>(
                    new ceres::AutoDiffCostFunction<BrownDennis, 20, 4>(
                        new BrownDennis))
              : new AutoDiffFunction<BrownDennis, 20, 4>(new BrownDennis),
        nullptr, x);
    Problem problem(&objective);
    Solver::Options options;
    options.expert.finite_difference_residual_hessians = differences;
    options.max_num_iterations = 100;
    Solver::Summary summary;
    Solve(options, &problem, &summary);
    return summary;
  };
  const Solver::Summary exact = solve(false, false);
  const Solver::Summary gauss_newton = solve(true, false);
  const Solver::Summary differences = solve(true, true);
  ASSERT_EQ(exact.termination_type, TerminationType::CONVERGENCE);
  EXPECT_EQ(gauss_newton.num_gauss_newton_hessian_blocks, 1);
  EXPECT_EQ(gauss_newton.termination_type, TerminationType::NO_CONVERGENCE);
  EXPECT_EQ(differences.num_finite_difference_hessian_blocks, 1);
  EXPECT_EQ(differences.termination_type, TerminationType::CONVERGENCE);
  EXPECT_LE(std::abs(differences.num_iterations - exact.num_iterations), 2)
      << differences.num_iterations << " against " << exact.num_iterations;
  EXPECT_NEAR(differences.final_cost, exact.final_cost,
              1e-9 * exact.final_cost);
}

}  // namespace
}  // namespace proxnlp
