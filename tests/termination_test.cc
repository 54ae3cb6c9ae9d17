// Tests of Termination: convergence by the KKT test and by the function
// tolerance (only where it applies, only after a full step), the iteration
// and time budgets, the callbacks' answers and what they are shown, and the
// Summary it writes.

#include "termination.h"

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

using ::testing::HasSubstr;

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Records the rows it is shown and answers `answer`.
class RecordingCallback : public IterationCallback {
 public:
  explicit RecordingCallback(CallbackReturnType answer) : answer_(answer) {}
  CallbackReturnType operator()(const IterationSummary& summary) override {
    rows.push_back(summary);
    return answer_;
  }
  std::vector<IterationSummary> rows;

 private:
  const CallbackReturnType answer_;
};

IterateReport Report(int iteration, double cost, double violation, double dual,
                     double complementarity, double step_size = 1.0) {
  IterateReport report;
  report.iteration = iteration;
  report.outer_iteration = iteration / 2;
  report.cost = cost;
  report.merit = 2.0 * cost;
  report.violation = violation;
  report.kkt.dual = dual;
  report.kkt.complementarity = complementarity;
  report.mu = 1e-3;
  report.step.step_size = step_size;
  report.step.step_norm = 0.5;
  report.step.regularization = 1e-8;
  report.step.line_search_evaluations = 2;
  return report;
}

TEST(Termination, ConvergedByTheKktTest) {
  TerminationOptions options;
  options.primal_tolerance = 1e-6;
  options.dual_tolerance = 1e-5;
  {
    Termination termination(options, Now());
    termination.Record(Report(0, 1.0, 1e-6, 1e-5, 1e-6));
    EXPECT_TRUE(termination.Converged(1.0, false));
    EXPECT_TRUE(termination.ended());
    EXPECT_EQ(termination.type(), TerminationType::CONVERGENCE);
    EXPECT_THAT(termination.message(), HasSubstr("Primal and dual"));
  }
  // Each of the three measures above its tolerance.
  const IterateReport failing[] = {Report(0, 1.0, 2e-6, 1e-5, 1e-6),
                                   Report(0, 1.0, 1e-6, 2e-5, 1e-6),
                                   Report(0, 1.0, 1e-6, 1e-5, 2e-6)};
  for (const IterateReport& report : failing) {
    Termination termination(options, Now());
    termination.Record(report);
    EXPECT_FALSE(termination.Converged(1.0, false));
    EXPECT_FALSE(termination.ended());
  }
}

TEST(Termination, FunctionToleranceOnlyWhereItAppliesAfterAFullStep) {
  TerminationOptions options;
  options.function_tolerance = 1e-3;
  // The KKT test fails throughout (dual 1); the scaled cost goes 10 →
  // 10.005: |ΔF| = 5e-4 ≤ 1e-3 · 10.
  auto converged = [&](bool applies, double step_size, double next_cost) {
    Termination termination(options, Now());
    termination.Record(Report(0, 10.0, 0.0, 1.0, 0.0));
    EXPECT_FALSE(termination.Converged(10.0, applies));
    termination.Record(Report(1, next_cost, 0.0, 1.0, 0.0, step_size));
    const bool result = termination.Converged(next_cost, applies);
    if (result) {
      EXPECT_EQ(termination.type(), TerminationType::CONVERGENCE);
      EXPECT_THAT(termination.message(), HasSubstr("Function tolerance"));
    }
    return result;
  };
  EXPECT_TRUE(converged(true, 1.0, 10.005));
  EXPECT_FALSE(converged(false, 1.0, 10.005));  // augmented-Lagrangian rows
  EXPECT_FALSE(converged(true, 0.5, 10.005));   // a cut step
  EXPECT_FALSE(converged(true, 1.0, 10.02));    // too large a change
  options.function_tolerance = 0.0;             // disabled
  EXPECT_FALSE(converged(true, 1.0, 10.0));

  // The change is measured from the last iterate, cut steps included.
  options.function_tolerance = 1e-3;
  Termination termination(options, Now());
  termination.Record(Report(0, 10.0, 0.0, 1.0, 0.0));
  EXPECT_FALSE(termination.Converged(10.0, true));
  termination.Record(Report(1, 12.0, 0.0, 1.0, 0.0, 0.5));
  EXPECT_FALSE(termination.Converged(12.0, true));
  termination.Record(Report(2, 12.001, 0.0, 1.0, 0.0, 1.0));
  EXPECT_TRUE(termination.Converged(12.001, true));
}

TEST(Termination, IterationAndTimeBudgets) {
  TerminationOptions options;
  options.max_num_iterations = 3;
  Termination termination(options, Now());
  termination.Record(Report(2, 1.0, 1.0, 1.0, 1.0));
  EXPECT_FALSE(termination.StopRequested());
  termination.Record(Report(3, 1.0, 1.0, 1.0, 1.0));
  EXPECT_TRUE(termination.StopRequested());
  EXPECT_EQ(termination.type(), TerminationType::NO_CONVERGENCE);
  EXPECT_THAT(termination.message(), HasSubstr("iterations"));

  options.max_num_iterations = 100;
  options.max_solver_time_in_seconds = 10.0;
  Termination late(options, Now() - 11.0);
  late.Record(Report(1, 1.0, 1.0, 1.0, 1.0));
  EXPECT_TRUE(late.StopRequested());
  EXPECT_EQ(late.type(), TerminationType::NO_CONVERGENCE);
  EXPECT_THAT(late.message(), HasSubstr("time"));
}

TEST(Termination, CallbacksAnswers) {
  struct Case {
    CallbackReturnType answer;
    bool stops;
    TerminationType type;
  };
  const Case cases[] = {
      {ceres::SOLVER_CONTINUE, false, TerminationType::FAILURE},
      {ceres::SOLVER_ABORT, true, TerminationType::USER_FAILURE},
      {ceres::SOLVER_TERMINATE_SUCCESSFULLY, true,
       TerminationType::USER_SUCCESS},
  };
  for (const Case& test : cases) {
    RecordingCallback first(ceres::SOLVER_CONTINUE);
    RecordingCallback second(test.answer);
    TerminationOptions options;
    options.callbacks = {&first, &second};
    Termination termination(options, Now());
    int before = 0;
    termination.set_before_callbacks([&] { ++before; });
    termination.Record(Report(4, 3.5, 1.0, 1.0, 1.0));
    EXPECT_EQ(termination.StopRequested(), test.stops);
    EXPECT_EQ(termination.ended(), test.stops);
    if (test.stops) {
      EXPECT_EQ(termination.type(), test.type);
    }
    EXPECT_EQ(before, 1);
    ASSERT_EQ(first.rows.size(), 1u);
    ASSERT_EQ(second.rows.size(), 1u);
    EXPECT_EQ(second.rows[0].iteration, 4);
    EXPECT_EQ(second.rows[0].cost, 3.5);
  }
}

TEST(Termination, CallbacksSeeTheConvergedRow) {
  RecordingCallback callback(ceres::SOLVER_ABORT);
  TerminationOptions options;
  options.callbacks = {&callback};
  Termination termination(options, Now());
  int before = 0;
  termination.set_before_callbacks([&] { ++before; });
  termination.Record(Report(0, 5.0, 1.0, 1.0, 1.0));
  EXPECT_FALSE(termination.Converged(5.0, false));
  EXPECT_TRUE(callback.rows.empty());
  termination.Record(Report(1, 4.25, 0.0, 0.0, 0.0));
  EXPECT_TRUE(termination.Converged(4.25, false));
  ASSERT_EQ(callback.rows.size(), 1u);
  EXPECT_EQ(callback.rows[0].iteration, 1);
  EXPECT_EQ(callback.rows[0].cost, 4.25);
  EXPECT_EQ(before, 1);
  // Its answer has nothing left to stop.
  EXPECT_EQ(termination.type(), TerminationType::CONVERGENCE);
}

TEST(Termination, WriteSummaryCopiesTheFinalRow) {
  TerminationOptions options;
  Termination termination(options, Now());
  termination.Record(Report(0, 9.0, 1.0, 2.0, 3.0));
  IterateReport last = Report(7, 1.25, 1e-3, 2e-3, 3e-3, 0.5);
  last.mu = 1e-5;
  const IterationSummary& row = termination.Record(last);
  EXPECT_EQ(row.merit, 2.5);
  EXPECT_EQ(row.step_norm, 0.5);
  EXPECT_EQ(row.regularization, 1e-8);
  EXPECT_EQ(row.line_search_evaluations, 2);
  termination.End(TerminationType::FAILURE, "Something broke.");
  LinearSolverStatistics linear;
  linear.num_factorizations = 11;
  linear.num_condensed_linear_solves = 4;
  linear.num_full_kkt_linear_solves = 6;
  linear.time_in_seconds = 0.125;
  Solver::Summary summary;
  termination.WriteSummary(20.0, 3, 17, linear, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_EQ(summary.message, "Something broke.");
  EXPECT_EQ(summary.initial_cost, 20.0);
  EXPECT_EQ(summary.final_cost, 1.25);
  EXPECT_EQ(summary.primal_infeasibility, 1e-3);
  EXPECT_EQ(summary.dual_infeasibility, 2e-3);
  EXPECT_EQ(summary.complementarity, 3e-3);
  EXPECT_EQ(summary.final_mu, 1e-5);
  EXPECT_EQ(summary.num_iterations, 7);
  ASSERT_EQ(summary.iterations.size(), 2u);
  EXPECT_EQ(summary.iterations[1].step_size, 0.5);
  EXPECT_EQ(summary.iterations[0].cost, 9.0);
  EXPECT_EQ(summary.num_outer_iterations, 3);
  EXPECT_EQ(summary.num_line_search_evaluations, 17);
  EXPECT_EQ(summary.num_factorizations, 11);
  EXPECT_EQ(summary.num_condensed_linear_solves, 4);
  EXPECT_EQ(summary.num_full_kkt_linear_solves, 6);
  EXPECT_EQ(summary.linear_solver_time_in_seconds, 0.125);
}

// Ceres's parameter tolerance: only where the Ceres tests apply, only after
// a full step, and only for a step below (|x| + tol) tol.
TEST(Termination, ParameterToleranceLikeCeres) {
  TerminationOptions options;
  options.primal_tolerance = 1e-12;
  options.dual_tolerance = 1e-12;
  options.parameter_tolerance = 1e-8;
  auto ends = [&](double step_norm, double step_size, bool apply,
                  double regularization = 0.0) {
    Termination termination(options, Now());
    termination.Record(Report(0, 2.0, 0.0, 1.0, 0.0));
    EXPECT_FALSE(termination.Converged(2.0, apply));
    IterateReport report = Report(1, 1.0, 0.0, 1e-3, 0.0, step_size);
    report.x_norm = 10.0;
    report.step.step_norm = step_norm;
    report.step.regularization = regularization;
    termination.Record(report);
    const bool converged = termination.Converged(1.0, apply);
    if (converged) {
      EXPECT_THAT(termination.message(), HasSubstr("Parameter tolerance"));
    }
    return converged;
  };
  // (10 + 1e-8) 1e-8 ≈ 1.0000000001e-7.
  EXPECT_TRUE(ends(1e-7, 1.0, true));
  EXPECT_FALSE(ends(2e-7, 1.0, true));
  EXPECT_FALSE(ends(1e-7, 0.5, true));   // a cut step
  EXPECT_FALSE(ends(1e-7, 1.0, false));  // augmented-Lagrangian rows
  // A step the inertia correction shortened says nothing about x*.
  EXPECT_FALSE(ends(1e-7, 1.0, true, 1e-4));
}

// With augmented-Lagrangian rows the function test ends the solve only at
// an iterate that meets primal_tolerance (violation and complementarity),
// after a full, unregularised step that changed the cost and the merit by
// at most function_tolerance of the cost, the model predicting no more.
TEST(Termination, FunctionToleranceWithConstraintsWaitsForThem) {
  TerminationOptions options;
  options.primal_tolerance = 1e-8;
  options.dual_tolerance = 1e-8;
  options.function_tolerance = 1e-6;
  auto converged = [&](double violation, double complementarity,
                       double regularization, double merit_decrease) {
    Termination termination(options, Now());
    termination.Record(Report(0, 10.0, 1e-3, 1.0, 1e-3));
    EXPECT_FALSE(termination.Converged(10.0, false));
    IterateReport report = Report(1, 10.0 - 1e-6, violation, 1e-2,
                                  complementarity);
    report.step.regularization = regularization;
    report.step.merit_decrease = merit_decrease;
    report.step.merit_slope = -2e-6;
    termination.Record(report);
    const bool result = termination.Converged(10.0 - 1e-6, false);
    if (result) {
      EXPECT_THAT(termination.message(),
                  HasSubstr("Function tolerance reached with the constraints "
                            "met"));
    }
    return result;
  };
  EXPECT_TRUE(converged(1e-9, 1e-9, 0.0, 1e-6));
  EXPECT_FALSE(converged(1e-7, 1e-9, 0.0, 1e-6));   // violated
  EXPECT_FALSE(converged(1e-9, 1e-7, 0.0, 1e-6));   // complementarity
  EXPECT_FALSE(converged(1e-9, 1e-9, 1e-4, 1e-6));  // regularised step
  EXPECT_FALSE(converged(1e-9, 1e-9, 0.0, 1e-3));   // the merit still moves
}

// The function tolerance also asks the Newton model: a full step that
// barely changed the cost while the model predicted a decrease (half the
// merit's slope) larger than the tolerance does not end the solve.
TEST(Termination, FunctionToleranceNeedsTheModelToAgree) {
  TerminationOptions options;
  options.function_tolerance = 1e-3;
  auto converged = [&](double merit_slope) {
    Termination termination(options, Now());
    termination.Record(Report(0, 10.0, 0.0, 1.0, 0.0));
    EXPECT_FALSE(termination.Converged(10.0, true));
    IterateReport report = Report(1, 10.005, 0.0, 1.0, 0.0);
    report.step.merit_slope = merit_slope;
    termination.Record(report);
    return termination.Converged(10.005, true);
  };
  // The bound is 1e-3 · 10 = 1e-2; the model predicts |slope| / 2.
  EXPECT_TRUE(converged(-0.019));
  EXPECT_FALSE(converged(-0.021));
}

// Ceres's gradient tolerance: where the Ceres tests apply, a gradient at
// most gradient_tolerance ends the solve though dual_tolerance is tighter.
TEST(Termination, GradientToleranceLikeCeres) {
  TerminationOptions options;
  options.dual_tolerance = 1e-12;
  options.gradient_tolerance = 1e-10;
  auto converged = [&](double dual, bool apply) {
    Termination termination(options, Now());
    termination.Record(Report(0, 10.0, 0.0, 1.0, 0.0));
    EXPECT_FALSE(termination.Converged(10.0, apply));
    termination.Record(Report(1, 5.0, 0.0, dual, 0.0, 0.5));
    const bool result = termination.Converged(5.0, apply);
    if (result) {
      EXPECT_THAT(termination.message(), HasSubstr("Gradient tolerance"));
    }
    return result;
  };
  EXPECT_TRUE(converged(1e-10, true));
  EXPECT_FALSE(converged(2e-10, true));
  EXPECT_FALSE(converged(1e-10, false));  // augmented-Lagrangian rows
}

// Steps that no longer move x: CONVERGENCE after kRoundingLevelIterations of
// them when the KKT residuals are near tolerance, NO_CONVERGENCE ("No
// progress") when they are not; one step that moves x starts the count
// again.
TEST(Termination, StopsAtTheRoundingLevel) {
  TerminationOptions options;
  options.primal_tolerance = 1e-9;
  options.dual_tolerance = 1e-9;
  const int n = Termination::kRoundingLevelIterations;
  auto run = [&](double dual, int moving_step_at, int* ended_at) {
    Termination termination(options, Now());
    *ended_at = -1;
    for (int k = 0; k <= 3 * n; ++k) {
      IterateReport report = Report(k, 1.0, 0.0, dual, 0.0);
      report.x_norm = 100.0;
      report.step.step_norm = k == moving_step_at ? 1e-3 : 1e-14;
      termination.Record(report);
      if (termination.Converged(1.0, false) || termination.StopRequested()) {
        *ended_at = k;
        return termination.type();
      }
    }
    return TerminationType::FAILURE;
  };
  int ended_at = 0;
  // Dual 1.2e-9 against 1e-9: near tolerance.
  EXPECT_EQ(run(1.2e-9, -1, &ended_at), TerminationType::CONVERGENCE);
  EXPECT_EQ(ended_at, n);
  // A step that moves x at iteration 2 restarts the count.
  EXPECT_EQ(run(1.2e-9, 2, &ended_at), TerminationType::CONVERGENCE);
  EXPECT_EQ(ended_at, n + 2);
  // Far from tolerance: no progress.
  EXPECT_EQ(run(1e-3, -1, &ended_at), TerminationType::NO_CONVERGENCE);
  EXPECT_EQ(ended_at, n);
  {
    Termination termination(options, Now());
    for (int k = 0; k <= n; ++k) {
      IterateReport report = Report(k, 1.0, 0.0, 1e-3, 0.0);
      report.x_norm = 100.0;
      report.step.step_norm = 1e-14;
      termination.Record(report);
      termination.Converged(1.0, false);
    }
    termination.StopRequested();
    EXPECT_THAT(termination.message(), HasSubstr("No progress"));
    EXPECT_THAT(termination.message(), HasSubstr("dual 1.00e-03"));
  }
}

// A failure before the first step returns nothing: the only iterate is the
// start the user gave.
TEST(Termination, FailureAtTheStartIsAFailure) {
  TerminationOptions options;
  Termination termination(options, Now());
  termination.Record(Report(0, 1.0, 1e-7, 1e-7, 1e-7));
  termination.Fail("Line search failed.");
  EXPECT_EQ(termination.type(), TerminationType::FAILURE);
  EXPECT_EQ(termination.message(), "Line search failed.");
  EXPECT_FALSE(termination.returns_best());
  Solver::Summary summary;
  termination.WriteSummary(1.0, 0, 0, LinearSolverStatistics(), &summary);
  EXPECT_FALSE(summary.IsSolutionUsable());
}

// A later failure returns the best iterate, the one with the smallest KKT
// residuals relative to the tolerances (the later one on ties), and the
// Summary describes it; the count of iterations is still all of them.
TEST(Termination, LateFailureReturnsTheBestIterate) {
  TerminationOptions options;
  options.primal_tolerance = 1e-6;
  options.dual_tolerance = 1e-4;
  Termination termination(options, Now());
  termination.Record(Report(0, 9.0, 1.0, 1.0, 1.0));
  EXPECT_TRUE(termination.last_is_best());
  // Scores max(primal/1e-6, dual/1e-4, complementarity/1e-6): 30, 20, 20.
  termination.Record(Report(1, 3.0, 3e-5, 1e-4, 0.0));
  termination.Record(Report(2, 2.0, 1e-6, 2e-3, 2e-5));
  EXPECT_TRUE(termination.last_is_best());
  termination.Record(Report(3, 1.0, 1e-3, 1e-1, 1e-3));
  EXPECT_FALSE(termination.last_is_best());
  EXPECT_EQ(termination.best_row(), 2);
  termination.Fail("Numerical breakdown in the linear solver: inertia.");
  EXPECT_EQ(termination.type(), TerminationType::FAILURE);
  EXPECT_TRUE(termination.returns_best());
  EXPECT_THAT(termination.message(),
              HasSubstr("Numerical breakdown in the linear solver: inertia."));
  EXPECT_THAT(termination.message(),
              HasSubstr("The best iterate, iteration 2, is returned: primal "
                        "1.00e-06, dual 2.00e-03, complementarity 2.00e-05"));
  Solver::Summary summary;
  termination.WriteSummary(9.0, 1, 4, LinearSolverStatistics(), &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_EQ(summary.num_iterations, 3);
  EXPECT_EQ(summary.final_cost, 2.0);
  EXPECT_EQ(summary.primal_infeasibility, 1e-6);
  EXPECT_EQ(summary.dual_infeasibility, 2e-3);
  EXPECT_EQ(summary.complementarity, 2e-5);
  EXPECT_TRUE(summary.IsSolutionUsable());
}

// A best iterate that met the tolerances makes the failure a CONVERGENCE,
// and the message says both. (Converged ends the solve at such an
// iterate, so only a caller that skipped it gets here.)
TEST(Termination, LateFailureAfterAConvergedIterateIsConvergence) {
  TerminationOptions options;
  options.primal_tolerance = 1e-6;
  options.dual_tolerance = 1e-6;
  Termination termination(options, Now());
  termination.Record(Report(0, 9.0, 1.0, 1.0, 1.0));
  termination.Record(Report(1, 1.0, 6e-15, 5e-7, 0.0));
  termination.Record(Report(2, 1.0, 1e-3, 1e-3, 1e-3));
  termination.Fail("Numerical breakdown in the linear solver: inertia.");
  EXPECT_EQ(termination.type(), TerminationType::CONVERGENCE);
  EXPECT_THAT(termination.message(),
              HasSubstr("Converged: iteration 1 met the tolerances (primal "
                        "6.00e-15, dual 5.00e-07"));
  EXPECT_THAT(termination.message(), HasSubstr("Numerical breakdown"));
  Solver::Summary summary;
  termination.WriteSummary(9.0, 1, 3, LinearSolverStatistics(), &summary);
  EXPECT_EQ(summary.primal_infeasibility, 6e-15);
  EXPECT_EQ(summary.dual_infeasibility, 5e-7);
}

// Non-finite residuals never make a row the best.
TEST(Termination, NonFiniteRowsAreNeverTheBest) {
  TerminationOptions options;
  Termination termination(options, Now());
  termination.Record(Report(0, 9.0, 1.0, 1.0, 1.0));
  termination.Record(Report(1, 1.0, std::nan(""), 0.0, 0.0));
  EXPECT_EQ(termination.best_row(), 0);
}

// The "No progress" stall returns the best iterate too: the iterates have
// stopped improving, and the last one can be worse than an earlier one.
TEST(Termination, NoProgressReturnsTheBestIterate) {
  TerminationOptions options;
  options.primal_tolerance = 1e-9;
  options.dual_tolerance = 1e-9;
  Termination termination(options, Now());
  const int n = Termination::kRoundingLevelIterations;
  bool stopped = false;
  for (int k = 0; k <= n + 1 && !stopped; ++k) {
    // Iteration 1 is the best: dual 1e-7; then dual 4 at the rounding level.
    IterateReport report = Report(k, 1.0, 0.0, k == 1 ? 1e-7 : 4.0, 0.0);
    report.x_norm = 1.0;
    report.step.step_norm = k <= 1 ? 0.5 : 1e-17;
    termination.Record(report);
    stopped = termination.Converged(1.0, false) || termination.StopRequested();
  }
  ASSERT_TRUE(stopped);
  EXPECT_EQ(termination.type(), TerminationType::NO_CONVERGENCE);
  EXPECT_TRUE(termination.returns_best());
  EXPECT_THAT(termination.message(), HasSubstr("No progress"));
  EXPECT_THAT(termination.message(),
              HasSubstr("The best iterate, iteration 1, is returned"));
  Solver::Summary summary;
  termination.WriteSummary(1.0, 1, 3, LinearSolverStatistics(), &summary);
  EXPECT_EQ(summary.dual_infeasibility, 1e-7);
}

// At a budget the last iterate is returned: a continued solve starts there.
TEST(Termination, BudgetReturnsTheLastIterate) {
  TerminationOptions options;
  options.max_num_iterations = 2;
  Termination termination(options, Now());
  termination.Record(Report(0, 1.0, 1e-3, 1e-3, 1e-3));
  EXPECT_FALSE(termination.StopRequested());
  termination.Record(Report(1, 1.0, 1e-4, 1e-4, 1e-4));
  EXPECT_FALSE(termination.StopRequested());
  termination.Record(Report(2, 1.0, 1e-2, 1e-2, 1e-2));
  ASSERT_TRUE(termination.StopRequested());
  EXPECT_FALSE(termination.returns_best());
  Solver::Summary summary;
  termination.WriteSummary(1.0, 1, 3, LinearSolverStatistics(), &summary);
  EXPECT_EQ(summary.dual_infeasibility, 1e-2);
}

}  // namespace
}  // namespace proxnlp::internal
