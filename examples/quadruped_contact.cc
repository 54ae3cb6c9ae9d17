// proxnlp example: inverse geometry of a quadruped standing on uneven ground,
// with its contact forces: the "Solo inverse geometry with heightmap"
// experiment of the ProxNLP paper.
//
// The robot is Solo-12-like, described in this file as a tree of revolute
// joints (examples/kinematic_tree.h) on a free-flying body: four legs (FL, FR,
// HL, HR) of three joints each,
//
//   HAA (hip abduction, axis x) at (±0.1946, ±0.0875, 0) in the body frame,
//   HFE (hip flexion, axis y)   0.014 further out,
//   KFE (knee, axis y)          at (0, ±0.037, −0.16) from the HFE (thigh),
//   foot                        at (0, ±0.008, −0.16) from the KFE (shank),
//
// with masses body 1.25 kg, hip 0.14, thigh 0.15, shank 0.04 kg (total
// 2.57 kg) and joint limits HAA ∈ [−0.8, 0.8], HFE ∈ [−2, 2],
// KFE ∈ [−3, 0] (knees bend one way) as parameter bounds.
//
// Variables: the body pose X (SE3Manifold block), the joint angles θ_i of leg
// i (a block of 3 each) and the contact force f_i at foot i (a block of 3
// each, newtons, world frame). The paper's problem:
//
//   minimise   ‖θ − θ₀‖² + 0.1 Σ_i ‖f_i‖²
//   subject to p_i,z = h(p_i,x, p_i,y)             feet on the heightmap
//              Σ_i (p_i − c) × f_i = 0              no moment about the CoM
//              c_z ≥ (1/4) Σ_i p_i,z                CoM above the mean foot
//              Σ_i f_i = (0, 0, m g)                forces carry the weight
//              f_i ∈ K_μ(n_i)                       friction cones
//
// where p_i(X, θ_i) are the feet and c(X, θ) the centre of mass, both from the
// forward kinematics, and θ₀ = (0, 0.8, −1.6) per leg is Solo's standing
// posture. The moment condition is static balance: with the weight acting at
// c, the angular momentum about the centre of mass stays zero.
//
// The body pose is not in the cost. Left entirely free, it makes the heightmap
// pointless: the solver walks the robot (1 m in a first attempt) to where the
// ground is flat, so that θ₀ fits exactly with vertical forces. So the body's
// place on the map is given, as in a footstep planner: its horizontal position
// is (0, 0) and its heading 0 (three equalities on the body pose); its
// height, roll and pitch, and where the feet land, are the solver's.
//
// The heightmap is analytic and smooth: a bump under the front-left foot, a
// hollow under the hind-right one and a gentle wave,
//
//   h(x, y) = 0.05 exp(−‖(x, y) − (0.22, 0.16)‖² / (2·0.08²))
//           − 0.04 exp(−‖(x, y) − (−0.2, −0.2)‖² / (2·0.1²))
//           + 0.015 sin(2π (x + y) / 0.9).
//
// The friction cones are taken about the terrain normal n_i = (−h_x, −h_y, 1)
// / ‖·‖ at each foot (a foot on a slope pushes along the slope's normal, not
// the vertical), with μ = 0.5 by default (--friction): with the tangent
// basis t₁ ∝ (1, 0, h_x), t₂ = n × t₁, the constraint output is
// (μ n·f, t₁·f, t₂·f), which lies in
// the standard second-order cone ‖(c₁, c₂)‖ ≤ c₀ (SecondOrderConeSet) exactly
// when ‖f_t‖ ≤ μ f_n.
//
// The cost terms are linear residual blocks of a ceres::Problem; every
// constraint is a proxnlp::AutoDiffFunction (exact Hessians). The two
// conditions on the whole robot share one block: a BoxSet whose first three
// rows have equal bounds (the moment, an equality) and whose fourth has
// [0, ∞) (the CoM height).
//
// The program exits nonzero unless the solve converges and, recomputed from
// the forward kinematics in plain double at the solution, the feet are on the
// heightmap within 1e-5, each force is in its cone (checked with the normal
// and the tangential component, not the tangent basis), the forces sum to the
// weight, the moment about the CoM vanishes and the CoM is above the mean
// foot height. With --plot_dir=D it draws D/quadruped_contact.png (the pose,
// the terrain and the forces) and D/quadruped_contact_convergence.png.
//
// Usage: quadruped_contact [--plot_dir=docs/images] [--minimizer_progress]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/problem.h"
#include "gflags/gflags.h"
#include "kinematic_tree.h"
#include "plotting.h"
#include "proxnlp/proxnlp.h"

DEFINE_string(plot_dir, "",
              "If set, write the tables and quadruped_contact*.png here.");
DEFINE_bool(minimizer_progress, false, "Print one row per solver iteration.");
DEFINE_int32(max_num_iterations, 200, "Iteration limit of the solve.");
DEFINE_double(friction, 0.5, "Friction coefficient mu of the feet.");

namespace {

using proxnlp::examples::Frame;
using proxnlp::examples::Joint;
using proxnlp::examples::KinematicTree;
using proxnlp::examples::PoseFromSe3Block;
using proxnlp::examples::ScaledDifference;
using proxnlp::examples::Transform;
using proxnlp::examples::Vector3;

constexpr double kCheckTolerance = 1e-5;
constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kGravity = 9.81;

// [model]
constexpr int kNumLegs = 4;
constexpr int kLegSize = 3;
const char* const kLegNames[kNumLegs] = {"FL", "FR", "HL", "HR"};
const double kStandingPosture[kLegSize] = {0.0, 0.8, -1.6};  // θ₀ per leg
constexpr double kForceWeight = 0.1;

// The heightmap: Gaussian bump and hollow plus a wave (see the top).
struct Gaussian {
  double amplitude, x, y, sigma;
};
constexpr Gaussian kBumps[] = {{0.05, 0.22, 0.16, 0.08},
                               {-0.04, -0.2, -0.2, 0.1}};
constexpr double kWaveAmplitude = 0.015;
constexpr double kWaveLength = 0.9;

// h(x, y) and its gradient, for any scalar type.
template <typename T>
T Height(const T& x, const T& y, T* dh_dx = nullptr, T* dh_dy = nullptr) {
  using std::cos;
  using std::exp;
  using std::sin;
  const double k = 2.0 * kPi / kWaveLength;
  T h = kWaveAmplitude * sin(k * (x + y));
  T gx = kWaveAmplitude * k * cos(k * (x + y));
  T gy = gx;
  for (const Gaussian& g : kBumps) {
    const T dx = x - g.x;
    const T dy = y - g.y;
    const double s2 = g.sigma * g.sigma;
    const T e = g.amplitude * exp(-(dx * dx + dy * dy) / (2.0 * s2));
    h += e;
    gx -= e * dx / s2;
    gy -= e * dy / s2;
  }
  if (dh_dx != nullptr) *dh_dx = gx;
  if (dh_dy != nullptr) *dh_dy = gy;
  return h;
}

// The Solo-12-like robot: joint angles of leg i in block i, feet frames.
struct Quadruped {
  KinematicTree tree{1.25, Eigen::Vector3d::Zero()};
  int foot[kNumLegs] = {-1, -1, -1, -1};
};

Quadruped MakeQuadruped() {
  Quadruped robot;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double sx = leg < 2 ? 1.0 : -1.0;       // front, hind
    const double sy = leg % 2 == 0 ? 1.0 : -1.0;  // left, right
    auto add = [&](const char* name, int parent, Eigen::Vector3d origin,
                   Eigen::Vector3d axis, int index, double lower, double upper,
                   double mass, Eigen::Vector3d centre_of_mass) {
      Joint joint;
      joint.name = std::string(kLegNames[leg]) + "_" + name;
      joint.parent = parent;
      joint.origin = origin;
      joint.axis = axis;
      joint.block = leg;
      joint.index = index;
      joint.lower = lower;
      joint.upper = upper;
      joint.mass = mass;
      joint.centre_of_mass = centre_of_mass;
      return robot.tree.AddJoint(joint);
    };
    int j =
        add("HAA", -1, {sx * 0.1946, sy * 0.0875, 0}, Eigen::Vector3d::UnitX(),
            0, -0.8, 0.8, 0.14, {0, sy * 0.015, 0});
    j = add("HFE", j, {0, sy * 0.014, 0}, Eigen::Vector3d::UnitY(), 1, -2.0,
            2.0, 0.15, {0, sy * 0.02, -0.08});
    j = add("KFE", j, {0, sy * 0.037, -0.16}, Eigen::Vector3d::UnitY(), 2, -3.0,
            0.0, 0.04, {0, sy * 0.008, -0.08});
    Frame foot;
    foot.name = std::string(kLegNames[leg]) + "_foot";
    foot.joint = j;
    foot.offset = {0, sy * 0.008, -0.16};
    robot.foot[leg] = robot.tree.AddFrame(foot);
  }
  return robot;
}
// [model]

// The variables, as plain arrays that the ceres::Problem points into.
struct State {
  double base[7] = {0, 0, 0, 0, 0, 0, 1};
  double legs[kNumLegs][kLegSize] = {};
  double forces[kNumLegs][3] = {};

  std::vector<const double*> Legs() const {
    return {legs[0], legs[1], legs[2], legs[3]};
  }
};

// [constraints]
// (t_x, t_y, R₂₁): the body's horizontal position and heading on the map.
// Fixed to 0 (see the top: without it the robot walks off to flat ground).
// R₂₁ = 0 keeps the body's x axis in the world's xz plane: zero heading, any
// pitch.
struct BodyPlacement {
  template <typename T>
  bool operator()(const T* base, T* c) const {
    const Transform<T> body = PoseFromSe3Block(base);
    c[0] = body.translation.x();
    c[1] = body.translation.y();
    c[2] = body.rotation(1, 0);
    return true;
  }
};

// p_z − h(p_x, p_y) for the foot of one leg, on (body, leg angles).
class FootOnTerrain {
 public:
  FootOnTerrain(const Quadruped* robot, int leg) : robot_(robot), leg_(leg) {}

  template <typename T>
  bool operator()(const T* base, const T* angles, T* c) const {
    const T* blocks[kNumLegs] = {nullptr, nullptr, nullptr, nullptr};
    blocks[leg_] = angles;
    const Vector3<T> p =
        robot_->tree
            .FramePose(robot_->foot[leg_], PoseFromSe3Block(base), blocks)
            .translation;
    c[0] = p.z() - Height(p.x(), p.y());
    return true;
  }

 private:
  const Quadruped* robot_;
  int leg_;
};

// (μ n·f, t₁·f, t₂·f) for one foot, on (body, leg angles, force): in the
// standard second-order cone iff ‖f_t‖ ≤ μ f_n about the terrain normal n at
// the foot. t₁ ∝ (1, 0, h_x) is tangent to the terrain along x, t₂ = n × t₁.
class FrictionCone {
 public:
  FrictionCone(const Quadruped* robot, int leg) : robot_(robot), leg_(leg) {}

  template <typename T>
  bool operator()(const T* base, const T* angles, const T* force, T* c) const {
    using std::sqrt;
    const T* blocks[kNumLegs] = {nullptr, nullptr, nullptr, nullptr};
    blocks[leg_] = angles;
    const Vector3<T> p =
        robot_->tree
            .FramePose(robot_->foot[leg_], PoseFromSe3Block(base), blocks)
            .translation;
    T h_x, h_y;
    Height(p.x(), p.y(), &h_x, &h_y);
    Vector3<T> n(-h_x, -h_y, T(1.0));
    n /= sqrt(n.squaredNorm());
    Vector3<T> t1(T(1.0), T(0.0), h_x);
    t1 /= sqrt(t1.squaredNorm());
    const Vector3<T> t2 = n.cross(t1);
    const Eigen::Map<const Vector3<T>> f(force);
    c[0] = FLAGS_friction * n.dot(f);
    c[1] = t1.dot(f);
    c[2] = t2.dot(f);
    return true;
  }

 private:
  const Quadruped* robot_;
  int leg_;
};

// Σ f_i − (0, 0, m g).
class ForcesCarryWeight {
 public:
  explicit ForcesCarryWeight(double weight) : weight_(weight) {}

  template <typename T>
  bool operator()(const T* f0, const T* f1, const T* f2, const T* f3,
                  T* c) const {
    for (int k = 0; k < 3; ++k) c[k] = f0[k] + f1[k] + f2[k] + f3[k];
    c[2] -= weight_;
    return true;
  }

 private:
  double weight_;
};

// The conditions on the whole robot, on (body, 4 legs, 4 forces):
//   (Σ_i (p_i − c) × f_i,  c_z − (1/4) Σ_i p_i,z)
// for the BoxSet {0}³ × [0, ∞).
class StaticBalance {
 public:
  explicit StaticBalance(const Quadruped* robot) : robot_(robot) {}

  template <typename T>
  bool operator()(const T* base, const T* leg0, const T* leg1, const T* leg2,
                  const T* leg3, const T* f0, const T* f1, const T* f2,
                  const T* f3, T* c) const {
    const T* blocks[kNumLegs] = {leg0, leg1, leg2, leg3};
    const T* forces[kNumLegs] = {f0, f1, f2, f3};
    const Transform<T> body = PoseFromSe3Block(base);
    const KinematicTree& tree = robot_->tree;
    const std::vector<Transform<T>> poses = tree.JointPoses(body, blocks);
    const Vector3<T> com = tree.CentreOfMass(body, poses);
    Vector3<T> moment = Vector3<T>::Zero();
    T mean_foot_height(0.0);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Frame& foot = tree.frames()[robot_->foot[leg]];
      const Vector3<T> p = poses[foot.joint] * foot.offset.template cast<T>();
      const Eigen::Map<const Vector3<T>> f(forces[leg]);
      moment += (p - com).cross(Vector3<T>(f));
      mean_foot_height += 0.25 * p.z();
    }
    for (int k = 0; k < 3; ++k) c[k] = moment[k];
    c[3] = com.z() - mean_foot_height;
    return true;
  }

 private:
  const Quadruped* robot_;
};
// [constraints]

// --- Independent checks --------------------------------------------------

Eigen::Vector3d FootPosition(const Quadruped& robot, const State& s, int leg) {
  const std::vector<const double*> legs = s.Legs();
  return robot.tree
      .FramePose(robot.foot[leg], PoseFromSe3Block(s.base), legs.data())
      .translation;
}

// Everything recomputed in double from the kinematics, with the cone tested
// through the normal and the tangential component of f (not the tangent
// basis of the functor). Prints the values; false if a condition fails.
bool CheckSolution(const Quadruped& robot, const State& s, double weight) {
  const std::vector<const double*> legs = s.Legs();
  const Transform<double> body = PoseFromSe3Block(s.base);
  const std::vector<Transform<double>> poses =
      robot.tree.JointPoses(body, legs.data());
  const Eigen::Vector3d com = robot.tree.CentreOfMass(body, poses);
  double terrain = 0.0, cone = 0.0, mean_height = 0.0;
  Eigen::Vector3d total_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d p = FootPosition(robot, s, leg);
    const Eigen::Vector3d f(s.forces[leg]);
    double h_x, h_y;
    const double h = Height(p.x(), p.y(), &h_x, &h_y);
    const Eigen::Vector3d n = Eigen::Vector3d(-h_x, -h_y, 1.0).normalized();
    const double normal = n.dot(f);
    const double tangential = (f - normal * n).norm();
    std::printf(
        "%s: foot (%.4f, %.4f, %.4f), h = %.4f, f = (%.3f, %.3f, "
        "%.3f) N, |f_t|/f_n = %.3f (mu = %.2f)\n",
        kLegNames[leg], p.x(), p.y(), p.z(), h, f.x(), f.y(), f.z(),
        tangential / normal, FLAGS_friction);
    terrain = std::max(terrain, std::abs(p.z() - h));
    cone = std::max(cone, tangential - FLAGS_friction * normal);
    total_force += f;
    moment += (p - com).cross(f);
    mean_height += 0.25 * p.z();
  }
  std::printf(
      "CoM (%.4f, %.4f, %.4f), mean foot height %.4f; moment about "
      "the CoM %.2e N m\n",
      com.x(), com.y(), com.z(), mean_height, moment.norm());
  double bounds = 0.0;
  for (const Joint& joint : robot.tree.joints()) {
    const double angle = s.legs[joint.block][joint.index];
    bounds = std::max({bounds, joint.lower - angle, angle - joint.upper});
  }
  struct Check {
    const char* what;
    double violation;
  };
  const Check checks[] = {
      {"feet on the heightmap", terrain},
      {"friction cones", cone},
      {"forces sum to the weight",
       (total_force - Eigen::Vector3d(0, 0, weight)).lpNorm<Eigen::Infinity>()},
      {"moment about the CoM", moment.lpNorm<Eigen::Infinity>()},
      {"CoM above the mean foot height", mean_height - com.z()},
      {"joint limits", bounds},
  };
  bool ok = true;
  for (const Check& check : checks) {
    if (!(check.violation <= kCheckTolerance)) {
      std::printf("FAILED: %s violated by %.3e\n", check.what, check.violation);
      ok = false;
    }
  }
  return ok;
}

// --- Plots -------------------------------------------------------------------

// The pose in 3D over the terrain and in a side view over the terrain's
// profiles under the left and right feet, with the forces as arrows
// (1 cm per newton); the convergence of the solve in a second picture.
void Plot(const std::string& dir, const Quadruped& robot, const State& start,
          const State& s, const proxnlp::Solver::Summary& summary) {
  using proxnlp::examples::WriteTable;
  auto segments = [&robot](const State& state) {
    const std::vector<const double*> legs = state.Legs();
    std::vector<std::vector<double>> rows;
    const Transform<double> body = PoseFromSe3Block(state.base);
    for (const auto& segment : robot.tree.Segments(body, legs.data())) {
      rows.push_back({segment[0].x(), segment[0].y(), segment[0].z(),
                      segment[1].x(), segment[1].y(), segment[1].z()});
    }
    // The body outline through the four hips.
    const int hips[5] = {0, 3, 9, 6, 0};  // FL, FR, HR, HL, FL (HAA joints)
    const std::vector<Transform<double>> poses =
        robot.tree.JointPoses(body, legs.data());
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d a = poses[hips[k]].translation;
      const Eigen::Vector3d b = poses[hips[k + 1]].translation;
      rows.push_back({a.x(), a.y(), a.z(), b.x(), b.y(), b.z()});
    }
    return rows;
  };
  const double kArrow = 0.01;  // metres per newton
  std::vector<std::vector<double>> forces;
  double left_y = 0.0, right_y = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d p = FootPosition(robot, s, leg);
    forces.push_back({p.x(), p.y(), p.z(), kArrow * s.forces[leg][0],
                      kArrow * s.forces[leg][1], kArrow * s.forces[leg][2]});
    (leg % 2 == 0 ? left_y : right_y) += 0.5 * p.y();
  }
  const std::vector<const double*> legs = s.Legs();
  const Transform<double> body = PoseFromSe3Block(s.base);
  const Eigen::Vector3d com =
      robot.tree.CentreOfMass(body, robot.tree.JointPoses(body, legs.data()));
  std::vector<std::vector<double>> iterations;
  for (const proxnlp::IterationSummary& it : summary.iterations) {
    iterations.push_back({static_cast<double>(it.iteration),
                          std::max(it.primal_infeasibility, 1e-16),
                          std::max(it.dual_infeasibility, 1e-16), it.cost});
  }
  if (!WriteTable(dir + "/quadruped_contact_start.txt", "x1 y1 z1 x2 y2 z2",
                  segments(start)) ||
      !WriteTable(dir + "/quadruped_contact_solution.txt", "x1 y1 z1 x2 y2 z2",
                  segments(s)) ||
      !WriteTable(dir + "/quadruped_contact_forces.txt",
                  "x y z fx fy fz (scaled)", forces) ||
      !WriteTable(dir + "/quadruped_contact_com.txt", "x y z",
                  {{com.x(), com.y(), com.z()}}) ||
      !WriteTable(dir + "/quadruped_contact_iterations.txt",
                  "iteration primal dual cost", iterations)) {
    return;
  }

  // The heightmap in gnuplot's syntax, from the same constants.
  std::string h = "h(x,y) = " + std::to_string(kWaveAmplitude) + "*sin(" +
                  std::to_string(2.0 * kPi / kWaveLength) + "*(x+y))";
  for (const Gaussian& g : kBumps) {
    char term[256];
    std::snprintf(term, sizeof(term),
                  " + (%.6g)*exp(-((x-(%.6g))**2+(y-(%.6g))**2)/(2*%.6g**2))",
                  g.amplitude, g.x, g.y, g.sigma);
    h += term;
  }
  char profiles[256];
  std::snprintf(profiles, sizeof(profiles), "yl = %.6g\nyr = %.6g\n", left_y,
                right_y);
  const std::string script =
      "set terminal pngcairo size 900,600 font ',10'\n"
      "set output 'quadruped_contact.png'\n" +
      h + "\n" + profiles +
      "set multiplot title 'quadruped on a heightmap: start (grey), solution "
      "(blue), contact forces (red, 1 cm/N), CoM (black)'\n"
      "set origin 0.0, 0.0\nset size 0.56, 0.95\n"
      "set title '3D view'\nset view 58, 32, 1.35\nset xyplane at -0.1\n"
      "set isosamples 25, 21\nset samples 25, 21\n"
      "set xrange [-0.45:0.45]\nset yrange [-0.4:0.4]\nset zrange "
      "[-0.1:0.45]\nset view equal xyz\nset xlabel 'x'\nset ylabel 'y'\n"
      "set ztics 0.1\nunset key\n"
      "splot h(x,y) with lines lc rgb '#c8b89a', "
      "'quadruped_contact_start.txt' using 1:2:3:($4-$1):($5-$2):($6-$3) "
      "with vectors nohead lw 1 lc rgb '#aaaaaa', "
      "'quadruped_contact_solution.txt' using 1:2:3:($4-$1):($5-$2):($6-$3) "
      "with vectors nohead lw 3 lc rgb '#1f5fbf', "
      "'quadruped_contact_forces.txt' using 1:2:3:4:5:6 with vectors "
      "filled head lw 2 lc rgb '#d62728', "
      "'quadruped_contact_com.txt' using 1:2:3 with points pt 7 ps 1.2 "
      "lc rgb '#000000'\n"
      "set origin 0.52, 0.12\nset size 0.48, 0.75\n"
      "set title 'side view (x-z), terrain under the left and right feet'\n"
      "set size ratio -1\nset key top left\nset grid\n"
      "set xrange [-0.4:0.4]\nset yrange [-0.1:0.4]\nset xlabel 'x (m)'\n"
      "set ylabel 'z (m)'\n"
      "plot h(x,yl) with lines lw 2 lc rgb '#8c564b' title 'h(x, y_{left})', "
      "h(x,yr) with lines lw 2 dt 2 lc rgb '#8c564b' title 'h(x, y_{right})', "
      "'quadruped_contact_start.txt' using 1:3:($4-$1):($6-$3) with "
      "vectors nohead lw 1 lc rgb '#aaaaaa' notitle, "
      "'quadruped_contact_solution.txt' using 1:3:($4-$1):($6-$3) with "
      "vectors nohead lw 3 lc rgb '#1f5fbf' notitle, "
      "'quadruped_contact_forces.txt' using 1:3:4:6 with vectors filled head "
      "lw 2 lc rgb '#d62728' title 'f_i', "
      "'quadruped_contact_com.txt' using 1:3 with points pt 7 ps 1.2 lc rgb "
      "'#000000' title 'CoM'\n"
      "unset multiplot\n"
      "set output 'quadruped_contact_convergence.png'\n"
      "set terminal pngcairo size 900,400 font ',10'\n"
      "set title 'quadruped contact: convergence'\n"
      "set origin 0, 0\nset size 1, 1\nset size noratio\n"
      "set autoscale\nset logscale y\nset format y '10^{%L}'\n"
      "set xlabel 'Newton iteration'\nset ylabel 'infeasibility'\n"
      "set key top right\n"
      "plot 'quadruped_contact_iterations.txt' using 1:2 with linespoints "
      "pt 7 ps 0.6 title 'primal', '' using 1:3 with linespoints pt 5 ps 0.6 "
      "title 'dual'\n";
  proxnlp::examples::RunGnuplot(dir, "quadruped_contact", script);
}

}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);

  const Quadruped robot = MakeQuadruped();
  const double weight = robot.tree.TotalMass() * kGravity;

  // Start: standing posture, body level at the height that puts the mean
  // foot height on the mean terrain height under the feet, forces equal and
  // vertical.
  State s;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    std::copy(kStandingPosture, kStandingPosture + kLegSize, s.legs[leg]);
    s.forces[leg][2] = weight / kNumLegs;
  }
  double offset = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d p = FootPosition(robot, s, leg);
    offset += 0.25 * (Height(p.x(), p.y()) - p.z());
  }
  s.base[2] += offset;
  const State start = s;

  // [problem]
  ceres::Problem objective;  // the cost: posture and force residuals
  objective.AddParameterBlock(s.base, 7, new proxnlp::SE3Manifold);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // ‖θ_i − θ₀‖² and 0.1‖f_i‖² as ½‖r‖² with r = √2 (θ_i − θ₀), √0.2 f_i.
    objective.AddResidualBlock(
        new ScaledDifference(
            std::vector<double>(kStandingPosture, kStandingPosture + kLegSize),
            std::sqrt(2.0)),
        nullptr, s.legs[leg]);
    objective.AddResidualBlock(
        new ScaledDifference({0.0, 0.0, 0.0}, std::sqrt(2.0 * kForceWeight)),
        nullptr, s.forces[leg]);
  }
  for (const Joint& joint : robot.tree.joints()) {
    objective.SetParameterLowerBound(s.legs[joint.block], joint.index,
                                     joint.lower);
    objective.SetParameterUpperBound(s.legs[joint.block], joint.index,
                                     joint.upper);
  }

  proxnlp::Problem problem(&objective);
  problem.AddEqualityConstraintBlock(
      new proxnlp::AutoDiffFunction<BodyPlacement, 3, 7>(new BodyPlacement),
      s.base);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    problem.AddEqualityConstraintBlock(
        new proxnlp::AutoDiffFunction<FootOnTerrain, 1, 7, kLegSize>(
            new FootOnTerrain(&robot, leg)),
        s.base, s.legs[leg]);
    problem.AddConstraintBlock(
        new proxnlp::AutoDiffFunction<FrictionCone, 3, 7, kLegSize, 3>(
            new FrictionCone(&robot, leg)),
        new proxnlp::SecondOrderConeSet, s.base, s.legs[leg], s.forces[leg]);
  }
  problem.AddEqualityConstraintBlock(
      new proxnlp::AutoDiffFunction<ForcesCarryWeight, 3, 3, 3, 3, 3>(
          new ForcesCarryWeight(weight)),
      s.forces[0], s.forces[1], s.forces[2], s.forces[3]);
  problem.AddConstraintBlock(
      new proxnlp::AutoDiffFunction<StaticBalance, 4, 7, kLegSize, kLegSize,
                                    kLegSize, kLegSize, 3, 3, 3, 3>(
          new StaticBalance(&robot)),
      new proxnlp::BoxSet({0.0, 0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, kInfinity}),
      {s.base, s.legs[0], s.legs[1], s.legs[2], s.legs[3], s.forces[0],
       s.forces[1], s.forces[2], s.forces[3]});
  // [problem]

  // [solve]
  proxnlp::Solver::Options options;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.minimizer_progress_to_stdout = FLAGS_minimizer_progress;
  proxnlp::Solver::Summary summary;
  proxnlp::Solve(options, &problem, &summary);
  std::cout << summary.FullReport() << "\n";
  // [solve]

  bool ok = true;
  if (summary.termination_type != proxnlp::TerminationType::CONVERGENCE) {
    std::printf("FAILED: the solve did not converge (%s)\n",
                summary.message.c_str());
    ok = false;
  }
  std::printf("mass %.3f kg, weight %.4f N\n", robot.tree.TotalMass(), weight);
  if (summary.IsSolutionUsable() && !CheckSolution(robot, s, weight)) {
    ok = false;
  }
  if (!FLAGS_plot_dir.empty()) Plot(FLAGS_plot_dir, robot, start, s, summary);
  std::printf("%s: %d iterations, %.3f s\n", ok ? "OK" : "FAILED",
              summary.num_iterations, summary.total_time_in_seconds);
  return ok ? 0 : 1;
}
