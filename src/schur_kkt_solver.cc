#include "schur_kkt_solver.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "cholmod_cholesky.h"
#include "condensed_matrix.h"
#include "elimination_group.h"
#include "full_kkt_fallback.h"
#include "kkt_solver_base.h"

namespace proxnlp::internal {
namespace {

using MatrixMap = Eigen::Map<Eigen::MatrixXd>;
using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXd>;
using VectorMap = Eigen::Map<Eigen::VectorXd>;

// Key of the block (row_block, column_block) of the reduced matrix, sorted
// by column block first, as its CSC pattern is laid out.
std::int64_t BlockKey(int row_block, int column_block) {
  return (static_cast<std::int64_t>(column_block) << 32) |
         static_cast<std::uint32_t>(row_block);
}

enum class SmallCholesky { kPositiveDefinite, kNotPositiveDefinite,
                           kNearlySingular };

// In-place Cholesky factor L (lower triangle; the strict upper triangle is
// left as it was) of the s×s matrix a, with CholmodCholesky's test of a
// nearly singular pivot: L_kk² ≤ tolerance × a_kk.
SmallCholesky FactorSmallBlock(double tolerance, MatrixMap* a) {
  const int s = static_cast<int>(a->rows());
  SmallCholesky result = SmallCholesky::kPositiveDefinite;
  for (int k = 0; k < s; ++k) {
    const double diagonal = (*a)(k, k);
    double pivot = diagonal;
    for (int p = 0; p < k; ++p) pivot -= (*a)(k, p) * (*a)(k, p);
    if (!(pivot > 0.0)) return SmallCholesky::kNotPositiveDefinite;
    if (pivot <= tolerance * diagonal) result = SmallCholesky::kNearlySingular;
    const double l_kk = std::sqrt(pivot);
    (*a)(k, k) = l_kk;
    for (int i = k + 1; i < s; ++i) {
      double value = (*a)(i, k);
      for (int p = 0; p < k; ++p) value -= (*a)(i, p) * (*a)(k, p);
      (*a)(i, k) = value / l_kk;
    }
  }
  return result;
}

// The elimination's kernels, on an eliminated block of size s (3 for a
// point) and the N columns of its neighbours, held as V = S_Ce (N × s,
// column-major, the blocks S_ce stacked as store_ holds them). Eigen's
// dynamic-size triangular solve and product pack blocks this small for
// their blocked kernels, which costs more than the arithmetic; here every
// inner loop is an axpy along a contiguous column of V.

// V ← V L⁻ᵀ for the s×s lower-triangular factor L: V's rows are the
// columns of W = L⁻¹ S_eC, so that S_CE S_EE⁻¹ S_EC = V Vᵀ.
void SolveTransposedFactorFromTheRight(const MatrixMap& l, MatrixMap* v) {
  const int s = static_cast<int>(l.rows());
  const std::ptrdiff_t n = v->rows();
  for (int k = 0; k < s; ++k) {
    double* column = v->data() + k * n;
    for (int p = 0; p < k; ++p) {
      const double l_kp = l(k, p);
      const double* previous = v->data() + p * n;
      for (std::ptrdiff_t r = 0; r < n; ++r) column[r] -= l_kp * previous[r];
    }
    const double inverse = 1.0 / l(k, k);
    for (std::ptrdiff_t r = 0; r < n; ++r) column[r] *= inverse;
  }
}

// target −= V(a..a+rows, :) V(b..b+cols, :)ᵀ, target rows × cols and
// column-major.
void SubtractRowProducts(const MatrixMap& v, int a, int rows, int b, int cols,
                         double* target) {
  const int s = static_cast<int>(v.cols());
  const std::ptrdiff_t n = v.rows();
  for (int j = 0; j < cols; ++j) {
    double* out = target + static_cast<std::ptrdiff_t>(j) * rows;
    for (int k = 0; k < s; ++k) {
      const double* column = v.data() + k * n;
      const double scale = column[b + j];
      const double* left = column + a;
      for (int i = 0; i < rows; ++i) out[i] -= scale * left[i];
    }
  }
}

// K(δ) through S(δ) by Schur elimination: the driver's hooks.
class SchurSystemSolver final : public KktSolverBase {
 public:
  SchurSystemSolver(const KktSolverOptions& options,
                    const SparseMatrix& hessian, const SparseMatrix& jacobian)
      : KktSolverBase(options, hessian, jacobian),
        pattern_(hessian, jacobian) {}

  // The elimination group, the layout of S's blocks, R's pattern and
  // CHOLMOD's symbolic analysis of it; false (with `error`) when that fails.
  bool Initialize(std::string* error);

  Elimination elimination() const override {
    return {static_cast<int>(eliminated_.size()), num_eliminated_columns_};
  }

 private:
  // A block of the elimination group.
  struct EliminatedBlock {
    int first_column = 0;
    int size = 0;
    // Of its s×s diagonal block in store_ (and of its factor in factors_).
    int diagonal_offset = 0;
    // Its neighbours, the C blocks it shares functions with:
    // neighbors_[neighbor_begin .. neighbor_end).
    int neighbor_begin = 0;
    int neighbor_end = 0;
    // Number of columns of all its neighbours together.
    int neighbor_columns = 0;
    // Where the products of its neighbour pairs (i, j ≤ i, i-major) go in
    // R: pair_offsets_[pair_begin ..).
    int pair_begin = 0;
  };
  // An off-diagonal block S_ce of an eliminated block e.
  struct Neighbor {
    int first_reduced_column = 0;  // of the C block
    int size = 0;                  // of the C block
    // Of the |c|×|e| block S_ce in store_.
    int offset = 0;
  };

  void AssembleValues(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                      const std::vector<bool>& /*active*/,
                      double /*mu*/) override {
    std::fill(store_.begin(), store_.end(), 0.0);
    pattern_.Assemble(hessian, jacobian, mask(), mu(), store_.data());
    any_active_ = m() > 0 && mask().maxCoeff() > 0.0;
  }

  // Haynsworth, twice: S(δ) ≻ 0 exactly when S_EE(δ) ≻ 0 and R(δ) ≻ 0.
  // As in the condensed solver, a nearly singular pivot with constraints
  // active is ambiguous (only the full LDLᵀ can tell whether H lacks
  // curvature), and wrong inertia without.
  Inertia Factorize(double delta, std::string* rejection) override {
    const double tolerance = options().pivot_relative_tolerance;
    bool nearly_singular = false;
    std::copy(store_.begin() + reduced_begin_, store_.end(),
              reduced_values_.begin());
    for (const EliminatedBlock& block : eliminated_) {
      const int s = block.size;
      MatrixMap factor(factors_.data() + block.diagonal_offset, s, s);
      factor = ConstMatrixMap(store_.data() + block.diagonal_offset, s, s);
      factor.diagonal().array() += delta;
      switch (FactorSmallBlock(tolerance, &factor)) {
        case SmallCholesky::kPositiveDefinite:
          break;
        case SmallCholesky::kNearlySingular:
          nearly_singular = true;
          break;
        case SmallCholesky::kNotPositiveDefinite:
          *rejection =
              "a diagonal block of the eliminated part of H + δI + J_Aᵀ J_A "
              "/ μ is not positive definite";
          return Inertia::kWrong;
      }
      // V = [S_c₁e; …; S_cₖe] L⁻ᵀ, then R(cᵢ, cⱼ) −= Vᵢ Vⱼᵀ.
      MatrixMap v(work_.data(), block.neighbor_columns, s);
      int row = 0;
      for (int i = block.neighbor_begin; i < block.neighbor_end; ++i) {
        const Neighbor& neighbor = neighbors_[i];
        v.middleRows(row, neighbor.size) =
            ConstMatrixMap(store_.data() + neighbor.offset, neighbor.size, s);
        row += neighbor.size;
      }
      SolveTransposedFactorFromTheRight(factor, &v);
      int pair = block.pair_begin;
      int row_i = 0;
      for (int i = block.neighbor_begin; i < block.neighbor_end; ++i) {
        const int size_i = neighbors_[i].size;
        int row_j = 0;
        for (int j = block.neighbor_begin; j <= i; ++j) {
          const int size_j = neighbors_[j].size;
          SubtractRowProducts(v, row_i, size_i, row_j, size_j,
                              reduced_values_.data() + pair_offsets_[pair++]);
          row_j += size_j;
        }
        row_i += size_i;
      }
    }
    if (num_reduced_ > 0) {
      double* values = cholmod_.values();
      for (size_t p = 0; p < cholmod_sources_.size(); ++p) {
        values[p] = reduced_values_[cholmod_sources_[p]];
      }
      switch (cholmod_.Factorize(delta, tolerance)) {
        case CholmodCholesky::Factorization::kPositiveDefinite:
          break;
        case CholmodCholesky::Factorization::kNearlySingular:
          nearly_singular = true;
          break;
        case CholmodCholesky::Factorization::kNotPositiveDefinite:
          *rejection =
              "the reduced system of H + δI + J_Aᵀ J_A / μ is not positive "
              "definite";
          return Inertia::kWrong;
      }
    }
    if (nearly_singular) {
      *rejection =
          "the condensed matrix H + δI + J_Aᵀ J_A / μ is nearly singular";
      return any_active_ ? Inertia::kUndecided : Inertia::kWrong;
    }
    return Inertia::kWanted;
  }

  // b ← S(δ)⁻¹ b: eliminate, solve R, back-substitute.
  bool SolveCondensed(Vector* b) {
    for (int k = 0; k < num_reduced_; ++k) {
      reduced_rhs_[k] = (*b)[reduced_to_column_[k]];
    }
    // reduced_rhs ← b_C − S_CE S_EE⁻¹ b_E.
    for (const EliminatedBlock& block : eliminated_) {
      const int s = block.size;
      ConstMatrixMap factor(factors_.data() + block.diagonal_offset, s, s);
      VectorMap t(work_.data(), s);
      t = b->segment(block.first_column, s);
      factor.triangularView<Eigen::Lower>().solveInPlace(t);
      factor.transpose().triangularView<Eigen::Upper>().solveInPlace(t);
      for (int i = block.neighbor_begin; i < block.neighbor_end; ++i) {
        const Neighbor& neighbor = neighbors_[i];
        reduced_rhs_.segment(neighbor.first_reduced_column, neighbor.size)
            .noalias() -=
            ConstMatrixMap(store_.data() + neighbor.offset, neighbor.size, s) *
            t;
      }
    }
    if (num_reduced_ > 0 && !cholmod_.SolveInPlace(&reduced_rhs_)) {
      return false;
    }
    // x_E = S_EE⁻¹ (b_E − S_EC x_C).
    for (const EliminatedBlock& block : eliminated_) {
      const int s = block.size;
      ConstMatrixMap factor(factors_.data() + block.diagonal_offset, s, s);
      VectorMap t(work_.data(), s);
      t = b->segment(block.first_column, s);
      for (int i = block.neighbor_begin; i < block.neighbor_end; ++i) {
        const Neighbor& neighbor = neighbors_[i];
        t.noalias() -=
            ConstMatrixMap(store_.data() + neighbor.offset, neighbor.size, s)
                .transpose() *
            reduced_rhs_.segment(neighbor.first_reduced_column, neighbor.size);
      }
      factor.triangularView<Eigen::Lower>().solveInPlace(t);
      factor.transpose().triangularView<Eigen::Upper>().solveInPlace(t);
      b->segment(block.first_column, s) = t;
    }
    for (int k = 0; k < num_reduced_; ++k) {
      (*b)[reduced_to_column_[k]] = reduced_rhs_[k];
    }
    return true;
  }

  bool SolveInPlace(const SparseMatrix& jacobian, Vector* z) override {
    return SolveThroughCondensedMatrix(
        jacobian, mask(), mu(), [this](Vector* b) { return SolveCondensed(b); },
        &condensed_workspace_, z);
  }

  // As for the condensed solver: S(δ) grows ill-conditioned as μ shrinks.
  bool AcceptsRefinedStep(double residual_norm,
                          double scale) const override {
    return residual_norm <=
           options().condensed_acceptance_relative_tolerance * scale;
  }

  // Relocated to store_: Assemble writes S there directly.
  CondensedMatrixPattern pattern_;
  // S by blocks: the eliminated diagonal blocks, the blocks S_ce, then
  // S_CC laid out as R (from reduced_begin_), each block dense and column-
  // major. Diagonal blocks hold their lower triangle only, which is all
  // the factorisations read.
  std::vector<double> store_;
  int reduced_begin_ = 0;
  std::vector<EliminatedBlock> eliminated_;
  // Columns of the eliminated blocks.
  int num_eliminated_columns_ = 0;
  std::vector<Neighbor> neighbors_;
  std::vector<int> pair_offsets_;
  // Cholesky factors of the eliminated diagonal blocks, laid out as they
  // are in store_.
  std::vector<double> factors_;
  // R's blocks; R's value k in CHOLMOD's layout is
  // reduced_values_[cholmod_sources_[k]].
  std::vector<double> reduced_values_;
  std::vector<int> cholmod_sources_;
  int num_reduced_ = 0;
  std::vector<int> reduced_to_column_;
  Vector reduced_rhs_;
  // Room for W (and for one block's right-hand side).
  std::vector<double> work_;
  CholmodCholesky cholmod_;
  CondensedSolveWorkspace condensed_workspace_;
  // This solve has an active row.
  bool any_active_ = false;
};

bool SchurSystemSolver::Initialize(std::string* error) {
  const int num_columns = n();
  const std::vector<int>& column_starts = pattern_.column_starts();
  const std::vector<int>& rows = pattern_.rows();
  std::vector<int> block_starts;
  const std::vector<bool>& given = options().eliminated_columns;
  if (!given.empty() && static_cast<int>(given.size()) != num_columns) {
    *error = "KktSolver: the eliminated columns do not match the system.";
    return false;
  }
  const BlockGraph graph =
      BlockGraphOfPattern(num_columns, column_starts, rows, &block_starts,
                          given.empty() ? nullptr : &given);
  const int num_blocks = static_cast<int>(graph.block_sizes.size());
  std::vector<bool> eliminated;
  if (given.empty()) {
    eliminated = FindEliminationGroup(graph);
  } else {
    // The user's group; it must be independent in S's graph, which the
    // preprocessor checked on the function blocks.
    eliminated.resize(num_blocks);
    for (int b = 0; b < num_blocks; ++b) {
      eliminated[b] = given[block_starts[b]];
    }
    for (int b = 0; b < num_blocks; ++b) {
      if (!eliminated[b]) continue;
      for (int neighbor : graph.neighbors[b]) {
        if (eliminated[neighbor]) {
          *error =
              "KktSolver: two blocks of the given elimination group are "
              "coupled in the condensed matrix.";
          return false;
        }
      }
    }
  }

  std::vector<int> block_of_column(num_columns);
  for (int b = 0; b < num_blocks; ++b) {
    for (int j = block_starts[b]; j < block_starts[b + 1]; ++j) {
      block_of_column[j] = b;
    }
  }
  // The C blocks, numbered in column order, and the reduced columns.
  std::vector<int> c_block_of_block(num_blocks, -1);
  std::vector<int> c_block_first;
  std::vector<int> c_block_size;
  std::vector<int> eliminated_index(num_blocks, -1);
  for (int b = 0; b < num_blocks; ++b) {
    if (eliminated[b]) continue;
    c_block_of_block[b] = static_cast<int>(c_block_first.size());
    c_block_first.push_back(num_reduced_);
    c_block_size.push_back(graph.block_sizes[b]);
    for (int j = block_starts[b]; j < block_starts[b + 1]; ++j) {
      reduced_to_column_.push_back(j);
    }
    num_reduced_ += graph.block_sizes[b];
  }

  // The eliminated blocks, their diagonal blocks and blocks S_ce.
  int offset = 0;
  int max_work = 0;
  for (int b = 0; b < num_blocks; ++b) {
    if (!eliminated[b]) continue;
    EliminatedBlock block;
    block.first_column = block_starts[b];
    block.size = graph.block_sizes[b];
    block.diagonal_offset = offset;
    offset += block.size * block.size;
    eliminated_index[b] = static_cast<int>(eliminated_.size());
    eliminated_.push_back(block);
    num_eliminated_columns_ += block.size;
  }
  const int factors_size = offset;
  for (EliminatedBlock& block : eliminated_) {
    const int b = block_of_column[block.first_column];
    block.neighbor_begin = static_cast<int>(neighbors_.size());
    // Neighbours are sorted by block, hence by C block.
    for (int other : graph.neighbors[b]) {
      Neighbor neighbor;
      const int c = c_block_of_block[other];
      neighbor.first_reduced_column = c_block_first[c];
      neighbor.size = c_block_size[c];
      neighbor.offset = offset;
      offset += neighbor.size * block.size;
      block.neighbor_columns += neighbor.size;
      neighbors_.push_back(neighbor);
    }
    block.neighbor_end = static_cast<int>(neighbors_.size());
    max_work = std::max(max_work, block.size * std::max(1, block.neighbor_columns));
  }
  reduced_begin_ = offset;

  // R's block pattern: S_CC's blocks, every C block's diagonal, and the
  // pairs of neighbours of each eliminated block.
  std::vector<std::int64_t> keys;
  for (int c = 0; c < static_cast<int>(c_block_first.size()); ++c) {
    keys.push_back(BlockKey(c, c));
  }
  for (int j = 0; j < num_columns; ++j) {
    const int column_block = c_block_of_block[block_of_column[j]];
    if (column_block < 0) continue;
    for (int p = column_starts[j]; p < column_starts[j + 1]; ++p) {
      const int row_block = c_block_of_block[block_of_column[rows[p]]];
      if (row_block >= 0) keys.push_back(BlockKey(row_block, column_block));
    }
  }
  auto c_block_of_neighbor = [&](const Neighbor& neighbor) {
    return static_cast<int>(
        std::upper_bound(c_block_first.begin(), c_block_first.end(),
                         neighbor.first_reduced_column) -
        c_block_first.begin() - 1);
  };
  for (const EliminatedBlock& block : eliminated_) {
    for (int i = block.neighbor_begin; i < block.neighbor_end; ++i) {
      for (int j = block.neighbor_begin; j <= i; ++j) {
        keys.push_back(BlockKey(c_block_of_neighbor(neighbors_[i]),
                                c_block_of_neighbor(neighbors_[j])));
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<int> key_offsets(keys.size());
  for (size_t k = 0; k < keys.size(); ++k) {
    const int row_block = static_cast<int>(keys[k] & 0xffffffff);
    const int column_block = static_cast<int>(keys[k] >> 32);
    key_offsets[k] = offset;
    offset += c_block_size[row_block] * c_block_size[column_block];
  }
  auto block_offset = [&](int row_block, int column_block) {
    const auto it = std::lower_bound(keys.begin(), keys.end(),
                                     BlockKey(row_block, column_block));
    return key_offsets[it - keys.begin()];
  };
  for (EliminatedBlock& block : eliminated_) {
    block.pair_begin = static_cast<int>(pair_offsets_.size());
    for (int i = block.neighbor_begin; i < block.neighbor_end; ++i) {
      for (int j = block.neighbor_begin; j <= i; ++j) {
        pair_offsets_.push_back(
            block_offset(c_block_of_neighbor(neighbors_[i]),
                         c_block_of_neighbor(neighbors_[j])) -
            reduced_begin_);
      }
    }
  }
  store_.assign(offset, 0.0);
  factors_.assign(factors_size, 0.0);
  reduced_values_.assign(offset - reduced_begin_, 0.0);
  reduced_rhs_.resize(num_reduced_);
  work_.assign(std::max(1, max_work), 0.0);

  // Where each entry (r, j), r ≥ j, of S goes in store_.
  std::vector<int> destination(pattern_.num_entries(), -1);
  for (int j = 0; j < num_columns; ++j) {
    const int bj = block_of_column[j];
    for (int p = column_starts[j]; p < column_starts[j + 1]; ++p) {
      const int r = rows[p];
      const int br = block_of_column[r];
      if (eliminated[bj] && eliminated[br]) {
        // An independent set: both in one block.
        const EliminatedBlock& block = eliminated_[eliminated_index[bj]];
        const int s = block.size;
        const int rl = r - block.first_column;
        const int jl = j - block.first_column;
        destination[p] = block.diagonal_offset + rl + jl * s;
      } else if (eliminated[bj] || eliminated[br]) {
        const int e = eliminated[bj] ? j : r;
        const int c = eliminated[bj] ? r : j;
        const EliminatedBlock& block =
            eliminated_[eliminated_index[block_of_column[e]]];
        const int c_block = c_block_of_block[block_of_column[c]];
        const int c_reduced_first = c_block_first[c_block];
        const auto it = std::lower_bound(
            neighbors_.begin() + block.neighbor_begin,
            neighbors_.begin() + block.neighbor_end, c_reduced_first,
            [](const Neighbor& neighbor, int first) {
              return neighbor.first_reduced_column < first;
            });
        const int cl = c - block_starts[block_of_column[c]];
        const int el = e - block.first_column;
        destination[p] = it->offset + cl + el * it->size;
      } else {
        const int row_block = c_block_of_block[br];
        const int column_block = c_block_of_block[bj];
        const int size = c_block_size[row_block];
        const int rl = r - block_starts[br];
        const int jl = j - block_starts[bj];
        const int base = block_offset(row_block, column_block);
        destination[p] = base + rl + jl * size;
      }
    }
  }
  pattern_.Relocate(destination);

  if (num_reduced_ == 0) {
    pattern_.ReleasePattern();
    return true;
  }
  // R's scalar lower triangle, column by column of the reduced numbering.
  std::vector<int> reduced_column_starts(1, 0);
  std::vector<int> reduced_rows;
  std::vector<int> sources;
  size_t key = 0;
  for (int column_block = 0;
       column_block < static_cast<int>(c_block_first.size()); ++column_block) {
    const size_t key_begin = key;
    while (key < keys.size() && (keys[key] >> 32) == column_block) ++key;
    for (int jl = 0; jl < c_block_size[column_block]; ++jl) {
      for (size_t k = key_begin; k < key; ++k) {
        const int row_block = static_cast<int>(keys[k] & 0xffffffff);
        const int size = c_block_size[row_block];
        for (int rl = row_block == column_block ? jl : 0; rl < size; ++rl) {
          reduced_rows.push_back(c_block_first[row_block] + rl);
          sources.push_back(key_offsets[k] - reduced_begin_ + rl + jl * size);
        }
      }
      reduced_column_starts.push_back(static_cast<int>(reduced_rows.size()));
    }
  }
  std::vector<int> entry_positions;
  if (!cholmod_.Analyze(num_reduced_, reduced_column_starts, reduced_rows,
                        &entry_positions)) {
    *error =
        "KktSolver: CHOLMOD's symbolic analysis of the reduced system "
        "failed.";
    return false;
  }
  cholmod_sources_.assign(sources.size(), 0);
  for (size_t k = 0; k < sources.size(); ++k) {
    cholmod_sources_[entry_positions[k]] = sources[k];
  }
  pattern_.ReleasePattern();
  return true;
}

}  // namespace

std::unique_ptr<KktSolver> CreateSchurKktSolver(const KktSolverOptions& options,
                                                const SparseMatrix& hessian,
                                                const SparseMatrix& jacobian,
                                                std::string* error) {
  auto schur = std::make_unique<SchurSystemSolver>(options, hessian, jacobian);
  if (!schur->Initialize(error)) return nullptr;
  return CreateFullKktFallbackSolver(options, hessian, jacobian,
                                     std::move(schur));
}

}  // namespace proxnlp::internal
