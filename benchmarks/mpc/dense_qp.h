// A seeded dense equality-constrained QP, the small dense problem of the MPC
// benchmark:
//
//   minimise ½ xᵀ H x + gᵀ x   subject to   A x = b,
//
// with x ∈ ℝⁿ (no bounds), A ∈ ℝ^{m×n} and H = MᵀM/n + I symmetric positive
// definite. The entries of M, g, A and b are uniform on [−1, 1], drawn from
// std::mt19937 with the given seed, so every run and every solver sees the
// same problem. Its solution is unique and known in closed form (one KKT
// solve), against which the solvers are checked.
//
// For proxnlp the objective is one objective term and the constraints one
// equality block, both hand-written functions that implement
// SecondOrderFunction, so EXACT gets H and 0 without finite differences.
#ifndef PROXNLP_BENCHMARKS_MPC_DENSE_QP_H_
#define PROXNLP_BENCHMARKS_MPC_DENSE_QP_H_

#include <vector>

#include "Eigen/Core"
#include "proxnlp/proxnlp.h"

namespace proxnlp::benchmarks {

struct DenseQp {
  DenseQp(int num_variables, int num_constraints, unsigned seed);

  int n;
  int m;
  Eigen::MatrixXd hessian;  // H
  Eigen::VectorXd gradient;  // g
  Eigen::MatrixXd jacobian;  // A
  Eigen::VectorXd rhs;       // b
  // The exact solution and its objective value.
  Eigen::VectorXd solution;
  double optimal_cost;

  double Cost(const double* x) const;
  // max |A x − b|.
  double MaxViolation(const double* x) const;
};

// The QP as a proxnlp::Problem on the parameter block `x` (n values, owned by
// the caller); the functions read `qp`, which must outlive the problem.
// Returns the equality block, for resetting its multipliers.
ConstraintBlockId AddDenseQp(const DenseQp& qp, double* x, Problem* problem);

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_MPC_DENSE_QP_H_
