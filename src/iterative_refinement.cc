#include "iterative_refinement.h"

namespace proxnlp::internal {

using Vector = Eigen::VectorXd;

RefinementResult RefineSolution(
    FunctionRef<void(const Vector&, Vector*)> multiply,
    FunctionRef<bool(Vector*)> solve, const Vector& rhs,
    double relative_tolerance, int max_num_steps, Vector* solution,
    RefinementWorkspace* workspace) {
  RefinementWorkspace local;
  RefinementWorkspace& w = workspace != nullptr ? *workspace : local;
  RefinementResult result;
  const double tolerance =
      relative_tolerance * (1.0 + rhs.lpNorm<Eigen::Infinity>());
  Vector& residual = w.residual;
  multiply(*solution, &residual);
  residual += rhs;
  result.residual_norm = residual.lpNorm<Eigen::Infinity>();

  Vector& candidate = w.candidate;
  Vector& candidate_residual = w.candidate_residual;
  while (result.residual_norm > tolerance && result.num_steps < max_num_steps) {
    if (!solve(&residual)) break;  // residual now holds the correction.
    candidate = *solution - residual;
    multiply(candidate, &candidate_residual);
    candidate_residual += rhs;
    const double candidate_norm = candidate_residual.lpNorm<Eigen::Infinity>();
    if (!(candidate_norm < result.residual_norm)) break;
    ++result.num_steps;
    solution->swap(candidate);
    residual.swap(candidate_residual);
    result.residual_norm = candidate_norm;
  }
  return result;
}

}  // namespace proxnlp::internal
