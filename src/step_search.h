// The search along a Newton step: Armijo backtracking on the pdAL merit
// (nonmonotone, over the last iterations of the subproblem), along the
// second-order-corrected path when the full step fails, projected onto the
// box of hard bounds; and the retreat to a point whose derivatives evaluate
// when the accepted one's do not.

#ifndef PROXNLP_SRC_STEP_SEARCH_H_
#define PROXNLP_SRC_STEP_SEARCH_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "evaluator.h"
#include "merit_function.h"
#include "minimizer_options.h"
#include "newton_step.h"

namespace proxnlp::internal {

class StepSearch {
 public:
  using Vector = Eigen::VectorXd;

  StepSearch(const StepSearchOptions& options, Evaluator* evaluator,
             const MeritFunction& merit);

  // The merit changed with μ or λ_e: the nonmonotone memory and the
  // monotone switch start again.
  void StartSubproblem();

  // Searches from `iterate` (constraints c, evaluated by the evaluator)
  // along (dx, dλ). On success trial_x() and trial_lambda() hold the
  // accepted point and `step` its size, norm and evaluations. False, with
  // `failure`, when no trial point evaluates.
  bool Search(const NewtonStep& newton, const Subproblem& subproblem,
              const Iterate& iterate, const Vector& c, const Vector& dx,
              const Vector& dlambda, StepInfo* step, std::string* failure);
  const Vector& trial_x() const { return trial_x_; }
  const Vector& trial_lambda() const { return trial_lambda_; }

  // The derivatives failed at the point the search accepted (whose values
  // did evaluate): tries shorter steps from (x_old, λ_old), then x_old
  // itself, until the derivatives evaluate, leaving the evaluator there and
  // the point in (x, λ). A function that fails only now and then is then
  // stepped around instead of ending the solve; a point that never
  // evaluates is never accepted. False when nothing evaluates.
  bool Retreat(const Vector& x_old, const Vector& lambda_old, const Vector& dx,
               const Vector& dlambda, StepInfo* step, Vector* x, Vector* lambda,
               std::string* error);

  // The rest of the solve (until the next subproblem) uses the monotone
  // test.
  void UseMonotoneTest() { monotone_ = true; }

  int num_evaluations() const { return num_evaluations_; }

 private:
  // The second-order correction (d, dλ_d) of the full step dx, from the
  // constraints c_full at its end: J d − μ dλ_d = −(c_full − c − J dx) on
  // the active rows, H d + J_Aᵀ dλ_d = 0, solved with the step's
  // factorisation. False when there is nothing to correct or the
  // correction is longer than the step (the quadratic model of c along dx
  // then says nothing about the full step).
  bool ComputeSecondOrderCorrection(const NewtonStep& newton,
                                    const Subproblem& subproblem,
                                    const Iterate& iterate, const Vector& c,
                                    const Vector& c_full, const Vector& dx,
                                    Vector* correction,
                                    Vector* correction_dlambda);
  // Remembers the merit at the start of a search for the nonmonotone test.
  void Remember(double merit);

  const StepSearchOptions options_;
  Evaluator* const evaluator_;
  const MeritFunction& merit_;
  Vector trial_x_;
  Vector trial_lambda_;
  // Merits at the last nonmonotone_memory iterations of the current
  // subproblem, a ring (so that remembering one allocates nothing): the
  // first num_recent_merits_ entries are used, oldest_recent_merit_ is the
  // next to be replaced once it is full.
  std::vector<double> recent_merits_;
  int oldest_recent_merit_ = 0;
  int num_recent_merits_ = 0;
  // Workspace of Search and ComputeSecondOrderCorrection, kept so that an
  // iteration allocates nothing once the sizes are known: the constraints
  // at the trial, the path's correction (when has_correction_) and one
  // more bend's, the step along the path, and the correction's system.
  Vector c_trial_;
  Vector correction_;
  Vector correction_dlambda_;
  bool has_correction_ = false;
  Vector more_;
  Vector more_dlambda_;
  Vector scaled_step_;
  Vector linearization_error_;
  Vector correction_r_lambda_;
  Vector zero_r_x_;
  // The rest of the current subproblem uses the monotone test.
  bool monotone_ = false;
  int num_evaluations_ = 0;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_STEP_SEARCH_H_
