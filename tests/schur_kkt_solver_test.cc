// SPARSE_SCHUR against DENSE_LDLT on random systems shaped like bundle
// adjustment (cameras and points, observations coupling one of each), with
// constraints that keep the points eliminable or not, and the elimination
// group itself.

#include <algorithm>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "condensed_matrix.h"
#include "elimination_group.h"
#include "gtest/gtest.h"
#include "kkt_solver.h"
#include "kkt_test_utils.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;

struct BundleShape {
  int num_cameras = 4;
  int camera_size = 9;
  int num_points = 12;
  int observations_per_point = 3;
  // Constraint rows: a row coupling two cameras (a rig baseline), rows on
  // single points (a plane), rows on single cameras (a height bound), and
  // rows coupling two points (which takes one of them out of the group).
  int num_rig_rows = 1;
  int num_point_rows = 3;
  int num_camera_rows = 2;
  int num_point_pair_rows = 0;
  double mu = 1e-2;
  // Subtracted from the Hessian's diagonal, to make H indefinite.
  double diagonal_shift = 0.0;
};

// A KktProblem whose variables are cameras and points in a shuffled order
// (as a program numbers them by first appearance), H = Σ JᵢᵀJᵢ over the
// observations plus a little curvature, and random constraint rows.
KktProblem MakeBundleProblem(const BundleShape& shape, unsigned seed,
                             std::vector<int>* point_first_columns) {
  std::mt19937 rng(seed);
  const int num_blocks = shape.num_cameras + shape.num_points;
  std::vector<int> order(num_blocks);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  // Blocks 0 .. num_cameras−1 are cameras; first column of each.
  std::vector<int> size(num_blocks), first(num_blocks);
  int n = 0;
  for (int position = 0; position < num_blocks; ++position) {
    const int b = order[position];
    size[b] = b < shape.num_cameras ? shape.camera_size : 3;
    first[b] = n;
    n += size[b];
  }
  point_first_columns->clear();
  for (int p = 0; p < shape.num_points; ++p) {
    point_first_columns->push_back(first[shape.num_cameras + p]);
  }
  MatrixXd h = MatrixXd::Zero(n, n);
  for (int p = 0; p < shape.num_points; ++p) {
    for (int k = 0; k < shape.observations_per_point; ++k) {
      const int camera = (p + k * 3) % shape.num_cameras;
      const int point = shape.num_cameras + p;
      MatrixXd jacobian = MatrixXd::Zero(2, n);
      jacobian.middleCols(first[camera], size[camera]) =
          RandomMatrix(2, size[camera], &rng);
      jacobian.middleCols(first[point], 3) = RandomMatrix(2, 3, &rng);
      h += jacobian.transpose() * jacobian;
    }
  }
  h.diagonal().array() += 0.1 - shape.diagonal_shift;

  std::vector<MatrixXd> rows;
  auto add_row = [&](std::vector<int> blocks) {
    MatrixXd row = MatrixXd::Zero(1, n);
    for (int b : blocks) {
      row.middleCols(first[b], size[b]) = RandomMatrix(1, size[b], &rng);
    }
    rows.push_back(row);
  };
  for (int i = 0; i < shape.num_rig_rows; ++i) add_row({0, 1});
  for (int i = 0; i < shape.num_point_rows; ++i) {
    add_row({shape.num_cameras + i % shape.num_points});
  }
  for (int i = 0; i < shape.num_camera_rows; ++i) {
    add_row({i % shape.num_cameras});
  }
  for (int i = 0; i < shape.num_point_pair_rows; ++i) {
    add_row({shape.num_cameras + 2 * i, shape.num_cameras + 2 * i + 1});
  }
  const int m = static_cast<int>(rows.size());
  MatrixXd j(m, n);
  for (int i = 0; i < m; ++i) j.row(i) = rows[i];

  KktProblem problem;
  // H keeps only its structural pattern, as the evaluator's does.
  std::vector<Eigen::Triplet<double>> triplets;
  for (int c = 0; c < n; ++c) {
    for (int r = c; r < n; ++r) {
      if (h(r, c) != 0.0 || r == c) triplets.emplace_back(r, c, h(r, c));
    }
  }
  problem.hessian.resize(n, n);
  problem.hessian.setFromTriplets(triplets.begin(), triplets.end());
  problem.hessian.makeCompressed();
  problem.jacobian = j.sparseView();
  problem.jacobian.makeCompressed();
  problem.active.resize(m);
  for (int i = 0; i < m; ++i) problem.active[i] = i % 4 != 2;
  problem.mu = shape.mu;
  problem.r_x = RandomVector(n, &rng);
  problem.r_lambda = RandomVector(m, &rng);
  return problem;
}

bool SolveWith(LinearSolverType type, const KktProblem& p, KktStep* step,
               std::string* error) {
  KktSolverOptions options;
  options.type = type;
  auto solver = KktSolver::Create(options, p.hessian, p.jacobian, error);
  if (solver == nullptr) return false;
  return solver->Solve(p.hessian, p.jacobian, p.active, p.mu, p.r_x,
                       p.r_lambda, &step->dx, &step->dlambda, &step->stats,
                       error);
}

// The eliminated columns of S's pattern for `p`.
std::vector<int> EliminatedColumns(const KktProblem& p) {
  const CondensedMatrixPattern pattern(p.hessian, p.jacobian);
  std::vector<int> block_starts;
  const BlockGraph graph = BlockGraphOfPattern(
      p.n(), pattern.column_starts(), pattern.rows(), &block_starts);
  const std::vector<bool> eliminated = FindEliminationGroup(graph);
  std::vector<int> columns;
  for (size_t b = 0; b < eliminated.size(); ++b) {
    if (eliminated[b]) columns.push_back(block_starts[b]);
  }
  return columns;
}

void ExpectSameStepAsDenseLdlt(const KktProblem& p) {
  KktStep dense;
  KktStep schur;
  std::string error;
  ASSERT_TRUE(SolveWith(LinearSolverType::DENSE_LDLT, p, &dense, &error))
      << error;
  ASSERT_TRUE(SolveWith(LinearSolverType::SPARSE_SCHUR, p, &schur, &error))
      << error;
  EXPECT_TRUE(schur.stats.used_condensed_system);
  EXPECT_EQ(schur.stats.regularization, dense.stats.regularization);
  EXPECT_LT(RelativeError(schur.Stacked(), dense.Stacked()), 1e-9);
  EXPECT_LT(RelativeResidual(p, schur.stats.regularization, schur), 1e-12);
}

TEST(SchurKktSolver, MatchesDenseLdltOnBundleShapedSystems) {
  std::vector<int> points;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    BundleShape shape;
    shape.camera_size = seed % 2 == 0 ? 6 : 9;
    const KktProblem p = MakeBundleProblem(shape, seed, &points);
    ExpectSameStepAsDenseLdlt(p);
  }
}

TEST(SchurKktSolver, WithoutConstraintsItMatchesDenseLdlt) {
  std::vector<int> points;
  BundleShape shape;
  shape.num_rig_rows = shape.num_point_rows = shape.num_camera_rows = 0;
  ExpectSameStepAsDenseLdlt(MakeBundleProblem(shape, 7, &points));
}

TEST(SchurKktSolver, InactiveRowsOnlyMatchDenseLdlt) {
  std::vector<int> points;
  KktProblem p = MakeBundleProblem(BundleShape(), 8, &points);
  std::fill(p.active.begin(), p.active.end(), false);
  ExpectSameStepAsDenseLdlt(p);
}

TEST(SchurKktSolver, EveryPointIsEliminatedAndAConstraintOnOneKeepsItSo) {
  std::vector<int> points;
  BundleShape shape;
  shape.num_point_rows = 12;  // a row on every point
  const KktProblem p = MakeBundleProblem(shape, 9, &points);
  std::vector<int> expected = points;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(EliminatedColumns(p), expected);
  ExpectSameStepAsDenseLdlt(p);
}

TEST(SchurKktSolver, ReportsTheBlocksAndColumnsItEliminates) {
  std::vector<int> points;
  const BundleShape shape;
  const KktProblem p = MakeBundleProblem(shape, 11, &points);
  KktSolverOptions options;
  options.type = LinearSolverType::SPARSE_SCHUR;
  std::string error;
  auto schur = KktSolver::Create(options, p.hessian, p.jacobian, &error);
  ASSERT_NE(schur, nullptr) << error;
  const KktSolver::Elimination elimination = schur->elimination();
  EXPECT_EQ(elimination.num_blocks, shape.num_points);
  EXPECT_EQ(elimination.num_columns, 3 * shape.num_points);
  options.type = LinearSolverType::SPARSE_CHOLESKY;
  auto cholesky = KktSolver::Create(options, p.hessian, p.jacobian, &error);
  ASSERT_NE(cholesky, nullptr) << error;
  EXPECT_EQ(cholesky->elimination().num_blocks, 0);
  EXPECT_EQ(cholesky->elimination().num_columns, 0);
}

TEST(SchurKktSolver, AConstraintOnTwoPointsTakesOneOutOfTheGroup) {
  std::vector<int> points;
  BundleShape shape;
  shape.num_point_pair_rows = 2;
  const KktProblem p = MakeBundleProblem(shape, 10, &points);
  EXPECT_EQ(EliminatedColumns(p).size(), points.size() - 2);
  ExpectSameStepAsDenseLdlt(p);
}

TEST(SchurKktSolver, IndefiniteHessianIsRegularizedLikeDenseLdlt) {
  std::vector<int> points;
  BundleShape shape;
  shape.num_rig_rows = shape.num_point_rows = shape.num_camera_rows = 0;
  shape.diagonal_shift = 0.5;
  const KktProblem p = MakeBundleProblem(shape, 11, &points);
  KktStep schur;
  std::string error;
  ASSERT_TRUE(SolveWith(LinearSolverType::SPARSE_SCHUR, p, &schur, &error))
      << error;
  EXPECT_GT(schur.stats.regularization, 0.0);
  EXPECT_GT(schur.stats.num_factorizations, 1);
  ExpectSameStepAsDenseLdlt(p);
}

TEST(SchurKktSolver, IndefiniteWithConstraintsIsRegularizedLikeDenseLdlt) {
  std::vector<int> points;
  BundleShape shape;
  shape.diagonal_shift = 0.5;
  shape.mu = 1.0;
  ExpectSameStepAsDenseLdlt(MakeBundleProblem(shape, 12, &points));
}

TEST(SchurKktSolver, ReusedAfterStartSolveGivesTheSameStep) {
  std::vector<int> points;
  const KktProblem p = MakeBundleProblem(BundleShape(), 13, &points);
  KktSolverOptions options;
  options.type = LinearSolverType::SPARSE_SCHUR;
  std::string error;
  auto solver = KktSolver::Create(options, p.hessian, p.jacobian, &error);
  ASSERT_NE(solver, nullptr) << error;
  KktStep first, second;
  ASSERT_TRUE(solver->Solve(p.hessian, p.jacobian, p.active, p.mu, p.r_x,
                            p.r_lambda, &first.dx, &first.dlambda,
                            &first.stats, &error));
  // The last factorisation applied to −rhs is the step before refinement.
  Vector z = -p.Rhs();
  ASSERT_TRUE(solver->ApplyLastFactorization(p.jacobian, &z));
  EXPECT_LT(RelativeError(z, first.Stacked()), 1e-9);
  solver->StartSolve();
  ASSERT_TRUE(solver->Solve(p.hessian, p.jacobian, p.active, p.mu, p.r_x,
                            p.r_lambda, &second.dx, &second.dlambda,
                            &second.stats, &error));
  EXPECT_EQ(first.Stacked(), second.Stacked());
}

TEST(SchurKktSolver, TinyMuFallsBackToTheFullSystem) {
  std::vector<int> points;
  BundleShape shape;
  shape.mu = 1e-14;
  const KktProblem p = MakeBundleProblem(shape, 14, &points);
  KktStep schur;
  std::string error;
  ASSERT_TRUE(SolveWith(LinearSolverType::SPARSE_SCHUR, p, &schur, &error))
      << error;
  // At this μ the condensed matrix is too ill-conditioned to refine; the
  // full LDLᵀ gives the step, as accurately as its conditioning allows.
  EXPECT_FALSE(schur.stats.used_condensed_system);
  EXPECT_LT(RelativeResidual(p, schur.stats.regularization, schur), 1e-6);
}

TEST(EliminationGroup, PrefersTheMostCommonBlockSize) {
  // A star: one block of size 9 joined to three of size 3.
  BlockGraph graph;
  graph.block_sizes = {9, 3, 3, 3};
  graph.neighbors = {{1, 2, 3}, {0}, {0}, {0}};
  EXPECT_EQ(FindEliminationGroup(graph),
            (std::vector<bool>{false, true, true, true}));
}

TEST(EliminationGroup, AChainGetsEveryOtherBlock) {
  BlockGraph graph;
  graph.block_sizes = {3, 3, 3, 3, 3};
  graph.neighbors = {{1}, {0, 2}, {1, 3}, {2, 4}, {3}};
  EXPECT_EQ(FindEliminationGroup(graph),
            (std::vector<bool>{true, false, true, false, true}));
}

TEST(EliminationGroup, PatternBlocksAreRunsOfColumnsWithTheSameNeighbors) {
  // Columns 0-1 coupled densely (one block), column 2 coupled with 1 only.
  MatrixXd s = MatrixXd::Zero(3, 3);
  s << 1, 1, 0, 1, 1, 1, 0, 1, 1;
  const SparseMatrix lower = LowerTriangle(s).pruned();
  std::vector<int> starts(lower.outerIndexPtr(), lower.outerIndexPtr() + 4);
  std::vector<int> rows(lower.innerIndexPtr(),
                        lower.innerIndexPtr() + lower.nonZeros());
  std::vector<int> block_starts;
  const BlockGraph graph = BlockGraphOfPattern(3, starts, rows, &block_starts);
  EXPECT_EQ(block_starts, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(graph.neighbors[0], (std::vector<int>{1}));
  EXPECT_EQ(graph.neighbors[1], (std::vector<int>{0, 2}));
}

}  // namespace
}  // namespace proxnlp::internal
