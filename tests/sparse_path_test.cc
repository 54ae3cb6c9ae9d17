// Correctness of the sparse path on the benchmark problems, at sizes that
// run in seconds: the sparse and dense linear solvers give the same iterates,
// and the number of evaluation threads does not change a single bit.
//
// Problems: a synthetic 3D pose graph (quaternions on a manifold, pose 0
// constant) with floor inequality constraints that become active, and the
// double-pendulum swing-up (trajectory/swing_up_problem.h) with N = 20
// shooting intervals, exact Hessian, torque bounds.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "Eigen/Geometry"
#include "ceres/autodiff_cost_function.h"
#include "ceres/problem.h"
#include "gtest/gtest.h"
#include "pose_graph/pose_graph_problem.h"
#include "proxnlp/proxnlp.h"
#include "trajectory/swing_up_problem.h"

namespace proxnlp::benchmarks {
namespace {

// Height of the floor in the pose-graph test: above the first 8 true poses,
// so the graph, pivoting about the constant pose 0, comes to rest on it.
constexpr double kFloor = 0.8;

// z_floor − z ≤ 0.
struct AboveFloor {
  explicit AboveFloor(double z_floor) : z_floor(z_floor) {}
  template <typename T>
  bool operator()(const T* p, T* c) const {
    c[0] = z_floor - p[2];
    return true;
  }
  double z_floor;
};

Pose3d Between(const Pose3d& a, const Pose3d& b) {
  Pose3d ab;
  ab.q = (a.q.conjugate() * b.q).normalized();
  ab.p = a.q.conjugate() * (b.p - a.p);
  return ab;
}

Pose3d Chain(const Pose3d& a, const Pose3d& ab) {
  Pose3d b;
  b.p = a.p + a.q * ab.p;
  b.q = (a.q * ab.q).normalized();
  return b;
}

// 36 poses on two turns of a helix; odometry edges and loop closures to the
// pose half a turn later; noisy measurements (fixed seed); the start chains
// the noisy odometry from the true first pose.
PoseGraph3d MakeHelixGraph() {
  constexpr int kNumPoses = 36;
  constexpr int kPerTurn = 18;
  std::vector<Pose3d> truth(kNumPoses);
  for (int i = 0; i < kNumPoses; ++i) {
    const double angle = 2.0 * M_PI * i / kPerTurn;
    truth[i].p =
        Eigen::Vector3d(3.0 * std::cos(angle), 3.0 * std::sin(angle), 0.1 * i);
    truth[i].q = Eigen::Quaterniond(
        Eigen::AngleAxisd(angle + M_PI / 2, Eigen::Vector3d::UnitZ()));
  }
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i + 1 < kNumPoses; ++i) pairs.emplace_back(i, i + 1);
  for (int i = 0; i + kPerTurn / 2 < kNumPoses; ++i) {
    pairs.emplace_back(i, i + kPerTurn / 2);
  }
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  PoseGraph3d graph;
  for (const auto& [a, b] : pairs) {
    Edge3d edge;
    edge.a = a;
    edge.b = b;
    edge.measured = Between(truth[a], truth[b]);
    Eigen::Vector3d dp, dr;
    for (int k = 0; k < 3; ++k) dp[k] = noise(rng);
    for (int k = 0; k < 3; ++k) dr[k] = 0.2 * noise(rng);
    edge.measured.p += dp;
    edge.measured.q = (edge.measured.q * Eigen::Quaterniond(Eigen::AngleAxisd(
                                             dr.norm(), dr.normalized())))
                          .normalized();
    edge.sqrt_information.diagonal() << 20, 20, 20, 100, 100, 100;
    graph.edges.push_back(edge);
  }
  graph.poses.resize(kNumPoses);
  graph.poses[0] = truth[0];
  for (int i = 0; i + 1 < kNumPoses; ++i) {
    graph.poses[i + 1] = Chain(graph.poses[i], graph.edges[i].measured);
  }
  return graph;
}

// What a solve produced: summary and every parameter value.
struct Outcome {
  Solver::Summary summary;
  std::vector<double> values;
  // Pose graph: poses whose height ended on the floor (within 1e-6).
  int num_on_floor = 0;
};

Outcome SolvePoseGraph(LinearSolverType linear_solver, int num_threads) {
  const PoseGraph3d graph = MakeHelixGraph();
  PoseGraphVariables3d variables(graph, Rotation3d::kQuaternion);
  ceres::Problem objective;
  variables.AddToProblem(graph, &objective);
  Problem problem(&objective);
  // The floor sits above the lowest true heights, so some poses end on it.
  for (int i = 1; i < variables.num_poses(); ++i) {
    problem.AddInequalityConstraintBlock(
        new AutoDiffFunction<AboveFloor, 1, 3>(new AboveFloor(kFloor)),
        {variables.position(i)});
  }
  Solver::Options options;
  options.hessian_approximation = HessianApproximation::GAUSS_NEWTON;
  options.linear_solver_type = linear_solver;
  options.num_threads = num_threads;
  Outcome outcome;
  Solve(options, &problem, &outcome.summary);
  for (int i = 0; i < variables.num_poses(); ++i) {
    outcome.values.insert(outcome.values.end(), variables.position(i),
                          variables.position(i) + 3);
    outcome.values.insert(outcome.values.end(), variables.rotation(i),
                          variables.rotation(i) + 4);
    if (i > 0) {
      EXPECT_GE(variables.position(i)[2], kFloor - 1e-6) << "pose " << i;
      if (variables.position(i)[2] < kFloor + 1e-6) ++outcome.num_on_floor;
    }
  }
  return outcome;
}

// active_set_iterations: Solver::Options::max_num_active_set_iterations
// (-1 for the default).
Outcome SolveSwingUp(LinearSolverType linear_solver, int num_threads,
                     int active_set_iterations = -1) {
  SwingUpOptions swing_up_options;
  swing_up_options.num_intervals = 20;
  SwingUpProblem swing_up(swing_up_options);
  ceres::Problem objective;
  swing_up.AddCost(&objective);
  Problem problem(&objective);
  for (int k = 0; k < swing_up.num_intervals(); ++k) {
    problem.AddEqualityConstraintBlock(swing_up.NewDefect(),
                                       swing_up.DefectBlocks(k));
  }
  Solver::Options options;
  options.hessian_approximation = HessianApproximation::EXACT;
  options.linear_solver_type = linear_solver;
  options.num_threads = num_threads;
  options.max_num_iterations = 1000;
  if (active_set_iterations >= 0) {
    options.expert.max_num_active_set_iterations = active_set_iterations;
  }
  Outcome outcome;
  Solve(options, &problem, &outcome.summary);
  for (int k = 0; k <= swing_up.num_intervals(); ++k) {
    outcome.values.insert(outcome.values.end(), swing_up.state(k),
                          swing_up.state(k) + 4);
  }
  for (int k = 0; k < swing_up.num_intervals(); ++k) {
    outcome.values.insert(outcome.values.end(), swing_up.control(k),
                          swing_up.control(k) + 2);
  }
  EXPECT_LE(swing_up.MaxViolation(), 1e-6);
  return outcome;
}

double RelativeDifference(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

// Same iteration count, per-iteration costs and final point to 1e-9.
void ExpectSameIterates(const Outcome& dense, const Outcome& sparse) {
  ASSERT_EQ(dense.summary.termination_type, TerminationType::CONVERGENCE)
      << dense.summary.message;
  ASSERT_EQ(sparse.summary.termination_type, TerminationType::CONVERGENCE)
      << sparse.summary.message;
  EXPECT_EQ(dense.summary.linear_solver_type_used,
            LinearSolverType::DENSE_LDLT);
  EXPECT_NE(sparse.summary.linear_solver_type_used,
            LinearSolverType::DENSE_LDLT);
  EXPECT_LE(
      RelativeDifference(dense.summary.final_cost, sparse.summary.final_cost),
      1e-9);
  ASSERT_EQ(dense.summary.num_iterations, sparse.summary.num_iterations);
  ASSERT_EQ(dense.summary.iterations.size(), sparse.summary.iterations.size());
  for (size_t k = 0; k < dense.summary.iterations.size(); ++k) {
    EXPECT_LE(RelativeDifference(dense.summary.iterations[k].cost,
                                 sparse.summary.iterations[k].cost),
              1e-9)
        << "iteration " << k;
  }
  ASSERT_EQ(dense.values.size(), sparse.values.size());
  double scale = 1.0;
  for (double v : dense.values) scale = std::max(scale, std::abs(v));
  for (size_t i = 0; i < dense.values.size(); ++i) {
    EXPECT_NEAR(dense.values[i], sparse.values[i], 1e-9 * scale)
        << "value " << i;
  }
}

// Bit for bit: every iteration's cost and merit, and the final point.
void ExpectIdentical(const Outcome& a, const Outcome& b) {
  ASSERT_EQ(a.summary.termination_type, b.summary.termination_type);
  ASSERT_EQ(a.summary.num_iterations, b.summary.num_iterations);
  EXPECT_EQ(a.summary.final_cost, b.summary.final_cost);
  ASSERT_EQ(a.summary.iterations.size(), b.summary.iterations.size());
  for (size_t k = 0; k < a.summary.iterations.size(); ++k) {
    EXPECT_EQ(a.summary.iterations[k].cost, b.summary.iterations[k].cost);
    EXPECT_EQ(a.summary.iterations[k].merit, b.summary.iterations[k].merit);
  }
  EXPECT_EQ(a.values, b.values);
}

TEST(SparsePath, PoseGraphSparseMatchesDense) {
  const Outcome dense = SolvePoseGraph(LinearSolverType::DENSE_LDLT, 1);
  const Outcome sparse = SolvePoseGraph(LinearSolverType::SPARSE_LDLT, 1);
  ExpectSameIterates(dense, sparse);
  // The floor is active: the constraints took part in the KKT systems.
  EXPECT_GE(dense.num_on_floor, 1);
  EXPECT_EQ(dense.num_on_floor, sparse.num_on_floor);
}

// The swing-up's long first subproblem amplifies rounding, and the
// active-set rounds add discrete decisions (which rows a step crosses,
// whether GMRES converged in its budget) that rounding can flip: with them
// the dense and sparse runs take different numbers of iterations to the
// same point. The iterates are therefore compared without the rounds, and
// the end points with them.
constexpr int kNoActiveSetRounds = 0;

TEST(SparsePath, SwingUpSparseMatchesDense) {
  const Outcome dense =
      SolveSwingUp(LinearSolverType::DENSE_LDLT, 1, kNoActiveSetRounds);
  const Outcome sparse =
      SolveSwingUp(LinearSolverType::SPARSE_LDLT, 1, kNoActiveSetRounds);
  ExpectSameIterates(dense, sparse);
}

TEST(SparsePath, SwingUpWithActiveSetRoundsEndsAtTheSamePoint) {
  const Outcome dense = SolveSwingUp(LinearSolverType::DENSE_LDLT, 1);
  for (LinearSolverType type :
       {LinearSolverType::SPARSE_LDLT, LinearSolverType::SPARSE_CHOLESKY}) {
    const Outcome sparse = SolveSwingUp(type, 1);
    ASSERT_EQ(dense.summary.termination_type, TerminationType::CONVERGENCE);
    ASSERT_EQ(sparse.summary.termination_type, TerminationType::CONVERGENCE)
        << sparse.summary.message;
    EXPECT_LE(
        RelativeDifference(dense.summary.final_cost, sparse.summary.final_cost),
        1e-8);
    double scale = 1.0;
    for (double v : dense.values) scale = std::max(scale, std::abs(v));
    ASSERT_EQ(dense.values.size(), sparse.values.size());
    for (size_t i = 0; i < dense.values.size(); ++i) {
      EXPECT_NEAR(dense.values[i], sparse.values[i], 1e-6 * scale)
          << "value " << i;
    }
  }
}

// The condensed CHOLMOD solver (AUTO's choice at scale) follows the same
// iterates; the swing-up's small μ may send some of its steps to the full
// LDLᵀ, and both kinds of solve are counted.
TEST(SparsePath, PoseGraphCholeskyMatchesDense) {
  const Outcome dense = SolvePoseGraph(LinearSolverType::DENSE_LDLT, 1);
  const Outcome cholesky =
      SolvePoseGraph(LinearSolverType::SPARSE_CHOLESKY, 1);
  ExpectSameIterates(dense, cholesky);
  EXPECT_GT(cholesky.summary.num_condensed_linear_solves, 0);
  EXPECT_EQ(cholesky.summary.num_condensed_linear_solves +
                cholesky.summary.num_full_kkt_linear_solves,
            cholesky.summary.num_iterations);
}

TEST(SparsePath, SwingUpCholeskyMatchesDense) {
  const Outcome dense =
      SolveSwingUp(LinearSolverType::DENSE_LDLT, 1, kNoActiveSetRounds);
  const Outcome cholesky =
      SolveSwingUp(LinearSolverType::SPARSE_CHOLESKY, 1, kNoActiveSetRounds);
  ExpectSameIterates(dense, cholesky);
  // One solve per iteration, and more where a step was re-solved because
  // the controls held at their bounds changed.
  EXPECT_GE(cholesky.summary.num_condensed_linear_solves +
                cholesky.summary.num_full_kkt_linear_solves,
            cholesky.summary.num_iterations);
}

TEST(SparsePath, PoseGraphThreadsGiveIdenticalResults) {
  const Outcome one = SolvePoseGraph(LinearSolverType::SPARSE_LDLT, 1);
  const Outcome two = SolvePoseGraph(LinearSolverType::SPARSE_LDLT, 2);
  EXPECT_EQ(two.summary.num_threads_used, 2);
  ExpectIdentical(one, two);
}

TEST(SparsePath, SwingUpThreadsGiveIdenticalResults) {
  const Outcome one = SolveSwingUp(LinearSolverType::SPARSE_LDLT, 1);
  const Outcome two = SolveSwingUp(LinearSolverType::SPARSE_LDLT, 2);
  EXPECT_EQ(two.summary.num_threads_used, 2);
  ExpectIdentical(one, two);
}

}  // namespace
}  // namespace proxnlp::benchmarks
