// The storage behind proxnlp::Problem: the wrapped ceres::Problem, the
// constraint blocks and objective terms, ownership, and recorded misuses.

#ifndef PROXNLP_SRC_PROBLEM_IMPL_H_
#define PROXNLP_SRC_PROBLEM_IMPL_H_

#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "ceres/cost_function.h"
#include "ceres/problem.h"
#include "proxnlp/constraint_set.h"
#include "proxnlp/problem.h"

namespace proxnlp::internal {

struct SolveStructure;

// c(x) ∈ set, with its multipliers (the warm start before Solve, the result
// after).
class ConstraintBlock {
 public:
  ConstraintBlock(ceres::CostFunction* function, ConstraintSet* set,
                  std::vector<double*> parameter_blocks)
      : function_(function),
        set_(set),
        parameter_blocks_(std::move(parameter_blocks)),
        multipliers_(function->num_residuals(), 0.0) {}

  const ceres::CostFunction* function() const { return function_; }
  const ConstraintSet* set() const { return set_; }
  const std::vector<double*>& parameter_blocks() const {
    return parameter_blocks_;
  }
  int num_outputs() const { return function_->num_residuals(); }
  std::vector<double>& multipliers() { return multipliers_; }
  const std::vector<double>& multipliers() const { return multipliers_; }

  // The misuse of the last SetMultipliers call on this block, empty when it
  // was valid. Kept here, not with the Add* misuses, so that a corrected
  // call clears it: a rejected warm start is an error of that call, not of
  // the problem's structure.
  const std::string& multiplier_error() const { return multiplier_error_; }
  void set_multiplier_error(std::string error) {
    multiplier_error_ = std::move(error);
  }

 private:
  ceres::CostFunction* function_;
  ConstraintSet* set_;
  std::vector<double*> parameter_blocks_;
  std::vector<double> multipliers_;
  std::string multiplier_error_;
};

// g(x), a scalar added to F.
class ObjectiveTerm {
 public:
  ObjectiveTerm(ceres::CostFunction* function,
                std::vector<double*> parameter_blocks)
      : function_(function), parameter_blocks_(std::move(parameter_blocks)) {}

  const ceres::CostFunction* function() const { return function_; }
  const std::vector<double*>& parameter_blocks() const {
    return parameter_blocks_;
  }

 private:
  ceres::CostFunction* function_;
  std::vector<double*> parameter_blocks_;
};

class ProblemImpl {
 public:
  ProblemImpl(ceres::Problem* borrowed, const Problem::Options& options);
  ~ProblemImpl();

  ceres::Problem* objective() { return objective_; }
  const ceres::Problem* objective() const { return objective_; }

  ConstraintBlock* AddConstraintBlock(ceres::CostFunction* function,
                                      ConstraintSet* set, bool owns_set,
                                      const std::vector<double*>& blocks);
  ObjectiveTerm* AddObjectiveTerm(ceres::CostFunction* function,
                                  const std::vector<double*>& blocks);

  // Whether sets passed by the user (not the shorthands' own) are owned.
  bool owns_user_sets() const {
    return options_.constraint_set_ownership == ceres::TAKE_OWNERSHIP;
  }

  // Null when `id` is not a block of this problem.
  ConstraintBlock* FindConstraintBlock(ConstraintBlockId id) const;

  const std::vector<std::unique_ptr<ConstraintBlock>>& constraint_blocks()
      const {
    return constraint_blocks_;
  }
  const std::vector<std::unique_ptr<ObjectiveTerm>>& objective_terms() const {
    return objective_terms_;
  }

  // Records a misuse: logged now, reported by IsValid and by Solve.
  void RecordError(const std::string& error);
  const std::vector<std::string>& errors() const { return errors_; }

  // What the last Solve built from this problem's structure
  // (solve_structure.h), for the next Solve to reuse or replace. A cache:
  // it changes no answer, so a const Problem may update it.
  std::unique_ptr<SolveStructure>& solve_structure() const {
    return solve_structure_;
  }

  // SetMultipliers: sets the block's multipliers, or records why they are
  // rejected (the block's previous multipliers are kept). A rejected call
  // is reported by IsValid and Solve until a valid call replaces it: on
  // the same block, or, for an id that is not a block of this problem, on
  // any block.
  void SetMultipliers(ConstraintBlockId id,
                      const std::vector<double>& multipliers);
  // The Add* misuses, then the pending SetMultipliers misuses, one each.
  std::vector<std::string> AllErrors() const;

 private:
  // Checks the parameter blocks of a new block against `function` and
  // objective(); registers blocks not yet known. False (with `error`) on a
  // rule broken; then objective() is left unchanged.
  bool CheckAndRegisterParameterBlocks(const ceres::CostFunction& function,
                                       const std::vector<double*>& blocks,
                                       std::string* error);
  void TakeFunction(ceres::CostFunction* function);
  void TakeSet(ConstraintSet* set, bool owns_set);

  std::unique_ptr<ceres::Problem> owned_objective_;
  ceres::Problem* objective_;
  Problem::Options options_;
  std::vector<std::unique_ptr<ConstraintBlock>> constraint_blocks_;
  std::vector<std::unique_ptr<ObjectiveTerm>> objective_terms_;
  std::unordered_set<ConstraintBlock*> constraint_block_set_;
  // Owned objects; sets so that an object shared by several blocks is
  // deleted once.
  std::unordered_set<ceres::CostFunction*> owned_functions_;
  std::unordered_set<ConstraintSet*> owned_sets_;
  std::vector<std::string> errors_;
  // A SetMultipliers call with an id that is not a block of this problem,
  // until the next valid SetMultipliers call.
  std::string unknown_id_multiplier_error_;
  // Add* calls so far, accepted or not: blocks are named by call number
  // (from 1) in messages, which is what the user can find in their code.
  int num_constraint_block_calls_ = 0;
  int num_objective_term_calls_ = 0;
  // Refers to the blocks above; the destructor resets it first.
  mutable std::unique_ptr<SolveStructure> solve_structure_;
};

// The solver's way to the storage of a Problem, which the public class
// keeps private.
class ProblemAccess {
 public:
  static const ProblemImpl& Impl(const Problem& problem) {
    return *problem.impl_;
  }
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_PROBLEM_IMPL_H_
