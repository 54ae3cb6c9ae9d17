#include "condensed_matrix.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace proxnlp::internal {
namespace {

// Whether every column of the (sorted, lower-triangular) H starts with
// its diagonal entry.
bool HasLeadingDiagonal(const SparseMatrix& hessian) {
  const int* starts = hessian.outerIndexPtr();
  const int* rows = hessian.innerIndexPtr();
  for (int j = 0; j < hessian.cols(); ++j) {
    if (starts[j] == starts[j + 1] || rows[starts[j]] != j) return false;
  }
  return true;
}

}  // namespace

CondensedMatrixPattern::CondensedMatrixPattern(const SparseMatrix& hessian,
                                               const SparseMatrix& jacobian)
    : num_columns_(static_cast<int>(hessian.cols())) {
  const int n = num_columns_;
  const int m = static_cast<int>(jacobian.rows());
  if (m == 0 && hessian.isCompressed() && HasLeadingDiagonal(hessian)) {
    // S = H has H's own pattern: nothing to merge or sort.
    column_starts_.assign(hessian.outerIndexPtr(),
                          hessian.outerIndexPtr() + n + 1);
    rows_.assign(hessian.innerIndexPtr(),
                 hessian.innerIndexPtr() + hessian.nonZeros());
    hessian_to_matrix_.resize(hessian.nonZeros());
    for (int k = 0; k < static_cast<int>(hessian.nonZeros()); ++k) {
      hessian_to_matrix_[k] = k;
    }
    pair_starts_.assign(1, 0);
    num_entries_ = static_cast<int>(rows_.size());
    return;
  }
  // J's entries grouped by row, each as (column, index in J's values).
  std::vector<int> row_starts(m + 1, 0);
  for (int j = 0; j < n; ++j) {
    for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
      ++row_starts[it.row() + 1];
    }
  }
  for (int i = 0; i < m; ++i) row_starts[i + 1] += row_starts[i];
  std::vector<std::pair<int, int>> row_entries(jacobian.nonZeros());
  {
    std::vector<int> next(row_starts.begin(), row_starts.end() - 1);
    int k = 0;
    for (int j = 0; j < n; ++j) {
      for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it, ++k) {
        row_entries[next[it.row()]++] = {j, k};
      }
    }
  }

  // Coordinates (column, row) of S's lower triangle, as 64-bit keys.
  auto key = [](int column, int row) {
    return (static_cast<std::int64_t>(column) << 32) |
           static_cast<std::uint32_t>(row);
  };
  std::vector<std::int64_t> keys;
  keys.reserve(hessian.nonZeros() + n);
  for (int j = 0; j < n; ++j) {
    keys.push_back(key(j, j));
    for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
      keys.push_back(key(j, static_cast<int>(it.row())));
    }
  }
  pair_starts_.assign(m + 1, 0);
  for (int i = 0; i < m; ++i) {
    for (int a = row_starts[i]; a < row_starts[i + 1]; ++a) {
      for (int b = row_starts[i]; b <= a; ++b) {
        // Entries of a row come in increasing column order.
        keys.push_back(key(row_entries[b].first, row_entries[a].first));
        pair_first_.push_back(row_entries[a].second);
        pair_second_.push_back(row_entries[b].second);
      }
    }
    pair_starts_[i + 1] = static_cast<int>(pair_first_.size());
  }
  const std::vector<std::int64_t> pair_keys(keys.end() - pair_first_.size(),
                                            keys.end());
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  column_starts_.assign(n + 1, 0);
  rows_.resize(keys.size());
  for (size_t p = 0; p < keys.size(); ++p) {
    ++column_starts_[(keys[p] >> 32) + 1];
    rows_[p] = static_cast<int>(keys[p] & 0xffffffff);
  }
  for (int j = 0; j < n; ++j) column_starts_[j + 1] += column_starts_[j];
  auto position = [&](std::int64_t k) {
    return static_cast<int>(std::lower_bound(keys.begin(), keys.end(), k) -
                            keys.begin());
  };
  for (int j = 0; j < n; ++j) {
    for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
      hessian_to_matrix_.push_back(
          position(key(j, static_cast<int>(it.row()))));
    }
  }
  pair_to_matrix_.resize(pair_keys.size());
  for (size_t p = 0; p < pair_keys.size(); ++p) {
    pair_to_matrix_[p] = position(pair_keys[p]);
  }
  num_entries_ = static_cast<int>(rows_.size());
}

void CondensedMatrixPattern::ReleasePattern() {
  std::vector<int>().swap(column_starts_);
  std::vector<int>().swap(rows_);
}

void CondensedMatrixPattern::Relocate(const std::vector<int>& positions) {
  for (int& p : hessian_to_matrix_) p = positions[p];
  for (int& p : pair_to_matrix_) p = positions[p];
}

void CondensedMatrixPattern::Assemble(const SparseMatrix& hessian,
                                      const SparseMatrix& jacobian,
                                      const Eigen::VectorXd& mask, double mu,
                                      double* values) const {
  const double* h = hessian.valuePtr();
  for (size_t k = 0; k < hessian_to_matrix_.size(); ++k) {
    values[hessian_to_matrix_[k]] += h[k];
  }
  const double* jv = jacobian.valuePtr();
  const int m = static_cast<int>(pair_starts_.size()) - 1;
  for (int i = 0; i < m; ++i) {
    if (mask[i] == 0.0) continue;
    const double weight = 1.0 / mu;
    for (int p = pair_starts_[i]; p < pair_starts_[i + 1]; ++p) {
      values[pair_to_matrix_[p]] +=
          weight * jv[pair_first_[p]] * jv[pair_second_[p]];
    }
  }
}

}  // namespace proxnlp::internal
