// Evaluates, block by block, everything the minimizer needs at a point x of
// the product manifold: F, ∇F, the Hessian model H, c and its Jacobian J,
// all in tangent space. Residual blocks are corrected for their loss
// functions exactly as Ceres does, so that ∇F and the Gauss–Newton Hessian
// equal Ceres's own. The sparsity patterns of H (lower triangle) and J are
// built once; each evaluation only writes values.

#ifndef PROXNLP_SRC_EVALUATOR_H_
#define PROXNLP_SRC_EVALUATOR_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "block_sparse_pattern.h"
#include "program.h"
#include "proxnlp/types.h"

namespace proxnlp::internal {

struct EvaluatorOptions {
  HessianApproximation hessian_approximation = HessianApproximation::EXACT;
  int num_threads = 1;
  // Make H's pattern dense (for quasi-Newton models).
  bool dense_hessian = false;
};

class Evaluator {
 public:
  using Vector = Eigen::VectorXd;
  using SparseMatrix = Eigen::SparseMatrix<double>;

  Evaluator(const Program& program, const EvaluatorOptions& options);
  ~Evaluator();

  // F(x) and c(x) only (line search). False when a function fails or
  // returns a non-finite value; `error` then names the block.
  bool EvaluateValues(const double* x, double* cost, Vector* constraints,
                      std::string* error);

  // F, ∇F, c, J and H at x. H is the Gauss–Newton model of the residual
  // blocks plus, with EXACT, the second-order terms of every
  // SecondOrderFunction: ∇²g for objective terms, Σ λ_k ∇²c_k for constraint
  // blocks with λ = `multipliers`, and Σ ρ'·r_k ∇²r_k for residual blocks.
  // With BFGS, H is left zero for the caller to fill.
  bool EvaluateDerivatives(const double* x, const Vector& multipliers,
                           std::string* error);

  double cost() const { return cost_; }
  const Vector& gradient() const { return gradient_; }
  const Vector& constraints() const { return constraints_; }
  const SparseMatrix& jacobian() const { return jacobian_; }
  const SparseMatrix& hessian() const { return hessian_; }
  SparseMatrix* mutable_hessian() { return &hessian_; }
  // Value index of each diagonal entry of hessian().
  const std::vector<int>& hessian_diagonal() const { return diagonal_; }

  // x_plus = x ⊞ dx (ambient x, tangent dx), block by block.
  bool Plus(const double* x, const double* dx, double* x_plus) const;
  // delta = y ⊟ x.
  bool Minus(const double* y, const double* x, double* delta) const;

  double time_in_seconds() const { return time_in_seconds_; }

 private:
  struct Workspace;
  bool EvaluateBlocks(const double* x, bool derivatives,
                      const Vector* multipliers, std::string* error);
  bool EvaluateBlock(int index, const double* x, bool derivatives,
                     const Vector* multipliers);
  void Assemble(bool derivatives);

  const Program& program_;
  EvaluatorOptions options_;
  // All function blocks: residual blocks, constraint blocks (bounds
  // included), objective terms.
  std::vector<const FunctionBlock*> blocks_;
  std::vector<Workspace> workspaces_;
  // Per block: did its last evaluation succeed (char, not bool, so that
  // threads write distinct bytes).
  std::vector<char> block_ok_;
  // PlusJacobian of each variable at the current x (ambient × tangent,
  // row-major).
  std::vector<std::vector<double>> plus_jacobians_;

  BlockSparsePattern hessian_pattern_;
  BlockSparsePattern jacobian_pattern_;
  std::vector<int> diagonal_;

  double cost_ = 0.0;
  Vector gradient_;
  Vector constraints_;
  SparseMatrix jacobian_;
  SparseMatrix hessian_;
  double time_in_seconds_ = 0.0;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_EVALUATOR_H_
