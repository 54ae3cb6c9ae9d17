#include "program.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "ceres/problem.h"
#include "problem_impl.h"
#include "proxnlp/problem.h"

namespace proxnlp::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Ceres stores "no bound" as ±std::numeric_limits<double>::max().
double NormalizeBound(double bound) {
  if (bound >= std::numeric_limits<double>::max()) return kInfinity;
  if (bound <= -std::numeric_limits<double>::max()) return -kInfinity;
  return bound;
}

class ProgramBuilder {
 public:
  ProgramBuilder(Problem* problem, Program* program)
      : problem_(problem),
        objective_(problem->objective()),
        program_(program) {}

  bool Build(std::string* error) {
    std::vector<ceres::ResidualBlockId> residual_ids;
    objective_->GetResidualBlocks(&residual_ids);
    // A FunctionBlock is large: growing the vector would move every one
    // built so far, each time (a bundle adjustment has 10⁵ of them).
    program_->residual_blocks.reserve(residual_ids.size());
    std::vector<double*> blocks;
    // Variables are numbered by first appearance: residual blocks in
    // insertion order, then constraint blocks, then objective terms.
    for (size_t i = 0; i < residual_ids.size(); ++i) {
      blocks.clear();
      objective_->GetParameterBlocksForResidualBlock(residual_ids[i], &blocks);
      FunctionBlock block;
      block.kind = FunctionKind::kResidual;
      block.function =
          objective_->GetCostFunctionForResidualBlock(residual_ids[i]);
      block.loss = objective_->GetLossFunctionForResidualBlock(residual_ids[i]);
      block.name = "residual block #" + std::to_string(i + 1);
      if (!AddParameters(blocks, &block, error)) return false;
      block.num_rows = block.function->num_residuals();
      program_->num_residuals += block.num_rows;
      program_->residual_blocks.push_back(std::move(block));
    }
    const ProblemImpl& impl = ProblemAccess::Impl(*problem_);
    int row = 0;
    for (size_t i = 0; i < impl.constraint_blocks().size(); ++i) {
      ConstraintBlock* source = impl.constraint_blocks()[i].get();
      FunctionBlock block;
      block.kind = FunctionKind::kConstraint;
      block.function = source->function();
      block.set = source->set();
      block.source = source;
      block.name = "constraint block #" + std::to_string(i + 1) + " (" +
                   source->set()->Name() + ")";
      if (!AddParameters(source->parameter_blocks(), &block, error)) {
        return false;
      }
      block.num_rows = source->num_outputs();
      block.row_offset = row;
      row += block.num_rows;
      if (block.set->IsEquality()) {
        program_->num_equality_constraints += block.num_rows;
      } else {
        program_->num_inequality_constraints += block.num_rows;
      }
      program_->constraint_blocks.push_back(std::move(block));
    }
    program_->num_user_constraint_blocks =
        static_cast<int>(program_->constraint_blocks.size());
    for (size_t i = 0; i < impl.objective_terms().size(); ++i) {
      const ObjectiveTerm& term = *impl.objective_terms()[i];
      FunctionBlock block;
      block.kind = FunctionKind::kObjectiveTerm;
      block.function = term.function();
      block.name = "objective term #" + std::to_string(i + 1);
      if (!AddParameters(term.parameter_blocks(), &block, error)) return false;
      block.num_rows = 1;
      program_->objective_terms.push_back(std::move(block));
    }
    for (size_t v = 0; v < program_->variables.size(); ++v) {
      AddBounds(static_cast<int>(v), &row, error);
    }
    if (!error->empty()) return false;
    if (program_->variables.empty()) {
      // Nothing to solve for: reporting CONVERGENCE would claim that the
      // constraints hold without having checked them.
      *error =
          index_of_.empty()
              ? "the problem is empty: no residual block, constraint block or "
                "objective term uses a parameter block"
              : "the problem has no variables (all " +
                    std::to_string(index_of_.size()) +
                    " parameter blocks are constant)";
      return false;
    }
    program_->num_constraints = row;
    for (FunctionBlock* block : AllBlocks()) {
      block->second_order =
          dynamic_cast<const SecondOrderFunction*>(block->function);
      if (block->second_order != nullptr) {
        block->second_order_source = SecondOrderSource::kExact;
      }
    }
    return true;
  }

 private:
  std::vector<FunctionBlock*> AllBlocks() {
    std::vector<FunctionBlock*> all;
    for (auto* list : {&program_->residual_blocks, &program_->constraint_blocks,
                       &program_->objective_terms}) {
      for (FunctionBlock& block : *list) all.push_back(&block);
    }
    return all;
  }

  bool AddParameters(const std::vector<double*>& blocks, FunctionBlock* block,
                     std::string* error) {
    for (double* values : blocks) {
      if (!objective_->HasParameterBlock(values)) {
        *error = block->name +
                 ": a parameter block was removed from the ceres::Problem "
                 "after the block was added";
        return false;
      }
      FunctionParameter parameter;
      parameter.size = objective_->ParameterBlockSize(values);
      int variable = -1;
      if (!VariableIndex(values, block->name, &variable, error)) {
        *error = block->name + ": " + *error;
        return false;
      }
      parameter.variable = variable;
      if (variable < 0) parameter.constant_values = values;
      block->parameters.push_back(parameter);
    }
    return true;
  }

  // Finds or creates the variable for `values`; -1 for a constant block.
  bool VariableIndex(double* values, const std::string& user, int* index,
                     std::string* error) {
    auto found = index_of_.find(values);
    if (found != index_of_.end()) {
      *index = found->second;
      return true;
    }
    const int ambient_size = objective_->ParameterBlockSize(values);
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
    if (objective_->HasParameterization(values)) {
#pragma GCC diagnostic pop
      *error = "its parameter block of size " + std::to_string(ambient_size) +
               " uses a deprecated ceres::LocalParameterization, which "
               "proxnlp does not accept (Ceres 2.1 cannot compute Minus "
               "for it); use the equivalent ceres::Manifold";
      return false;
    }
    // A NaN or ±∞ start value would reach the user's functions and the
    // linear algebra; a constant block's value is read by the functions the
    // same way, so the rule holds for it too.
    for (int k = 0; k < ambient_size; ++k) {
      if (!std::isfinite(values[k])) {
        std::ostringstream message;
        message << "its parameter block of size " << ambient_size
                << " has the non-finite value " << values[k]
                << " at coordinate " << k
                << " (the start point must be finite)";
        *error = message.str();
        return false;
      }
    }
    const int tangent_size = objective_->ParameterBlockTangentSize(values);
    if (objective_->IsParameterBlockConstant(values) || tangent_size == 0) {
      index_of_[values] = -1;
      *index = -1;
      return true;
    }
    VariableBlock variable;
    variable.user_values = values;
    variable.ambient_size = ambient_size;
    variable.tangent_size = tangent_size;
    variable.ambient_offset = program_->num_ambient;
    variable.tangent_offset = program_->num_tangent;
    variable.manifold = objective_->GetManifold(values);
    program_->num_ambient += ambient_size;
    program_->num_tangent += tangent_size;
    *index = static_cast<int>(program_->variables.size());
    index_of_[values] = *index;
    program_->variables.push_back(variable);
    first_user_.push_back(user);
    return true;
  }

  void AddBounds(int v, int* row, std::string* error) {
    const VariableBlock& variable = program_->variables[v];
    std::vector<double> lower, upper;
    FunctionBlock block;
    for (int k = 0; k < variable.ambient_size; ++k) {
      const double lo = NormalizeBound(
          objective_->GetParameterLowerBound(variable.user_values, k));
      const double hi = NormalizeBound(
          objective_->GetParameterUpperBound(variable.user_values, k));
      if (lo == -kInfinity && hi == kInfinity) continue;
      if (!(lo <= hi)) {
        if (error->empty()) {
          std::ostringstream message;
          message << "the parameter block of size " << variable.ambient_size
                  << " first used by " << first_user_[v] << " has lower bound "
                  << lo << " > upper bound " << hi << " at coordinate " << k;
          *error = message.str();
        }
        return;
      }
      block.bounded_coordinates.push_back(k);
      lower.push_back(lo);
      upper.push_back(hi);
    }
    if (block.bounded_coordinates.empty()) return;
    block.kind = FunctionKind::kBound;
    program_->owned_sets.push_back(
        std::make_unique<BoxSet>(std::move(lower), std::move(upper)));
    block.set = program_->owned_sets.back().get();
    FunctionParameter parameter;
    parameter.variable = v;
    parameter.size = variable.ambient_size;
    block.parameters.push_back(parameter);
    block.num_rows = static_cast<int>(block.bounded_coordinates.size());
    block.row_offset = *row;
    block.name = "bounds of variable #" + std::to_string(v + 1);
    *row += block.num_rows;
    program_->num_bound_constraints += block.num_rows;
    program_->constraint_blocks.push_back(std::move(block));
  }

  Problem* problem_;
  ceres::Problem* objective_;
  Program* program_;
  std::unordered_map<const double*, int> index_of_;
  // Per variable: the first block that uses it, for messages.
  std::vector<std::string> first_user_;
};

}  // namespace

bool BuildProgram(Problem* problem, Program* program, std::string* error) {
  error->clear();
  return ProgramBuilder(problem, program).Build(error);
}

void GatherState(const Program& program, double* x) {
  for (const VariableBlock& variable : program.variables) {
    std::copy(variable.user_values,
              variable.user_values + variable.ambient_size,
              x + variable.ambient_offset);
  }
}

void ScatterState(const Program& program, const double* x) {
  for (const VariableBlock& variable : program.variables) {
    std::copy(x + variable.ambient_offset,
              x + variable.ambient_offset + variable.ambient_size,
              variable.user_values);
  }
}

}  // namespace proxnlp::internal
