// The inertia of K(δ) read from the pivots D of an LDLᵀ factorisation (by
// Sylvester's law of inertia the signs of D are K(δ)'s inertia), for the
// dense and sparse LDLᵀ KKT solvers.

#ifndef PROXNLP_SRC_PIVOT_INERTIA_H_
#define PROXNLP_SRC_PIVOT_INERTIA_H_

#include <string>

#include "kkt_solver.h"

namespace proxnlp::internal {

class PivotInertia {
 public:
  PivotInertia(int n, int m);

  // Reads H's diagonal and, for each row of K, the largest magnitude of an
  // off-diagonal entry (J's entries weighted by `mask`, 1 for an active
  // row, 0 otherwise): together with the diagonal it is the scale against
  // which a pivot counts as zero.
  void PrepareScales(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                     const Vector& mask);

  // The same from K's lower triangle stored densely (H in the first n rows
  // and columns, J weighted by the mask in the last m rows; the (2,2) block
  // is not read), for DENSE_LDLT, whose contiguous columns this reads
  // faster than the sparse patterns.
  void PrepareScalesFromDense(const Eigen::MatrixXd& kkt_lower);

  // H's diagonal (0 where H's pattern lacks the entry), from PrepareScales.
  const Vector& hessian_diagonal() const { return hessian_diagonal_; }

  // Whether `pivots` (in the order of K's rows) show the wanted inertia
  // (n, m, 0) for K(δ) with this μ. A pivot whose magnitude is at most
  // pivot_relative_tolerance times the scale of its row counts as zero:
  // such a pivot is rounding error left over from a (numerically) singular
  // matrix, and dividing by it would produce a meaningless, huge step. When
  // false, `rejection` describes the inertia found.
  bool HasWantedInertia(double delta, double mu, const Vector& pivots,
                        double pivot_relative_tolerance,
                        std::string* rejection) const;

 private:
  const int n_;
  const int m_;
  Vector hessian_diagonal_;
  Vector off_diagonal_row_max_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_PIVOT_INERTIA_H_
