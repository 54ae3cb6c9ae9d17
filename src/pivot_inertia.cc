#include "pivot_inertia.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

namespace proxnlp::internal {

PivotInertia::PivotInertia(int n, int m)
    : n_(n), m_(m), hessian_diagonal_(n), off_diagonal_row_max_(n + m) {}

void PivotInertia::PrepareScales(const SparseMatrix& hessian,
                                 const SparseMatrix& jacobian,
                                 const Vector& mask) {
  hessian_diagonal_.setZero();
  off_diagonal_row_max_.setZero();
  // Column j's own maximum is kept in a register: updating its entry of
  // off_diagonal_row_max_ for every entry of the column would chain each
  // update on the store before it.
  for (int j = 0; j < n_; ++j) {
    double column_max = off_diagonal_row_max_[j];
    for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
      const int i = static_cast<int>(it.row());
      const double value = std::abs(it.value());
      if (i == j) {
        hessian_diagonal_[j] = it.value();
      } else {
        off_diagonal_row_max_[i] = std::max(off_diagonal_row_max_[i], value);
        column_max = std::max(column_max, value);
      }
    }
    for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
      const int i = n_ + static_cast<int>(it.row());
      const double value = mask[it.row()] * std::abs(it.value());
      off_diagonal_row_max_[i] = std::max(off_diagonal_row_max_[i], value);
      column_max = std::max(column_max, value);
    }
    off_diagonal_row_max_[j] = column_max;
  }
}

void PivotInertia::PrepareScalesFromDense(const Eigen::MatrixXd& kkt_lower) {
  off_diagonal_row_max_.setZero();
  const int size = n_ + m_;
  double* row_max = off_diagonal_row_max_.data();
  for (int j = 0; j < n_; ++j) {
    const double* column =
        kkt_lower.data() + static_cast<Eigen::Index>(j) * size;
    hessian_diagonal_[j] = column[j];
    // The column's maximum in two lanes, so that the comparisons do not
    // chain on each other.
    double column_max[2] = {row_max[j], row_max[j]};
    int i = j + 1;
    for (; i + 2 <= size; i += 2) {
      for (int lane = 0; lane < 2; ++lane) {
        const double value = std::abs(column[i + lane]);
        row_max[i + lane] = std::max(row_max[i + lane], value);
        column_max[lane] = std::max(column_max[lane], value);
      }
    }
    if (i < size) {
      const double value = std::abs(column[i]);
      row_max[i] = std::max(row_max[i], value);
      column_max[0] = std::max(column_max[0], value);
    }
    row_max[j] = std::max(column_max[0], column_max[1]);
  }
}

// The scale is the row's, not the largest pivot's, because small pivots are
// legitimate: with small μ a constraint row eliminated first has pivot −μ
// and makes the pivots of its variables ~‖J_i‖²/μ.
bool PivotInertia::HasWantedInertia(double delta, double mu,
                                    const Vector& pivots,
                                    double pivot_relative_tolerance,
                                    std::string* rejection) const {
  int num_positive = 0;
  int num_negative = 0;
  int num_zero = 0;
  for (int i = 0; i < n_ + m_; ++i) {
    const double diagonal = i < n_ ? hessian_diagonal_[i] + delta : -mu;
    // K(δ) is singular exactly when H + δI + J_AᵀJ_A/μ is (the −μI block
    // is always regular), which shows in the primal pivots. A constraint
    // row's pivot is −μ minus positive terms: measured against its row's
    // Jacobian entries it would count as zero whenever μ ≪ ‖J_i‖ (small μ,
    // badly scaled constraints), so it is measured against μ itself.
    const double scale =
        i < n_ ? std::max(off_diagonal_row_max_[i], std::abs(diagonal))
               : std::abs(diagonal);
    const double d = pivots[i];
    if (!(std::abs(d) > pivot_relative_tolerance * scale)) {
      ++num_zero;  // Also catches NaN.
    } else if (d > 0.0) {
      ++num_positive;
    } else {
      ++num_negative;
    }
  }
  if (num_positive == n_ && num_negative == m_) return true;
  // Formatted in place, without printf's format parsing: a rejected δ is
  // routine in the inertia search, and the caller's string keeps its
  // capacity from one trial to the next.
  char text[128];
  char* end = text;
  auto append = [&](const char* literal) {
    for (; *literal != '\0'; ++literal) *end++ = *literal;
  };
  auto append_int = [&](int value) {
    end = std::to_chars(end, text + sizeof(text), value).ptr;
  };
  append("inertia (+, -, 0) = (");
  append_int(num_positive);
  append(", ");
  append_int(num_negative);
  append(", ");
  append_int(num_zero);
  append("), need (");
  append_int(n_);
  append(", ");
  append_int(m_);
  append(", 0)");
  rejection->assign(text, end);
  return false;
}

}  // namespace proxnlp::internal
