// Tests of the search along the Newton step: the full step is taken where
// the merit is quadratic along it (a convex QP), and on a curved constraint
// (the unit circle, Maratos's example) the second-order correction turns a
// cut step into a full one at a lower merit.

#include "step_search.h"

#include <cmath>
#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "minimizer_test_utils.h"

namespace proxnlp::internal::test {
namespace {

// 2(x₀² + x₁² − 1) − x₀: with the unit circle, x* = (1, 0), λ* = −1.5.
struct MaratosObjective {
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = T(2.0) * (x[0] * x[0] + x[1] * x[1] - T(1.0)) - x[0];
    return true;
  }
};

// A Newton step computed at (x, λ) of the built `test`, and a search along
// it.
class StepAtIterate {
 public:
  StepAtIterate(TestProblem* test, const Subproblem& subproblem,
                const VectorXd& lambda, const StepSearchOptions& options)
      : test_(test),
        subproblem_(subproblem),
        kkt_(MakeKktSolver(test->evaluator())),
        newton_(NewtonStepOptions(), kkt_.get(), &test->projector(),
                &test->bounds(), test->merit(),
                test->evaluator().hessian_diagonal(), test->m()),
        search_(options, &test->evaluator(), test->merit()) {
    iterate_ = test->At(subproblem, test->State(), lambda);
    c_ = test->evaluator().constraints();
    std::string failure;
    EXPECT_TRUE(newton_.Compute(subproblem, iterate_,
                                test->evaluator().mutable_hessian(), &dx_,
                                &dlambda_, &step_, &failure))
        << failure;
    merit0_ = test->merit().Value(subproblem, test->evaluator().cost(), c_,
                                  lambda, iterate_.x);
    slope_ = test->merit().DirectionalDerivative(
        subproblem, iterate_.shifted, lambda, iterate_.x, dx_, dlambda_);
  }

  void Search() {
    std::string failure;
    ASSERT_TRUE(search_.Search(newton_, subproblem_, iterate_, c_, dx_,
                               dlambda_, &step_, &failure))
        << failure;
  }
  // M at the end of the straight full step (overwrites the evaluator's
  // values).
  double FullStepMerit() {
    return test_->Merit(subproblem_, test_->Plus(iterate_.x, dx_),
                        iterate_.lambda + dlambda_);
  }
  double AcceptedMerit() {
    return test_->Merit(subproblem_, search_.trial_x(), search_.trial_lambda());
  }

  TestProblem* const test_;
  const Subproblem subproblem_;
  std::unique_ptr<KktSolver> kkt_;
  NewtonStep newton_;
  StepSearch search_;
  Iterate iterate_;
  VectorXd c_, dx_, dlambda_;
  StepInfo step_;
  double merit0_ = 0.0;
  double slope_ = 0.0;
};

TEST(StepSearch, TakesTheFullStepOnAQuadraticMerit) {
  double x[3] = {0.2, -0.4, 0.9};
  TestProblem test;
  AddEqualityQp({-1.0, 2.0, 0.5}, x, &test.problem());
  test.Build();
  const Subproblem subproblem =
      MakeSubproblem(1e-3, (VectorXd(2) << 0.2, -0.1).finished(), test.State());
  StepAtIterate at(&test, subproblem, (VectorXd(2) << 0.5, 0.3).finished(),
                   StepSearchOptions());
  ASSERT_LT(at.slope_, 0.0);
  at.Search();
  EXPECT_EQ(at.step_.step_size, 1.0);
  EXPECT_EQ(at.step_.line_search_evaluations, 1);
  EXPECT_EQ(at.search_.num_evaluations(), 1);
  EXPECT_TRUE(Near(at.search_.trial_x(), at.iterate_.x + at.dx_, 1e-15));
  EXPECT_TRUE(
      Near(at.search_.trial_lambda(), at.iterate_.lambda + at.dlambda_, 1e-15));
  EXPECT_DOUBLE_EQ(at.step_.step_norm, at.dx_.lpNorm<Eigen::Infinity>());
  // The merit is quadratic along the step, which ends at its minimiser:
  // M(1) = M(0) + M'(0)/2.
  EXPECT_NEAR(at.AcceptedMerit(), at.merit0_ + 0.5 * at.slope_,
              1e-9 * std::abs(at.merit0_));
}

TEST(StepSearch, SecondOrderCorrectionLowersTheMeritOfTheFullStep) {
  // On the circle near x*, with a stiff penalty (μ = 1e-6) and the
  // multipliers at λ*: the straight full step leaves the circle by O(‖dx‖²),
  // which 1/μ magnifies, and is cut; the corrected path's full step is taken.
  for (int bends : {0, 1}) {
    SCOPED_TRACE("max_bends " + std::to_string(bends));
    double x[2] = {std::cos(0.1), std::sin(0.1)};
    TestProblem test;
    test.problem().AddObjectiveTerm(
        new AutoDiffFunction<MaratosObjective, 1, 2>(new MaratosObjective), x);
    test.problem().AddEqualityConstraintBlock(
        new AutoDiffFunction<UnitCircle, 1, 2>(new UnitCircle), x);
    test.Build();
    const VectorXd lambda = VectorXd::Constant(1, -1.5);
    const Subproblem subproblem = MakeSubproblem(1e-6, lambda, test.State());
    StepSearchOptions options;
    options.line_search.max_bends = bends;
    StepAtIterate at(&test, subproblem, lambda, options);
    ASSERT_LT(at.slope_, 0.0);
    at.Search();
    // After the search: evaluating a point overwrites the evaluator's cost,
    // from which the search reads M(0). The straight full step fails the
    // Armijo test.
    const double full_step_merit = at.FullStepMerit();
    ASSERT_GT(full_step_merit,
              at.merit0_ + options.line_search.armijo_c1 * at.slope_);
    if (bends == 0) {
      EXPECT_LT(at.step_.step_size, 1.0);
      continue;
    }
    EXPECT_EQ(at.step_.step_size, 1.0);
    EXPECT_EQ(at.step_.line_search_evaluations, 2);
    const VectorXd trial = at.search_.trial_x();
    const double accepted = at.AcceptedMerit();
    EXPECT_LT(accepted, full_step_merit);
    EXPECT_LE(accepted, at.merit0_ + options.line_search.armijo_c1 * at.slope_);
    // The corrected point lies on the circle to higher order.
    const VectorXd straight = at.iterate_.x + at.dx_;
    EXPECT_LT(std::abs(trial.squaredNorm() - 1.0),
              0.01 * std::abs(straight.squaredNorm() - 1.0));
  }
}

}  // namespace
}  // namespace proxnlp::internal::test
