#include "infeasibility_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace proxnlp::internal {

bool InfeasibilityDetector::Update(double mu, double violation,
                                   const Eigen::SparseMatrix<double>& jacobian,
                                   const Eigen::VectorXd& normal) {
  return Update(mu, violation, jacobian, normal, jacobian.transpose() * normal);
}

bool InfeasibilityDetector::Update(double mu, double violation,
                                   const Eigen::SparseMatrix<double>& jacobian,
                                   const Eigen::VectorXd& normal,
                                   const Eigen::VectorXd& gradient) {
  // Only at the floor (with room for rounding in max(μ·factor, μ_min)) and
  // only while clearly infeasible; anything else restarts the count.
  if (!(mu <= options_.mu_min * (1.0 + 1e-12)) ||
      !ClearlyInfeasible(violation) || !std::isfinite(violation)) {
    violations_.clear();
    return false;
  }
  violations_.push_back(violation);
  if (static_cast<int>(violations_.size()) >
      options_.num_stalled_iterations + 1) {
    violations_.pop_front();
  }
  if (static_cast<int>(violations_.size()) <= options_.num_stalled_iterations) {
    return false;
  }
  const double oldest = violations_.front();
  if (violation < (1.0 - options_.stall_ratio) * oldest) return false;
  // ‖Jᵀ‖∞ is the largest absolute column sum of J.
  double jacobian_norm = 0.0;
  for (int col = 0; col < jacobian.outerSize(); ++col) {
    double sum = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(jacobian, col); it;
         ++it) {
      sum += std::abs(it.value());
    }
    jacobian_norm = std::max(jacobian_norm, sum);
  }
  const double stationarity =
      gradient.size() == 0 ? 0.0 : gradient.lpNorm<Eigen::Infinity>();
  const double scale = jacobian_norm * normal.lpNorm<Eigen::Infinity>();
  const double relative = scale > 0.0 ? stationarity / scale : 0.0;
  if (!(relative <= options_.relative_stationarity_tolerance)) return false;
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "Locally infeasible: the iterates reached a stationary point "
                "of the constraint violation that is not feasible (violation "
                "%.6e, stalled over %d iterations at mu = %.1e; relative "
                "stationarity %.1e).",
                violation, options_.num_stalled_iterations, mu, relative);
  message_ = buffer;
  return true;
}

}  // namespace proxnlp::internal
