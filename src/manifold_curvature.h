// The retraction's share of the tangent Hessian of the Lagrangian, for the
// Evaluator (HessianApproximation::EXACT). Moving a variable by Plus, the
// Hessian of L(Plus(x, δ)) at δ = 0 is
//
//   Pᵀ ∇²L P + C(x, g),   C_ij = Σ_a g_a ∂²Plus_a(x, δ)/∂δ_i∂δ_j,
//
// with P = PlusJacobian and g = ∂L/∂x the ambient gradient of the
// Lagrangian L = F + λᵀc with respect to the variable. The evaluator forms
// Pᵀ ∇²L P; this class forms C (plus_curvature.h) and adds it to the
// variable's diagonal block. C does not vanish at a solution: there Pᵀg = 0,
// but the normal part of g, contracted with the manifold's curvature, stays.
//
// C is part of each block's second-order term, so g sums the blocks whose
// second-order terms the Hessian has: residual blocks with ρ′Jᵀr, objective
// terms with their gradient, constraint rows with λ_k ∇c_k, and the
// parameter-bound rows (linear: λ_k times a unit vector). A Gauss–Newton
// block (no second-order term) keeps its model J̃ᵀJ̃ in tangent space:
// adding its share of C alone, without its own Σ r_k ∇²r_k, depends on how
// the function extends off the manifold and made quaternion pose graphs
// slower (docs/algorithm.md, "The tangent Hessian").
//
// Only variables whose Plus is curved take part: a variable without a
// manifold or with a flat one (Euclidean, SubsetManifold) costs nothing and
// its Hessian entries are those the evaluator forms alone.

#ifndef PROXNLP_SRC_MANIFOLD_CURVATURE_H_
#define PROXNLP_SRC_MANIFOLD_CURVATURE_H_

#include <memory>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "block_sparse_pattern.h"
#include "plus_curvature.h"
#include "program.h"

namespace proxnlp::internal {

class ManifoldCurvature {
 public:
  // Null when no variable of `program` has a curved Plus. `blocks` are the
  // evaluator's function blocks, numbered as it numbers them, and
  // `second_order[i]` says whether block i's second-order term is in the
  // Hessian (bound blocks take part regardless).
  static std::unique_ptr<ManifoldCurvature> Create(
      const Program& program, const std::vector<const FunctionBlock*>& blocks,
      const std::vector<bool>& second_order);

  // Records block `index`'s ambient gradient of the Lagrangian with respect
  // to its curved parameters, while the evaluator has the block's values and
  // ambient Jacobians at hand: `values` its outputs (before any loss
  // correction or row scaling), `ambient_jacobians[p]` the row-major
  // Jacobian of parameter p (rows × ambient size; read for curved
  // parameters only), `multipliers` and `constraint_scales` (empty: none)
  // as the evaluator has them. Threads may record distinct blocks at once.
  void RecordBlock(int index, const double* values,
                   const double* const* ambient_jacobians,
                   const Eigen::VectorXd& multipliers,
                   const Eigen::VectorXd& constraint_scales);

  // Adds C(x_v, g_v) to the diagonal block of every curved variable v of the
  // Hessian (values of `pattern`'s matrix), g_v summed over the blocks
  // recorded at x and the bound rows. A variable whose C cannot be
  // evaluated (a failed Plus in the finite differences) gets none.
  void AddToHessian(const double* x, const Eigen::VectorXd& multipliers,
                    const BlockSparsePattern& pattern, int num_threads,
                    double* hessian_values) const;

 private:
  ManifoldCurvature() = default;

  // A curved variable: its curvature, and where its gradient comes from.
  struct CurvedVariable {
    int variable;
    const PlusCurvature* curvature;
    // Offsets into gradients_ of the blocks' shares.
    std::vector<int> shares;
    // Bound rows on the variable: constraint row and ambient coordinate.
    std::vector<std::pair<int, int>> bound_rows;
  };

  const Program* program_ = nullptr;
  std::vector<const FunctionBlock*> blocks_;
  // One PlusCurvature per distinct manifold.
  std::vector<std::unique_ptr<PlusCurvature>> curvatures_;
  std::vector<CurvedVariable> curved_;
  // Per block: first entry in share_offsets_ (−1: no curved parameter);
  // per parameter of such a block: offset of its share in gradients_ (−1:
  // not curved).
  std::vector<int> block_shares_begin_;
  std::vector<int> share_offsets_;
  // The blocks' shares of the ambient gradients, written by RecordBlock.
  std::vector<double> gradients_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_MANIFOLD_CURVATURE_H_
