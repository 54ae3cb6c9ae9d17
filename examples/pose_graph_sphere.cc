// proxnlp example: a 3D pose graph on a sphere, solved without and with
// constraints.
//
// The pose graph is the classic "sphere" benchmark (sphere2500): a robot
// drives rings of poses around a sphere of radius R, ring after ring from the
// bottom to the top. Odometry edges join consecutive poses; loop-closure edges
// join each pose to the pose at the same azimuth on the next ring. Each pose
// is a position block (3) and a unit quaternion block (4, Eigen order
// x, y, z, w, on ceres::EigenQuaternionManifold); each edge contributes the
// usual 6 relative-pose residuals (translation error in the frame of the first
// pose, then twice the vector part of the rotation error), weighted by the
// square root of the edge's information matrix, as plain
// ceres::AutoDiffCostFunctions in a ceres::Problem. The first pose is held
// constant to fix the gauge.
//
// The graph is solved twice, from the same starting point (odometry chained
// from the first pose, or the file's vertices) unless --warm_start starts the
// second solve from the solution of the first:
//
//   1. unconstrained: the ceres::Problem alone, solved by proxnlp;
//   2. constrained: the same ceres::Problem wrapped in a proxnlp::Problem
//      with, for every variable pose i,
//        - an equality constraint block   ‖p_i − c‖² − R² = 0  (on the sphere),
//        - an inequality constraint block z_floor − z_i ≤ 0    (above a floor),
//      both proxnlp::AutoDiffFunctions (exact constraint Hessians).
//
// Synthetic graphs (the default) are generated deterministically: the poses
// lie on a sphere centred at the origin with radius --radius, the first pose
// (constant) is the true one, and the measurements are the true relative
// poses perturbed by Gaussian noise (std::mt19937 seeded by --seed). Centre
// and radius are known constants. The floor is the height of the lowest ring,
// so the ground truth touches it and the noisy unconstrained solution dips
// below it around the bottom ring. Both solutions are compared with the
// noiseless poses: RMS and maximum position and rotation errors.
//
// With --g2o=FILE a 3D g2o file is read instead (VERTEX_SE3:QUAT and
// EDGE_SE3:QUAT; vertices missing from the file are initialised by chaining
// edges from the first vertex along a breadth-first spanning tree). There is
// no ground truth, so only costs and constraint violations are printed. The
// sphere is fitted to the positions of the unconstrained solution (not to
// the starting point, which odometry drift distorts) by algebraic least
// squares, ‖p‖² = 2 cᵀp + (R² − ‖c‖²), which is linear in c and
// R² − ‖c‖²; the floor is the 2nd percentile of the unconstrained solution's
// heights, so that some poses violate it. The constant first pose is left out
// of the constraints: it is not a variable and need not lie on the fitted
// sphere. 2D files (VERTEX_SE2, EDGE_SE2) are rejected.
//
// The exit code is nonzero when a solve does not converge or the constrained
// solution violates a constraint by more than 1e-6.
//
// Usage:
//   pose_graph_sphere [--num_rings=25 --poses_per_ring=40 --seed=2500]
//   pose_graph_sphere --g2o=sphere2500.g2o [--max_poses=500]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <queue>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/autodiff_cost_function.h"
#include "ceres/manifold.h"
#include "ceres/problem.h"
#include "gflags/gflags.h"
#include "proxnlp/proxnlp.h"

DEFINE_int32(num_rings, 25, "Synthetic graph: number of rings of poses.");
DEFINE_int32(poses_per_ring, 40, "Synthetic graph: poses on each ring.");
DEFINE_double(radius, 10.0, "Synthetic graph: radius of the sphere.");
DEFINE_double(translation_sigma, 0.05,
              "Synthetic graph: standard deviation of the measurement noise "
              "on each translation coordinate.");
DEFINE_double(rotation_sigma, 0.01,
              "Synthetic graph: standard deviation, in radians, of the "
              "measurement noise on each rotation-vector coordinate.");
DEFINE_int32(seed, 2500, "Synthetic graph: seed of the noise generator.");
DEFINE_string(g2o, "",
              "Read this 3D g2o file instead of generating a synthetic graph.");
DEFINE_int32(max_poses, 0,
             "If positive, keep only the first max_poses poses (and the "
             "edges between them).");
DEFINE_bool(minimizer_progress, false, "Print one row per solver iteration.");
DEFINE_int32(max_num_iterations, 200, "Iteration limit of each solve.");
DEFINE_int32(num_threads, 1, "Threads used to evaluate the blocks.");
DEFINE_bool(warm_start, false,
            "Start the constrained solve from the unconstrained solution "
            "rather than from the starting point of the unconstrained one.");
// Defaults are the library's.
DEFINE_double(dual_tolerance, 1e-6,
              "Converged when the Lagrangian gradient is at most this.");
DEFINE_double(
    mu_min, 1e-9,
    "Smallest penalty parameter mu (Solver::Options::expert.mu_min).");

namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The violation above which the constrained solution counts as infeasible.
constexpr double kFeasibilityTolerance = 1e-6;

// A pose as the two parameter blocks the solver sees: plain arrays rather
// than Eigen members, so that a std::vector<Pose> holds the blocks without
// alignment concerns and never moves them once the problem is built.
struct Pose {
  double p[3] = {0.0, 0.0, 0.0};
  // Eigen order: x, y, z, w.
  double q[4] = {0.0, 0.0, 0.0, 1.0};

  Vector3d position() const { return Vector3d(p[0], p[1], p[2]); }
  Quaterniond rotation() const { return Quaterniond(q[3], q[0], q[1], q[2]); }
  void Set(const Vector3d& position, const Quaterniond& rotation) {
    Eigen::Map<Vector3d> p_map(p);
    Eigen::Map<Eigen::Vector4d> q_map(q);
    p_map = position;
    q_map = rotation.normalized().coeffs();
  }
};

// T_a⁻¹ T_b: pose b seen from pose a.
Pose Between(const Pose& a, const Pose& b) {
  const Quaterniond q_a_inverse = a.rotation().conjugate();
  Pose ab;
  ab.Set(q_a_inverse * (b.position() - a.position()),
         q_a_inverse * b.rotation());
  return ab;
}

// T_a T_ab.
Pose Compose(const Pose& a, const Pose& ab) {
  Pose b;
  b.Set(a.position() + a.rotation() * ab.position(),
        a.rotation() * ab.rotation());
  return b;
}

Pose Inverse(const Pose& a) {
  const Quaterniond q_inverse = a.rotation().conjugate();
  Pose inverse;
  inverse.Set(-(q_inverse * a.position()), q_inverse);
  return inverse;
}

// A relative-pose measurement of pose b in the frame of pose a.
struct Edge {
  int a = 0;
  int b = 0;
  Pose measured;
  // Upper-triangular U with UᵀU = information, so that ‖U e‖² = eᵀ Ω e.
  Matrix6d sqrt_information = Matrix6d::Identity();
};

struct PoseGraph {
  std::vector<Pose> poses;  // Starting point of both solves.
  std::vector<Edge> edges;
  std::vector<Pose> ground_truth;  // Empty for g2o files.
};

// [residual]
// The 6 weighted residuals of one edge. The rotation error is twice the
// vector part of q_ab_measured · q_ab⁻¹, which is the rotation vector to first
// order, so an information matrix for (translation, rotation vector) applies.
class RelativePoseError {
 public:
  RelativePoseError(const Pose& measured, const Matrix6d& sqrt_information)
      : p_ab_measured_(measured.position()),
        q_ab_measured_(measured.rotation()),
        sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* p_a_ptr, const T* q_a_ptr, const T* p_b_ptr,
                  const T* q_b_ptr, T* residuals_ptr) const {
    using Vector3T = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Vector3T> p_a(p_a_ptr);
    const Eigen::Map<const Vector3T> p_b(p_b_ptr);
    const Eigen::Map<const Eigen::Quaternion<T>> q_a(q_a_ptr);
    const Eigen::Map<const Eigen::Quaternion<T>> q_b(q_b_ptr);

    // The manifold keeps the quaternions at unit norm, so the conjugate is
    // the inverse.
    const Eigen::Quaternion<T> q_a_inverse = q_a.conjugate();
    const Vector3T p_ab = q_a_inverse * (p_b - p_a);
    const Eigen::Quaternion<T> q_ab = q_a_inverse * q_b;
    const Eigen::Quaternion<T> q_error =
        q_ab_measured_.template cast<T>() * q_ab.conjugate();

    Eigen::Matrix<T, 6, 1> error;
    error.template head<3>() = p_ab - p_ab_measured_.template cast<T>();
    error.template tail<3>() = T(2.0) * q_error.vec();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> residuals(residuals_ptr);
    residuals = sqrt_information_.template cast<T>() * error;
    return true;
  }

 private:
  Vector3d p_ab_measured_;
  Quaterniond q_ab_measured_;
  Matrix6d sqrt_information_;
};
// [residual]

// [constraint_functors]
// ‖p − c‖² − R² = 0. The squared form is polynomial, so its Hessian (2 I) is
// constant and the constraint is smooth everywhere, including at the centre.
class OnSphere {
 public:
  OnSphere(const Vector3d& centre, double radius)
      : centre_(centre), radius_(radius) {}

  template <typename T>
  bool operator()(const T* p, T* c) const {
    const T dx = p[0] - centre_.x();
    const T dy = p[1] - centre_.y();
    const T dz = p[2] - centre_.z();
    c[0] = dx * dx + dy * dy + dz * dz - radius_ * radius_;
    return true;
  }

 private:
  Vector3d centre_;
  double radius_;
};

// z_floor − z ≤ 0.
class AboveFloor {
 public:
  explicit AboveFloor(double z_floor) : z_floor_(z_floor) {}

  template <typename T>
  bool operator()(const T* p, T* c) const {
    c[0] = z_floor_ - p[2];
    return true;
  }

 private:
  double z_floor_;
};
// [constraint_functors]

// --- Synthetic graph ---------------------------------------------------------

// Rings of constant height, from just above the south pole to just below the
// north pole; along a ring the x axis points in the direction of travel and
// the z axis out of the sphere.
std::vector<Pose> SpherePoses(int num_rings, int poses_per_ring,
                              double radius) {
  std::vector<Pose> poses;
  poses.reserve(num_rings * poses_per_ring);
  for (int ring = 0; ring < num_rings; ++ring) {
    const double polar = M_PI * (ring + 1) / (num_rings + 1);
    for (int k = 0; k < poses_per_ring; ++k) {
      const double azimuth = 2.0 * M_PI * k / poses_per_ring;
      const Vector3d normal(std::sin(polar) * std::cos(azimuth),
                            std::sin(polar) * std::sin(azimuth),
                            -std::cos(polar));
      const Vector3d heading(-std::sin(azimuth), std::cos(azimuth), 0.0);
      Matrix3d frame;
      frame.col(0) = heading;
      frame.col(1) = normal.cross(heading);
      frame.col(2) = normal;
      Pose pose;
      pose.Set(radius * normal, Quaterniond(frame));
      poses.push_back(pose);
    }
  }
  return poses;
}

PoseGraph MakeSyntheticGraph() {
  PoseGraph graph;
  const int n = FLAGS_poses_per_ring;
  graph.ground_truth = SpherePoses(FLAGS_num_rings, n, FLAGS_radius);
  const int num_poses = static_cast<int>(graph.ground_truth.size());

  Matrix6d sqrt_information = Matrix6d::Zero();
  sqrt_information.diagonal().head<3>().setConstant(1.0 /
                                                    FLAGS_translation_sigma);
  sqrt_information.diagonal().tail<3>().setConstant(1.0 / FLAGS_rotation_sigma);

  // Edges in a fixed order (odometry, then loop closures) and the noise drawn
  // in that order, so a seed always gives the same graph.
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i + 1 < num_poses; ++i) pairs.emplace_back(i, i + 1);
  for (int i = 0; i + n < num_poses; ++i) pairs.emplace_back(i, i + n);

  std::mt19937 rng(FLAGS_seed);
  std::normal_distribution<double> translation_noise(0.0,
                                                     FLAGS_translation_sigma);
  std::normal_distribution<double> rotation_noise(0.0, FLAGS_rotation_sigma);
  for (const auto& [a, b] : pairs) {
    const Pose truth = Between(graph.ground_truth[a], graph.ground_truth[b]);
    Vector3d dp, dtheta;
    for (int k = 0; k < 3; ++k) dp[k] = translation_noise(rng);
    for (int k = 0; k < 3; ++k) dtheta[k] = rotation_noise(rng);
    const double angle = dtheta.norm();
    const Quaterniond dq =
        angle > 0.0 ? Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle))
                    : Quaterniond::Identity();
    Edge edge;
    edge.a = a;
    edge.b = b;
    edge.measured.Set(truth.position() + dp, truth.rotation() * dq);
    edge.sqrt_information = sqrt_information;
    graph.edges.push_back(edge);
  }

  // Start from the true first pose and the chained (drifting) odometry.
  graph.poses.resize(num_poses);
  if (num_poses > 0) graph.poses[0] = graph.ground_truth[0];
  for (int i = 0; i + 1 < num_poses; ++i) {
    graph.poses[i + 1] = Compose(graph.poses[i], graph.edges[i].measured);
  }
  return graph;
}

// --- g2o files ---------------------------------------------------------------

// Calls visit(edge, from, to) for the edges of a breadth-first spanning tree
// from pose 0, each time a pose `to` is first reached from pose `from`.
// Returns the number of poses reached (pose 0 included).
template <typename Visitor>
int VisitBreadthFirst(const PoseGraph& graph, Visitor visit) {
  const int num_poses = static_cast<int>(graph.poses.size());
  std::vector<std::vector<int>> incident(num_poses);
  for (int e = 0; e < static_cast<int>(graph.edges.size()); ++e) {
    incident[graph.edges[e].a].push_back(e);
    incident[graph.edges[e].b].push_back(e);
  }
  std::vector<bool> reached(num_poses, false);
  std::queue<int> frontier;
  reached[0] = true;
  frontier.push(0);
  int num_reached = 1;
  while (!frontier.empty()) {
    const int i = frontier.front();
    frontier.pop();
    for (int e : incident[i]) {
      const Edge& edge = graph.edges[e];
      const int j = edge.a == i ? edge.b : edge.a;
      if (reached[j]) continue;
      reached[j] = true;
      ++num_reached;
      visit(edge, i, j);
      frontier.push(j);
    }
  }
  return num_reached;
}

// Reads VERTEX_SE3:QUAT and EDGE_SE3:QUAT lines. Vertex ids are mapped to
// 0..n−1 in increasing order. Returns false with a message on a 2D file, a
// malformed line or a non-positive-definite information matrix.
bool ReadG2o(const std::string& filename, PoseGraph* graph,
             std::string* error) {
  std::ifstream file(filename);
  if (!file) {
    *error = "cannot open " + filename;
    return false;
  }
  std::map<int, Pose> vertices;
  struct RawEdge {
    int a, b;
    Edge edge;
  };
  std::vector<RawEdge> raw_edges;
  std::map<std::string, int> skipped;
  std::string line;
  int line_number = 0;
  while (std::getline(file, line)) {
    ++line_number;
    std::istringstream in(line);
    std::string tag;
    if (!(in >> tag) || tag[0] == '#') continue;
    const std::string where = filename + ":" + std::to_string(line_number);
    if (tag == "VERTEX_SE2" || tag == "EDGE_SE2") {
      *error = where + ": " + tag +
               " is a 2D pose graph; this example reads 3D graphs "
               "(VERTEX_SE3:QUAT, EDGE_SE3:QUAT) only.";
      return false;
    }
    if (tag == "VERTEX_SE3:QUAT") {
      int id;
      double v[7];
      if (!(in >> id >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6])) {
        *error = where + ": malformed VERTEX_SE3:QUAT";
        return false;
      }
      Pose pose;
      pose.Set(Vector3d(v[0], v[1], v[2]), Quaterniond(v[6], v[3], v[4], v[5]));
      vertices[id] = pose;
    } else if (tag == "EDGE_SE3:QUAT") {
      RawEdge raw;
      double v[7];
      bool ok = static_cast<bool>(in >> raw.a >> raw.b);
      for (double& value : v) ok = ok && static_cast<bool>(in >> value);
      Matrix6d information;
      for (int i = 0; i < 6; ++i) {
        for (int j = i; j < 6; ++j) {
          ok = ok && static_cast<bool>(in >> information(i, j));
          information(j, i) = information(i, j);
        }
      }
      if (!ok) {
        *error = where + ": malformed EDGE_SE3:QUAT";
        return false;
      }
      raw.edge.measured.Set(Vector3d(v[0], v[1], v[2]),
                            Quaterniond(v[6], v[3], v[4], v[5]));
      const Eigen::LLT<Matrix6d> llt(information);
      if (llt.info() != Eigen::Success) {
        *error = where + ": information matrix is not positive definite";
        return false;
      }
      raw.edge.sqrt_information = llt.matrixU();
      raw_edges.push_back(raw);
    } else {
      ++skipped[tag];
    }
  }
  for (const auto& [tag, count] : skipped) {
    std::cerr << "Warning: skipped " << count << " " << tag << " line(s).\n";
  }
  if (raw_edges.empty()) {
    *error = filename + ": no EDGE_SE3:QUAT lines";
    return false;
  }

  // Every id named by a vertex or an edge is a pose.
  std::map<int, int> index;
  for (const auto& [id, pose] : vertices) index[id] = 0;
  for (const RawEdge& raw : raw_edges) {
    index[raw.a] = 0;
    index[raw.b] = 0;
  }
  int next = 0;
  for (auto& [id, i] : index) i = next++;
  const int num_poses = next;

  graph->poses.assign(num_poses, Pose());
  std::vector<bool> known(num_poses, false);
  for (const auto& [id, pose] : vertices) {
    graph->poses[index[id]] = pose;
    known[index[id]] = true;
  }
  for (const RawEdge& raw : raw_edges) {
    Edge edge = raw.edge;
    edge.a = index[raw.a];
    edge.b = index[raw.b];
    graph->edges.push_back(edge);
  }

  // Poses without a vertex line: chain the measurements outwards from the
  // first pose (which is the origin when it has no vertex line either).
  known[0] = true;
  VisitBreadthFirst(*graph, [&](const Edge& edge, int from, int to) {
    if (known[to]) return;
    graph->poses[to] =
        edge.a == from ? Compose(graph->poses[from], edge.measured)
                       : Compose(graph->poses[from], Inverse(edge.measured));
    known[to] = true;
  });
  return true;
}

// Keeps poses 0..max_poses−1 and the edges between them.
void Truncate(int max_poses, PoseGraph* graph) {
  if (max_poses <= 0 || max_poses >= static_cast<int>(graph->poses.size())) {
    return;
  }
  graph->poses.resize(max_poses);
  if (!graph->ground_truth.empty()) graph->ground_truth.resize(max_poses);
  std::vector<Edge> kept;
  for (const Edge& edge : graph->edges) {
    if (edge.a < max_poses && edge.b < max_poses) kept.push_back(edge);
  }
  graph->edges.swap(kept);
}

// --- Problem and diagnostics -------------------------------------------------

// [build]
// Adds the residual blocks and manifolds of `graph` to `problem`, with pose 0
// held constant. The manifold is owned by the problem's caller so that one
// instance serves every quaternion block.
void BuildPoseGraphProblem(ceres::Manifold* quaternion_manifold,
                           PoseGraph* graph, ceres::Problem* problem) {
  for (const Edge& edge : graph->edges) {
    Pose& a = graph->poses[edge.a];
    Pose& b = graph->poses[edge.b];
    problem->AddResidualBlock(
        new ceres::AutoDiffCostFunction<RelativePoseError, 6, 3, 4, 3, 4>(
            new RelativePoseError(edge.measured, edge.sqrt_information)),
        nullptr, a.p, a.q, b.p, b.q);
  }
  for (Pose& pose : graph->poses) {
    if (problem->HasParameterBlock(pose.q)) {
      problem->SetManifold(pose.q, quaternion_manifold);
    }
  }
  problem->SetParameterBlockConstant(graph->poses[0].p);
  problem->SetParameterBlockConstant(graph->poses[0].q);
}
// [build]

// The sphere through `poses` in the least-squares sense of the algebraic fit
// ‖p‖² = 2 cᵀp + d, d = R² − ‖c‖².
void FitSphere(const std::vector<Pose>& poses, Vector3d* centre,
               double* radius) {
  Eigen::MatrixXd a(poses.size(), 4);
  Eigen::VectorXd b(poses.size());
  for (int i = 0; i < static_cast<int>(poses.size()); ++i) {
    const Vector3d p = poses[i].position();
    a.row(i) << 2.0 * p.transpose(), 1.0;
    b[i] = p.squaredNorm();
  }
  const Eigen::Vector4d x = a.colPivHouseholderQr().solve(b);
  *centre = x.head<3>();
  *radius = std::sqrt(std::max(0.0, x[3] + centre->squaredNorm()));
}

double Percentile(std::vector<double> values, double fraction) {
  const int k = std::clamp(static_cast<int>(fraction * values.size()), 0,
                           static_cast<int>(values.size()) - 1);
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

struct Constraints {
  Vector3d centre = Vector3d::Zero();
  double radius = 1.0;
  double z_floor = 0.0;
};

// Violations of the constraints by the variable poses (all but pose 0).
struct Violation {
  double sphere = 0.0;  // max |‖p − c‖² − R²|
  double floor = 0.0;   // max (z_floor − z)₊
  int num_below_floor = 0;
  double max() const { return std::max(sphere, floor); }
};

Violation ComputeViolation(const std::vector<Pose>& poses,
                           const Constraints& constraints) {
  Violation v;
  for (int i = 1; i < static_cast<int>(poses.size()); ++i) {
    const Vector3d p = poses[i].position();
    v.sphere =
        std::max(v.sphere, std::abs((p - constraints.centre).squaredNorm() -
                                    constraints.radius * constraints.radius));
    const double below = constraints.z_floor - p.z();
    if (below > 0.0) {
      ++v.num_below_floor;
      v.floor = std::max(v.floor, below);
    }
  }
  return v;
}

struct Errors {
  double rms_position = 0.0;
  double max_position = 0.0;
  double rms_rotation_in_degrees = 0.0;
  double max_rotation_in_degrees = 0.0;
};

Errors ComputeErrors(const std::vector<Pose>& poses,
                     const std::vector<Pose>& truth) {
  Errors e;
  for (int i = 0; i < static_cast<int>(poses.size()); ++i) {
    const double dp = (poses[i].position() - truth[i].position()).norm();
    const double dr =
        truth[i].rotation().angularDistance(poses[i].rotation()) * 180.0 / M_PI;
    e.rms_position += dp * dp;
    e.rms_rotation_in_degrees += dr * dr;
    e.max_position = std::max(e.max_position, dp);
    e.max_rotation_in_degrees = std::max(e.max_rotation_in_degrees, dr);
  }
  const double n = std::max<size_t>(poses.size(), 1);
  e.rms_position = std::sqrt(e.rms_position / n);
  e.rms_rotation_in_degrees = std::sqrt(e.rms_rotation_in_degrees / n);
  return e;
}

void PrintErrors(const std::vector<Pose>& poses,
                 const std::vector<Pose>& truth) {
  const Errors e = ComputeErrors(poses, truth);
  std::printf(
      "  error to ground truth: position RMS %.4f max %.4f, rotation RMS "
      "%.4f deg max %.4f deg\n",
      e.rms_position, e.max_position, e.rms_rotation_in_degrees,
      e.max_rotation_in_degrees);
}

void PrintSolution(const char* name, const proxnlp::Solver::Summary& summary,
                   const PoseGraph& graph, const std::vector<Pose>& poses,
                   const Constraints& constraints) {
  std::printf("%s: %s, cost %.6e -> %.6e, %d iterations, %.3f s\n", name,
              proxnlp::ToString(summary.termination_type), summary.initial_cost,
              summary.final_cost, summary.num_iterations,
              summary.total_time_in_seconds);
  if (!graph.ground_truth.empty()) PrintErrors(poses, graph.ground_truth);
  const Violation v = ComputeViolation(poses, constraints);
  std::printf(
      "  constraint violation: sphere max |‖p-c‖²-R²| %.3e, floor max %.3e "
      "(%d poses below)\n",
      v.sphere, v.floor, v.num_below_floor);
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Solves a 3D pose graph on a sphere without and with proxnlp "
      "constraints (on the sphere, above a floor).");
  gflags::ParseCommandLineFlags(&argc, &argv, true);

  PoseGraph graph;
  if (FLAGS_g2o.empty()) {
    if (FLAGS_num_rings < 1 || FLAGS_poses_per_ring < 2 ||
        !(FLAGS_radius > 0.0) || !(FLAGS_translation_sigma > 0.0) ||
        !(FLAGS_rotation_sigma > 0.0)) {
      std::cerr << "Need num_rings >= 1, poses_per_ring >= 2 and positive "
                   "radius and sigmas.\n";
      return 2;
    }
    graph = MakeSyntheticGraph();
  } else {
    std::string error;
    if (!ReadG2o(FLAGS_g2o, &graph, &error)) {
      std::cerr << "Error: " << error << "\n";
      return 2;
    }
  }
  Truncate(FLAGS_max_poses, &graph);
  // A pose not linked to the constant first one would leave its gauge free.
  const int num_reached =
      VisitBreadthFirst(graph, [](const Edge&, int, int) {});
  if (graph.poses.size() < 2 ||
      num_reached != static_cast<int>(graph.poses.size())) {
    std::cerr << "Error: the pose graph needs at least two poses, all "
                 "linked to the first by edges ("
              << graph.poses.size() - num_reached << " poses are not).\n";
    return 2;
  }
  std::printf("Pose graph: %zu poses, %zu edges (%s)\n", graph.poses.size(),
              graph.edges.size(),
              FLAGS_g2o.empty() ? "synthetic sphere" : FLAGS_g2o.c_str());

  const std::vector<Pose> start = graph.poses;
  // [options]
  proxnlp::Solver::Options options;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.num_threads = FLAGS_num_threads;
  options.minimizer_progress_to_stdout = FLAGS_minimizer_progress;
  options.dual_tolerance = FLAGS_dual_tolerance;
  options.expert.mu_min = FLAGS_mu_min;
  // [options]

  // [manifold]
  // Both problems borrow the manifold, so it outlives them.
  ceres::EigenQuaternionManifold quaternion_manifold;
  ceres::Problem::Options ceres_options;
  ceres_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  // [manifold]

  // --- 1. Unconstrained ------------------------------------------------------
  proxnlp::Solver::Summary unconstrained_summary;
  std::vector<Pose> unconstrained;
  {
    // [unconstrained]
    ceres::Problem ceres_problem(ceres_options);
    BuildPoseGraphProblem(&quaternion_manifold, &graph, &ceres_problem);
    proxnlp::Problem problem(&ceres_problem);
    proxnlp::Solve(options, &problem, &unconstrained_summary);
    // [unconstrained]
    unconstrained = graph.poses;
  }
  std::cout << "\n=== Unconstrained ===\n"
            << unconstrained_summary.FullReport() << "\n";

  // The constraints: known for a synthetic graph, fitted for a file.
  Constraints constraints;
  if (graph.ground_truth.empty()) {
    FitSphere(unconstrained, &constraints.centre, &constraints.radius);
    std::vector<double> heights;
    for (const Pose& pose : unconstrained) heights.push_back(pose.p[2]);
    constraints.z_floor = Percentile(heights, 0.02);
  } else {
    constraints.radius = FLAGS_radius;
    double z_floor = graph.ground_truth[0].p[2];
    for (const Pose& pose : graph.ground_truth) {
      z_floor = std::min(z_floor, pose.p[2]);
    }
    constraints.z_floor = z_floor;
  }

  // --- 2. Constrained --------------------------------------------------------
  graph.poses = FLAGS_warm_start ? unconstrained : start;
  proxnlp::Solver::Summary constrained_summary;
  std::vector<Pose> constrained;
  {
    // [constrained]
    ceres::Problem ceres_problem(ceres_options);
    BuildPoseGraphProblem(&quaternion_manifold, &graph, &ceres_problem);
    proxnlp::Problem problem(&ceres_problem);
    bool valid = true;
    for (int i = 1; i < static_cast<int>(graph.poses.size()); ++i) {
      double* p = graph.poses[i].p;
      valid = valid &&
              problem.AddEqualityConstraintBlock(
                  new proxnlp::AutoDiffFunction<OnSphere, 1, 3>(
                      new OnSphere(constraints.centre, constraints.radius)),
                  p) != nullptr;
      valid = valid && problem.AddInequalityConstraintBlock(
                           new proxnlp::AutoDiffFunction<AboveFloor, 1, 3>(
                               new AboveFloor(constraints.z_floor)),
                           p) != nullptr;
    }
    std::string error;
    if (!valid || !problem.IsValid(&error)) {
      std::cerr << "Error: constraint block rejected: " << error << "\n";
      return 1;
    }
    proxnlp::Solve(options, &problem, &constrained_summary);
    // [constrained]
    constrained = graph.poses;
  }
  std::cout << "\n=== Constrained: on the sphere, above the floor ===\n"
            << constrained_summary.FullReport() << "\n";

  std::printf(
      "\nConstraints: centre (%.4f, %.4f, %.4f), radius %.4f (%s), floor "
      "z >= %.4f, on %zu poses\n",
      constraints.centre.x(), constraints.centre.y(), constraints.centre.z(),
      constraints.radius, graph.ground_truth.empty() ? "fitted" : "known",
      constraints.z_floor, graph.poses.size() - 1);
  if (!graph.ground_truth.empty()) {
    std::printf("start (odometry):\n");
    PrintErrors(start, graph.ground_truth);
  }
  PrintSolution("unconstrained", unconstrained_summary, graph, unconstrained,
                constraints);
  PrintSolution("constrained", constrained_summary, graph, constrained,
                constraints);

  int status = 0;
  if (unconstrained_summary.termination_type !=
      proxnlp::TerminationType::CONVERGENCE) {
    std::printf("FAILED: the unconstrained solve did not converge: %s\n",
                unconstrained_summary.message.c_str());
    status = 1;
  }
  if (constrained_summary.termination_type !=
      proxnlp::TerminationType::CONVERGENCE) {
    std::printf("FAILED: the constrained solve did not converge: %s\n",
                constrained_summary.message.c_str());
    status = 1;
  }
  const double violation = ComputeViolation(constrained, constraints).max();
  if (!(violation <= kFeasibilityTolerance)) {
    std::printf(
        "FAILED: the constrained solution violates its constraints "
        "by %.3e > %.0e\n",
        violation, kFeasibilityTolerance);
    status = 1;
  }
  return status;
}
