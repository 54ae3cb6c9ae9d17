// Evaluates, block by block, everything the minimizer needs at a point x of
// the product manifold: F, ∇F, the Hessian model H, c and its Jacobian J,
// all in tangent space. Residual blocks are corrected for their loss
// functions exactly as Ceres does, so that ∇F and the Gauss–Newton Hessian
// equal Ceres's own. The sparsity patterns of H (lower triangle) and J are
// built once; each evaluation only writes values.

#ifndef PROXNLP_SRC_EVALUATOR_H_
#define PROXNLP_SRC_EVALUATOR_H_

#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "block_hessian.h"
#include "block_sparse_pattern.h"
#include "manifold_curvature.h"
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
  // blocks with λ = `multipliers`, and Σ ρ'·r_k ∇²r_k for residual blocks;
  // for residual blocks with a loss, the curvature 2ρ''·JᵀrrᵀJ that
  // Ceres's correction drops when ρ'' < 0, with the weight of
  // set_loss_curvature_weight,
  // and the curvature term of every curved Plus (manifold_curvature.h).
  // With BFGS, H is left zero (the minimizer keeps its own model in H's
  // pattern). The outputs are read-only: the Newton step works on a copy.
  bool EvaluateDerivatives(const double* x, const Vector& multipliers,
                           std::string* error);

  double cost() const { return cost_; }
  const Vector& gradient() const { return gradient_; }
  const Vector& constraints() const { return constraints_; }
  const SparseMatrix& jacobian() const { return jacobian_; }
  const SparseMatrix& hessian() const { return hessian_; }
  // H for the Newton step to modify in place (newton_system.h): every
  // EvaluateDerivatives rewrites it whole.
  SparseMatrix* mutable_hessian() { return &hessian_; }
  // Value index of each diagonal entry of hessian().
  const std::vector<int>& hessian_diagonal() const { return diagonal_; }

  // x_plus = x ⊞ dx (ambient x, tangent dx), block by block.
  bool Plus(const double* x, const double* dx, double* x_plus) const;
  // delta = y ⊟ x.
  bool Minus(const double* y, const double* x, double* delta) const;

  double time_in_seconds() const { return time_in_seconds_; }

  // A new solve starts with this evaluator (built for an earlier one of
  // the same structure): unscaled, without loss curvature, its clock at 0.
  void StartSolve() {
    time_in_seconds_ = 0.0;
    objective_scale_ = 1.0;
    loss_curvature_weight_ = 0.0;
    constraint_scales_.resize(0);
  }

  // From the next evaluation on, with EXACT, the curvature 2ρ''·JᵀrrᵀJ of
  // the residual blocks with a loss enters H with weight β ∈ [0, 1]
  // (robust_loss_hessian.h): 0, the default, is Ceres's corrected model,
  // 1 the exact Hessian of ½ρ(‖r‖²).
  void set_loss_curvature_weight(double weight) {
    loss_curvature_weight_ = weight;
  }
  // Whether that weight can change H: EXACT, and residual blocks with a
  // loss on variables.
  bool has_loss_curvature() const { return !loss_gradients_.empty(); }

  // From the next evaluation on, the objective F (residual blocks and
  // objective terms) is multiplied by `scale` > 0: cost, gradient and
  // Hessian are those of sF, and the multipliers given to
  // EvaluateDerivatives are those of the scaled problem.
  void set_objective_scale(double scale) { objective_scale_ = scale; }
  double objective_scale() const { return objective_scale_; }

  // From the next evaluation on, constraint row i is multiplied by
  // scales[i] > 0 (values, Jacobian rows, and the weight of its second-order
  // term), so that the multipliers given to EvaluateDerivatives are those of
  // the scaled rows. Bound rows must keep scale 1. Empty: no scaling.
  void set_constraint_scales(const Vector& scales) {
    constraint_scales_ = scales;
  }
  const Vector& constraint_scales() const { return constraint_scales_; }

 private:
  struct BlockState;
  struct Scratch;
  bool EvaluateBlocks(const double* x, bool derivatives,
                      const Vector* multipliers, std::string* error);
  bool EvaluateBlock(int index, const double* x, bool derivatives,
                     const Vector* multipliers, Scratch* scratch);
  void Assemble(bool derivatives);
  // Adds the block's rank-one loss curvature w·ggᵀ (robust_loss_hessian.h).
  void AddLossCurvature(const FunctionBlock& block, const BlockState& state);
  // Multiplies the block's values and tangent Jacobian rows by `scales`.
  void ScaleRows(const double* scales, const FunctionBlock& block,
                 bool derivatives, const BlockState& state);
  const double* plus_jacobian(int variable) const {
    return plus_jacobians_.data() + plus_jacobian_offsets_[variable];
  }

  const Program& program_;
  EvaluatorOptions options_;
  // All function blocks: residual blocks, constraint blocks (bounds
  // included), objective terms.
  std::vector<const FunctionBlock*> blocks_;
  // What a block's evaluation leaves for the assembly, in flat arrays
  // indexed through BlockState: one small allocation per block would cost
  // more than the values themselves on large pose graphs.
  std::vector<BlockState> states_;
  // Per parameter of every block (BlockState::parameters_begin): offset of
  // its tangent Jacobian in jacobians_ (−1 for constants), and for
  // constraint blocks its block id in the Jacobian pattern.
  std::vector<int> parameter_jacobian_offsets_;
  std::vector<int> jacobian_block_ids_;
  // Function values (loss-corrected for residual blocks) and tangent
  // Jacobians (row-major, rows × tangent size per parameter) of all blocks.
  std::vector<double> values_;
  std::vector<double> jacobians_;
  // Hessian blocks of every block, and (second-order blocks only, whose
  // contribution is computed while the block is evaluated) their values.
  std::vector<HessianPair> pairs_;
  std::vector<double> pair_values_;
  // Per residual block with a loss under EXACT, per variable parameter p:
  // g_p = J_pᵀr (robust_loss_hessian.h); the block's w is in its state.
  std::vector<double> loss_gradients_;
  // AddLossCurvature's w·g of one parameter.
  std::vector<double> weighted_loss_gradient_;
  // Per block: did its last evaluation succeed (char, not bool, so that
  // threads write distinct bytes).
  std::vector<char> block_ok_;
  // PlusJacobian of each variable at the current x (ambient × tangent,
  // row-major), at plus_jacobian_offsets_[v].
  std::vector<double> plus_jacobians_;
  std::vector<int> plus_jacobian_offsets_;

  // EXACT: the retractions' curvature term (null when no Plus is curved).
  std::unique_ptr<ManifoldCurvature> curvature_;
  // One scratch space per chunk of blocks (EvaluateBlocks), kept from one
  // evaluation to the next so that an evaluation allocates nothing once
  // each chunk has seen its blocks' sizes; a chunk runs on one thread at a
  // time.
  std::vector<std::unique_ptr<Scratch>> chunk_scratch_;

  BlockSparsePattern hessian_pattern_;
  BlockSparsePattern jacobian_pattern_;
  std::vector<int> diagonal_;

  double cost_ = 0.0;
  Vector gradient_;
  Vector constraints_;
  SparseMatrix jacobian_;
  SparseMatrix hessian_;
  double time_in_seconds_ = 0.0;
  double objective_scale_ = 1.0;
  double loss_curvature_weight_ = 0.0;
  Vector constraint_scales_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_EVALUATOR_H_
