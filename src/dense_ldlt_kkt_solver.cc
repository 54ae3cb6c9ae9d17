#include "dense_ldlt_kkt_solver.h"

#include <memory>
#include <string>
#include <vector>

#include "Eigen/Cholesky"
#include "Eigen/Core"
#include "dense_ldlt.h"
#include "kkt_solver_base.h"
#include "pivot_inertia.h"

namespace proxnlp::internal {
namespace {

// Assembles the dense (n+m)² K and factors it with DenseLdlt, which pivots
// on the largest remaining diagonal entry (1×1 pivots only); by Sylvester's
// law of inertia the signs of D are the inertia of K(δ) whenever the
// factorisation exists.
class DenseLdltKktSolver final : public KktSolverBase {
 public:
  DenseLdltKktSolver(const KktSolverOptions& options,
                     const SparseMatrix& hessian, const SparseMatrix& jacobian)
      : KktSolverBase(options, hessian, jacobian),
        inertia_(n(), m()),
        matrix_(Eigen::MatrixXd::Zero(n() + m(), n() + m())),
        ldlt_(n() + m()) {}

 private:
  void AssembleValues(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                      const std::vector<bool>& active, double mu) override {
    // Only the lower triangle is read by the factorisation. The
    // patterns are fixed, so the entries outside them stay zero from the
    // construction and only those inside are written; the primal diagonal,
    // which Factorize overwrites, is cleared first.
    matrix_.diagonal().head(n()).setZero();
    for (int j = 0; j < n(); ++j) {
      for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
        matrix_(it.row(), j) = it.value();
      }
      for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
        matrix_(n() + it.row(), j) = active[it.row()] ? it.value() : 0.0;
      }
    }
    matrix_.diagonal().tail(m()).setConstant(-mu);
    inertia_.PrepareScalesFromDense(matrix_);
  }

  Inertia Factorize(double delta, std::string* rejection) override {
    if (!FactorizeWithPivots(delta)) {
      *rejection = "the factorisation broke down (zero pivot)";
      return Inertia::kWrong;
    }
    return inertia_.HasWantedInertia(delta, mu(), pivots_,
                                     options().pivot_relative_tolerance,
                                     rejection)
               ? Inertia::kWanted
               : Inertia::kWrong;
  }

  // Factors K(δ) and fills pivots_, the pivots D in the order of K's rows;
  // false when the factorisation broke down.
  bool FactorizeWithPivots(double delta) {
    matrix_.diagonal().head(n()) = inertia_.hessian_diagonal().array() + delta;
    condensed_ = false;
    if (ldlt_.Factorize(matrix_)) {
      pivots_ = ldlt_.pivots();
      return true;
    }
    // The LDLᵀ pivots on the largest diagonal entry, 1×1 only, so it
    // can eliminate H's null direction before the constraint rows that
    // make K regular, and break down on a zero pivot although K has the
    // right inertia (H singular, positive definite on J's null space).
    // K has the right inertia exactly when the condensed matrix
    // S = H + δI + J_AᵀJ_A/μ is positive definite (the −μI block is
    // regular), which Cholesky decides; its pivots then stand for K's.
    if (m() == 0 || !(mu() > 0.0)) return false;
    const auto j_a = matrix_.bottomLeftCorner(m(), n());
    Eigen::MatrixXd condensed =
        matrix_.topLeftCorner(n(), n()).selfadjointView<Eigen::Lower>();
    condensed.noalias() += j_a.transpose() * j_a / mu();
    llt_.compute(condensed);
    if (llt_.info() != Eigen::Success) return false;
    pivots_.resize(n() + m());
    pivots_.head(n()) =
        Eigen::MatrixXd(llt_.matrixL()).diagonal().array().square();
    pivots_.tail(m()).setConstant(-mu());
    condensed_ = true;
    return true;
  }

  bool SolveInPlace(const SparseMatrix& /*jacobian*/, Vector* b) override {
    if (!condensed_) {
      ldlt_.SolveInPlace(b);
      return true;
    }
    // K z = b through S: S z_x = b_x + J_Aᵀ b_λ/μ, z_λ = (J_A z_x − b_λ)/μ.
    const auto j_a = matrix_.bottomLeftCorner(m(), n());
    const Vector b_lambda = b->tail(m());
    Vector z_x = b->head(n());
    z_x.noalias() += j_a.transpose() * b_lambda / mu();
    z_x = llt_.solve(z_x);
    b->tail(m()) = (j_a * z_x - b_lambda) / mu();
    b->head(n()) = z_x;
    return true;
  }

  PivotInertia inertia_;
  Eigen::MatrixXd matrix_;
  DenseLdlt ldlt_;
  // Fallback when the LDLᵀ breaks down: the Cholesky factor of S, used
  // when condensed_.
  Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> llt_;
  bool condensed_ = false;
  Vector pivots_;
};

}  // namespace

std::unique_ptr<KktSolver> CreateDenseLdltKktSolver(
    const KktSolverOptions& options, const SparseMatrix& hessian,
    const SparseMatrix& jacobian) {
  return std::make_unique<DenseLdltKktSolver>(options, hessian, jacobian);
}

}  // namespace proxnlp::internal
