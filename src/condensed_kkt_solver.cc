#include "condensed_kkt_solver.h"

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cholmod_cholesky.h"
#include "condensed_matrix.h"
#include "full_kkt_fallback.h"
#include "kkt_solver_base.h"

namespace proxnlp::internal {
namespace {

// K(δ) through S(δ): the driver's hooks for the condensed system, factored
// by CHOLMOD.
class CondensedSystemSolver final : public KktSolverBase {
 public:
  CondensedSystemSolver(const KktSolverOptions& options,
                        const SparseMatrix& hessian,
                        const SparseMatrix& jacobian)
      : KktSolverBase(options, hessian, jacobian),
        pattern_(hessian, jacobian) {}

  // CHOLMOD's symbolic analysis of S; false (with `error`) when that fails.
  bool Initialize(std::string* error) {
    std::vector<int> entry_positions;
    if (!cholmod_.Analyze(n(), pattern_.column_starts(), pattern_.rows(),
                          &entry_positions)) {
      *error =
          "KktSolver: CHOLMOD's symbolic analysis of the condensed "
          "system failed.";
      return false;
    }
    pattern_.Relocate(entry_positions);
    pattern_.ReleasePattern();
    return true;
  }

 private:
  // S(0) = H + J_Aᵀ J_A / μ into CHOLMOD's value array.
  void AssembleValues(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                      const std::vector<bool>& /*active*/,
                      double /*mu*/) override {
    double* values = cholmod_.values();
    std::fill_n(values, pattern_.num_entries(), 0.0);
    pattern_.Assemble(hessian, jacobian, mask(), mu(), values);
    any_active_ = m() > 0 && mask().maxCoeff() > 0.0;
  }

  // By Haynsworth's theorem "the Cholesky factorisation of S(δ) succeeded"
  // is the inertia test. A nearly singular S with active constraints is
  // ambiguous: H may lack curvature (δ is needed), or the J_AᵀJ_A/μ term
  // may merely have swamped curvature that H has (the full system needs no
  // δ, and a δ would distort the step). Only the full LDLᵀ can tell.
  Inertia Factorize(double delta, std::string* rejection) override {
    switch (cholmod_.Factorize(delta, options().pivot_relative_tolerance)) {
      case CholmodCholesky::Factorization::kPositiveDefinite:
        return Inertia::kWanted;
      case CholmodCholesky::Factorization::kNearlySingular:
        *rejection =
            "the condensed matrix H + δI + J_Aᵀ J_A / μ is nearly singular";
        return any_active_ ? Inertia::kUndecided : Inertia::kWrong;
      case CholmodCholesky::Factorization::kNotPositiveDefinite:
        break;
    }
    *rejection =
        "the condensed matrix H + δI + J_Aᵀ J_A / μ is not positive definite";
    return Inertia::kWrong;
  }

  // z ← K(δ)⁻¹ z through the condensed system.
  bool SolveInPlace(const SparseMatrix& jacobian, Vector* z) override {
    return SolveThroughCondensedMatrix(
        jacobian, mask(), mu(),
        [this](Vector* b) { return cholmod_.SolveInPlace(b); },
        &condensed_workspace_, z);
  }

  // S(δ) grows ill-conditioned as μ shrinks (its rounding error like
  // ‖J_A‖²/μ, against K(δ)'s ‖K(δ)‖), and refinement against K(δ) may not
  // recover the accuracy lost.
  bool AcceptsRefinedStep(double residual_norm,
                          double scale) const override {
    return residual_norm <=
           options().condensed_acceptance_relative_tolerance * scale;
  }

  CondensedMatrixPattern pattern_;
  CholmodCholesky cholmod_;
  CondensedSolveWorkspace condensed_workspace_;
  // This solve has an active row.
  bool any_active_ = false;
};

}  // namespace

std::unique_ptr<KktSolver> CreateCondensedKktSolver(
    const KktSolverOptions& options, const SparseMatrix& hessian,
    const SparseMatrix& jacobian, std::string* error) {
  auto condensed =
      std::make_unique<CondensedSystemSolver>(options, hessian, jacobian);
  if (!condensed->Initialize(error)) return nullptr;
  return CreateFullKktFallbackSolver(options, hessian, jacobian,
                                     std::move(condensed));
}

}  // namespace proxnlp::internal
