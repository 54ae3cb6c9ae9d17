// Consumer of the installed proxnlp package: the closest point to a = (3, 4)
// on the unit circle,
//
//   minimize ½‖x − a‖²  subject to  ‖x‖² − 1 = 0,
//
// whose solution is x* = a/‖a‖ = (0.6, 0.8) with multiplier
// λ* = (‖a‖ − 1)/2 = 2 (stationarity: x − a + 2λx = 0). Exits with 0 only if
// Solve converges there.

#include <cmath>
#include <cstdio>
#include <vector>

#include "ceres/problem.h"
#include "ceres/sized_cost_function.h"
#include "proxnlp/proxnlp.h"

namespace {

constexpr double kTarget[2] = {3.0, 4.0};

// r(x) = x − a, a hand-written Ceres residual block.
class DistanceToTarget final : public ceres::SizedCostFunction<2, 2> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* x = parameters[0];
    residuals[0] = x[0] - kTarget[0];
    residuals[1] = x[1] - kTarget[1];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      double* J = jacobians[0];  // Row-major 2×2 identity.
      J[0] = 1.0;
      J[1] = 0.0;
      J[2] = 0.0;
      J[3] = 1.0;
    }
    return true;
  }
};

// c(x) = ‖x‖² − 1, an ordinary Ceres functor. Through AutoDiffFunction the
// solver also gets its exact Hessian, which needs the installed
// proxnlp/internal/ headers.
struct OnUnitCircle {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1] * x[1] - T(1.0);
    return true;
  }
};

}  // namespace

int main() {
  double x[2] = {1.0, 1.0};

  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(new DistanceToTarget, nullptr, x);
  proxnlp::Problem problem(&ceres_problem);
  const proxnlp::ConstraintBlockId circle =
      problem.AddEqualityConstraintBlock(
          new proxnlp::AutoDiffFunction<OnUnitCircle, 1, 2>(new OnUnitCircle),
          x);
  if (circle == nullptr) {
    std::fprintf(stderr, "AddEqualityConstraintBlock rejected the block\n");
    return 1;
  }

  proxnlp::Solver::Options options;
  options.primal_tolerance = 1e-10;
  options.dual_tolerance = 1e-10;
  proxnlp::Solver::Summary summary;
  proxnlp::Solve(options, &problem, &summary);
  std::printf("%s\n", summary.BriefReport().c_str());

  if (summary.termination_type != proxnlp::TerminationType::CONVERGENCE) {
    std::fprintf(stderr, "expected CONVERGENCE, got %s: %s\n",
                 proxnlp::ToString(summary.termination_type),
                 summary.message.c_str());
    return 1;
  }

  const std::vector<double> lambda = problem.GetMultipliers(circle);
  const double x_error =
      std::fmax(std::fabs(x[0] - 0.6), std::fabs(x[1] - 0.8));
  const double lambda_error =
      lambda.size() == 1 ? std::fabs(lambda[0] - 2.0) : HUGE_VAL;
  // F(x*) = ½‖x* − a‖² = ½ (2.4² + 3.2²) = 8.
  const double cost_error = std::fabs(summary.final_cost - 8.0);
  std::printf("x = (%.12f, %.12f), lambda error %.3e, cost error %.3e\n",
              x[0], x[1], lambda_error, cost_error);
  if (x_error > 1e-8 || lambda_error > 1e-8 || cost_error > 1e-8) {
    std::fprintf(stderr, "wrong solution: |x - x*| = %.3e\n", x_error);
    return 1;
  }
  return 0;
}
