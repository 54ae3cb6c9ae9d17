/// \file
/// proxnlp: a ceres::Problem with constraint blocks and objective terms.

#ifndef PROXNLP_PROBLEM_H_
#define PROXNLP_PROBLEM_H_

#include <memory>
#include <string>
#include <vector>

#include "ceres/cost_function.h"
#include "ceres/problem.h"
#include "ceres/types.h"
#include "proxnlp/constraint_set.h"

namespace proxnlp {

namespace internal {
class ConstraintBlock;
class ObjectiveTerm;
class ProblemAccess;
class ProblemImpl;
}  // namespace internal

/// Opaque handle to a constraint block; nullptr when AddConstraintBlock
/// rejected the block.
using ConstraintBlockId = internal::ConstraintBlock*;
/// Opaque handle to an objective term; nullptr when AddObjectiveTerm rejected
/// the term.
using ObjectiveTermId = internal::ObjectiveTerm*;

/// A ceres::Problem with constraint blocks and objective terms: the problem
///
/// \code{.unparsed}
///   minimize    F(x) = Σ_i ½ ρ_i(‖r_i(x)‖²) + Σ_j g_j(x)
///   subject to  c_b(x) ∈ C_b   for every constraint block b,
/// \endcode
///
/// where the residual blocks r_i, the manifolds, the parameter bounds and the
/// constant blocks are those of a ceres::Problem (objective()).
///
/// Ownership: the functions and sets given to Add* are owned by the Problem
/// (deleted by its destructor, each object once even when shared) unless
/// Options says DO_NOT_TAKE_OWNERSHIP. A borrowed ceres::Problem is never
/// deleted. Rejected blocks are owned like accepted ones, so that a misuse
/// never leaks.
///
/// Misuse (null function or set, wrong number of parameter blocks, a block
/// size that disagrees with objective(), a set that does not fit the number of
/// outputs, ...) does not abort: the Add* call returns nullptr, logs the
/// reason, and Solve returns FAILURE with that message.
class Problem {
 public:
  /// What the Problem owns.
  struct Options {
    /// Ownership of the ceres::CostFunctions passed to AddConstraintBlock and
    /// AddObjectiveTerm.
    ceres::Ownership function_ownership = ceres::TAKE_OWNERSHIP;
    /// Ownership of the ConstraintSets passed to AddConstraintBlock (the
    /// shorthand forms create their sets and always own them).
    ceres::Ownership constraint_set_ownership = ceres::TAKE_OWNERSHIP;
  };

  /// Owns an empty ceres::Problem with default options.
  Problem();
  /// Owns an empty ceres::Problem with default options; `options` says what
  /// else it owns.
  explicit Problem(const Options& options);
  /// Borrows `objective`; the caller keeps ownership and must keep it alive
  /// for the lifetime of this Problem.
  explicit Problem(ceres::Problem* objective);
  /// Borrows `objective` as above; `options` says what else it owns.
  Problem(ceres::Problem* objective, const Options& options);
  /// Deletes what it owns (see the ownership rules above).
  ~Problem();

  /// Not copyable: it owns its blocks and may own the ceres::Problem.
  Problem(const Problem&) = delete;
  /// Not copyable: it owns its blocks and may own the ceres::Problem.
  Problem& operator=(const Problem&) = delete;

  /// The least-squares part: residual blocks, manifolds, bounds, constant
  /// blocks. Parameter blocks first seen in a constraint block or objective
  /// term are added here, so SetManifold, SetParameterBlockConstant and
  /// SetParameter{Lower,Upper}Bound work on them as usual.
  ceres::Problem* objective();
  /// The least-squares part, read-only.
  const ceres::Problem* objective() const;

  /// Adds the constraint c(x) ∈ set, where c is `function`'s residual vector
  /// evaluated at `parameter_blocks`. Returns the block's id, or nullptr when
  /// the block is rejected (see IsValid).
  ConstraintBlockId AddConstraintBlock(
      ceres::CostFunction* function, ConstraintSet* set,
      const std::vector<double*>& parameter_blocks);
  /// The same, with the parameter blocks as arguments:
  /// `AddConstraintBlock(function, set, x, y)`.
  template <typename... Ts>
  ConstraintBlockId AddConstraintBlock(ceres::CostFunction* function,
                                       ConstraintSet* set, double* x0,
                                       Ts*... xs) {
    return AddConstraintBlock(function, set, std::vector<double*>{x0, xs...});
  }

  /// Adds the constraint c(x) = 0 (an EqualitySet, owned by the Problem).
  ConstraintBlockId AddEqualityConstraintBlock(
      ceres::CostFunction* function,
      const std::vector<double*>& parameter_blocks);
  /// The same, with the parameter blocks as arguments:
  /// `AddEqualityConstraintBlock(function, x, y)`.
  template <typename... Ts>
  ConstraintBlockId AddEqualityConstraintBlock(ceres::CostFunction* function,
                                               double* x0, Ts*... xs) {
    return AddEqualityConstraintBlock(function,
                                      std::vector<double*>{x0, xs...});
  }

  /// Adds the constraint c(x) ≤ 0 componentwise (a NegativeOrthantSet, owned
  /// by the Problem).
  ConstraintBlockId AddInequalityConstraintBlock(
      ceres::CostFunction* function,
      const std::vector<double*>& parameter_blocks);
  /// The same, with the parameter blocks as arguments:
  /// `AddInequalityConstraintBlock(function, x, y)`.
  template <typename... Ts>
  ConstraintBlockId AddInequalityConstraintBlock(ceres::CostFunction* function,
                                                 double* x0, Ts*... xs) {
    return AddInequalityConstraintBlock(function,
                                        std::vector<double*>{x0, xs...});
  }

  /// Adds g(x) to F as is (not squared). function->num_residuals() must be 1.
  ObjectiveTermId AddObjectiveTerm(
      ceres::CostFunction* function,
      const std::vector<double*>& parameter_blocks);
  /// The same, with the parameter blocks as arguments:
  /// `AddObjectiveTerm(function, x, y)`.
  template <typename... Ts>
  ObjectiveTermId AddObjectiveTerm(ceres::CostFunction* function, double* x0,
                                   Ts*... xs) {
    return AddObjectiveTerm(function, std::vector<double*>{x0, xs...});
  }

  /// Lagrange multipliers of a block, one per output. Sign convention: the
  /// Lagrangian is F(x) + Σ_b λ_bᵀ c_b(x), so at a solution λ ≥ 0 for
  /// c(x) ≤ 0, λ ≤ 0 on an active lower bound of a BoxSet and λ ≥ 0 on an
  /// active upper bound. Written by Solve; zero before. Returns an empty
  /// vector for an unknown or rejected id.
  std::vector<double> GetMultipliers(ConstraintBlockId id) const;
  /// Sets the multipliers used to start the next Solve (warm start). A vector
  /// of the wrong size or with non-finite entries is rejected (the block
  /// keeps its multipliers) and makes IsValid and Solve fail, naming the
  /// block and the rule, until a valid call on the same block replaces it;
  /// an id that is not a block of this problem does so until the next valid
  /// SetMultipliers call. Unlike the Add* misuses, this one can be
  /// corrected.
  void SetMultipliers(ConstraintBlockId id,
                      const std::vector<double>& multipliers);

  /// Number of accepted constraint blocks.
  int NumConstraintBlocks() const;
  /// Total number of outputs of the accepted constraint blocks.
  int NumConstraints() const;
  /// Number of accepted objective terms.
  int NumObjectiveTerms() const;

  /// False if a misuse was recorded (and, for SetMultipliers, not yet
  /// corrected); `error` then says which block broke which rule (all
  /// recorded misuses, one per line).
  bool IsValid(std::string* error) const;

 private:
  friend class internal::ProblemAccess;
  std::unique_ptr<internal::ProblemImpl> impl_;
};

}  // namespace proxnlp

#endif  // PROXNLP_PROBLEM_H_
