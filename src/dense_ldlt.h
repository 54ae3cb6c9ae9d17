// A dense symmetric LDLᵀ factorisation with 1×1 diagonal pivots, for the
// small KKT matrices of DENSE_LDLT.
//
// The pivot order is Eigen::LDLT's: at step k the remaining row whose
// *original* diagonal entry is largest in magnitude (the first such row in
// the current order on ties), so the inertia search sees the same pivots as
// with Eigen's factorisation, to rounding. Once the order is known the
// factorisation needs no further search, and it runs right-looking in
// panels of four columns whose update of the trailing matrix reads and
// writes each trailing entry once per panel instead of once per column.
// Eigen's own factorisation updates one column at a time through
// matrix-vector products, whose call and blocking costs dominate at these
// sizes (docs/algorithm.md, tuning history, has the timings).

#ifndef PROXNLP_SRC_DENSE_LDLT_H_
#define PROXNLP_SRC_DENSE_LDLT_H_

#include <vector>

#include "Eigen/Core"

namespace proxnlp::internal {

class DenseLdlt {
 public:
  explicit DenseLdlt(int size);

  // Factors P A Pᵀ = L D Lᵀ, reading A's lower triangle only. False when a
  // zero pivot meets a non-zero column below it (Eigen's NumericalIssue); a
  // zero pivot over a zero column is kept, as a zero in D.
  bool Factorize(const Eigen::MatrixXd& matrix);

  // D in the order of A's rows: by Sylvester's law of inertia, their signs
  // are A's inertia. Valid after a successful Factorize.
  const Eigen::VectorXd& pivots() const { return pivots_; }

  // b ← A⁻¹ b from the last successful Factorize. A zero pivot (to the
  // smallest normal double) contributes zero, as in Eigen's solve.
  void SolveInPlace(Eigen::VectorXd* b) const;

 private:
  void ChoosePivotOrder(const Eigen::MatrixXd& matrix);
  // Column k of the panel starting at `panel_begin`: the panel's earlier
  // columns subtracted, then divided by its pivot.
  bool FactorPanelColumn(int panel_begin, int k);
  void UpdateTrailingColumns(int panel_begin, int panel_end);

  const int size_;
  // The permuted matrix, factored in place: D on the diagonal, L's
  // strictly lower part below it, column-major.
  Eigen::MatrixXd factor_;
  // order_[k]: the row of A eliminated at step k.
  std::vector<int> order_;
  std::vector<double> diagonal_magnitudes_;
  Eigen::VectorXd pivots_;
  mutable Eigen::VectorXd permuted_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_DENSE_LDLT_H_
