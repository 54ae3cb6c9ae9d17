// Detects local infeasibility: the iterates stall at a point where the
// constraint violation is not zero but cannot be decreased to first order.

#ifndef PROXNLP_SRC_INFEASIBILITY_DETECTOR_H_
#define PROXNLP_SRC_INFEASIBILITY_DETECTOR_H_

#include <deque>
#include <string>

#include "Eigen/Core"
#include "Eigen/SparseCore"

namespace proxnlp::internal {

struct InfeasibilityDetectorOptions {
  // Violations (∞-norm of c − Π_C(c)) at most this are feasible; only
  // kInfeasibleToleranceFactor times it or more are reported infeasible.
  double primal_tolerance = 1e-6;
  // The penalty floor μ_min: only there can the violation not be pushed
  // further down by the outer loop.
  double mu_min = 1e-9;
  // Stationarity of v(x) = ½‖Π_N(c(x))‖² relative to its scale:
  // ‖JᵀΠ_N(c)‖∞ / (‖Jᵀ‖∞ ‖Π_N(c)‖∞), which is 1 when the violation points
  // straight along a row of J and 0 at a stationary point of v.
  double relative_stationarity_tolerance = 1e-3;
  // Iterations at the floor over which the violation must have stalled...
  int num_stalled_iterations = 5;
  // ...i.e. decreased by less than this fraction of its value.
  double stall_ratio = 1e-3;
};

// One Update per iteration of the minimizer, with the quantities at the
// current iterate. Independent of F: with μ at its floor the objective may
// still keep the iterate off the exact stationary point of the violation
// (μ ∇F need not be small), so the test combines a relative first-order
// test with a stall of the violation over several iterations, rather than
// an absolute test on ‖JᵀΠ_N(c)‖ alone.
class InfeasibilityDetector {
 public:
  explicit InfeasibilityDetector(const InfeasibilityDetectorOptions& options)
      : options_(options) {}

  // At the current iterate: `mu` the penalty, `violation` = ‖c − Π_C(c)‖∞,
  // `jacobian` J of c (tangent space) and `normal` = Π_N(c) = c − Π_C(c).
  // True when the problem is found locally infeasible; message() then
  // says why. Costs O(1) away from the floor.
  bool Update(double mu, double violation,
              const Eigen::SparseMatrix<double>& jacobian,
              const Eigen::VectorXd& normal);
  // The same with the violation's gradient JᵀΠ_N(c) given, for a caller
  // whose iterates are held in a box: the components the box blocks
  // (at a bound, pointing out of it for a descent step) are left out, since
  // the violation cannot be decreased along them.
  bool Update(double mu, double violation,
              const Eigen::SparseMatrix<double>& jacobian,
              const Eigen::VectorXd& normal, const Eigen::VectorXd& gradient);

  const std::string& message() const { return message_; }

  // A violation this many times primal_tolerance or more is clearly
  // infeasible. Below it, a stall at μ_min is a nearly feasible point (the
  // rounding of c amplified by 1/μ_min, or a tolerance at the limit of what
  // the problem allows), and the solve goes on to return it (CONVERGENCE,
  // or NO_CONVERGENCE with the iterate) rather than discard it.
  static constexpr double kInfeasibleToleranceFactor = 10.0;
  bool ClearlyInfeasible(double violation) const {
    return violation >= kInfeasibleToleranceFactor * options_.primal_tolerance;
  }

 private:
  InfeasibilityDetectorOptions options_;
  // Violations of the last iterations at the floor, oldest first.
  std::deque<double> violations_;
  std::string message_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_INFEASIBILITY_DETECTOR_H_
