// Infeasible and degenerate problems. An infeasible problem must be reported
// as INFEASIBLE (the iterates reach a stationary point of the constraint
// violation that is not feasible), not run to the iteration limit; a
// degenerate but solvable one (rank-deficient constraint Jacobian, LICQ
// failing at the solution, a singular Hessian) must converge, or end with a
// clean status.

#include <cmath>
#include <string>
#include <vector>

#include "ceres/ceres.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/proxnlp.h"
#include "solve_expectations.h"

namespace proxnlp {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::SaysWhy;
using testing::StateRecorder;

// r = x − target, for a block of size N.
template <int N>
struct ToTarget {
  explicit ToTarget(std::vector<double> target) : target(std::move(target)) {}
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < N; ++i) r[i] = x[i] - T(target[i]);
    return true;
  }
  std::vector<double> target;
};

template <int N>
ceres::CostFunction* NewToTarget(std::vector<double> target) {
  return new ceres::AutoDiffCostFunction<ToTarget<N>, N, N>(
      new ToTarget<N>(std::move(target)));
}

// c = a·x − b, for a block of size 2.
struct Affine2 {
  Affine2(double a0, double a1, double b) : a0(a0), a1(a1), b(b) {}
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = T(a0) * x[0] + T(a1) * x[1] - T(b);
    return true;
  }
  double a0, a1, b;
};

ceres::CostFunction* NewAffine2(double a0, double a1, double b) {
  return new AutoDiffFunction<Affine2, 1, 2>(new Affine2(a0, a1, b));
}

// c = x − b, for a scalar.
struct Affine1 {
  explicit Affine1(double b) : b(b) {}
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] - T(b);
    return true;
  }
  double b;
};

void ExpectInfeasible(const Solver::Summary& summary, double expected_violation,
                      double tolerance = 1e-5) {
  EXPECT_EQ(summary.termination_type, TerminationType::INFEASIBLE)
      << summary.FullReport();
  EXPECT_THAT(summary.message, HasSubstr("not feasible"));
  // Which block is violated most, named as every other message names it.
  EXPECT_THAT(summary.message, HasSubstr("largest violation in "));
  EXPECT_NEAR(summary.primal_infeasibility, expected_violation, tolerance);
  // Found, not run into the iteration limit.
  EXPECT_LT(summary.num_iterations, Solver::Options().max_num_iterations);
  // The last iterate is not a solution: the parameter blocks keep their
  // initial values.
  EXPECT_FALSE(summary.IsSolutionUsable());
}

// --- Infeasible problems -----------------------------------------------------

// x0 + x1 = 1 and x0 + x1 = 2: the least violation ½(s − 1)² + ½(s − 2)²
// (s = x0 + x1) is at s = 3/2, violation ½.
TEST(Infeasible, ContradictoryEqualities) {
  double x[2] = {0.25, 0.5};
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<2>({0.0, 0.0}), nullptr, x);
  problem.AddEqualityConstraintBlock(NewAffine2(1, 1, 1), x);
  problem.AddEqualityConstraintBlock(NewAffine2(1, 1, 2), x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ExpectInfeasible(summary, 0.5);
  EXPECT_EQ(x[0], 0.25);
  EXPECT_EQ(x[1], 0.5);
}

// x0 + x1 ≤ −1 and x0 + x1 ≥ 1 (as −x0 − x1 + 1 ≤ 0): least violation at
// s = 0, violation 1.
TEST(Infeasible, ContradictoryInequalities) {
  double x[2] = {2.0, -0.5};
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<2>({1.0, 1.0}), nullptr, x);
  problem.AddInequalityConstraintBlock(NewAffine2(1, 1, -1), x);
  problem.AddInequalityConstraintBlock(NewAffine2(-1, -1, -1), x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ExpectInfeasible(summary, 1.0);
}

// Parameter bounds 0 ≤ x ≤ 1 against the BoxSet 2.5 ≤ x0 + x1 ≤ 3, which
// needs x0 + x1 ≥ 2.5 > 2.
void AddBoundsContradictingAConstraint(double* x, Problem* problem) {
  problem->objective()->AddResidualBlock(NewToTarget<2>({0.0, 0.0}), nullptr,
                                         x);
  problem->AddConstraintBlock(NewAffine2(1, 1, 0), new BoxSet({2.5}, {3.0}),
                              x);
  for (int i = 0; i < 2; ++i) {
    problem->objective()->SetParameterLowerBound(x, i, 0.0);
    problem->objective()->SetParameterUpperBound(x, i, 1.0);
  }
}

// Hard bounds (the default) hold x in the box, where the least violation
// is at the corner x = (1, 1): the box row is violated by 0.5.
TEST(Infeasible, BoundsContradictingAConstraint) {
  double x[2] = {0.5, 0.5};
  Problem problem;
  AddBoundsContradictingAConstraint(x, &problem);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ExpectInfeasible(summary, 0.5);
}

// With the bounds as rows the violation is shared: x = (1 + t, 1 + t) with
// bound rows violated by t and the box row by 0.5 − 2t; minimising
// 2·½t² + ½(0.5 − 2t)² gives t = 1/6, so the ∞-norm of the violation is
// max(1/6, 1/6) = 1/6.
TEST(Infeasible, BoundRowsContradictingAConstraint) {
  double x[2] = {0.5, 0.5};
  Problem problem;
  AddBoundsContradictingAConstraint(x, &problem);
  Solver::Options options;
  options.hard_parameter_bounds = false;
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ExpectInfeasible(summary, 1.0 / 6.0);
}

// c(x) = x³ − 3x + 4 = 0 has its only root at x ≈ −2.196, but from x = 1.5
// the iterates reach the local minimum of ½c² at x = 1, where c = 2: the
// feasible set is empty near the iterates only.
struct Cubic {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] * x[0] - T(3.0) * x[0] + T(4.0);
    return true;
  }
};

TEST(Infeasible, FeasibleSetEmptyOnlyLocally) {
  double x = 1.5;
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<1>({1.5}), nullptr, &x);
  problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<Cubic, 1, 1>(new Cubic), &x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ExpectInfeasible(summary, 2.0);

  // From the other side of the local maximum at x = −1 the root is found:
  // the problem is feasible, just not from x = 1.5.
  double y = -3.0;
  Problem feasible;
  feasible.objective()->AddResidualBlock(NewToTarget<1>({-3.0}), nullptr, &y);
  feasible.AddEqualityConstraintBlock(
      new AutoDiffFunction<Cubic, 1, 1>(new Cubic), &y);
  Solve(Solver::Options(), &feasible, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(y * y * y - 3.0 * y + 4.0, 0.0, 1e-6);
}

// Disjoint discs x² + y² ≤ 1 and (x − 3)² + y² ≤ 1 (least violation at
// (1.5, 0), 1.25 each), with an objective w²/2 ‖x − (0.3, 2)‖² of growing
// scale. With μ at its floor the objective still pulls the iterate off the
// least-violation point by about μ_min w², so the violation is checked to
// 1e-4. (Beyond w ≈ 1e3, μ_min w² is no longer small: the iterate stays
// off the stationary point of the violation and the solve ends cleanly
// with NO_CONVERGENCE at the iteration limit instead.)
struct Disc {
  explicit Disc(double cx) : cx(cx) {}
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = (x[0] - T(cx)) * (x[0] - T(cx)) + x[1] * x[1] - T(1.0);
    return true;
  }
  double cx;
};

struct Scaled {
  explicit Scaled(double w) : w(w) {}
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = T(w) * (x[0] - T(0.3));
    r[1] = T(w) * (x[1] - T(2.0));
    return true;
  }
  double w;
};

struct Scaling {
  double w;
  double mu_min;
};

class DisjointDiscs : public ::testing::TestWithParam<Scaling> {};

TEST_P(DisjointDiscs, AreInfeasibleAtEveryObjectiveScale) {
  double x[2] = {0.0, 1.0};
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<Scaled, 2, 2>(new Scaled(GetParam().w)),
      nullptr, x);
  problem.AddInequalityConstraintBlock(
      new AutoDiffFunction<Disc, 1, 2>(new Disc(0.0)), x);
  problem.AddInequalityConstraintBlock(
      new AutoDiffFunction<Disc, 1, 2>(new Disc(3.0)), x);
  Solver::Options options;
  options.expert.mu_min = GetParam().mu_min;
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ExpectInfeasible(summary, 1.25, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Scales, DisjointDiscs,
                         ::testing::Values(Scaling{1.0, 1e-9},
                                           Scaling{1e2, 1e-9},
                                           Scaling{1e3, 1e-9}));

// x0 + x1 = 1 and 3(x0 + x1) = 9: the least violation ½(s − 1)² +
// ½(3s − 9)² is at s = 2.8, where the first block is violated by 1.8 and
// the second by 0.6. The message names the first, with its violation, and
// not the second (below half the largest).
TEST(Infeasible, MessageNamesTheMostViolatedBlock) {
  double x[2] = {0.25, 0.5};
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<2>({0.0, 0.0}), nullptr, x);
  problem.AddEqualityConstraintBlock(NewAffine2(1, 1, 1), x);
  problem.AddEqualityConstraintBlock(NewAffine2(3, 3, 9), x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ExpectInfeasible(summary, 1.8);
  EXPECT_THAT(summary.message,
              HasSubstr("largest violation in constraint block #1 "
                        "(EqualitySet): 1.80e+00 at output 0"));
  EXPECT_THAT(summary.message, Not(HasSubstr("constraint block #2")));
}

TEST(Infeasible, MessageNamesEveryBlockOfATie) {
  double x[2] = {0.25, 0.5};
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<2>({0.0, 0.0}), nullptr, x);
  problem.AddEqualityConstraintBlock(NewAffine2(1, 1, 1), x);
  problem.AddEqualityConstraintBlock(NewAffine2(1, 1, 2), x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ExpectInfeasible(summary, 0.5);
  EXPECT_THAT(summary.message,
              HasSubstr("constraint block #1 (EqualitySet): 5.00e-01"));
  EXPECT_THAT(summary.message,
              HasSubstr("constraint block #2 (EqualitySet): 5.00e-01"));
}

// Bounds as rows are named by their variable and coordinate.
TEST(Infeasible, MessageNamesViolatedBounds) {
  double x[2] = {0.5, 0.5};
  Problem problem;
  AddBoundsContradictingAConstraint(x, &problem);
  Solver::Options options;
  options.hard_parameter_bounds = false;
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ExpectInfeasible(summary, 1.0 / 6.0);
  EXPECT_THAT(summary.message, HasSubstr("bounds of variable #1"));
  EXPECT_THAT(summary.message, HasSubstr("at coordinate"));
}

// x = 0 and x = 3e-6 (r = x − ½): the least violation, 1.5e-6 at
// x = 1.5e-6, is above primal_tolerance (1e-6) but not clearly: a problem
// feasible to within rounding of its data, not an infeasible one. The
// solve returns that point and its multipliers, which a loop can use.
TEST(NearlyFeasible, ViolationJustAboveToleranceIsNotInfeasible) {
  double x = 0.5;
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<1>({0.5}), nullptr, &x);
  ConstraintBlockId zero = problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<Affine1, 1, 1>(new Affine1(0.0)), &x);
  ConstraintBlockId tiny = problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<Affine1, 1, 1>(new Affine1(3e-6)), &x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  EXPECT_NE(summary.termination_type, TerminationType::INFEASIBLE)
      << summary.FullReport();
  EXPECT_THAT(summary.message, SaysWhy(summary.termination_type));
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  EXPECT_NEAR(x, 1.5e-6, 1e-9);
  EXPECT_NEAR(summary.primal_infeasibility, 1.5e-6, 1e-9);
  EXPECT_LE(summary.dual_infeasibility, Solver::Options().dual_tolerance);
  // ∇F + λ1 + λ2 = 0 with ∇F = x − ½: the multipliers are written back.
  EXPECT_NEAR(problem.GetMultipliers(zero)[0] + problem.GetMultipliers(tiny)[0],
              0.5, 1e-5);
}

// The same at ten times the tolerance is clearly infeasible.
TEST(NearlyFeasible, TenTimesTheToleranceIsInfeasible) {
  double x = 0.5;
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<1>({0.5}), nullptr, &x);
  problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<Affine1, 1, 1>(new Affine1(0.0)), &x);
  problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<Affine1, 1, 1>(new Affine1(3e-5)), &x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ExpectInfeasible(summary, 1.5e-5, 1e-8);
  EXPECT_EQ(x, 0.5);
}

// --- Degenerate but solvable problems ----------------------------------------

// The projection of (1, 2) on x0 + x1 ≤ 1 is (0, 1) with λ = 1; with the
// constraint given twice the Jacobian has rank 1 and only λ1 + λ2 = 1 is
// determined.
TEST(Degenerate, DuplicatedInequalityConstraints) {
  double x[2] = {0.5, -0.25};
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<2>({1.0, 2.0}), nullptr, x);
  ConstraintBlockId a =
      problem.AddInequalityConstraintBlock(NewAffine2(1, 1, 1), x);
  ConstraintBlockId b =
      problem.AddInequalityConstraintBlock(NewAffine2(1, 1, 1), x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(x[0], 0.0, 1e-6);
  EXPECT_NEAR(x[1], 1.0, 1e-6);
  const double la = problem.GetMultipliers(a)[0];
  const double lb = problem.GetMultipliers(b)[0];
  EXPECT_GE(la, -1e-8);
  EXPECT_GE(lb, -1e-8);
  EXPECT_NEAR(la + lb, 1.0, 1e-6);
}

// The same with the equality x0 + x1 = 1 given twice, and once more scaled
// by 2 (three rows of rank 1): x* = (0, 1) and λ1 + λ2 + 2λ3 = 1.
TEST(Degenerate, DuplicatedEqualityConstraints) {
  double x[2] = {0.5, -0.25};
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<2>({1.0, 2.0}), nullptr, x);
  ConstraintBlockId a =
      problem.AddEqualityConstraintBlock(NewAffine2(1, 1, 1), x);
  ConstraintBlockId b =
      problem.AddEqualityConstraintBlock(NewAffine2(1, 1, 1), x);
  ConstraintBlockId c =
      problem.AddEqualityConstraintBlock(NewAffine2(2, 2, 2), x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(x[0], 0.0, 1e-6);
  EXPECT_NEAR(x[1], 1.0, 1e-6);
  EXPECT_NEAR(problem.GetMultipliers(a)[0] + problem.GetMultipliers(b)[0] +
                  2.0 * problem.GetMultipliers(c)[0],
              1.0, 1e-6);
}

// min ½‖x − (2, 2)‖² s.t. x0 ≤ 1, x1 ≤ 1, x0 + x1 ≤ 2: three constraints
// active at x* = (1, 1) in the plane, so LICQ fails (MFCQ holds); the
// multipliers satisfy λ1 + λ3 = 1, λ2 + λ3 = 1, λ ≥ 0, not uniquely.
TEST(Degenerate, LicqFailsAtTheSolution) {
  double x[2] = {0.0, 0.0};
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<2>({2.0, 2.0}), nullptr, x);
  ConstraintBlockId c1 =
      problem.AddInequalityConstraintBlock(NewAffine2(1, 0, 1), x);
  ConstraintBlockId c2 =
      problem.AddInequalityConstraintBlock(NewAffine2(0, 1, 1), x);
  ConstraintBlockId c3 =
      problem.AddInequalityConstraintBlock(NewAffine2(1, 1, 2), x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(x[0], 1.0, 1e-6);
  EXPECT_NEAR(x[1], 1.0, 1e-6);
  const double l1 = problem.GetMultipliers(c1)[0];
  const double l2 = problem.GetMultipliers(c2)[0];
  const double l3 = problem.GetMultipliers(c3)[0];
  for (double l : {l1, l2, l3}) EXPECT_GE(l, -1e-8);
  EXPECT_NEAR(l1 + l3, 1.0, 1e-6);
  EXPECT_NEAR(l2 + l3, 1.0, 1e-6);
}

// min x s.t. x² ≤ 0: the only feasible point x* = 0 has no multiplier
// (∇c(0) = 0, so MFCQ fails too). The solver may approach it with growing
// λ; it must end cleanly, with x near 0, and never call it infeasible.
struct Square {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0];
    return true;
  }
};

struct Identity {
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = x[0];
    return true;
  }
};

TEST(Degenerate, NoMultiplierExistsAtTheSolution) {
  double x = 1.0;
  Problem problem;
  problem.AddObjectiveTerm(new AutoDiffFunction<Identity, 1, 1>(new Identity),
                           &x);
  problem.AddInequalityConstraintBlock(
      new AutoDiffFunction<Square, 1, 1>(new Square), &x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  EXPECT_TRUE(summary.termination_type == TerminationType::CONVERGENCE ||
              summary.termination_type == TerminationType::NO_CONVERGENCE)
      << summary.FullReport();
  EXPECT_THAT(summary.message, SaysWhy(summary.termination_type));
  EXPECT_TRUE(summary.IsSolutionUsable());
  EXPECT_LT(std::abs(x), 1e-2);
}

// Powell's singular function: F = ½(r1² + … + r4²) with r1 = x1 + 10 x2,
// r2 = √5 (x3 − x4), r3 = (x2 − 2 x3)², r4 = √10 (x1 − x4)²; its minimum
// x* = 0 has a singular Hessian. The equality Σ xi = 0, which x* satisfies,
// makes it a constrained problem.
struct Powell {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] + T(10.0) * x[1];
    r[1] = T(std::sqrt(5.0)) * (x[2] - x[3]);
    r[2] = (x[1] - T(2.0) * x[2]) * (x[1] - T(2.0) * x[2]);
    r[3] = T(std::sqrt(10.0)) * (x[0] - x[3]) * (x[0] - x[3]);
    return true;
  }
};

struct Sum4 {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] + x[1] + x[2] + x[3];
    return true;
  }
};

TEST(Degenerate, PowellSingularHessian) {
  double x[4] = {3.0, -1.0, 0.0, 1.0};
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<Powell, 4, 4>(new Powell), nullptr, x);
  ConstraintBlockId sum = problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<Sum4, 1, 4>(new Sum4), x);
  Solver::Options options;
  options.hessian_approximation = HessianApproximation::EXACT;
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_LT(summary.final_cost, 1e-10);
  EXPECT_NEAR(x[0] + x[1] + x[2] + x[3], 0.0, 1e-6);
  // The minimum is degenerate: x approaches 0 only like F^(1/4).
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(x[i]), 1e-2) << i;
  EXPECT_NEAR(problem.GetMultipliers(sum)[0], 0.0, 1e-5);
}

// ‖x‖ = 0 (autodiff through sqrt) against r = x − (2, 1): the solution is
// x = 0, where the constraint is not differentiable, and its exact Hessian
// (I − x̂x̂ᵀ)/‖x‖ grows without bound as the iterates get there. At a tight
// tolerance the iterates reach a good point and then wander off it; the
// solve must return the best iterate it saw, not the last.
struct Norm {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = sqrt(x[0] * x[0] + x[1] * x[1]);
    return true;
  }
};

TEST(Degenerate, NondifferentiableSolutionReturnsTheBestIterate) {
  double x[2] = {1.0, 0.5};
  Problem problem;
  problem.objective()->AddResidualBlock(NewToTarget<2>({2.0, 1.0}), nullptr, x);
  problem.AddEqualityConstraintBlock(new AutoDiffFunction<Norm, 1, 2>(new Norm),
                                     x);
  StateRecorder recorder(x);
  Solver::Options options;
  options.primal_tolerance = 1e-10;
  options.dual_tolerance = 1e-10;
  // The KKT test alone, which no iterate can pass here: Ceres's function
  // tolerance would end the solve at x ≈ 0 before the wandering starts.
  options.function_tolerance = 0.0;
  options.update_state_every_iteration = true;
  options.callbacks = {&recorder};
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  EXPECT_THAT(summary.message, SaysWhy(summary.termination_type));
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  auto score = [&](const IterationSummary& row) {
    return std::max(row.primal_infeasibility / options.primal_tolerance,
                    row.dual_infeasibility / options.dual_tolerance);
  };
  size_t best = 0;
  for (size_t i = 1; i < recorder.rows.size(); ++i) {
    if (score(recorder.rows[i]) <= score(recorder.rows[best])) best = i;
  }
  // The user gets the best iterate and the Summary describes it.
  EXPECT_EQ(x[0], recorder.states[best][0]);
  EXPECT_EQ(x[1], recorder.states[best][1]);
  EXPECT_EQ(summary.primal_infeasibility,
            recorder.rows[best].primal_infeasibility);
  EXPECT_EQ(summary.dual_infeasibility, recorder.rows[best].dual_infeasibility);
  // Which is a good point: x = 0 and a multiplier that nearly certifies it
  // (the default tolerances would accept it).
  EXPECT_LT(std::hypot(x[0], x[1]), 1e-9);
  EXPECT_LE(summary.dual_infeasibility, Solver::Options().dual_tolerance);
  if (summary.termination_type != TerminationType::CONVERGENCE) {
    EXPECT_THAT(summary.message, HasSubstr("The best iterate, iteration " +
                                           std::to_string(best)));
  }
}

}  // namespace
}  // namespace proxnlp
