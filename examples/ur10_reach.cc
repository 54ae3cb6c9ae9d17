// proxnlp example: a UR10-like arm reaches waypoints at given times while
// spheres around its wrist and end effector stay out of cylinders (the
// obstacle-avoidance example of the ProxNLP paper, fig. 3).
//
// Model (multiple shooting in joint space, N intervals of dt = horizon / N):
//
//   variables    q_k ∈ R⁶ (joint angles, k = 1..N; q_0 is given, constant)
//                v_k ∈ R⁶ (joint velocities, k = 0..N−1)
//   minimize     ½ Σ_k dt ‖v_k‖²                       (Ceres residuals)
//   subject to   q_{k+1} − q_k − dt v_k = 0            (equality blocks)
//                p_ee(q_{k_w}) − p_w = 0 for each waypoint w, reached at
//                the knot k_w nearest its time t_w    (equality blocks)
//                r_c + r_s − dist(o_s(q_k), axis_c) ≤ 0 for every knot
//                k ≥ 1, sphere s ∈ {wrist, end effector}, cylinder c
//                                                      (inequality blocks)
//                q_min ≤ q_k ≤ q_max, |v_k| ≤ v_max    (parameter bounds)
//
// The forward kinematics is that of the published standard Denavit–
// Hartenberg parameters of the UR10 (Universal Robots): frame i is frame
// i−1 moved by Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i). The end effector is the
// origin of frame 6 (the tool flange), the wrist the origin of frame 4 (on
// the wrist-2 axis). Only the two spheres are checked for collisions, as in
// the paper, and only at the knots.
//
// The waypoints are positions (not orientations). The start trajectory is
// the joint-space linear interpolation between q_0 and an inverse-kinematics
// solution of each waypoint, each computed by a plain ceres::Solve from the
// previous one; that start goes through the obstacles, and the solver pushes
// the path out of them.
//
// After the solve the answer is checked independently, in plain double with
// a second forward-kinematics implementation (products of 4×4 homogeneous
// DH matrices): the end effector at each waypoint knot within 1e-4 of its
// waypoint, every clearance ≥ −1e-6, the dynamics satisfied, the joint and
// velocity limits respected, and at least one clearance active (zero with a
// positive multiplier), without which the obstacles would not matter. The
// exit code is nonzero when any check fails or the solve does not converge.
//
// The default horizon, 1.5 s, is short enough for the base and shoulder
// speed limits to bind over part of the motion (down to 1.35 s the problem
// still solves; from 1.3 s down the solver reports INFEASIBLE).
//
// With --plot_dir=D it writes the data tables and D/ur10_reach_path.png (the
// end-effector and wrist paths with the cylinders, the waypoints and arm
// snapshots, in 3D and three projections), D/ur10_reach_clearance.png (each
// clearance over time) and D/ur10_reach_velocity.png (each joint velocity
// over time, as a fraction of its limit).
//
// Usage: ur10_reach [--num_intervals=60] [--horizon=1.5]
//                   [--plot_dir=docs/images]

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/autodiff_cost_function.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "gflags/gflags.h"
#include "plotting.h"
#include "proxnlp/proxnlp.h"

DEFINE_int32(num_intervals, 60,
             "Number of shooting intervals N over the horizon. A multiple of "
             "3 puts the waypoints exactly at their times; otherwise each is "
             "moved to the nearest knot, which can leave a segment too short "
             "for the speed limits (at the default horizon, N = 4, 5 and 7 "
             "are infeasible).");
DEFINE_double(horizon, 1.5,
              "Duration of the motion in seconds; the waypoints are reached "
              "at a third, two thirds and the end of it.");
DEFINE_string(plot_dir, "",
              "If set, write data tables and PNG plots into this directory.");
DEFINE_bool(minimizer_progress, false, "Print one row per solver iteration.");
DEFINE_int32(max_num_iterations, 500, "Newton iteration limit.");
DEFINE_string(hessian, "exact",
              "Hessian approximation: exact, gauss_newton or bfgs.");
DEFINE_string(linear_solver, "auto",
              "Linear solver: auto, dense_ldlt, sparse_ldlt or "
              "sparse_cholesky.");

namespace {

using Vector3d = Eigen::Vector3d;
constexpr int kNumJoints = 6;
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

// [dh]
// Standard DH parameters of the UR10 as published by Universal Robots
// (metres, radians); the joint angle θ_i is the fourth parameter of row i.
struct DhRow {
  double d;
  double a;
  double alpha;
};
constexpr DhRow kUr10Dh[kNumJoints] = {
    {0.1273, 0.0, M_PI / 2},    // base
    {0.0, -0.612, 0.0},         // shoulder
    {0.0, -0.5723, 0.0},        // elbow
    {0.163941, 0.0, M_PI / 2},  // wrist 1
    {0.1157, 0.0, -M_PI / 2},   // wrist 2
    {0.0922, 0.0, 0.0},         // wrist 3
};

// Origins of DH frames 1..6 in the base frame, for any scalar type (double,
// ceres::Jet, proxnlp's second-order scalar). The frame is carried as a
// rotation R and an origin p: moving by Rz(θ) Tz(d) Tx(a) Rx(α) gives
// p ← p + R (a cos θ, a sin θ, d) and R ← R Rz(θ) Rx(α).
template <typename T>
std::array<Eigen::Matrix<T, 3, 1>, kNumJoints> FrameOrigins(const T* q) {
  using Vector3T = Eigen::Matrix<T, 3, 1>;
  using Matrix3T = Eigen::Matrix<T, 3, 3>;
  Matrix3T rotation = Matrix3T::Identity();
  Vector3T origin = Vector3T::Zero();
  std::array<Vector3T, kNumJoints> origins;
  for (int i = 0; i < kNumJoints; ++i) {
    const DhRow& row = kUr10Dh[i];
    const T c = cos(q[i]);
    const T s = sin(q[i]);
    const double ca = std::cos(row.alpha);
    const double sa = std::sin(row.alpha);
    origin += rotation * Vector3T(row.a * c, row.a * s, T(row.d));
    Matrix3T step;
    step << c, -s * ca, s * sa,  //
        s, c * ca, -c * sa,      //
        T(0.0), T(sa), T(ca);
    rotation = (rotation * step).eval();
    origins[i] = origin;
  }
  return origins;
}
// [dh]

// The two collision spheres: centre = origin of a DH frame, and radius.
struct CollisionSphere {
  const char* name;
  int frame;  // 1-based DH frame.
  double radius;
};
constexpr int kNumSpheres = 2;
constexpr CollisionSphere kSpheres[kNumSpheres] = {
    {"wrist", 4, 0.09},
    {"end effector", 6, 0.07},
};

// An infinite cylinder: a point on its axis, the unit axis and the radius.
// The plots draw it between `from` and `to` along the axis.
struct Cylinder {
  const char* name;
  Vector3d point;
  Vector3d axis;
  double radius;
  double from;
  double to;
};
constexpr int kNumCylinders = 3;
constexpr int kNumClearances = kNumSpheres * kNumCylinders;

std::array<Cylinder, kNumCylinders> Obstacles() {
  return {{
      {"post A", Vector3d(-0.45, -0.75, 0.0), Vector3d::UnitZ(), 0.08, 0.0,
       1.2},
      {"post B", Vector3d(0.35, -0.55, 0.0), Vector3d::UnitZ(), 0.08, 0.0, 1.2},
      {"bar", Vector3d(0.3, 0.0, 0.5), Vector3d::UnitY(), 0.06, -1.1, 0.3},
  }};
}

// Waypoints of the end effector and the times they are reached at: a third,
// two thirds and the whole of the horizon.
struct Waypoint {
  double time;
  Vector3d position;
};
std::vector<Waypoint> Waypoints(double horizon) {
  return {
      {horizon / 3, Vector3d(-0.62, -0.62, 0.37)},
      {2 * horizon / 3, Vector3d(0.11, -0.80, 0.09)},
      {horizon, Vector3d(0.55, -0.14, 0.92)},
  };
}

// Start configuration: upper arm up, forearm level, tool pointing down.
JointVector StartConfiguration() {
  JointVector q;
  q << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  return q;
}

// [limits]
// Maximum joint speeds of the UR10 data sheet: 120°/s for the base and
// shoulder, 180°/s for the elbow and the wrists.
JointVector VelocityLimits() {
  JointVector v;
  v << 2 * M_PI / 3, 2 * M_PI / 3, M_PI, M_PI, M_PI, M_PI;
  return v;
}
// Joint ranges: ±2π as on the UR10, except the shoulder kept in [−π, 0] so
// that the upper arm stays above the base's horizontal plane.
JointVector LowerJointLimits() {
  JointVector q;
  q << -2 * M_PI, -M_PI, -2 * M_PI, -2 * M_PI, -2 * M_PI, -2 * M_PI;
  return q;
}
JointVector UpperJointLimits() {
  JointVector q;
  q << 2 * M_PI, 0.0, 2 * M_PI, 2 * M_PI, 2 * M_PI, 2 * M_PI;
  return q;
}
// [limits]

// [functors]
// √dt v: the cost ½ dt ‖v‖² of one interval, a Ceres residual block.
struct VelocityCost {
  explicit VelocityCost(double dt) : sqrt_dt(std::sqrt(dt)) {}
  template <typename T>
  bool operator()(const T* v, T* r) const {
    for (int j = 0; j < kNumJoints; ++j) r[j] = sqrt_dt * v[j];
    return true;
  }
  double sqrt_dt;
};

// Multiple shooting: q_{k+1} − q_k − dt v_k = 0.
struct Dynamics {
  explicit Dynamics(double dt) : dt(dt) {}
  template <typename T>
  bool operator()(const T* q, const T* v, const T* q_next, T* c) const {
    for (int j = 0; j < kNumJoints; ++j) c[j] = q_next[j] - q[j] - dt * v[j];
    return true;
  }
  double dt;
};

// p_ee(q) − p_w = 0.
struct ReachWaypoint {
  explicit ReachWaypoint(const Vector3d& target) : target(target) {}
  template <typename T>
  bool operator()(const T* q, T* c) const {
    const Eigen::Matrix<T, 3, 1> p = FrameOrigins(q)[kNumJoints - 1];
    for (int i = 0; i < 3; ++i) c[i] = p[i] - target[i];
    return true;
  }
  Vector3d target;
};

// Distance from x to the axis of `cylinder`, minus the radii:
// ‖w − (w·u) u‖ − r_c − r_s with w = x − a. Written for any scalar type.
template <typename T>
T Clearance(const Eigen::Matrix<T, 3, 1>& x, const Cylinder& cylinder,
            double sphere_radius) {
  const Eigen::Matrix<T, 3, 1> w = x - cylinder.point.cast<T>();
  const Eigen::Matrix<T, 3, 1> radial =
      w - w.dot(cylinder.axis.cast<T>()) * cylinder.axis.cast<T>();
  return sqrt(radial.squaredNorm()) - (cylinder.radius + sphere_radius);
}

// All clearances of one knot, as c = −clearance ≤ 0 (sphere-major order).
struct KeepOut {
  explicit KeepOut(const std::array<Cylinder, kNumCylinders>& cylinders)
      : cylinders(cylinders) {}
  template <typename T>
  bool operator()(const T* q, T* c) const {
    const auto origins = FrameOrigins(q);
    for (int s = 0; s < kNumSpheres; ++s) {
      for (int o = 0; o < kNumCylinders; ++o) {
        c[s * kNumCylinders + o] = -Clearance(origins[kSpheres[s].frame - 1],
                                              cylinders[o], kSpheres[s].radius);
      }
    }
    return true;
  }
  std::array<Cylinder, kNumCylinders> cylinders;
};
// [functors]

// Inverse-kinematics residual for the start trajectory: the end-effector
// error, and a small pull towards the previous configuration, which picks
// one of the many solutions (6 joints, 3 equations) near the previous one.
struct IkResidual {
  IkResidual(const Vector3d& target, const JointVector& previous)
      : target(target), previous(previous) {}
  template <typename T>
  bool operator()(const T* q, T* r) const {
    const Eigen::Matrix<T, 3, 1> p = FrameOrigins(q)[kNumJoints - 1];
    for (int i = 0; i < 3; ++i) r[i] = p[i] - target[i];
    for (int j = 0; j < kNumJoints; ++j) {
      r[3 + j] = kPull * (q[j] - previous[j]);
    }
    return true;
  }
  static constexpr double kPull = 1e-3;
  Vector3d target;
  JointVector previous;
};

JointVector InverseKinematics(const Vector3d& target,
                              const JointVector& previous) {
  JointVector q = previous;
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<IkResidual, 3 + kNumJoints, kNumJoints>(
          new IkResidual(target, previous)),
      nullptr, q.data());
  ceres::Solver::Options options;
  options.max_num_iterations = 100;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return q;
}

// [start]
// Start trajectory: the joint-space linear interpolation between the start
// configuration and an IK solution of each waypoint, at its knot; the
// velocities are the matching finite differences, so the start satisfies
// the dynamics and (to IK accuracy) the waypoints, but not the obstacles.
// Knots after the last waypoint repeat its configuration.
void StartTrajectory(const std::vector<Waypoint>& waypoints,
                     const std::vector<int>& waypoint_knots, int n, double dt,
                     std::vector<JointVector>* q, std::vector<JointVector>* v) {
  std::vector<int> knots = {0};
  std::vector<JointVector> anchors = {StartConfiguration()};
  for (size_t w = 0; w < waypoints.size(); ++w) {
    anchors.push_back(InverseKinematics(waypoints[w].position, anchors.back()));
    knots.push_back(waypoint_knots[w]);
  }
  q->resize(n + 1);
  v->resize(n);
  size_t segment = 0;
  for (int k = 0; k <= n; ++k) {
    while (segment + 2 < knots.size() && k > knots[segment + 1]) ++segment;
    const int k0 = knots[segment];
    const int k1 = knots[segment + 1];
    const double s =
        k1 > k0 ? std::clamp(double(k - k0) / (k1 - k0), 0.0, 1.0) : 1.0;
    (*q)[k] = (1 - s) * anchors[segment] + s * anchors[segment + 1];
  }
  for (int k = 0; k < n; ++k) (*v)[k] = ((*q)[k + 1] - (*q)[k]) / dt;
}
// [start]

// --- Independent checks ------------------------------------------------------

// Frame origins again, as products of 4×4 homogeneous DH matrices in double:
// a second implementation of the kinematics to check the solution with.
std::array<Vector3d, kNumJoints> FrameOriginsHomogeneous(const double* q) {
  Eigen::Matrix4d frame = Eigen::Matrix4d::Identity();
  std::array<Vector3d, kNumJoints> origins;
  for (int i = 0; i < kNumJoints; ++i) {
    const DhRow& row = kUr10Dh[i];
    Eigen::Matrix4d rot_z = Eigen::Matrix4d::Identity();
    rot_z.topLeftCorner<2, 2>() << std::cos(q[i]), -std::sin(q[i]),
        std::sin(q[i]), std::cos(q[i]);
    Eigen::Matrix4d trans_z = Eigen::Matrix4d::Identity();
    trans_z(2, 3) = row.d;
    Eigen::Matrix4d trans_x = Eigen::Matrix4d::Identity();
    trans_x(0, 3) = row.a;
    Eigen::Matrix4d rot_x = Eigen::Matrix4d::Identity();
    rot_x.block<2, 2>(1, 1) << std::cos(row.alpha), -std::sin(row.alpha),
        std::sin(row.alpha), std::cos(row.alpha);
    frame = frame * rot_z * trans_z * trans_x * rot_x;
    origins[i] = frame.topRightCorner<3, 1>();
  }
  return origins;
}

// Distance from x to a cylinder's axis minus the radii, by projecting on the
// axis line through two of its points (independent of Clearance's formula).
double ClearanceCheck(const Vector3d& x, const Cylinder& cylinder,
                      double sphere_radius) {
  const Vector3d a = cylinder.point;
  const Vector3d b = cylinder.point + cylinder.axis;
  const double t = (x - a).dot(b - a) / (b - a).squaredNorm();
  return (x - (a + t * (b - a))).norm() - cylinder.radius - sphere_radius;
}

// The clearances of every knot, from the homogeneous kinematics.
std::vector<std::array<double, kNumClearances>> AllClearances(
    const std::vector<JointVector>& q,
    const std::array<Cylinder, kNumCylinders>& cylinders) {
  std::vector<std::array<double, kNumClearances>> clearances;
  for (const JointVector& qk : q) {
    const auto origins = FrameOriginsHomogeneous(qk.data());
    std::array<double, kNumClearances> row;
    for (int s = 0; s < kNumSpheres; ++s) {
      for (int o = 0; o < kNumCylinders; ++o) {
        row[s * kNumCylinders + o] = ClearanceCheck(
            origins[kSpheres[s].frame - 1], cylinders[o], kSpheres[s].radius);
      }
    }
    clearances.push_back(row);
  }
  return clearances;
}

// Per sphere–cylinder pair: the smallest clearance of the start trajectory
// and of the solution over the variable knots, and the number of knots where
// it is active.
void PrintClearances(
    const std::vector<std::array<double, kNumClearances>>& start_clearances,
    const std::vector<std::array<double, kNumClearances>>& clearances,
    const std::array<Cylinder, kNumCylinders>& cylinders) {
  const int n = static_cast<int>(clearances.size()) - 1;
  std::printf("%-13s %-7s %12s %12s %7s\n", "sphere", "cylinder", "start min",
              "solution min", "active");
  for (int s = 0; s < kNumSpheres; ++s) {
    for (int o = 0; o < kNumCylinders; ++o) {
      const int i = s * kNumCylinders + o;
      double start_min = std::numeric_limits<double>::infinity();
      double solution_min = start_min;
      int active = 0;
      for (int k = 1; k <= n; ++k) {
        start_min = std::min(start_min, start_clearances[k][i]);
        solution_min = std::min(solution_min, clearances[k][i]);
        if (clearances[k][i] < 1e-5) ++active;
      }
      std::printf("%-13s %-7s %12.4f %12.2e %7d\n", kSpheres[s].name,
                  cylinders[o].name, start_min, solution_min, active);
    }
  }
}

// --- Command line ------------------------------------------------------------

std::string Lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(c));
  return text;
}

// --- Plots -------------------------------------------------------------------

// Rows of the arm's polyline (base, then the origins of frames 1..6) for a
// few knots, each snapshot followed by a row of NaNs, which gnuplot takes as
// a break in the line.
std::vector<std::vector<double>> ArmSnapshots(const std::vector<JointVector>& q,
                                              const std::vector<int>& knots) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double>> rows;
  for (int k : knots) {
    rows.push_back({0.0, 0.0, 0.0});
    for (const Vector3d& o : FrameOriginsHomogeneous(q[k].data())) {
      rows.push_back({o.x(), o.y(), o.z()});
    }
    rows.push_back({nan, nan, nan});
  }
  return rows;
}

// A wireframe of each cylinder, its radius grown by `margin`, between its
// `from` and `to`: rings at both ends (and in the middle when `middle`), and
// `num_lines` lines along the axis. With a multiple of 4 lines, projections
// along a coordinate axis show the silhouette of an axis-aligned cylinder.
std::vector<std::vector<double>> CylinderWireframes(
    const std::array<Cylinder, kNumCylinders>& cylinders, double margin,
    bool middle, int num_lines) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr int kNumSegments = 48;
  std::vector<std::vector<double>> rows;
  for (const Cylinder& c : cylinders) {
    // An orthonormal pair (e1, e2) perpendicular to the axis.
    const Vector3d helper =
        std::abs(c.axis.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX();
    const Vector3d e1 = c.axis.cross(helper).normalized();
    const Vector3d e2 = c.axis.cross(e1);
    const double radius = c.radius + margin;
    auto at = [&](double along, double angle) {
      const Vector3d p = c.point + along * c.axis +
                         radius * (std::cos(angle) * e1 + std::sin(angle) * e2);
      return std::vector<double>{p.x(), p.y(), p.z()};
    };
    std::vector<double> rings = {c.from, c.to};
    if (middle) rings.push_back(0.5 * (c.from + c.to));
    for (double along : rings) {
      for (int i = 0; i <= kNumSegments; ++i) {
        rows.push_back(at(along, 2 * M_PI * i / kNumSegments));
      }
      rows.push_back({nan, nan, nan});
    }
    for (int i = 0; i < num_lines; ++i) {
      rows.push_back(at(c.from, 2 * M_PI * i / num_lines));
      rows.push_back(at(c.to, 2 * M_PI * i / num_lines));
      rows.push_back({nan, nan, nan});
    }
  }
  return rows;
}

void WritePlots(const std::string& dir, double dt,
                const std::vector<JointVector>& start,
                const std::vector<JointVector>& q,
                const std::vector<JointVector>& v,
                const std::vector<Waypoint>& waypoints,
                const std::vector<int>& waypoint_knots,
                const std::array<Cylinder, kNumCylinders>& cylinders) {
  namespace ex = proxnlp::examples;
  const int num_knots = static_cast<int>(q.size());
  std::vector<std::vector<double>> path;
  for (int k = 0; k < num_knots; ++k) {
    const auto o = FrameOriginsHomogeneous(q[k].data());
    const auto o0 = FrameOriginsHomogeneous(start[k].data());
    const Vector3d& ee = o[kSpheres[1].frame - 1];
    const Vector3d& wrist = o[kSpheres[0].frame - 1];
    const Vector3d& ee0 = o0[kSpheres[1].frame - 1];
    path.push_back({k * dt, ee.x(), ee.y(), ee.z(), wrist.x(), wrist.y(),
                    wrist.z(), ee0.x(), ee0.y(), ee0.z()});
  }
  std::vector<std::vector<double>> points;
  for (const Waypoint& w : waypoints) {
    points.push_back({w.time, w.position.x(), w.position.y(), w.position.z()});
  }
  std::vector<int> snapshot_knots = {0};
  snapshot_knots.insert(snapshot_knots.end(), waypoint_knots.begin(),
                        waypoint_knots.end());
  std::vector<std::vector<double>> clearance_rows;
  const auto clearances = AllClearances(q, cylinders);
  for (int k = 0; k < num_knots; ++k) {
    std::vector<double> row = {k * dt};
    row.insert(row.end(), clearances[k].begin(), clearances[k].end());
    clearance_rows.push_back(row);
  }
  std::vector<std::vector<double>> joint_rows;
  for (int k = 0; k < num_knots; ++k) {
    joint_rows.push_back({k * dt});
    joint_rows.back().insert(joint_rows.back().end(), q[k].data(),
                             q[k].data() + kNumJoints);
  }
  // Each velocity over its interval, as a fraction of its limit; the last
  // row repeats the last interval so that gnuplot's steps reach the end.
  std::vector<std::vector<double>> speed_rows;
  const JointVector v_max = VelocityLimits();
  for (int k = 0; k <= static_cast<int>(v.size()); ++k) {
    const JointVector& vk = v[std::min<size_t>(k, v.size() - 1)];
    std::vector<double> row = {k * dt};
    for (int j = 0; j < kNumJoints; ++j) row.push_back(vk[j] / v_max[j]);
    speed_rows.push_back(row);
  }
  bool ok =
      ex::WriteTable(dir + "/ur10_reach_path.dat",
                     "t ee_x ee_y ee_z wrist_x wrist_y wrist_z "
                     "start_ee_x start_ee_y start_ee_z",
                     path) &&
      ex::WriteTable(dir + "/ur10_reach_waypoints.dat", "t x y z", points) &&
      ex::WriteTable(dir + "/ur10_reach_arm.dat", "x y z",
                     ArmSnapshots(q, snapshot_knots)) &&
      ex::WriteTable(dir + "/ur10_reach_cylinders.dat", "x y z",
                     CylinderWireframes(cylinders, 0.0, true, 12)) &&
      ex::WriteTable(dir + "/ur10_reach_cylinders_outline.dat", "x y z",
                     CylinderWireframes(cylinders, 0.0, false, 4)) &&
      ex::WriteTable(
          dir + "/ur10_reach_cylinders_ee.dat", "x y z",
          CylinderWireframes(cylinders, kSpheres[1].radius, false, 4)) &&
      ex::WriteTable(
          dir + "/ur10_reach_cylinders_wrist.dat", "x y z",
          CylinderWireframes(cylinders, kSpheres[0].radius, false, 4)) &&
      ex::WriteTable(dir + "/ur10_reach_clearance.dat",
                     "t wrist-A wrist-B wrist-bar ee-A ee-B ee-bar",
                     clearance_rows) &&
      ex::WriteTable(dir + "/ur10_reach_joints.dat", "t q1 ... q6",
                     joint_rows) &&
      ex::WriteTable(dir + "/ur10_reach_velocity.dat",
                     "t v1/vmax1 ... v6/vmax6", speed_rows);
  if (!ok) return;

  const char* const kCylinderColours[kNumCylinders] = {"#009e73", "#0072b2",
                                                       "#d55e00"};
  std::string clearance_curves;
  for (int s = 0; s < kNumSpheres; ++s) {
    for (int o = 0; o < kNumCylinders; ++o) {
      clearance_curves += ",\\\n  'ur10_reach_clearance.dat' u 1:" +
                          std::to_string(2 + s * kNumCylinders + o) +
                          " w lp pt 7 ps 0.4 lw 1.5 dt " +
                          std::to_string(1 + 2 * s) + " lc rgb '" +
                          kCylinderColours[o] + "' title '" + kSpheres[s].name +
                          " - " + cylinders[o].name + "'";
    }
  }

  // Dotted vertical lines at the waypoint times.
  std::string waypoint_lines;
  for (const Waypoint& w : waypoints) {
    waypoint_lines += "set arrow from " + std::to_string(w.time) +
                      ", graph 0 to " + std::to_string(w.time) +
                      ", graph 1 nohead dt 3 lc rgb '#d62728'\n";
  }
  const std::string time_range =
      "set xrange [0:" + std::to_string((num_knots - 1) * dt) + "]\n";

  // [plots]
  const std::string terminal =
      "set terminal pngcairo size 900,600 noenhanced font 'Sans,10'\n";
  // Four views: 3D, and projections along z (top), y (front) and x (side).
  // The dashed outlines are the cylinders grown by a sphere's radius: in a
  // projection along a cylinder's axis, a sphere's centre may touch but not
  // enter its outline.
  const std::string curves2d =
      "plot 'ur10_reach_cylinders_outline.dat' u A:B w l lw 1.5 lc rgb "
      "'#9b59b6' notitle,\\\n"
      "  'ur10_reach_cylinders_ee.dat' u A:B w l dt 2 lc rgb '#1f77b4' "
      "notitle,\\\n"
      "  'ur10_reach_cylinders_wrist.dat' u A:B w l dt 3 lc rgb '#e67e22' "
      "notitle,\\\n"
      "  'ur10_reach_path.dat' u (column(A+7)):(column(B+7)) w l dt 2 lw 1.5 "
      "lc rgb '#777777' notitle,\\\n"
      "  'ur10_reach_path.dat' u (column(A+4)):(column(B+4)) w lp pt 7 ps 0.3 "
      "lc rgb '#e67e22' notitle,\\\n"
      "  'ur10_reach_path.dat' u (column(A+1)):(column(B+1)) w lp pt 7 ps 0.3 "
      "lw 2 lc rgb '#1f77b4' notitle,\\\n"
      "  'ur10_reach_waypoints.dat' u (column(A+1)):(column(B+1)) w p pt 3 "
      "ps 2 lw 2 lc rgb '#d62728' notitle\n";
  auto view2d = [&](int a, int b, const std::string& title,
                    const std::string& ranges) {
    return "set title '" + title + "'\nA = " + std::to_string(a) +
           "\nB = " + std::to_string(b) + "\n" + ranges + curves2d;
  };
  ex::RunGnuplot(
      dir, "ur10_reach_path",
      "set terminal pngcairo size 1000,900 noenhanced font 'Sans,9'\n"
      "set output 'ur10_reach_path.png'\n"
      "set multiplot layout 2,2 title 'UR10 reach: end-effector (blue) and "
      "wrist (orange) paths, start path (grey), cylinders (purple), waypoints "
      "(red), arm at the start and the waypoints'\n"
      "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset zlabel 'z [m]'\n"
      "set view 62, 300, 1.6\nset view equal xyz\nset xyplane at 0\n"
      "set xrange [-1.0:1.0]\nset yrange [-1.2:0.4]\nset zrange [0:1.2]\n"
      "set title '3D'\n"
      "splot 'ur10_reach_cylinders.dat' w l lc rgb '#9b59b6' notitle,\\\n"
      "  'ur10_reach_path.dat' u 8:9:10 w l dt 2 lw 1.5 lc rgb '#777777' "
      "notitle,\\\n"
      "  'ur10_reach_arm.dat' w lp pt 6 ps 0.6 lc rgb '#2c3e50' notitle,\\\n"
      "  'ur10_reach_path.dat' u 5:6:7 w lp pt 7 ps 0.3 lc rgb '#e67e22' "
      "notitle,\\\n"
      "  'ur10_reach_path.dat' u 2:3:4 w lp pt 7 ps 0.3 lw 2 lc rgb "
      "'#1f77b4' notitle,\\\n"
      "  'ur10_reach_waypoints.dat' u 2:3:4 w p pt 3 ps 2 lw 2 lc rgb "
      "'#d62728' notitle\n"
      "set size ratio -1\n" +
          view2d(1, 2, "top (x-y)",
                 "set xlabel 'x [m]'\nset ylabel 'y [m]'\n"
                 "set xrange [-1.0:1.0]\nset yrange [-1.2:0.4]\n") +
          view2d(1, 3, "front (x-z)",
                 "set xlabel 'x [m]'\nset ylabel 'z [m]'\n"
                 "set xrange [-1.0:1.0]\nset yrange [0:1.2]\n") +
          view2d(2, 3, "side (y-z)",
                 "set xlabel 'y [m]'\nset ylabel 'z [m]'\n"
                 "set xrange [-1.2:0.4]\nset yrange [0:1.2]\n") +
          "unset multiplot\n");
  ex::RunGnuplot(
      dir, "ur10_reach_clearance",
      terminal +
          "set output 'ur10_reach_clearance.png'\n"
          "set title 'Clearance of each sphere from each cylinder (>= 0 "
          "means no collision)'\n"
          "set xlabel 'time [s] (red: waypoint times)'\n"
          "set ylabel 'clearance [m]'\n" +
          time_range + "set key outside right\nset grid\n" + waypoint_lines +
          "plot 0 w l lc rgb 'black' lw 2 title 'zero'" + clearance_curves +
          "\n");
  ex::RunGnuplot(
      dir, "ur10_reach_velocity",
      terminal +
          "set output 'ur10_reach_velocity.png'\n"
          "set title 'Joint velocities as fractions of their limits (base "
          "and shoulder 120 deg/s, others 180 deg/s)'\n"
          "set xlabel 'time [s] (red: waypoint times)'\n"
          "set ylabel 'v_j / v_max,j'\n" +
          time_range + waypoint_lines +
          "set yrange [-1.15:1.15]\nset key outside right\nset grid\n"
          "plot 1 w l lc rgb 'grey40' lw 3 dt 2 title 'limits', -1 w l lc "
          "rgb 'grey40' lw 3 dt 2 notitle,\\\n"
          "  for [j=1:6] 'ur10_reach_velocity.dat' u 1:(column(j+1)) w steps "
          "lw 1.5 title sprintf('joint %d', j)\n");
  // [plots]
}

bool ParseHessian(const std::string& name,
                  proxnlp::HessianApproximation* hessian) {
  using proxnlp::HessianApproximation;
  for (HessianApproximation h :
       {HessianApproximation::EXACT, HessianApproximation::GAUSS_NEWTON,
        HessianApproximation::BFGS}) {
    if (Lowercase(proxnlp::ToString(h)) == name) {
      *hessian = h;
      return true;
    }
  }
  return false;
}

bool ParseLinearSolver(const std::string& name,
                       proxnlp::LinearSolverType* solver) {
  using proxnlp::LinearSolverType;
  for (LinearSolverType t :
       {LinearSolverType::AUTO, LinearSolverType::DENSE_LDLT,
        LinearSolverType::SPARSE_LDLT, LinearSolverType::SPARSE_CHOLESKY}) {
    if (Lowercase(proxnlp::ToString(t)) == name) {
      *solver = t;
      return true;
    }
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "A UR10-like arm reaching waypoints around cylindrical obstacles, as a "
      "multiple-shooting NLP solved by proxnlp.");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  const int n = FLAGS_num_intervals;
  if (n < 3 || !(FLAGS_horizon > 0.0)) {
    std::cerr << "Need num_intervals >= 3 and a positive horizon.\n";
    return 2;
  }
  const double dt = FLAGS_horizon / n;
  const std::array<Cylinder, kNumCylinders> cylinders = Obstacles();
  const std::vector<Waypoint> waypoints = Waypoints(FLAGS_horizon);
  std::vector<int> waypoint_knots;
  for (const Waypoint& w : waypoints) {
    const int k = static_cast<int>(std::lround(w.time / dt));
    if (k < 1 || k > n) {
      std::cerr << "Waypoint time " << w.time << " is outside (0, horizon].\n";
      return 2;
    }
    waypoint_knots.push_back(k);
  }

  std::vector<JointVector> q, v;
  StartTrajectory(waypoints, waypoint_knots, n, dt, &q, &v);
  const std::vector<JointVector> start = q;

  // [problem]
  ceres::Problem ceres_problem;
  for (int k = 0; k < n; ++k) {
    ceres_problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<VelocityCost, kNumJoints, kNumJoints>(
            new VelocityCost(dt)),
        nullptr, v[k].data());
  }
  proxnlp::Problem problem(&ceres_problem);
  std::vector<proxnlp::ConstraintBlockId> keep_out(n + 1, nullptr);
  bool valid = true;
  for (int k = 0; k < n; ++k) {
    valid &= problem.AddEqualityConstraintBlock(
                 new proxnlp::AutoDiffFunction<Dynamics, kNumJoints, kNumJoints,
                                               kNumJoints, kNumJoints>(
                     new Dynamics(dt)),
                 q[k].data(), v[k].data(), q[k + 1].data()) != nullptr;
  }
  for (size_t w = 0; w < waypoints.size(); ++w) {
    valid &= problem.AddEqualityConstraintBlock(
                 new proxnlp::AutoDiffFunction<ReachWaypoint, 3, kNumJoints>(
                     new ReachWaypoint(waypoints[w].position)),
                 q[waypoint_knots[w]].data()) != nullptr;
  }
  for (int k = 1; k <= n; ++k) {
    keep_out[k] = problem.AddInequalityConstraintBlock(
        new proxnlp::AutoDiffFunction<KeepOut, kNumClearances, kNumJoints>(
            new KeepOut(cylinders)),
        q[k].data());
    valid &= keep_out[k] != nullptr;
  }
  ceres_problem.SetParameterBlockConstant(q[0].data());
  const JointVector v_max = VelocityLimits();
  const JointVector q_min = LowerJointLimits();
  const JointVector q_max = UpperJointLimits();
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < kNumJoints; ++j) {
      ceres_problem.SetParameterLowerBound(v[k].data(), j, -v_max[j]);
      ceres_problem.SetParameterUpperBound(v[k].data(), j, v_max[j]);
      ceres_problem.SetParameterLowerBound(q[k + 1].data(), j, q_min[j]);
      ceres_problem.SetParameterUpperBound(q[k + 1].data(), j, q_max[j]);
    }
  }
  // [problem]
  std::string error;
  if (!valid || !problem.IsValid(&error)) {
    std::cerr << "Error: constraint block rejected: " << error << "\n";
    return 1;
  }

  proxnlp::HessianApproximation hessian;
  proxnlp::LinearSolverType linear_solver;
  if (!ParseHessian(FLAGS_hessian, &hessian) ||
      !ParseLinearSolver(FLAGS_linear_solver, &linear_solver)) {
    std::cerr << "Unknown --hessian or --linear_solver.\n";
    return 2;
  }
  // [solve]
  proxnlp::Solver::Options options;
  options.hessian_approximation = hessian;
  options.linear_solver_type = linear_solver;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.minimizer_progress_to_stdout = FLAGS_minimizer_progress;
  proxnlp::Solver::Summary summary;
  proxnlp::Solve(options, &problem, &summary);
  // [solve]
  std::cout << summary.FullReport() << "\n";

  // --- Checks, in plain double ----------------------------------------------
  int status = 0;
  auto fail = [&status](const std::string& what) {
    std::printf("FAILED: %s\n", what.c_str());
    status = 1;
  };
  if (summary.termination_type != proxnlp::TerminationType::CONVERGENCE) {
    fail("the solve did not converge: " + summary.message);
  }
  double waypoint_error = 0.0;
  for (size_t w = 0; w < waypoints.size(); ++w) {
    const Vector3d ee = FrameOriginsHomogeneous(
        q[waypoint_knots[w]].data())[kSpheres[1].frame - 1];
    waypoint_error =
        std::max(waypoint_error, (ee - waypoints[w].position).norm());
  }
  double dynamics_error = 0.0;
  double limit_violation = 0.0;
  int num_velocity_bounds_active = 0;
  double max_speed_ratio = 0.0;
  for (int k = 0; k < n; ++k) {
    dynamics_error =
        std::max(dynamics_error,
                 (q[k + 1] - q[k] - dt * v[k]).lpNorm<Eigen::Infinity>());
    for (int j = 0; j < kNumJoints; ++j) {
      limit_violation =
          std::max({limit_violation, std::abs(v[k][j]) - v_max[j],
                    q_min[j] - q[k + 1][j], q[k + 1][j] - q_max[j]});
      if (std::abs(v[k][j]) > v_max[j] - 1e-6) ++num_velocity_bounds_active;
      max_speed_ratio = std::max(max_speed_ratio, std::abs(v[k][j]) / v_max[j]);
    }
  }
  const auto clearances = AllClearances(q, cylinders);
  // Knot 0 is data, not a variable: a start configuration in collision
  // would be an error of the model, so it is checked too.
  double min_clearance =
      *std::min_element(clearances[0].begin(), clearances[0].end());
  int num_active = 0;
  double largest_multiplier = 0.0;
  for (int k = 1; k <= n; ++k) {
    const std::vector<double> lambda = problem.GetMultipliers(keep_out[k]);
    for (int i = 0; i < kNumClearances; ++i) {
      min_clearance = std::min(min_clearance, clearances[k][i]);
      if (lambda.size() == kNumClearances && clearances[k][i] < 1e-5 &&
          lambda[i] > 1e-8) {
        ++num_active;
        largest_multiplier = std::max(largest_multiplier, lambda[i]);
      }
    }
  }
  const auto start_clearances = AllClearances(start, cylinders);
  PrintClearances(start_clearances, clearances, cylinders);
  double start_min_clearance = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= n; ++k) {
    for (double c : start_clearances[k]) {
      start_min_clearance = std::min(start_min_clearance, c);
    }
  }
  std::printf(
      "UR10 reach: %d intervals of %.4f s, %zu waypoints, %d cylinders\n"
      "  %s in %d iterations (%d outer), %.3f s\n"
      "  cost %.6f (start %.6f)\n"
      "  waypoint error max %.2e m (homogeneous FK)\n"
      "  dynamics residual max %.2e, joint/velocity limit violation %.2e, "
      "%d velocity bounds active, max |v_j|/v_max,j %.3f\n"
      "  min clearance %.3e m (start trajectory: %.3f m), %d active "
      "clearances, largest multiplier %.4f\n",
      n, dt, waypoints.size(), kNumCylinders,
      proxnlp::ToString(summary.termination_type), summary.num_iterations,
      summary.num_outer_iterations, summary.total_time_in_seconds,
      summary.final_cost, summary.initial_cost, waypoint_error, dynamics_error,
      std::max(limit_violation, 0.0), num_velocity_bounds_active,
      max_speed_ratio, min_clearance, start_min_clearance, num_active,
      largest_multiplier);
  if (!(waypoint_error <= 1e-4)) fail("a waypoint is missed by more than 1e-4");
  if (!(dynamics_error <= 1e-6)) fail("the dynamics are violated");
  if (!(limit_violation <= 1e-6)) {
    fail("a joint or velocity limit is violated by more than 1e-6");
  }
  if (!(min_clearance >= -1e-6)) fail("a sphere enters a cylinder");
  if (num_active == 0) fail("no obstacle constrains the motion");

  if (!FLAGS_plot_dir.empty()) {
    WritePlots(FLAGS_plot_dir, dt, start, q, v, waypoints, waypoint_knots,
               cylinders);
  }
  return status;
}
