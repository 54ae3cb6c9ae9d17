// A flat, ordered view of a proxnlp::Problem, built once per Solve: the
// variable blocks with their ambient/tangent offsets in the solver's state
// vector, and every function block (residual blocks, constraint blocks,
// parameter bounds, objective terms) with the rows it owns.

#ifndef PROXNLP_SRC_PROGRAM_H_
#define PROXNLP_SRC_PROGRAM_H_

#include <memory>
#include <string>
#include <vector>

#include "ceres/cost_function.h"
#include "ceres/loss_function.h"
#include "ceres/manifold.h"
#include "proxnlp/constraint_set.h"
#include "proxnlp/second_order_function.h"

namespace proxnlp {
class Problem;
}

namespace proxnlp::internal {

class ConstraintBlock;

// A non-constant parameter block of the problem.
struct VariableBlock {
  double* user_values = nullptr;  // the user's memory, written back at the end
  int ambient_size = 0;
  int tangent_size = 0;
  int ambient_offset = 0;  // into the state vector x
  int tangent_offset = 0;  // into dx, gradients, Jacobian columns
  const ceres::Manifold* manifold = nullptr;  // null: Euclidean
};

// A parameter of a function block: a variable, or a constant read from the
// user's memory.
struct FunctionParameter {
  int variable = -1;                        // index into variables, or -1
  const double* constant_values = nullptr;  // when variable == -1
  int size = 0;                             // ambient size
};

enum class FunctionKind { kResidual, kConstraint, kBound, kObjectiveTerm };

// Where a block's second-order term Σ_k w_k ∇²c_k comes from under EXACT:
// none (Gauss–Newton: JᵀJ for residual blocks, nothing for the others), its
// own SecondOrderFunction, or finite differences of its Jacobian
// (src/finite_difference_hessian.h).
enum class SecondOrderSource { kNone, kExact, kFiniteDifferences };

// A residual block, constraint block, objective term, or the bounds of one
// variable block (c = the bounded coordinates of the variable, in a BoxSet).
struct FunctionBlock {
  FunctionKind kind = FunctionKind::kResidual;
  const ceres::CostFunction* function = nullptr;  // null for kBound
  const ceres::LossFunction* loss = nullptr;      // kResidual only
  const SecondOrderFunction* second_order = nullptr;
  SecondOrderSource second_order_source = SecondOrderSource::kNone;
  const ConstraintSet* set = nullptr;  // kConstraint and kBound
  ConstraintBlock* source = nullptr;   // kConstraint: where multipliers live
  std::vector<FunctionParameter> parameters;
  int num_rows = 0;
  // Offset of the rows in the constraint vector (kConstraint, kBound).
  int row_offset = 0;
  // kBound: the bounded ambient coordinates of parameters[0].
  std::vector<int> bounded_coordinates;
  // Where the block comes from, for messages ("constraint block #3").
  std::string name;
};

struct Program {
  std::vector<VariableBlock> variables;
  std::vector<FunctionBlock> residual_blocks;
  // Constraint blocks first, then one bound block per bounded variable;
  // rows numbered in this order.
  std::vector<FunctionBlock> constraint_blocks;
  std::vector<FunctionBlock> objective_terms;
  // Sets created for the bound blocks.
  std::vector<std::unique_ptr<ConstraintSet>> owned_sets;
  // Second-order terms created for blocks that have none of their own.
  std::vector<std::unique_ptr<SecondOrderFunction>> owned_second_order;

  int num_ambient = 0;
  int num_tangent = 0;
  int num_residuals = 0;
  int num_constraints = 0;  // rows of c, bounds included
  int num_equality_constraints = 0;
  int num_inequality_constraints = 0;  // user blocks only
  int num_bound_constraints = 0;
  int num_user_constraint_blocks = 0;
};

// Builds the program. Returns false with a message naming the block and the
// rule broken (LocalParameterization, inconsistent manifold, ...).
bool BuildProgram(Problem* problem, Program* program, std::string* error);

// Copies the variables' user values into x (size num_ambient) and back.
void GatherState(const Program& program, double* x);
void ScatterState(const Program& program, const double* x);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_PROGRAM_H_
