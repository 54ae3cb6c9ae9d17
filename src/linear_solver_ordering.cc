#include "linear_solver_ordering.h"

#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace proxnlp::internal {
namespace {

std::string Address(const void* pointer) {
  char text[32];
  std::snprintf(text, sizeof(text), "%p", pointer);
  return text;
}

}  // namespace

bool EliminatedColumnsOfOrdering(
    const ceres::ParameterBlockOrdering& ordering, const Program& program,
    std::vector<bool>* columns, std::string* error) {
  columns->assign(program.num_tangent, false);
  const std::map<int, std::set<double*>>& groups = ordering.group_to_elements();
  if (groups.empty()) return true;
  std::unordered_map<const double*, int> variable_of;
  for (size_t v = 0; v < program.variables.size(); ++v) {
    variable_of[program.variables[v].user_values] = static_cast<int>(v);
  }
  std::unordered_set<const double*> constants;
  const std::vector<FunctionBlock>* kinds[] = {
      &program.residual_blocks, &program.constraint_blocks,
      &program.objective_terms};
  for (const std::vector<FunctionBlock>* blocks : kinds) {
    for (const FunctionBlock& block : *blocks) {
      for (const FunctionParameter& parameter : block.parameters) {
        if (parameter.variable < 0) constants.insert(parameter.constant_values);
      }
    }
  }

  std::vector<bool> eliminated(program.variables.size(), false);
  for (const double* values : groups.begin()->second) {
    const auto it = variable_of.find(values);
    if (it == variable_of.end()) {
      if (constants.count(values) > 0) continue;
      *error =
          "linear_solver_ordering names the block at " + Address(values) +
          ", which is not a parameter block of the problem.";
      return false;
    }
    eliminated[it->second] = true;
  }
  // Two eliminated blocks in one function would couple them in the
  // condensed matrix, whose eliminated part must be block-diagonal.
  for (const std::vector<FunctionBlock>* blocks : kinds) {
    for (const FunctionBlock& block : *blocks) {
      int first = -1;
      for (const FunctionParameter& parameter : block.parameters) {
        const int v = parameter.variable;
        if (v < 0 || !eliminated[v]) continue;
        if (first >= 0 && first != v) {
          *error = "linear_solver_ordering: the blocks at " +
                   Address(program.variables[first].user_values) + " and " +
                   Address(program.variables[v].user_values) +
                   " of the eliminated group (its lowest) share " +
                   block.name +
                   "; blocks eliminated together must not share a residual "
                   "block, constraint block or objective term.";
          return false;
        }
        first = v;
      }
    }
  }
  for (size_t v = 0; v < program.variables.size(); ++v) {
    if (!eliminated[v]) continue;
    const VariableBlock& variable = program.variables[v];
    for (int k = 0; k < variable.tangent_size; ++k) {
      (*columns)[variable.tangent_offset + k] = true;
    }
  }
  return true;
}

}  // namespace proxnlp::internal
