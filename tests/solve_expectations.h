// What a solve must report, shared by the system tests of proxnlp::Solve:
// the words its message must contain for each way a solve ends, and the
// order of convergence its iteration log shows at the end.

#ifndef PROXNLP_TESTS_SOLVE_EXPECTATIONS_H_
#define PROXNLP_TESTS_SOLVE_EXPECTATIONS_H_

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp::testing {

// Records every IterationSummary a solve reports.
class Recorder : public IterationCallback {
 public:
  CallbackReturnType operator()(const IterationSummary& summary) override {
    rows.push_back(summary);
    return ceres::SOLVER_CONTINUE;
  }
  std::vector<IterationSummary> rows;
};

// Records every IterationSummary and the user's two-coordinate parameter
// block at that iteration (with update_state_every_iteration), so that a
// test can tell which iterate the user was given.
class StateRecorder : public IterationCallback {
 public:
  explicit StateRecorder(const double* x) : x_(x) {}
  CallbackReturnType operator()(const IterationSummary& summary) override {
    rows.push_back(summary);
    states.push_back({x_[0], x_[1]});
    return ceres::SOLVER_CONTINUE;
  }
  std::vector<IterationSummary> rows;
  std::vector<std::vector<double>> states;

 private:
  const double* x_;
};

// The message of a solve that ended with `type` says why: the tolerance
// met, the limit reached, that no feasible point was found, that a
// callback asked, or (FAILURE) which block or term failed or was misused.
inline ::testing::Matcher<const std::string&> SaysWhy(TerminationType type) {
  using ::testing::ContainsRegex;
  using ::testing::HasSubstr;
  switch (type) {
    case TerminationType::CONVERGENCE:
      return HasSubstr("tolerance");
    case TerminationType::NO_CONVERGENCE:
      // A budget spent, or steps that no longer move x.
      return ::testing::AnyOf(HasSubstr("Maximum"), HasSubstr("No progress"));
    case TerminationType::INFEASIBLE:
      return HasSubstr("not feasible");
    case TerminationType::USER_SUCCESS:
    case TerminationType::USER_FAILURE:
      return HasSubstr("User callback");
    case TerminationType::FAILURE:
      return ContainsRegex("(block|term) #[0-9]");
  }
  return ::testing::IsEmpty();  // Not a TerminationType: never says why.
}

// The KKT residual of one row of an iteration log.
inline double KktResidual(const IterationSummary& row) {
  return std::max(row.primal_infeasibility, row.dual_infeasibility);
}

// The order of convergence of a solve's last step, estimated from its log
// as p = log r_N / log r_{N−1} with r the KKT residual (r_N ≈ r_{N−1}^p).
// Newton's method near a regular solution gives p ≈ 2; a linear rate ρ
// gives p = 1 + log ρ / log r_{N−1}, which is below 1.5 unless ρ is below
// √r_{N−1}. NaN if the log is too short or r_{N−1} is not in (0, 1), where
// the estimate means nothing.
inline double FinalConvergenceOrder(const std::vector<IterationSummary>& log) {
  if (log.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  const double previous = KktResidual(log[log.size() - 2]);
  const double last = KktResidual(log.back());
  if (!(previous > 0.0 && previous < 1.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (last == 0.0) return std::numeric_limits<double>::infinity();
  return std::log(last) / std::log(previous);
}

// Superlinear (in practice quadratic) convergence at the end of a solve.
inline constexpr double kSuperlinearOrder = 1.5;

}  // namespace proxnlp::testing

#endif  // PROXNLP_TESTS_SOLVE_EXPECTATIONS_H_
