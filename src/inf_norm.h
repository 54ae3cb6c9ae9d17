// ‖v‖∞, 0 for an empty vector (Eigen's lpNorm is undefined there): the norm
// every stage of the minimizer measures steps, gradients and violations in.

#ifndef PROXNLP_SRC_INF_NORM_H_
#define PROXNLP_SRC_INF_NORM_H_

#include "Eigen/Core"

namespace proxnlp::internal {

inline double InfNorm(const Eigen::VectorXd& v) {
  return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>();
}

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_INF_NORM_H_
