// Tests of Solver::Summary: default state, reports, IsSolutionUsable.

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/solver.h"

namespace proxnlp {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// A summary as Solve would leave it after a converged run.
Solver::Summary FilledSummary() {
  Solver::Summary summary;
  summary.termination_type = TerminationType::CONVERGENCE;
  summary.message = "Primal and dual tolerances reached.";
  summary.initial_cost = 10.0;
  summary.final_cost = 17.0;
  summary.primal_infeasibility = 1e-9;
  summary.dual_infeasibility = 2e-9;
  summary.complementarity = 3e-10;
  summary.final_mu = 1e-5;
  summary.num_iterations = 12;
  summary.num_outer_iterations = 4;
  summary.num_line_search_evaluations = 15;
  summary.num_factorizations = 14;
  summary.total_time_in_seconds = 0.5;
  summary.preprocessor_time_in_seconds = 0.125;
  summary.evaluation_time_in_seconds = 0.25;
  summary.linear_solver_time_in_seconds = 0.0625;
  summary.minimizer_time_in_seconds = 0.375;
  summary.num_parameter_blocks = 2;
  summary.num_parameters = 7;
  summary.num_effective_parameters = 6;
  summary.num_residual_blocks = 3;
  summary.num_residuals = 9;
  summary.num_objective_terms = 1;
  summary.num_constraint_blocks = 5;
  summary.num_constraints = 11;
  summary.num_equality_constraints = 4;
  summary.num_inequality_constraints = 5;
  summary.num_bound_constraints = 2;
  summary.hessian_approximation = HessianApproximation::GAUSS_NEWTON;
  summary.num_exact_hessian_blocks = 0;
  summary.num_finite_difference_hessian_blocks = 0;
  summary.num_gauss_newton_hessian_blocks = 9;
  summary.linear_solver_type_given = LinearSolverType::AUTO;
  summary.linear_solver_type_used = LinearSolverType::DENSE_LDLT;
  summary.num_threads_given = 4;
  summary.num_threads_used = 3;
  summary.iterations.resize(13);
  return summary;
}

// A row of FullReport: the label, then the value(s) right-aligned after
// spaces, then the end of the line.
std::string Row(const std::string& label, const std::string& value) {
  return "(^|\n)" + label + " +" + value + "\n";
}

TEST(Summary, DefaultSaysSolveWasNotCalled) {
  Solver::Summary summary;
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("Solve was not called"));
  EXPECT_FALSE(summary.IsSolutionUsable());
  EXPECT_EQ(summary.BriefReport(),
            "proxnlp Solver Report: Termination: FAILURE "
            "(proxnlp::Solve was not called.)");

  const std::string full = summary.FullReport();
  EXPECT_THAT(full, HasSubstr("Solver Summary (v 0.1.0)"));
  EXPECT_THAT(full, ContainsRegex("\nTermination: +FAILURE "
                                  "\\(proxnlp::Solve was not called\\.\\)\n"));
  // Nothing was computed, so no cost, problem size or -1 is shown.
  EXPECT_THAT(full, Not(HasSubstr("Cost:")));
  EXPECT_THAT(full, Not(HasSubstr("Parameter blocks")));
  EXPECT_THAT(full, Not(HasSubstr("-1")));
  EXPECT_THAT(full, ContainsRegex(Row("Total", "-")));
}

TEST(Summary, BriefReportOfFilledSummary) {
  EXPECT_EQ(FilledSummary().BriefReport(),
            "proxnlp Solver Report: Iterations: 12, Initial cost: "
            "1.000000e+01, Final cost: 1.700000e+01, Primal: 1.00e-09, "
            "Dual: 2.00e-09, Termination: CONVERGENCE");
}

TEST(Summary, FullReportOfFilledSummary) {
  const std::string full = FilledSummary().FullReport();
  EXPECT_THAT(full, StartsWith("\nSolver Summary (v 0.1.0)\n"));

  EXPECT_THAT(full, ContainsRegex(Row("Parameter blocks", "2")));
  EXPECT_THAT(full, ContainsRegex(Row("Parameters", "7")));
  EXPECT_THAT(full, ContainsRegex(Row("Effective parameters", "6")));
  EXPECT_THAT(full, ContainsRegex(Row("Residual blocks", "3")));
  EXPECT_THAT(full, ContainsRegex(Row("Residuals", "9")));
  EXPECT_THAT(full, ContainsRegex(Row("Objective terms", "1")));
  EXPECT_THAT(full, ContainsRegex(Row("Constraint blocks", "5")));
  EXPECT_THAT(full, ContainsRegex(Row("Constraints", "11")));
  EXPECT_THAT(full, ContainsRegex(Row("  Equality", "4")));
  EXPECT_THAT(full, ContainsRegex(Row("  Inequality", "5")));
  EXPECT_THAT(full, ContainsRegex(Row("  Bounds", "2")));

  EXPECT_THAT(full,
              ContainsRegex(Row("Hessian approximation", "GAUSS_NEWTON")));
  EXPECT_THAT(full, ContainsRegex(Row("  Exact block Hessians", "0")));
  EXPECT_THAT(full, ContainsRegex(Row("  Finite-difference Hessians", "0")));
  EXPECT_THAT(full, ContainsRegex(Row("  Gauss-Newton blocks", "9")));
  EXPECT_THAT(full, ContainsRegex(Row(" ", "Given +Used")));
  EXPECT_THAT(full, ContainsRegex(Row("Linear solver", "AUTO +DENSE_LDLT")));
  EXPECT_THAT(full, ContainsRegex(Row("Threads", "4 +3")));

  EXPECT_THAT(full, ContainsRegex(Row("Initial", "1\\.000000e\\+01")));
  EXPECT_THAT(full, ContainsRegex(Row("Final", "1\\.700000e\\+01")));
  EXPECT_THAT(full, ContainsRegex(Row("Change", "-7\\.000000e\\+00")));
  EXPECT_THAT(full,
              ContainsRegex(Row("Primal infeasibility", "1\\.000000e-09")));
  EXPECT_THAT(full, ContainsRegex(Row("Dual infeasibility", "2\\.000000e-09")));
  EXPECT_THAT(full, ContainsRegex(Row("Complementarity", "3\\.000000e-10")));
  EXPECT_THAT(full, ContainsRegex(Row("Final mu", "1\\.000000e-05")));

  EXPECT_THAT(full, ContainsRegex(Row("Newton", "12")));
  EXPECT_THAT(full, ContainsRegex(Row("Outer", "4")));
  EXPECT_THAT(full, ContainsRegex(Row("Line search evaluations", "15")));
  EXPECT_THAT(full, ContainsRegex(Row("Factorizations", "14")));

  EXPECT_THAT(full, ContainsRegex(Row("Structure", "built")));
  EXPECT_THAT(full, ContainsRegex(Row("Start", "cold")));

  EXPECT_THAT(full, HasSubstr("Time (in seconds):\n"));
  EXPECT_THAT(full, ContainsRegex(Row("Preprocessor", "0\\.125000")));
  EXPECT_THAT(full, ContainsRegex(Row("  Evaluation", "0\\.250000")));
  EXPECT_THAT(full, ContainsRegex(Row("  Linear solver", "0\\.062500")));
  EXPECT_THAT(full, ContainsRegex(Row("Minimizer", "0\\.375000")));
  EXPECT_THAT(full, ContainsRegex(Row("Total", "0\\.500000")));

  EXPECT_THAT(full,
              ContainsRegex("\nTermination: +CONVERGENCE \\(Primal and dual "
                            "tolerances reached\\.\\)\n$"));
}

TEST(Summary, FullReportColumnsAreAligned) {
  const std::string full = FilledSummary().FullReport();
  // Every value row ends its first value column at the same character.
  size_t line_start = 0;
  int rows = 0;
  while (line_start < full.size()) {
    size_t line_end = full.find('\n', line_start);
    if (line_end == std::string::npos) line_end = full.size();
    const std::string line = full.substr(line_start, line_end - line_start);
    line_start = line_end + 1;
    if (line.empty() || line.back() == ':' || line.rfind("Solver", 0) == 0 ||
        line.rfind("Termination", 0) == 0) {
      continue;
    }
    SCOPED_TRACE(line);
    ++rows;
    const bool two_columns = line.rfind("Linear solver", 0) == 0 ||
                             line.rfind("Threads", 0) == 0 ||
                             line.find("Given") != std::string::npos;
    EXPECT_EQ(line.size(), two_columns ? 70u : 50u);
  }
  EXPECT_EQ(
      rows,
      38);  // 11 problem, 9 minimizer, 3 cost, 4 norms, 6 counts, 5 times.
}

TEST(Summary, FailureDuringPreprocessingShowsSizesButNoCosts) {
  Solver::Summary summary;
  summary.message = "Constraint block 2: BoxSet: lower[0] = 3 > upper[0] = 1.";
  summary.num_parameter_blocks = 1;
  summary.num_parameters = 3;
  summary.preprocessor_time_in_seconds = 0.25;
  const std::string full = summary.FullReport();
  EXPECT_THAT(full, ContainsRegex(Row("Parameter blocks", "1")));
  EXPECT_THAT(full, ContainsRegex(Row("Residuals", "-")));
  EXPECT_THAT(full, ContainsRegex(Row("Preprocessor", "0\\.250000")));
  EXPECT_THAT(full, ContainsRegex(Row("Minimizer", "-")));
  EXPECT_THAT(full, Not(HasSubstr("Cost:")));
  EXPECT_THAT(full, Not(HasSubstr("Newton")));
  EXPECT_THAT(full, HasSubstr("Termination:"));
  EXPECT_THAT(full, HasSubstr("FAILURE (Constraint block 2: BoxSet: "
                              "lower[0] = 3 > upper[0] = 1.)\n"));
  EXPECT_EQ(summary.BriefReport(),
            "proxnlp Solver Report: Termination: FAILURE (Constraint block 2: "
            "BoxSet: lower[0] = 3 > upper[0] = 1.)");
}

TEST(Summary, ConvergedAtStartingPointStillReportsCosts) {
  Solver::Summary summary;
  summary.termination_type = TerminationType::CONVERGENCE;
  summary.message = "Starting point is a KKT point.";
  summary.initial_cost = summary.final_cost = -2.5;
  summary.num_iterations = 0;
  summary.iterations.resize(1);
  const std::string full = summary.FullReport();
  EXPECT_THAT(full, ContainsRegex(Row("Initial", "-2\\.500000e\\+00")));
  EXPECT_THAT(full, ContainsRegex(Row("Change", "0\\.000000e\\+00")));
  EXPECT_THAT(full, ContainsRegex(Row("Newton", "0")));
  EXPECT_THAT(summary.BriefReport(), HasSubstr("Iterations: 0, Initial cost: "
                                               "-2.500000e+00"));
}

TEST(Summary, IsSolutionUsable) {
  struct Case {
    TerminationType type;
    bool usable;
  };
  for (const Case& c : {Case{TerminationType::CONVERGENCE, true},
                        Case{TerminationType::NO_CONVERGENCE, true},
                        Case{TerminationType::USER_SUCCESS, true},
                        Case{TerminationType::INFEASIBLE, false},
                        Case{TerminationType::FAILURE, false},
                        Case{TerminationType::USER_FAILURE, false}}) {
    SCOPED_TRACE(ToString(c.type));
    Solver::Summary summary;
    summary.termination_type = c.type;
    EXPECT_EQ(summary.IsSolutionUsable(), c.usable);
  }
  // A FAILURE after the first step returns the best iterate; only
  // FAILURE depends on the iterations.
  for (const Case& c : {Case{TerminationType::CONVERGENCE, true},
                        Case{TerminationType::NO_CONVERGENCE, true},
                        Case{TerminationType::USER_SUCCESS, true},
                        Case{TerminationType::INFEASIBLE, false},
                        Case{TerminationType::FAILURE, true},
                        Case{TerminationType::USER_FAILURE, false}}) {
    SCOPED_TRACE(ToString(c.type));
    Solver::Summary summary;
    summary.termination_type = c.type;
    summary.num_iterations = 7;
    EXPECT_EQ(summary.IsSolutionUsable(), c.usable);
  }
}

}  // namespace
}  // namespace proxnlp
