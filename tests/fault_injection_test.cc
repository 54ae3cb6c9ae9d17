// Faults during the solve: functions that fail (return false) or return
// non-finite values at some trial points, in a region of the domain or now
// and then. Such a point must never be accepted: the line search shortens
// the step, a point whose derivatives fail is stepped back from, and only a
// failure that persists ends the solve, with FAILURE and a message naming
// the block.

#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ceres/ceres.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/proxnlp.h"
#include "solve_expectations.h"
#include "test_problems.h"

namespace proxnlp {
namespace {

using ::testing::HasSubstr;
using testing::Hs71;
using testing::Hs71Functions;
using testing::kHs71OptimalCost;
using testing::kHs71Solution;
using testing::kHs71Start;
using testing::Recorder;
using testing::StateRecorder;
using testing::SaysWhy;

void ExpectEveryRowFinite(const Recorder& recorder) {
  for (const IterationSummary& row : recorder.rows) {
    EXPECT_TRUE(std::isfinite(row.cost)) << row.iteration;
    EXPECT_TRUE(std::isfinite(row.merit)) << row.iteration;
    EXPECT_TRUE(std::isfinite(row.primal_infeasibility)) << row.iteration;
    EXPECT_TRUE(std::isfinite(row.dual_infeasibility)) << row.iteration;
  }
}

// True if some iteration's line search needed more than one trial.
bool SomeStepWasShortened(const Recorder& recorder) {
  for (const IterationSummary& row : recorder.rows) {
    if (row.iteration > 0 && row.step_size < 1.0 &&
        row.line_search_evaluations > 1) {
      return true;
    }
  }
  return false;
}

Solver::Options TightOptions(Recorder* recorder) {
  Solver::Options options;
  options.primal_tolerance = 1e-10;
  options.dual_tolerance = 1e-10;
  options.callbacks = {recorder};
  return options;
}

// --- A region where a function returns NaN -----------------------------------

// r = √x − ½: NaN for x < 0 (autodiff through std::sqrt, as a user's
// functor would). From x = 4 the Gauss–Newton step lands at x = −2.
struct SqrtResidual {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = sqrt(x[0]) - T(0.5);
    return true;
  }
};

// x ≤ 5 (inactive at the solution, so that the problem is constrained but
// the answer is the unconstrained one).
struct AtMostFive {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] - T(5.0);
    return true;
  }
};

TEST(FaultInjection, SqrtOfNegativeTrialPointIsRejected) {
  double x = 4.0;
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<SqrtResidual, 1, 1>(new SqrtResidual),
      nullptr, &x);
  problem.AddInequalityConstraintBlock(
      new AutoDiffFunction<AtMostFive, 1, 1>(new AtMostFive), &x);
  Recorder recorder;
  Solver::Summary summary;
  Solve(TightOptions(&recorder), &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(x, 0.25, 1e-9);
  ASSERT_GE(recorder.rows.size(), 2u);
  // The full step to x = −2 gave NaN; the accepted one was shorter.
  EXPECT_LT(recorder.rows[1].step_size, 1.0);
  EXPECT_GT(recorder.rows[1].line_search_evaluations, 1);
  ExpectEveryRowFinite(recorder);
}

// --- A region where a function fails (returns false)
// --------------------------

// a x − log x, which fails for x ≤ 0, counting its failures.
class LinearMinusLog final : public ceres::SizedCostFunction<1, 1>,
                             public SecondOrderFunction {
 public:
  LinearMinusLog(double a, std::atomic<int>* num_failures)
      : a_(a), num_failures_(num_failures) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double x = parameters[0][0];
    if (!(x > 0.0)) {
      ++*num_failures_;
      return false;
    }
    residuals[0] = a_ * x - std::log(x);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = a_ - 1.0 / x;
    }
    return true;
  }

  bool EvaluateWeightedHessian(double const* const* parameters,
                               const double* weights,
                               double* hessian) const override {
    const double x = parameters[0][0];
    if (!(x > 0.0)) return false;
    hessian[0] = weights[0] / (x * x);
    return true;
  }

 private:
  const double a_;
  std::atomic<int>* num_failures_;
};

// x0 − x1 = 0.
struct Equal {
  template <typename T>
  bool operator()(const T* x0, const T* x1, T* c) const {
    c[0] = x0[0] - x1[0];
    return true;
  }
};

// min (2 x0 − log x0) + (x1 − log x1) s.t. x0 = x1: on the constraint
// 3x − 2 log x, so x* = 2/3, and 2 − 1/x0 + λ = 0 gives λ* = −½. From
// (3, 3) the Newton step on 3x − 2 log x is −10.5: deep into x < 0.
TEST(FaultInjection, LogOfNonPositiveTrialPointIsRejected) {
  double x0 = 3.0, x1 = 3.0;
  std::atomic<int> num_failures{0};
  Problem problem;
  problem.AddObjectiveTerm(new LinearMinusLog(2.0, &num_failures), &x0);
  problem.AddObjectiveTerm(new LinearMinusLog(1.0, &num_failures), &x1);
  ConstraintBlockId equal = problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<Equal, 1, 1, 1>(new Equal), &x0, &x1);
  Recorder recorder;
  Solver::Summary summary;
  Solve(TightOptions(&recorder), &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(x0, 2.0 / 3.0, 1e-8);
  EXPECT_NEAR(x1, 2.0 / 3.0, 1e-8);
  EXPECT_NEAR(problem.GetMultipliers(equal)[0], -0.5, 1e-8);
  // The test is only meaningful if the failure region was hit.
  EXPECT_GT(num_failures.load(), 0);
  EXPECT_TRUE(SomeStepWasShortened(recorder));
  ExpectEveryRowFinite(recorder);
}

// --- Values evaluate, derivatives do not -------------------------------------

// r = x² − 4, whose Jacobian is NaN for 2.4 < x < 2.6 (the values are
// fine there). From x = 1 the Gauss–Newton step lands at x = 2.5 and
// passes the Armijo test; only its derivatives then fail, so the solver
// must step back along the step instead of ending the solve.
class NaNJacobianNear2_5 final : public ceres::SizedCostFunction<1, 1> {
 public:
  explicit NaNJacobianNear2_5(std::atomic<int>* num_failures)
      : num_failures_(num_failures) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double x = parameters[0][0];
    residuals[0] = x * x - 4.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      const bool broken = x > 2.4 && x < 2.6;
      if (broken) ++*num_failures_;
      jacobians[0][0] = broken ? std::nan("") : 2.0 * x;
    }
    return true;
  }

 private:
  std::atomic<int>* num_failures_;
};

TEST(FaultInjection, PointWhoseDerivativesFailIsSteppedBackFrom) {
  double x = 1.0;
  std::atomic<int> num_failures{0};
  Problem problem;
  problem.objective()->AddResidualBlock(new NaNJacobianNear2_5(&num_failures),
                                        nullptr, &x);
  problem.AddInequalityConstraintBlock(
      new AutoDiffFunction<AtMostFive, 1, 1>(new AtMostFive), &x);
  Recorder recorder;
  Solver::Summary summary;
  Solve(TightOptions(&recorder), &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(x, 2.0, 1e-9);
  EXPECT_EQ(num_failures.load(), 1);
  ASSERT_GE(recorder.rows.size(), 2u);
  EXPECT_EQ(recorder.rows[1].step_size, 0.5);  // halved from the full step
  ExpectEveryRowFinite(recorder);
}

// --- Failures now and then ---------------------------------------------------

// Decorates a function so that every k-th call of Evaluate fails, as a
// flaky simulator or a sensor model with occasional dropouts would. Wraps
// a function that implements SecondOrderFunction (an AutoDiffFunction),
// whose Hessians are passed through.
class FailsEveryKth final : public ceres::CostFunction,
                            public SecondOrderFunction {
 public:
  FailsEveryKth(ceres::CostFunction* function, int k)
      : function_(function),
        second_order_(dynamic_cast<SecondOrderFunction*>(function)),
        k_(k) {
    set_num_residuals(function->num_residuals());
    *mutable_parameter_block_sizes() = function->parameter_block_sizes();
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (++num_calls_ % k_ == 0) {
      ++num_failures_;
      return false;
    }
    return function_->Evaluate(parameters, residuals, jacobians);
  }

  bool EvaluateWeightedHessian(double const* const* parameters,
                               const double* weights,
                               double* hessian) const override {
    return second_order_ != nullptr &&
           second_order_->EvaluateWeightedHessian(parameters, weights, hessian);
  }

  int num_failures() const { return num_failures_.load(); }

 private:
  std::unique_ptr<ceres::CostFunction> function_;
  SecondOrderFunction* second_order_;
  const int k_;
  mutable std::atomic<int> num_calls_{0};
  mutable std::atomic<int> num_failures_{0};
};

// HS71 whose objective, inequality and equality functions fail every k-th,
// (k+1)-th and (k+2)-th call of Evaluate.
struct FlakyHs71 {
  explicit FlakyHs71(int k) : hs71(kHs71Start, false, Wrap(k)) {}

  int num_failures() const {
    return objective->num_failures() + inequality->num_failures() +
           equality->num_failures();
  }

  FailsEveryKth* objective;
  FailsEveryKth* inequality;
  FailsEveryKth* equality;
  Hs71 hs71;

 private:
  Hs71Functions Wrap(int k) {
    Hs71Functions functions;
    functions.objective = objective = new FailsEveryKth(functions.objective, k);
    functions.inequality = inequality =
        new FailsEveryKth(functions.inequality, k + 1);
    functions.equality = equality =
        new FailsEveryKth(functions.equality, k + 2);
    return functions;
  }
};

class EveryKthEvaluationFails : public ::testing::TestWithParam<int> {};

// With one failure in five evaluations or fewer the solve converges to the
// solution within the default iteration limit (with several times the
// iterations of the solve without failures: each failure cuts a step).
TEST_P(EveryKthEvaluationFails, Hs71StillConvergesToTheSolution) {
  const int k = GetParam();
  FlakyHs71 flaky(k);
  Recorder recorder;
  Solver::Summary summary;
  Solve(TightOptions(&recorder), &flaky.hs71.problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << "k = " << k << "\n"
      << summary.FullReport();
  EXPECT_NEAR(summary.final_cost, kHs71OptimalCost, 1e-8);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(flaky.hs71.x[i], kHs71Solution[i], 1e-6) << i;
  }
  EXPECT_GT(flaky.num_failures(), 0);
  ExpectEveryRowFinite(recorder);
}

INSTANTIATE_TEST_SUITE_P(Periods, EveryKthEvaluationFails,
                         ::testing::Values(5, 7, 11));

// Most evaluations failing (k = 2: two in three fail; k = 3: three in five)
// leaves steps that do not move x, and the solve ends NO_CONVERGENCE once
// they persist (or CONVERGENCE, if it gets there), with a usable iterate
// and a message, never with a crash, a non-finite iterate or a wrong
// CONVERGENCE.
TEST(FaultInjection, MostEvaluationsFailingEndsCleanly) {
  for (int k : {2, 3}) {
    FlakyHs71 flaky(k);
    Recorder recorder;
    Solver::Summary summary;
    Solve(TightOptions(&recorder), &flaky.hs71.problem, &summary);
    EXPECT_TRUE(summary.termination_type == TerminationType::CONVERGENCE ||
                summary.termination_type == TerminationType::NO_CONVERGENCE)
        << summary.FullReport();
    EXPECT_THAT(summary.message, SaysWhy(summary.termination_type));
    EXPECT_TRUE(summary.IsSolutionUsable());
    for (int i = 0; i < 4; ++i) {
      EXPECT_TRUE(std::isfinite(flaky.hs71.x[i]));
      EXPECT_GE(flaky.hs71.x[i], 1.0 - 1e-2);  // bounds hold roughly all along
      EXPECT_LE(flaky.hs71.x[i], 5.0 + 1e-2);
    }
    if (summary.termination_type == TerminationType::CONVERGENCE) {
      EXPECT_NEAR(summary.final_cost, kHs71OptimalCost, 1e-8);
    }
    EXPECT_GT(flaky.num_failures(), 0);
    ExpectEveryRowFinite(recorder);
  }
}

// --- Persistent failure ------------------------------------------------------

// x0 + x1 − 1, which evaluates at the start point only.
class FailsAwayFromStart final : public ceres::SizedCostFunction<1, 2> {
 public:
  explicit FailsAwayFromStart(const double* start)
      : start_{start[0], start[1]} {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* x = parameters[0];
    if (x[0] != start_[0] || x[1] != start_[1]) return false;
    residuals[0] = x[0] + x[1] - 1.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = 1.0;
      jacobians[0][1] = 1.0;
    }
    return true;
  }

 private:
  const double start_[2];
};

struct ToOrigin {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0];
    r[1] = x[1];
    return true;
  }
};

TEST(FaultInjection, PersistentFailureEndsInFailureNamingTheBlock) {
  double x[2] = {2.0, 3.0};
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<ToOrigin, 2, 2>(new ToOrigin), nullptr,
      x);
  ConstraintBlockId id =
      problem.AddEqualityConstraintBlock(new FailsAwayFromStart(x), x);
  problem.SetMultipliers(id, {0.5});
  Recorder recorder;
  Solver::Summary summary;
  Solve(TightOptions(&recorder), &problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("Line search failed"));
  EXPECT_THAT(summary.message, HasSubstr("constraint block #1 (EqualitySet)"));
  EXPECT_FALSE(summary.IsSolutionUsable());
  // The start point is all that ever evaluated, and it is what the user
  // keeps, with the multipliers given.
  EXPECT_EQ(x[0], 2.0);
  EXPECT_EQ(x[1], 3.0);
  EXPECT_EQ(problem.GetMultipliers(id), std::vector<double>{0.5});
  ExpectEveryRowFinite(recorder);
}

// (x − 3)², whose values evaluate everywhere but whose derivatives evaluate
// once only, at the start point: every accepted point is stepped back from,
// down to the current iterate, where the derivatives now fail too.
class DerivativesOnlyAtStart final : public ceres::SizedCostFunction<1, 1> {
 public:
  explicit DerivativesOnlyAtStart(double start) : start_(start) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double x = parameters[0][0];
    residuals[0] = (x - 3.0) * (x - 3.0);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      if (x != start_ || used_) return false;
      used_ = true;
      jacobians[0][0] = 2.0 * (x - 3.0);
    }
    return true;
  }

 private:
  const double start_;
  mutable bool used_ = false;
};

TEST(FaultInjection, DerivativesFailingEverywhereEndInFailure) {
  double x = 1.0;
  Problem problem;
  problem.AddObjectiveTerm(new DerivativesOnlyAtStart(x), &x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("Derivative evaluation failed"));
  EXPECT_THAT(summary.message, HasSubstr("objective term #1"));
  EXPECT_EQ(x, 1.0);
}

// --- Derivatives failing where the values succeed, persistently -------------

// c = x − 1 ≤ 0, whose Jacobian fails for x > 0.5 (the values never do),
// against r = x − 2: every step goes into the failing region, so the
// retreats keep less and less of it.
class JacobianFailsAboveHalf final : public ceres::SizedCostFunction<1, 1> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double x = parameters[0][0];
    residuals[0] = x - 1.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      if (x > 0.5) return false;
      jacobians[0][0] = 1.0;
    }
    return true;
  }
};

// The same constraint with a Jacobian that evaluates at the start point
// only: each retreat comes back to it.
class JacobianOnlyAtStart final : public ceres::SizedCostFunction<1, 1> {
 public:
  explicit JacobianOnlyAtStart(double start) : start_(start) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double x = parameters[0][0];
    residuals[0] = x - 1.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      if (x != start_) return false;
      jacobians[0][0] = 1.0;
    }
    return true;
  }

 private:
  const double start_;
};

struct ToTwo {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(2.0);
    return true;
  }
};

// The docs promise FAILURE naming the block, not a run of zero-length steps
// into the iteration limit or NO_CONVERGENCE.
void ExpectDerivativeFailure(const Solver::Summary& summary) {
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE)
      << summary.FullReport();
  EXPECT_THAT(summary.message,
              HasSubstr("Derivative evaluation failed at an accepted point"));
  EXPECT_THAT(summary.message,
              HasSubstr("constraint block #1 (NegativeOrthantSet)"));
  EXPECT_THAT(summary.message, HasSubstr("3 iterations in a row"));
}

TEST(FaultInjection, JacobianFailingOnlyAwayFromTheStartEndsInFailure) {
  double x = 0.0;
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<ToTwo, 1, 1>(new ToTwo), nullptr, &x);
  problem.AddInequalityConstraintBlock(new JacobianOnlyAtStart(x), &x);
  Recorder recorder;
  Solver::Options options;
  options.callbacks = {&recorder};
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ExpectDerivativeFailure(summary);
  // Every retreat ends at the start point, so each iteration is one of the
  // three that end the solve.
  EXPECT_EQ(summary.num_iterations, 2);
  for (const IterationSummary& row : recorder.rows) {
    EXPECT_EQ(row.step_norm, 0.0) << row.iteration;
  }
  // The start point is the only iterate, and what the user keeps.
  EXPECT_EQ(x, 0.0);
  ExpectEveryRowFinite(recorder);
}

TEST(FaultInjection, JacobianFailingBeyondABoundaryEndsInFailure) {
  double x = 0.0;
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<ToTwo, 1, 1>(new ToTwo), nullptr, &x);
  problem.AddInequalityConstraintBlock(new JacobianFailsAboveHalf, &x);
  Recorder recorder;
  Solver::Options options;
  options.callbacks = {&recorder};
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ExpectDerivativeFailure(summary);
  // Each retreat at least halves the step kept, so within about
  // log2(1000) ≈ 10 iterations it keeps less than 1e-3 of it, and three
  // such iterations end the solve: far from the iteration limit.
  EXPECT_LT(summary.num_iterations, 20);
  // The iterates crept up to the boundary of the failing region, and the
  // best of them (they all improved) is the user's.
  EXPECT_TRUE(summary.IsSolutionUsable());
  EXPECT_LE(x, 0.5);
  EXPECT_GT(x, 0.49);
  EXPECT_EQ(summary.dual_infeasibility, recorder.rows.back().dual_infeasibility);
  ExpectEveryRowFinite(recorder);
}

// --- A numerical breakdown late in a solve -----------------------------------

// c = x0² + x1² − 1 = 0, with a hand-written Hessian that is exact for its
// first kHonestHessians evaluations and then turns strongly negative, as a
// model with a numerical defect might: with expert.max_regularization = 1
// no regularisation then restores the KKT inertia.
class HessianDegradesAfterAFewCalls final
    : public ceres::SizedCostFunction<1, 2>,
      public SecondOrderFunction {
 public:
  static constexpr int kHonestHessians = 4;
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* x = parameters[0];
    residuals[0] = x[0] * x[0] + x[1] * x[1] - 1.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = 2.0 * x[0];
      jacobians[0][1] = 2.0 * x[1];
    }
    return true;
  }
  bool EvaluateWeightedHessian(double const* const* /*parameters*/,
                               const double* weights,
                               double* hessian) const override {
    const bool honest = ++num_calls_ <= kHonestHessians;
    hessian[0] = hessian[3] = honest ? 2.0 * weights[0] : -1e4;
    hessian[1] = hessian[2] = 0.0;
    return true;
  }
  int num_calls() const { return num_calls_; }

 private:
  mutable int num_calls_ = 0;
};

struct ToTwoOne {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(2.0);
    r[1] = x[1] - T(1.0);
    return true;
  }
};

TEST(FaultInjection, LateNumericalBreakdownReturnsTheBestIterate) {
  double x[2] = {0.5, 2.0};
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<ToTwoOne, 2, 2>(new ToTwoOne), nullptr,
      x);
  auto* circle = new HessianDegradesAfterAFewCalls;
  ConstraintBlockId id = problem.AddEqualityConstraintBlock(circle, x);
  StateRecorder recorder(x);
  Solver::Options options;
  options.primal_tolerance = 1e-10;
  options.dual_tolerance = 1e-10;
  options.expert.max_regularization = 1.0;
  options.update_state_every_iteration = true;
  options.callbacks = {&recorder};
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::FAILURE)
      << summary.FullReport();
  EXPECT_THAT(summary.message, HasSubstr("Numerical breakdown"));
  EXPECT_GT(circle->num_calls(),
            HessianDegradesAfterAFewCalls::kHonestHessians);
  ASSERT_GT(summary.num_iterations, 0);
  // The best iterate: the smallest KKT residuals relative to the
  // tolerances.
  auto score = [&](const IterationSummary& row) {
    return std::max(row.primal_infeasibility / options.primal_tolerance,
                    row.dual_infeasibility / options.dual_tolerance);
  };
  size_t best = 0;
  for (size_t i = 1; i < recorder.rows.size(); ++i) {
    if (score(recorder.rows[i]) <= score(recorder.rows[best])) best = i;
  }
  EXPECT_GT(best, 0u);  // the solve made progress before it broke down
  EXPECT_LT(score(recorder.rows[best]), score(recorder.rows[0]));
  EXPECT_THAT(summary.message,
              HasSubstr("iteration " +
                        std::to_string(recorder.rows[best].iteration)));
  // It is the user's, with its residuals in the Summary.
  EXPECT_TRUE(summary.IsSolutionUsable());
  EXPECT_EQ(summary.primal_infeasibility,
            recorder.rows[best].primal_infeasibility);
  EXPECT_EQ(summary.dual_infeasibility, recorder.rows[best].dual_infeasibility);
  EXPECT_EQ(x[0], recorder.states[best][0]);
  EXPECT_EQ(x[1], recorder.states[best][1]);
  // And so are its multipliers: near the circle's exact one, ‖(2, 1)‖ − 1
  // halved (∇F = x − (2, 1) = −2λx at x = (2, 1)/√5).
  ASSERT_EQ(problem.GetMultipliers(id).size(), 1u);
  EXPECT_NEAR(problem.GetMultipliers(id)[0], 0.5 * (std::sqrt(5.0) - 1.0),
              0.1);
}

}  // namespace
}  // namespace proxnlp
