// Iteration callbacks and Solver::Options::update_state_every_iteration: what
// a callback can read of the solve while it runs, as in Ceres.

#include <cmath>
#include <vector>

#include "ceres/ceres.h"
#include "gtest/gtest.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp {
namespace {

// Wants x₀ + x₁ = 2.
struct Fit {
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    residual[0] = x[0] + x[1] - T(2.0);
    return true;
  }
};

// ‖x‖² − 1 ≤ 0.
struct InsideUnitCircle {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1] * x[1] - T(1.0);
    return true;
  }
};

// Reads the parameter block at every callback and returns `answer` from
// iteration `stop_at` on.
class StateReader : public IterationCallback {
 public:
  StateReader(const double* x, int stop_at, CallbackReturnType answer)
      : x_(x), stop_at_(stop_at), answer_(answer) {}

  CallbackReturnType operator()(const IterationSummary& row) override {
    seen.push_back({x_[0], x_[1]});
    costs.push_back(row.cost);
    return row.iteration >= stop_at_ ? answer_ : ceres::SOLVER_CONTINUE;
  }

  std::vector<std::vector<double>> seen;
  std::vector<double> costs;

 private:
  const double* x_;
  const int stop_at_;
  const CallbackReturnType answer_;
};

struct Solved {
  Solver::Summary summary;
  std::vector<double> final_x;
};

Solved SolveHello(bool update_state, StateReader* reader, double* x) {
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Fit, 1, 2>(new Fit), nullptr, x);
  Problem problem(&ceres_problem);
  problem.AddInequalityConstraintBlock(
      new AutoDiffFunction<InsideUnitCircle, 1, 2>(new InsideUnitCircle), {x});
  Solver::Options options;
  options.update_state_every_iteration = update_state;
  options.callbacks = {reader};
  Solved solved;
  Solve(options, &problem, &solved.summary);
  solved.final_x = {x[0], x[1]};
  return solved;
}

double FitCost(const std::vector<double>& x) {
  const double r = x[0] + x[1] - 2.0;
  return 0.5 * r * r;
}

TEST(IterationCallback, SeesEveryIterateWithUpdateState) {
  double x[2] = {0.1, -0.3};
  StateReader reader(x, 1000, ceres::SOLVER_CONTINUE);
  const Solved solved = SolveHello(true, &reader, x);
  ASSERT_EQ(solved.summary.termination_type, TerminationType::CONVERGENCE);
  ASSERT_EQ(reader.seen.size(), solved.summary.iterations.size());
  ASSERT_GE(reader.seen.size(), 3u);
  // The cost of the values the callback read is the cost of its row.
  for (size_t k = 0; k < reader.seen.size(); ++k) {
    EXPECT_NEAR(FitCost(reader.seen[k]), reader.costs[k],
                1e-12 * (1.0 + reader.costs[k]))
        << "iteration " << k;
  }
  // The iterates move, and the last one read is the solution.
  EXPECT_NE(reader.seen.front(), reader.seen.back());
  EXPECT_EQ(reader.seen.back(), solved.final_x);
  EXPECT_NEAR(solved.final_x[0], std::sqrt(0.5), 1e-6);
}

TEST(IterationCallback, SeesTheInitialValuesWithoutUpdateState) {
  double x[2] = {0.1, -0.3};
  StateReader reader(x, 1000, ceres::SOLVER_CONTINUE);
  const Solved solved = SolveHello(false, &reader, x);
  ASSERT_EQ(solved.summary.termination_type, TerminationType::CONVERGENCE);
  for (const std::vector<double>& seen : reader.seen) {
    EXPECT_EQ(seen, (std::vector<double>{0.1, -0.3}));
  }
  EXPECT_NEAR(solved.final_x[0], std::sqrt(0.5), 1e-6);
}

TEST(IterationCallback, AnAbortedSolveRestoresTheInitialValues) {
  double x[2] = {0.1, -0.3};
  StateReader reader(x, 2, ceres::SOLVER_ABORT);
  const Solved solved = SolveHello(true, &reader, x);
  EXPECT_EQ(solved.summary.termination_type, TerminationType::USER_FAILURE);
  ASSERT_EQ(reader.seen.size(), 3u);
  // The callback saw the iterate move away from the start ...
  EXPECT_NE(reader.seen.back(), (std::vector<double>{0.1, -0.3}));
  // ... and the user's data is as it was given.
  EXPECT_EQ(solved.final_x, (std::vector<double>{0.1, -0.3}));
}

TEST(IterationCallback, ASuccessfulStopKeepsTheIterateTheCallbackSaw) {
  double x[2] = {0.1, -0.3};
  StateReader reader(x, 2, ceres::SOLVER_TERMINATE_SUCCESSFULLY);
  const Solved solved = SolveHello(true, &reader, x);
  EXPECT_EQ(solved.summary.termination_type, TerminationType::USER_SUCCESS);
  EXPECT_EQ(solved.final_x, reader.seen.back());
}

}  // namespace
}  // namespace proxnlp
