#include "solve_structure.h"

#include <typeinfo>

#include "proxnlp/constraint_set.h"

namespace proxnlp::internal {
namespace {

const std::type_info* ManifoldType(const ceres::Manifold* manifold) {
  return manifold == nullptr ? nullptr : &typeid(*manifold);
}

bool SameParameters(const std::vector<FunctionParameter>& a,
                    const std::vector<FunctionParameter>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k].variable != b[k].variable ||
        a[k].constant_values != b[k].constant_values ||
        a[k].size != b[k].size) {
      return false;
    }
  }
  return true;
}

// Bound blocks own their BoxSet (a new one per Program): compared by value.
bool SameBounds(const ConstraintSet* a, const ConstraintSet* b) {
  const auto* box_a = dynamic_cast<const BoxSet*>(a);
  const auto* box_b = dynamic_cast<const BoxSet*>(b);
  return box_a != nullptr && box_b != nullptr &&
         box_a->lower() == box_b->lower() && box_a->upper() == box_b->upper();
}

bool SameBlock(const FunctionBlock& a, const FunctionBlock& b) {
  if (a.kind != b.kind || a.function != b.function || a.loss != b.loss ||
      a.second_order_source != b.second_order_source ||
      a.source != b.source || a.num_rows != b.num_rows ||
      a.row_offset != b.row_offset ||
      a.bounded_coordinates != b.bounded_coordinates || a.name != b.name ||
      !SameParameters(a.parameters, b.parameters)) {
    return false;
  }
  // A block's own second-order function is the function itself; one the
  // program made (finite differences) is new in every Program.
  if (a.second_order_source == SecondOrderSource::kExact &&
      a.second_order != b.second_order) {
    return false;
  }
  if (a.kind == FunctionKind::kBound) return SameBounds(a.set, b.set);
  return a.set == b.set;
}

bool SameBlocks(const std::vector<FunctionBlock>& a,
                const std::vector<FunctionBlock>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    if (!SameBlock(a[k], b[k])) return false;
  }
  return true;
}

}  // namespace

SolveStructure::SolveStructure(Program&& built) : program(std::move(built)) {
  for (const VariableBlock& variable : program.variables) {
    manifold_types.push_back(ManifoldType(variable.manifold));
  }
}

bool SolveStructure::Serves(const Program& fresh) const {
  const Program& cached = program;
  if (cached.num_ambient != fresh.num_ambient ||
      cached.num_tangent != fresh.num_tangent ||
      cached.num_residuals != fresh.num_residuals ||
      cached.num_constraints != fresh.num_constraints ||
      cached.variables.size() != fresh.variables.size()) {
    return false;
  }
  for (size_t k = 0; k < cached.variables.size(); ++k) {
    const VariableBlock& a = cached.variables[k];
    const VariableBlock& b = fresh.variables[k];
    if (a.user_values != b.user_values || a.ambient_size != b.ambient_size ||
        a.tangent_size != b.tangent_size ||
        a.ambient_offset != b.ambient_offset ||
        a.tangent_offset != b.tangent_offset ||
        a.manifold != b.manifold ||
        (b.manifold != nullptr && *manifold_types[k] != typeid(*b.manifold))) {
      return false;
    }
  }
  return SameBlocks(cached.residual_blocks, fresh.residual_blocks) &&
         SameBlocks(cached.constraint_blocks, fresh.constraint_blocks) &&
         SameBlocks(cached.objective_terms, fresh.objective_terms);
}

bool SameEvaluatorOptions(const EvaluatorOptions& a,
                          const EvaluatorOptions& b) {
  return a.hessian_approximation == b.hessian_approximation &&
         a.num_threads == b.num_threads && a.dense_hessian == b.dense_hessian;
}

bool SameKktSolverOptions(const KktSolverOptions& a,
                          const KktSolverOptions& b) {
  return a.type == b.type && a.min_regularization == b.min_regularization &&
         a.max_regularization == b.max_regularization &&
         a.regularization_increase_factor == b.regularization_increase_factor &&
         a.first_regularization_increase_factor ==
             b.first_regularization_increase_factor &&
         a.pivot_relative_tolerance == b.pivot_relative_tolerance &&
         a.max_num_refinement_steps == b.max_num_refinement_steps &&
         a.refinement_relative_tolerance == b.refinement_relative_tolerance &&
         a.condensed_acceptance_relative_tolerance ==
             b.condensed_acceptance_relative_tolerance &&
         a.eliminated_columns == b.eliminated_columns;
}

}  // namespace proxnlp::internal
