#include "supernodal_cholesky.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "cholmod.h"

namespace proxnlp::internal {
namespace {

// A block matrix shaped like a 3D pose graph's normal equations: 6×6 dense
// blocks on a grid's nodes, coupled along the grid's edges, plus a few
// random long-range couplings (loop closures), so that the supernodes have
// many descendants. Symmetric positive definite by diagonal dominance.
Eigen::MatrixXd PoseGraphLikeMatrix(int side, unsigned seed) {
  constexpr int kBlock = 6;
  const int nodes = side * side;
  const int n = kBlock * nodes;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  auto couple = [&](int u, int v) {
    Eigen::MatrixXd block(kBlock, kBlock);
    for (int i = 0; i < kBlock; ++i) {
      for (int j = 0; j < kBlock; ++j) block(i, j) = uniform(random);
    }
    a.block(kBlock * u, kBlock * v, kBlock, kBlock) += block;
    a.block(kBlock * v, kBlock * u, kBlock, kBlock) += block.transpose();
  };
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      const int u = r * side + c;
      if (c + 1 < side) couple(u, u + 1);
      if (r + 1 < side) couple(u, u + side);
    }
  }
  std::uniform_int_distribution<int> node(0, nodes - 1);
  for (int k = 0; k < nodes / 4; ++k) {
    const int u = node(random);
    const int v = node(random);
    if (u != v) couple(u, v);
  }
  for (int i = 0; i < n; ++i) {
    a(i, i) = a.row(i).cwiseAbs().sum() + 1.0;
  }
  return a;
}

// The matrix's lower triangle and a supernodal factor of its pattern in
// the natural order, as the condensed KKT solver analyses it.
class Fixture {
 public:
  explicit Fixture(const Eigen::MatrixXd& dense) : n_(dense.rows()) {
    cholmod_start(&common_);
    common_.print = 0;
    common_.error_handler = nullptr;
    common_.quick_return_if_not_posdef = 1;
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.nmethods = 1;
    common_.method[0].ordering = CHOLMOD_NATURAL;
    common_.postorder = 0;
    int nnz = 0;
    for (int j = 0; j < n_; ++j) {
      for (int i = j; i < n_; ++i) nnz += dense(i, j) != 0.0;
    }
    lower_ =
        cholmod_allocate_sparse(n_, n_, nnz, 1, 1, -1, CHOLMOD_REAL, &common_);
    int* starts = static_cast<int*>(lower_->p);
    int* rows = static_cast<int*>(lower_->i);
    double* values = static_cast<double*>(lower_->x);
    int p = 0;
    for (int j = 0; j < n_; ++j) {
      starts[j] = p;
      for (int i = j; i < n_; ++i) {
        if (dense(i, j) == 0.0) continue;
        rows[p] = i;
        values[p++] = dense(i, j);
      }
    }
    starts[n_] = p;
  }
  ~Fixture() {
    for (cholmod_factor* factor : factors_) {
      cholmod_free_factor(&factor, &common_);
    }
    cholmod_free_sparse(&lower_, &common_);
    cholmod_finish(&common_);
  }

  cholmod_factor* Analyze() {
    factors_.push_back(cholmod_analyze(lower_, &common_));
    return factors_.back();
  }
  // CHOLMOD's own numeric factorisation of lower + δI.
  bool CholmodFactorize(double delta, cholmod_factor* factor) {
    double beta[2] = {delta, 0.0};
    return cholmod_factorize_p(lower_, beta, nullptr, 0, factor, &common_) &&
           factor->minor == factor->n;
  }
  Eigen::VectorXd Solve(cholmod_factor* factor, const Eigen::VectorXd& b) {
    cholmod_dense* rhs =
        cholmod_allocate_dense(n_, 1, n_, CHOLMOD_REAL, &common_);
    std::copy(b.data(), b.data() + n_, static_cast<double*>(rhs->x));
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor, rhs, &common_);
    Eigen::VectorXd result =
        Eigen::Map<const Eigen::VectorXd>(static_cast<double*>(x->x), n_);
    cholmod_free_dense(&x, &common_);
    cholmod_free_dense(&rhs, &common_);
    return result;
  }
  static Eigen::Map<const Eigen::VectorXd> Values(
      const cholmod_factor& factor) {
    return {static_cast<const double*>(factor.x),
            static_cast<Eigen::Index>(factor.xsize)};
  }

  // Rewrites lower's values from `dense`, whose nonzeros must lie in
  // lower's pattern.
  void SetValues(const Eigen::MatrixXd& dense) {
    const int* starts = static_cast<const int*>(lower_->p);
    const int* rows = static_cast<const int*>(lower_->i);
    double* values = static_cast<double*>(lower_->x);
    for (int j = 0; j < n_; ++j) {
      for (int p = starts[j]; p < starts[j + 1]; ++p) {
        values[p] = dense(rows[p], j);
      }
    }
  }

  cholmod_sparse* lower() { return lower_; }
  cholmod_common* common() { return &common_; }

 private:
  const int n_;
  cholmod_common common_;
  cholmod_sparse* lower_ = nullptr;
  std::vector<cholmod_factor*> factors_;
};

// Our factor against CHOLMOD's of the same matrix, entry by entry.
void ExpectSameFactor(const cholmod_factor& ours,
                      const cholmod_factor& reference) {
  const auto reference_values = Fixture::Values(reference);
  EXPECT_LE(
      (Fixture::Values(ours) - reference_values).lpNorm<Eigen::Infinity>(),
      1e-12 * reference_values.lpNorm<Eigen::Infinity>());
}

TEST(SupernodalCholesky, MatchesCholmodsFactorAndSolves) {
  const Eigen::MatrixXd a = PoseGraphLikeMatrix(12, 1);
  Fixture fixture(a);
  cholmod_factor* ours = fixture.Analyze();
  cholmod_factor* reference = fixture.Analyze();
  ASSERT_TRUE(ours->is_super);
  // Enough supernodes for a real tree of updates.
  ASSERT_GT(ours->nsuper, 20u);
  SupernodalCholesky cholesky;
  const double delta = 0.25;
  ASSERT_EQ(cholesky.Factorize(*fixture.lower(), delta, ours, fixture.common()),
            -1);
  EXPECT_EQ(ours->minor, ours->n);
  ASSERT_TRUE(fixture.CholmodFactorize(delta, reference));
  ExpectSameFactor(*ours, *reference);

  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(a.rows(), -1.0, 2.0);
  const Eigen::MatrixXd shifted =
      a + delta * Eigen::MatrixXd::Identity(a.rows(), a.cols());
  const Eigen::VectorXd x = fixture.Solve(ours, b);
  const Eigen::VectorXd expected = shifted.llt().solve(b);
  EXPECT_LE((x - expected).lpNorm<Eigen::Infinity>(),
            1e-12 * expected.lpNorm<Eigen::Infinity>());
}

TEST(SupernodalCholesky, RefactorsTheSameFactorWithANewShift) {
  const Eigen::MatrixXd a = PoseGraphLikeMatrix(8, 2);
  Fixture fixture(a);
  cholmod_factor* factor = fixture.Analyze();
  SupernodalCholesky cholesky;
  ASSERT_EQ(cholesky.Factorize(*fixture.lower(), 0.0, factor, fixture.common()),
            -1);
  ASSERT_EQ(
      cholesky.Factorize(*fixture.lower(), 10.0, factor, fixture.common()), -1);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(a.rows());
  const Eigen::MatrixXd shifted =
      a + 10.0 * Eigen::MatrixXd::Identity(a.rows(), a.cols());
  EXPECT_LE((shifted * fixture.Solve(factor, b) - b).lpNorm<Eigen::Infinity>(),
            1e-12);
}

TEST(SupernodalCholesky, ReportsTheColumnOfTheFirstNonPositivePivot) {
  Eigen::MatrixXd a = PoseGraphLikeMatrix(8, 3);
  // Column 200's pivot is a₂₀₀,₂₀₀ minus a positive Schur term: negative.
  const int bad = 200;
  a(bad, bad) = -1.0;
  Fixture fixture(a);
  cholmod_factor* ours = fixture.Analyze();
  cholmod_factor* reference = fixture.Analyze();
  SupernodalCholesky cholesky;
  EXPECT_EQ(cholesky.Factorize(*fixture.lower(), 0.0, ours, fixture.common()),
            bad);
  EXPECT_EQ(ours->minor, static_cast<size_t>(bad));
  EXPECT_FALSE(fixture.CholmodFactorize(0.0, reference));
  EXPECT_EQ(reference->minor, static_cast<size_t>(bad));
  // A shift that makes it positive definite again is accepted.
  EXPECT_EQ(cholesky.Factorize(*fixture.lower(), 1e3, ours, fixture.common()),
            -1);
}

TEST(SupernodalCholesky, RejectsANotANumberEntry) {
  Eigen::MatrixXd a = PoseGraphLikeMatrix(6, 4);
  a(50, 50) = std::numeric_limits<double>::quiet_NaN();
  Fixture fixture(a);
  cholmod_factor* factor = fixture.Analyze();
  SupernodalCholesky cholesky;
  const int minor =
      cholesky.Factorize(*fixture.lower(), 0.0, factor, fixture.common());
  EXPECT_EQ(minor, 50);
}

// A coordinate fixed by the binding set: its row and column become the
// identity's, as the minimizer's mask makes them.
void Mask(int k, Eigen::MatrixXd* a) {
  a->row(k).setZero();
  a->col(k).setZero();
  (*a)(k, k) = 1.0;
}

TEST(SupernodalCholesky, RecomputesOnlyWhatAMaskChangeReaches) {
  Eigen::MatrixXd a = PoseGraphLikeMatrix(12, 5);
  Fixture fixture(a);
  cholmod_factor* ours = fixture.Analyze();
  SupernodalCholesky cholesky;
  ASSERT_EQ(cholesky.Factorize(*fixture.lower(), 0.0, ours, fixture.common()),
            -1);
  const int num_supernodes = static_cast<int>(ours->nsuper);
  EXPECT_EQ(cholesky.num_recomputed_supernodes(), num_supernodes);

  // The same values again: nothing to recompute, the same factor.
  const Eigen::VectorXd before = Fixture::Values(*ours);
  ASSERT_EQ(cholesky.Factorize(*fixture.lower(), 0.0, ours, fixture.common()),
            -1);
  EXPECT_EQ(cholesky.num_recomputed_supernodes(), 0);
  EXPECT_EQ(Fixture::Values(*ours), before);

  // Two coordinates masked, then one of them restored: each result is
  // the factor of its own matrix, computed from fewer supernodes.
  Eigen::MatrixXd masked = a;
  Mask(3, &masked);
  Mask(40, &masked);
  Eigen::MatrixXd restored = a;
  Mask(40, &restored);
  for (const Eigen::MatrixXd* next : {&masked, &restored}) {
    fixture.SetValues(*next);
    ASSERT_EQ(cholesky.Factorize(*fixture.lower(), 0.0, ours, fixture.common()),
              -1);
    EXPECT_GT(cholesky.num_recomputed_supernodes(), 0);
    EXPECT_LT(cholesky.num_recomputed_supernodes(), num_supernodes);
    cholmod_factor* reference = fixture.Analyze();
    ASSERT_TRUE(fixture.CholmodFactorize(0.0, reference));
    ExpectSameFactor(*ours, *reference);
  }
}

TEST(SupernodalCholesky, RecomputesEverythingAfterAShiftChangeOrAFailure) {
  const Eigen::MatrixXd a = PoseGraphLikeMatrix(8, 6);
  Fixture fixture(a);
  cholmod_factor* factor = fixture.Analyze();
  SupernodalCholesky cholesky;
  const int num_supernodes = static_cast<int>(factor->nsuper);
  ASSERT_EQ(cholesky.Factorize(*fixture.lower(), 0.0, factor, fixture.common()),
            -1);
  ASSERT_EQ(cholesky.Factorize(*fixture.lower(), 1.0, factor, fixture.common()),
            -1);
  EXPECT_EQ(cholesky.num_recomputed_supernodes(), num_supernodes);

  // A shift that makes A indefinite fails; the next factorisation, at the
  // previous shift again, cannot reuse the half-overwritten blocks.
  const double indefinite = -2.0 * a.diagonal().maxCoeff();
  EXPECT_GE(cholesky.Factorize(*fixture.lower(), indefinite, factor,
                               fixture.common()),
            0);
  ASSERT_EQ(cholesky.Factorize(*fixture.lower(), 1.0, factor, fixture.common()),
            -1);
  EXPECT_EQ(cholesky.num_recomputed_supernodes(), num_supernodes);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(a.rows());
  const Eigen::MatrixXd shifted =
      a + Eigen::MatrixXd::Identity(a.rows(), a.cols());
  EXPECT_LE((shifted * fixture.Solve(factor, b) - b).lpNorm<Eigen::Infinity>(),
            1e-12);
}

}  // namespace
}  // namespace proxnlp::internal
