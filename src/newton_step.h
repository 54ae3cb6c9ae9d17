// The pdAL Newton step at an iterate: the KKT solve with inertia
// correction, re-solved with more regularization while the step dwarfs
// the iterate, with the binding coordinates of hard bounds fixed (and the
// binding set corrected from the step), and the regularization memory
// between steps.

#ifndef PROXNLP_SRC_NEWTON_STEP_H_
#define PROXNLP_SRC_NEWTON_STEP_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "kkt_solver.h"
#include "merit_function.h"
#include "minimizer_options.h"
#include "newton_system.h"

namespace proxnlp::internal {

// The last accepted step, for the iteration log.
struct StepInfo {
  double step_size = 0.0;
  double step_norm = 0.0;
  double regularization = 0.0;
  int line_search_evaluations = 0;
  // The merit and F at the iterate minus those at the accepted point.
  double merit_decrease = 0.0;
  double cost_decrease = 0.0;
  // The merit's slope along the step at its start (≤ 0 for a descent
  // step): twice the decrease the Newton model predicts for the full step.
  double merit_slope = 0.0;
};

// Counts and time of the linear solves, for the Summary.
struct LinearSolverStatistics {
  int num_factorizations = 0;
  int num_condensed_linear_solves = 0;
  int num_full_kkt_linear_solves = 0;
  double time_in_seconds = 0.0;
};

class NewtonStep {
 public:
  using Vector = Eigen::VectorXd;

  NewtonStep(const NewtonStepOptions& options, KktSolver* kkt,
             ConstraintProjector* projector, HardBounds* bounds,
             const MeritFunction& merit, const std::vector<int>& diagonal,
             int num_constraints);

  // Solves the Newton system at `iterate` with H = `*model_hessian`, which
  // the step modifies in place (system()) and which the caller evaluates
  // again before the next Compute. Fills (dx, dλ) and step->regularization.
  // False, with `failure`, when the linear solver breaks down.
  bool Compute(const Subproblem& subproblem, const Iterate& iterate,
               Eigen::SparseMatrix<double>* model_hessian, Vector* dx,
               Vector* dlambda, StepInfo* step, std::string* failure);

  // With hard bounds: a step that does not descend along the projected path
  // is replaced by steepest descent of the merit on the free coordinates,
  // dλ = λ⁺ − λ (the line search needs descent).
  void EnsureProjectedDescent(const Subproblem& subproblem,
                              const Iterate& iterate, Vector* dx,
                              Vector* dlambda) const;

  // Factors the system of the last Compute again, for the active set
  // `active` instead of the iterate's (inertia-corrected), and solves it
  // with the right-hand sides (r_x, r_λ): for an active-set round that
  // GMRES could not solve with the step's factorisation. The new
  // factorisation replaces the kept one. False when the solver breaks down.
  bool SolveForActiveSet(const Subproblem& subproblem,
                         const std::vector<bool>& active, const Vector& r_x,
                         const Vector& r_lambda, Vector* dx, Vector* dlambda);

  // The regularization memory after an accepted step, like
  // Levenberg–Marquardt's damping (see newton_step.cc).
  void UpdateRegularizationFloor(const StepInfo& step);

  // The system of the last step, as factored: the refinement rounds and the
  // second-order corrections solve with it.
  const NewtonSystem& system() const { return system_; }
  KktSolver* kkt() const { return kkt_; }
  const LinearSolverStatistics& statistics() const { return statistics_; }

 private:
  // One solve with the binding set fixed.
  bool SolveForBindingSet(const Subproblem& subproblem, const Iterate& iterate,
                          const Vector& r_x, const Vector& r_lambda, Vector* dx,
                          Vector* dlambda, KktSolveStats* stats,
                          double* extra_regularization, std::string* failure);
  // One KKT solve, re-solved with more regularization while the step is
  // much longer than the iterate.
  bool SolveWithStepLimit(const Subproblem& subproblem, const Iterate& iterate,
                          const Eigen::SparseMatrix<double>& jacobian,
                          const Vector& r_x, const Vector& r_lambda, Vector* dx,
                          Vector* dlambda, KktSolveStats* stats,
                          double* extra_regularization, std::string* failure);
  // H ← `hessian` + `regularization` I, masked for the binding set.
  void Remask(const Eigen::SparseMatrix<double>& hessian,
              double regularization);

  const NewtonStepOptions options_;
  KktSolver* const kkt_;
  ConstraintProjector* const projector_;
  HardBounds* const bounds_;
  const MeritFunction& merit_;
  NewtonSystem system_;
  const int num_constraints_;
  // J with the rows of dense blocks scaled by their S (only with such
  // blocks).
  Eigen::SparseMatrix<double> scaled_jacobian_;
  // δ added to H before the inertia correction of the next Newton step.
  double regularization_floor_ = 0.0;
  LinearSolverStatistics statistics_;
  // Compute's workspace, kept so that a step allocates nothing once the
  // sizes are known: the residuals, the unmasked H, the first solve's
  // step and binding set, the predicted gradient of the re-solves, the
  // mask of fixed coordinates, and the r_x with those zeroed.
  Vector r_x_;
  Vector r_lambda_;
  Vector zero_shift_;
  Vector residual_multipliers_;
  Eigen::SparseMatrix<double> unmasked_hessian_;
  Vector first_dx_;
  Vector first_dlambda_;
  std::vector<int> first_binding_;
  Vector predicted_;
  Vector active_dlambda_;
  std::vector<bool> fixed_tangents_;
  Vector fixed_r_x_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_NEWTON_STEP_H_
