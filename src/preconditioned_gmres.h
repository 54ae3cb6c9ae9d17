// GMRES with right preconditioning, without restarts, for systems A x = b
// whose matrix differs from an already factored one by a low-rank change:
// with the factored matrix as preconditioner, A P is the identity plus a
// matrix of rank k, and GMRES ends in at most k + 1 iterations in exact
// arithmetic, each one product with A and one solve with the factor.
#ifndef PROXNLP_SRC_PRECONDITIONED_GMRES_H_
#define PROXNLP_SRC_PRECONDITIONED_GMRES_H_

#include <vector>

#include "Eigen/Core"
#include "function_ref.h"

namespace proxnlp::internal {

struct GmresResult {
  bool converged = false;
  int num_iterations = 0;
  // ‖b − A x‖₂ as estimated by the Arnoldi recurrence.
  double residual_norm = 0.0;
};

// multiply(v, out): out = A v. precondition(v): v ← P v, false on failure.
// Stops when the estimated residual is at most `tolerance` · ‖b‖₂ or after
// max_iterations; x is then the best iterate found (0 when b = 0).
// The storage of one GMRES solve (the Arnoldi basis, the Hessenberg
// matrix, the rotations), kept by a caller that solves again and again so
// that no solve allocates once the sizes have been seen.
struct GmresWorkspace {
  // The Arnoldi vectors, created as the iterations need them and kept.
  std::vector<Eigen::VectorXd> basis;
  Eigen::MatrixXd hessenberg;
  Eigen::VectorXd cosines;
  Eigen::VectorXd sines;
  Eigen::VectorXd g;
  Eigen::VectorXd w;
  Eigen::VectorXd z;
  Eigen::VectorXd y;
};

// Gives `workspace` the sizes of a solve of `size` unknowns with up to
// `max_iterations` iterations (the Arnoldi vectors included; a solve
// without this creates them as it needs them).
void ReserveGmres(int size, int max_iterations, GmresWorkspace* workspace);

GmresResult SolveWithPreconditionedGmres(
    FunctionRef<void(const Eigen::VectorXd&, Eigen::VectorXd*)> multiply,
    FunctionRef<bool(Eigen::VectorXd*)> precondition, const Eigen::VectorXd& b,
    int max_iterations, double tolerance, Eigen::VectorXd* x,
    GmresWorkspace* workspace = nullptr);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_PRECONDITIONED_GMRES_H_
