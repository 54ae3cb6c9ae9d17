// proxnlp example: bundle adjustment of a stereo rig's image sequence,
// without and with the rig as constraints.
//
// A calibrated stereo rig (two pinhole cameras rigidly mounted side by side,
// --baseline apart, the right one slightly toed in) drives along a curving
// path and observes points around it. Every camera is its own pose, as in a
// plain structure-from-motion pipeline: a unit quaternion block (Ceres order
// w, x, y, z, on ceres::QuaternionManifold) and a translation block, both
// world-to-camera. The observations carry Gaussian pixel noise and a share of
// outliers; every reprojection residual is a ceres::AutoDiffCostFunction
// with a ceres::HuberLoss. Points lie off the line of travel, on tracks of
// 4 observations or more over 3 frames or more, with at most one outlier
// each: what a front end would hand over, and what keeps every point's
// Huber cost lowest near the point rather than at infinity.
//
// The gauge (7 degrees of freedom: pose and scale) is fixed as a Ceres user
// with a calibrated rig fixes it: both cameras of the first frame are
// constant at their true poses, so the first frame's baseline sets the
// scale. Then four solves from the same perturbed start:
//
//   1. unconstrained: the ceres::Problem alone, by ceres::Solve (plain
//      bundle adjustment, SPARSE_SCHUR): every camera is free, and the
//      scale travels from the first frame along the sequence through the
//      points, drifting with the noise;
//   2. rig-constrained: the same ceres::Problem wrapped in a
//      proxnlp::Problem with, for every later frame, one equality constraint
//      block of 6 outputs (a proxnlp::AutoDiffFunction) saying that the right
//      camera's pose relative to the left one is the calibrated rig
//      transform, solved by proxnlp::Solve;
//   3. the check of 2: ceres::Solve on the rig written into the residuals
//      (each right camera's residual reads the left camera's pose and applies
//      the rig transform), which has the same minimiser as 2 when the
//      constraints hold exactly. The two solutions must agree;
//   4. baseline only: as 2, but each later frame's block knows only the
//      distance between the two camera centres (one equality), which no
//      simple reparametrisation of the right camera expresses.
//
// Each solution is compared with the ground truth: the trajectory error (RMS
// and largest distance of the left camera centres to the true ones; no
// alignment, the gauge is the true first frame), the rotation error, the
// scale error (the distance from the first to the last left camera centre
// against the true distance) and the largest rig violation.
//
// The exit code is nonzero when a solve fails, when the rig-constrained
// solution violates the rig (or the baseline-constrained one its baseline)
// by more than 1e-8, when solve 2 disagrees with solve 3 by more than
// 1e-5 m, or (unless --noexpect_improvement) when solve 2 is not closer to
// the truth than solve 1 in trajectory and scale. With --plot_dir it
// writes its data there and draws bundle_adjustment_rig.png (gnuplot).
//
// Usage:
//   bundle_adjustment_rig [--num_frames=20 --num_points=800 --seed=7]
//                         [--plot_dir=docs/images]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "ceres/ceres.h"
#include "ceres/rotation.h"
#include "gflags/gflags.h"
#include "plotting.h"
#include "proxnlp/proxnlp.h"

DEFINE_int32(num_frames, 20, "Frames of the sequence (stereo pairs).");
DEFINE_int32(num_points, 800, "Points of the scene.");
DEFINE_int32(max_num_iterations, 200,
             "Iteration limit of the rig-constrained solve.");
DEFINE_double(primal_tolerance, 1e-9,
              "Primal tolerance of the rig-constrained solve (rad, m).");
DEFINE_double(objective_scaling_max_gradient,
              proxnlp::Solver::Options().expert.objective_scaling_max_gradient,
              "Solver::Options::Expert::objective_scaling_max_gradient of the "
              "rig-constrained solve (0, the default, is off; 100 takes a "
              "third of the iterations here, see "
              "docs/example_bundle_adjustment_rig.md).");
DEFINE_int32(seed, 7, "Seed of the scene, its noise and the start.");
DEFINE_double(baseline, 0.2, "Distance between the rig's cameras (m).");
DEFINE_double(pixel_noise, 1.0, "Standard deviation of the pixel noise.");
DEFINE_double(outlier_ratio, 0.05,
              "Chance that an observation is moved by 10 to 50 pixels "
              "instead of the pixel noise (at most one per point).");
DEFINE_double(huber_scale, 2.0, "Scale of the Huber loss (pixels).");
DEFINE_double(max_depth, 12.0,
              "Farthest a camera sees (m): a shorter view keeps the points "
              "fewer frames in sight, so the scale drifts more.");
DEFINE_double(start_noise, 0.01,
              "Perturbation of the start: rotations (rad); camera and point "
              "positions get 5 times this (m).");
DEFINE_bool(expect_improvement, true,
            "Fail unless the rig-constrained solution is closer to the truth "
            "than the unconstrained one, in trajectory RMS and scale. It is "
            "at the default seed and most others, not at every one (the "
            "noise decides; see docs/example_bundle_adjustment_rig.md).");
DEFINE_bool(progress, false, "Print the solvers' iterations.");
DEFINE_string(plot_dir, "",
              "If set, write the data tables and bundle_adjustment_rig.png "
              "there.");

namespace {

// Pinhole intrinsics, known and shared by both cameras (pixels).
constexpr double kFocal = 450.0;
constexpr double kCx = 320.0;
constexpr double kCy = 240.0;
constexpr double kWidth = 640.0;
constexpr double kHeight = 480.0;
constexpr double kStep = 0.6;  // metres between frames along z

// A camera's pose, world to camera: p_c = R(q) X + t.
struct Pose {
  double q[4] = {1.0, 0.0, 0.0, 0.0};  // Ceres order w, x, y, z
  double t[3] = {0.0, 0.0, 0.0};
};

// The calibrated rig: the right camera's pose relative to the left one,
// p_right = R(q) p_left + t.
struct Rig {
  double q[4];
  double t[3];
};

struct Observation {
  int camera;  // 2 k for the left camera of frame k, 2 k + 1 for the right
  int point;
  double pixel[2];
};

struct Scene {
  std::vector<Pose> cameras;
  std::vector<double> points;  // 3 per point
  std::vector<Observation> observations;
  int num_outliers = 0;
  int num_frames() const { return static_cast<int>(cameras.size()) / 2; }
  double* point(int j) { return points.data() + 3 * j; }
};

// The camera's centre in the world, −R(q)ᵀ t.
template <typename T>
void Centre(const T* q, const T* t, T* centre) {
  const T q_inverse[4] = {q[0], -q[1], -q[2], -q[3]};
  const T minus_t[3] = {-t[0], -t[1], -t[2]};
  ceres::UnitQuaternionRotatePoint(q_inverse, minus_t, centre);
}

// The pose b ∘ a (a first): q = q_b q_a, t = R(q_b) t_a + t_b.
template <typename T>
void Compose(const T* q_b, const T* t_b, const T* q_a, const T* t_a, T* q,
             T* t) {
  ceres::QuaternionProduct(q_b, q_a, q);
  ceres::UnitQuaternionRotatePoint(q_b, t_a, t);
  for (int k = 0; k < 3; ++k) t[k] += t_b[k];
}

// Pixel of a world point; false when it is behind the camera.
template <typename T>
bool Project(const T* q, const T* t, const T* point, T* pixel) {
  T p[3];
  ceres::UnitQuaternionRotatePoint(q, point, p);
  for (int k = 0; k < 3; ++k) p[k] += t[k];
  pixel[0] = kFocal * p[0] / p[2] + kCx;
  pixel[1] = kFocal * p[1] / p[2] + kCy;
  return p[2] > 0.0;
}

// The reprojection residual of one observation, on a camera's (q, t) and a
// point. With a rig, (q, t) is the left camera of the frame and the residual
// is that of its right camera, rig ∘ (q, t): solve 3. One functor for both so
// that the example compiles one autodiff instantiation for them.
struct Reprojection {
  Reprojection(const double* observed, const Rig* rig)
      : u(observed[0]), v(observed[1]), rig(rig) {}
  template <typename T>
  bool operator()(const T* q, const T* t, const T* point, T* residual) const {
    T pixel[2];
    bool in_front;
    if (rig == nullptr) {
      in_front = Project(q, t, point, pixel);
    } else {
      T rig_q[4], rig_t[3], right_q[4], right_t[3];
      for (int k = 0; k < 4; ++k) rig_q[k] = T(rig->q[k]);
      for (int k = 0; k < 3; ++k) rig_t[k] = T(rig->t[k]);
      Compose(rig_q, rig_t, q, t, right_q, right_t);
      in_front = Project(right_q, right_t, point, pixel);
    }
    residual[0] = pixel[0] - u;
    residual[1] = pixel[1] - v;
    // A point behind the camera projects like its mirror image in front:
    // failing there makes both solvers shorten a step that would cross.
    return in_front;
  }
  double u, v;
  const Rig* rig;
};

// [rig_constraint]
// The rig constraint of one frame, on (q_l, t_l, q_r, t_r): 6 outputs in
// radians and metres, all zero exactly when the right camera is the rig
// transform of the left one.
//   - Rotation: 2 vec(q_rig⁻¹ q_r q_l⁻¹), the rotation vector of the error
//     to first order.
//   - Translation: the right camera's centre in the left camera's frame,
//     R_l (c_r − c_l), minus the calibrated one, −R_rigᵀ t_rig. Unlike
//     t_r − R_rel t_l, this does not grow with the distance to the world
//     origin, so the outputs keep one scale along the sequence.
struct RigConstraint {
  explicit RigConstraint(const Rig& rig) {
    rig_q_inverse[0] = rig.q[0];
    for (int k = 1; k < 4; ++k) rig_q_inverse[k] = -rig.q[k];
    Centre(rig.q, rig.t, right_centre_in_left);
  }
  template <typename T>
  bool operator()(const T* q_l, const T* t_l, const T* q_r, const T* t_r,
                  T* c) const {
    const T q_l_inverse[4] = {q_l[0], -q_l[1], -q_l[2], -q_l[3]};
    T relative[4], error[4], rig_inverse[4];
    ceres::QuaternionProduct(q_r, q_l_inverse, relative);
    for (int k = 0; k < 4; ++k) rig_inverse[k] = T(rig_q_inverse[k]);
    ceres::QuaternionProduct(rig_inverse, relative, error);
    for (int k = 0; k < 3; ++k) c[k] = 2.0 * error[1 + k];
    T c_l[3], c_r[3], d[3], d_in_left[3];
    Centre(q_l, t_l, c_l);
    Centre(q_r, t_r, c_r);
    for (int k = 0; k < 3; ++k) d[k] = c_r[k] - c_l[k];
    ceres::UnitQuaternionRotatePoint(q_l, d, d_in_left);
    for (int k = 0; k < 3; ++k)
      c[3 + k] = d_in_left[k] - right_centre_in_left[k];
    return true;
  }
  double rig_q_inverse[4];
  double right_centre_in_left[3];
};
// [rig_constraint]

// The weaker constraint of solve 4, on the same blocks: only the distance
// between the two centres is known, ‖c_r − c_l‖ − baseline (metres). A
// reparametrisation of the right camera cannot say this simply (its centre
// on a sphere around the left one, its rotation free); a constraint block
// does.
struct BaselineConstraint {
  explicit BaselineConstraint(double baseline) : baseline(baseline) {}
  template <typename T>
  bool operator()(const T* q_l, const T* t_l, const T* q_r, const T* t_r,
                  T* c) const {
    using std::sqrt;
    T c_l[3], c_r[3];
    Centre(q_l, t_l, c_l);
    Centre(q_r, t_r, c_r);
    T squared(0.0);
    for (int k = 0; k < 3; ++k)
      squared += (c_r[k] - c_l[k]) * (c_r[k] - c_l[k]);
    c[0] = sqrt(squared) - baseline;
    return true;
  }
  double baseline;
};

// The same arithmetic on every platform for a seed (the standard
// distributions are implementation-defined).
class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * ((engine_() >> 11) * 0x1.0p-53);
  }
  double Normal() {  // Box–Muller
    const double u = 1.0 - Uniform(0.0, 1.0);
    return std::sqrt(-2.0 * std::log(u)) *
           std::cos(2.0 * M_PI * Uniform(0.0, 1.0));
  }

 private:
  std::mt19937_64 engine_;
};

Rig MakeRig(double baseline) {
  // Toed in by 1° about the cameras' y axis (down), the right camera's
  // centre `baseline` along the left camera's x axis (right).
  Rig rig;
  const double toe_in[3] = {0.0, -1.0 * M_PI / 180.0, 0.0};
  ceres::AngleAxisToQuaternion(toe_in, rig.q);
  const double centre[3] = {baseline, 0.0, 0.0};
  ceres::UnitQuaternionRotatePoint(rig.q, centre, rig.t);
  for (double& t : rig.t) t = -t;
  return rig;
}

// Left camera centre of frame k (x right, y down, z forward): forward along
// z on a weaving curve.
void PathCentre(double k, double* centre) {
  centre[0] = 3.0 * std::sin(0.08 * k);
  centre[1] = 0.05 * std::sin(0.3 * k);
  centre[2] = kStep * k;
}

// The true scene and its noisy observations.
Scene GenerateScene(const Rig& rig, Random* random) {
  Scene scene;
  const int n = FLAGS_num_frames;
  for (int k = 0; k < n; ++k) {
    // The left camera looks along the path's direction (yaw about y), with
    // a little pitch and roll; camera to world is that rotation.
    double centre[3];
    PathCentre(k, centre);
    const double yaw = std::atan2(0.24 * std::cos(0.08 * k), kStep);
    const double camera_to_world[3] = {random->Uniform(-0.02, 0.02), yaw,
                                       random->Uniform(-0.02, 0.02)};
    const double world_to_camera[3] = {-camera_to_world[0], -camera_to_world[1],
                                       -camera_to_world[2]};
    Pose left;
    ceres::AngleAxisToQuaternion(world_to_camera, left.q);
    ceres::UnitQuaternionRotatePoint(left.q, centre, left.t);
    for (double& t : left.t) t = -t;
    Pose right;
    Compose(rig.q, rig.t, left.q, left.t, right.q, right.t);
    scene.cameras.push_back(left);
    scene.cameras.push_back(right);
  }
  // Points in a corridor around the path (walls, ground, ceiling), each kept
  // when four cameras or more see it; a camera that sees a point within
  // the image and max_depth observes it with probability 0.8.
  const double z_max = kStep * (n - 1) + FLAGS_max_depth;
  while (static_cast<int>(scene.points.size()) < 3 * FLAGS_num_points) {
    const double z = random->Uniform(-1.0, z_max);
    double on_path[3];
    PathCentre(z / kStep, on_path);
    // Off the line of travel: a point near the focus of expansion has
    // little parallax, and with two outliers among its observations its
    // Huber cost is lowest at infinity.
    const double side = random->Uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
    const double point[3] = {on_path[0] + side * random->Uniform(2.0, 6.0),
                             random->Uniform(-3.0, 1.5), z};
    const int index = static_cast<int>(scene.points.size()) / 3;
    std::vector<Observation> seen;
    for (int i = 0; i < 2 * n; ++i) {
      const Pose& camera = scene.cameras[i];
      double p[3];
      ceres::UnitQuaternionRotatePoint(camera.q, point, p);
      for (int k = 0; k < 3; ++k) p[k] += camera.t[k];
      if (p[2] < 1.5 || p[2] > FLAGS_max_depth) continue;
      Observation observation{i, index, {0.0, 0.0}};
      Project(camera.q, camera.t, point, observation.pixel);
      if (observation.pixel[0] < 0.0 || observation.pixel[0] > kWidth ||
          observation.pixel[1] < 0.0 || observation.pixel[1] > kHeight ||
          random->Uniform(0.0, 1.0) > 0.8) {
        continue;
      }
      seen.push_back(observation);
    }
    // Tracks of three frames or more: a point seen by one or two frames
    // only has little parallax.
    if (seen.size() < 4 ||
        seen.back().camera / 2 - seen.front().camera / 2 < 2) {
      continue;
    }
    scene.points.insert(scene.points.end(), point, point + 3);
    scene.observations.insert(scene.observations.end(), seen.begin(),
                              seen.end());
  }
  // At most one outlier per point: a front end's track checks would drop
  // a point with more, and a point with several outliers among few
  // observations may have its lowest Huber cost at infinity.
  std::vector<bool> has_outlier(FLAGS_num_points, false);
  for (Observation& observation : scene.observations) {
    const bool outlier = !has_outlier[observation.point] &&
                         random->Uniform(0.0, 1.0) < FLAGS_outlier_ratio;
    if (outlier) {
      has_outlier[observation.point] = true;
      ++scene.num_outliers;
    }
    for (double& coordinate : observation.pixel) {
      if (outlier) {
        const double offset = random->Uniform(10.0, 50.0);
        coordinate += random->Uniform(0.0, 1.0) < 0.5 ? -offset : offset;
      } else {
        coordinate += FLAGS_pixel_noise * random->Normal();
      }
    }
  }
  return scene;
}

// The start: every camera but the first frame's perturbed by
// --start_noise (rad) and 5 × that (m), every point by 5 × that (m); the
// right cameras independently of the left ones, so that the start violates
// the rig.
void PerturbStart(Random* random, Scene* scene) {
  for (int i = 2; i < static_cast<int>(scene->cameras.size()); ++i) {
    Pose& camera = scene->cameras[i];
    const double noise = FLAGS_start_noise;
    const double delta[3] = {noise * random->Normal(), noise * random->Normal(),
                             noise * random->Normal()};
    double dq[4], q[4];
    ceres::AngleAxisToQuaternion(delta, dq);
    ceres::QuaternionProduct(dq, camera.q, q);
    std::copy(q, q + 4, camera.q);
    for (double& t : camera.t) t += 5.0 * noise * random->Normal();
  }
  for (double& coordinate : scene->points) {
    coordinate += 5.0 * FLAGS_start_noise * random->Normal();
  }
}

// The residual blocks, manifolds and gauge of `scene` in `problem`. With a
// rig (solve 3), right cameras are not parameters: their residuals read the
// left camera of their frame.
void BuildObjective(const Rig* rig, Scene* scene, ceres::Problem* problem) {
  for (const Observation& o : scene->observations) {
    const bool through_rig = rig != nullptr && o.camera % 2 == 1;
    Pose& camera = scene->cameras[through_rig ? o.camera - 1 : o.camera];
    problem->AddResidualBlock(
        new ceres::AutoDiffCostFunction<Reprojection, 2, 4, 3, 3>(
            new Reprojection(o.pixel, through_rig ? rig : nullptr)),
        new ceres::HuberLoss(FLAGS_huber_scale), camera.q, camera.t,
        scene->point(o.point));
  }
  for (Pose& camera : scene->cameras) {
    if (problem->HasParameterBlock(camera.q)) {
      problem->SetManifold(camera.q, new ceres::QuaternionManifold);
    }
  }
  for (int i = 0; i < 2; ++i) {
    Pose& camera = scene->cameras[i];
    if (problem->HasParameterBlock(camera.q)) {
      problem->SetParameterBlockConstant(camera.q);
      problem->SetParameterBlockConstant(camera.t);
    }
  }
}

// What a solution is compared on.
struct Errors {
  double trajectory_rms = 0.0;  // m, left camera centres
  double trajectory_max = 0.0;  // m
  double rotation_rms = 0.0;    // degrees, left cameras
  double scale_error = 0.0;     // relative, first to last left centre
  double rig_violation = 0.0;   // ∞-norm of the rig constraints (rad, m)
  double baseline_error = 0.0;  // m, largest | ‖c_r − c_l‖ − baseline |
};

double Distance(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) +
                   (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// Per frame of `scene` against `truth`: the left centre's error (m) and the
// rig violation (∞-norm); and the summary errors.
Errors Compare(const Rig& rig, const Scene& truth, const Scene& scene,
               std::vector<double>* position_errors,
               std::vector<double>* rig_violations) {
  Errors e;
  const RigConstraint constraint(rig);
  const double baseline = FLAGS_baseline;
  const int n = scene.num_frames();
  double first[2][3] = {}, last[2][3] = {};
  position_errors->clear();
  rig_violations->clear();
  for (int k = 0; k < n; ++k) {
    const Pose& left = scene.cameras[2 * k];
    const Pose& right = scene.cameras[2 * k + 1];
    const Pose& true_left = truth.cameras[2 * k];
    double c[3], c_true[3], c_right[3];
    Centre(left.q, left.t, c);
    Centre(true_left.q, true_left.t, c_true);
    Centre(right.q, right.t, c_right);
    const double error = Distance(c, c_true);
    e.trajectory_rms += error * error;
    e.trajectory_max = std::max(e.trajectory_max, error);
    position_errors->push_back(error);
    // The angle of q q_true⁻¹.
    const double q_true_inverse[4] = {true_left.q[0], -true_left.q[1],
                                      -true_left.q[2], -true_left.q[3]};
    double dq[4];
    ceres::QuaternionProduct(left.q, q_true_inverse, dq);
    const double angle =
        2.0 *
        std::atan2(std::sqrt(dq[1] * dq[1] + dq[2] * dq[2] + dq[3] * dq[3]),
                   std::abs(dq[0]));
    e.rotation_rms += angle * angle;
    double outputs[6];
    constraint(left.q, left.t, right.q, right.t, outputs);
    double violation = 0.0;
    for (double v : outputs) violation = std::max(violation, std::abs(v));
    rig_violations->push_back(violation);
    e.rig_violation = std::max(e.rig_violation, violation);
    e.baseline_error =
        std::max(e.baseline_error, std::abs(Distance(c, c_right) - baseline));
    if (k == 0) {
      std::copy(c, c + 3, first[0]);
      std::copy(c_true, c_true + 3, first[1]);
    }
    std::copy(c, c + 3, last[0]);
    std::copy(c_true, c_true + 3, last[1]);
  }
  e.trajectory_rms = std::sqrt(e.trajectory_rms / n);
  e.rotation_rms = std::sqrt(e.rotation_rms / n) * 180.0 / M_PI;
  e.scale_error =
      Distance(first[0], last[0]) / Distance(first[1], last[1]) - 1.0;
  return e;
}

// Solve 3's right cameras, which were not parameters: the rig transform of
// their left cameras.
void ApplyRig(const Rig& rig, Scene* scene) {
  for (int k = 0; k < scene->num_frames(); ++k) {
    const Pose& left = scene->cameras[2 * k];
    Pose& right = scene->cameras[2 * k + 1];
    Compose(rig.q, rig.t, left.q, left.t, right.q, right.t);
  }
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since)
      .count();
}

ceres::Solver::Options CeresOptions() {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_SCHUR;
  options.max_num_iterations = 500;
  // Tight, so that each solve reaches its minimum and the comparisons are
  // between minima, not between stopping points.
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  return options;
}

// Solves 2 and 4: the objective of `scene` and, for every frame but the
// first, the rig (or with `baseline_only` its baseline) as an equality
// block, by proxnlp::Solve.
proxnlp::Solver::Summary SolveWithRig(const Rig& rig, bool baseline_only,
                                      Scene* scene, double* seconds) {
  // [constrained]
  ceres::Problem objective;
  BuildObjective(nullptr, scene, &objective);
  proxnlp::Problem problem(&objective);
  for (int k = 1; k < scene->num_frames(); ++k) {
    Pose& left = scene->cameras[2 * k];
    Pose& right = scene->cameras[2 * k + 1];
    ceres::CostFunction* constraint =
        baseline_only
            ? static_cast<ceres::CostFunction*>(
                  new proxnlp::AutoDiffFunction<BaselineConstraint, 1, 4, 3, 4,
                                                3>(
                      new BaselineConstraint(FLAGS_baseline)))
            : new proxnlp::AutoDiffFunction<RigConstraint, 6, 4, 3, 4, 3>(
                  new RigConstraint(rig));
    problem.AddEqualityConstraintBlock(constraint,
                                       {left.q, left.t, right.q, right.t});
  }
  proxnlp::Solver::Options options;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.primal_tolerance = FLAGS_primal_tolerance;
  // Gradients here are in pixels² per unit: 1e-6 would ask for more than
  // rounding gives on thousands of residuals.
  options.dual_tolerance = 1e-4;
  options.expert.objective_scaling_max_gradient =
      FLAGS_objective_scaling_max_gradient;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  proxnlp::Solver::Summary summary;
  const auto begin = std::chrono::steady_clock::now();
  proxnlp::Solve(options, &problem, &summary);
  *seconds = Seconds(begin);
  // [constrained]
  std::printf(
      "%s %s\n%s, %d outer iterations, final mu %.1e\n\n",
      baseline_only ? "baseline only:" : "rig:", summary.BriefReport().c_str(),
      proxnlp::ToString(summary.linear_solver_type_used),
      summary.num_outer_iterations, summary.final_mu);
  return summary;
}

// Three panels: the path seen from above with the points, the left-centre
// error per frame of solves 1, 2 and 4, and their rig violation per frame.
bool WritePlot(const std::string& dir, const Scene& truth,
               const std::vector<Scene>& solutions,
               const std::vector<std::vector<double>>& position_errors,
               const std::vector<std::vector<double>>& rig_violations) {
  std::vector<std::vector<double>> frames;
  for (int k = 0; k < truth.num_frames(); ++k) {
    std::vector<double> row = {static_cast<double>(k)};
    for (const Scene* scene : {&truth, &solutions[0], &solutions[1]}) {
      double c[3];
      Centre(scene->cameras[2 * k].q, scene->cameras[2 * k].t, c);
      row.push_back(c[0]);
      row.push_back(c[2]);
    }
    // Solves 1, 2 and 4 (3 is 2's double).
    for (int s : {0, 1, 3}) {
      row.push_back(position_errors[s][k]);
      row.push_back(rig_violations[s][k]);
    }
    frames.push_back(row);
  }
  std::vector<std::vector<double>> points;
  for (size_t j = 0; j < truth.points.size(); j += 3) {
    points.push_back({truth.points[j], truth.points[j + 2]});
  }
  if (!proxnlp::examples::WriteTable(
          dir + "/bundle_adjustment_rig_frames.dat",
          "frame true_x true_z unconstrained_x unconstrained_z rig_x rig_z "
          "unconstrained_error unconstrained_violation rig_error "
          "rig_violation baseline_error baseline_violation",
          frames) ||
      !proxnlp::examples::WriteTable(dir + "/bundle_adjustment_rig_points.dat",
                                     "x z (true points)", points)) {
    return false;
  }
  const std::string script =
      "set terminal pngcairo size 1200,450 font ',10'\n"
      "set output 'bundle_adjustment_rig.png'\n"
      "set multiplot layout 1,3\n"
      "set grid\n"
      "set key top left opaque box\n"
      "set title 'seen from above'\n"
      "set xlabel 'x (m)'\n"
      "set ylabel 'z (m)'\n"
      "set size ratio -1\n"
      "plot 'bundle_adjustment_rig_points.dat' u 1:2 w p pt 7 ps 0.2 "
      "lc rgb 'gray70' t 'points', "
      "'bundle_adjustment_rig_frames.dat' u 2:3 w l lw 3 lc rgb 'black' "
      "t 'true path', "
      "'' u 4:5 w lp pt 6 ps 0.6 lc rgb 'red' t 'unconstrained', "
      "'' u 6:7 w lp pt 7 ps 0.4 lc rgb 'blue' t 'rig-constrained'\n"
      "set size noratio\n"
      "unset key\n"
      "set key noopaque nobox\n"
      "set title 'left camera centre error'\n"
      "set xlabel 'frame'\n"
      "set ylabel 'distance to the true centre (m)'\n"
      "set key top left\n"
      "plot 'bundle_adjustment_rig_frames.dat' u 1:8 w lp pt 6 lc rgb 'red' "
      "t 'unconstrained', '' u 1:10 w lp pt 7 lc rgb 'blue' "
      "t 'rig-constrained', '' u 1:12 w lp pt 4 lc rgb 'dark-green' "
      "t 'baseline only'\n"
      "set title 'rig violation (frame 0 is constant, exact)'\n"
      "set ylabel 'largest rig constraint output (rad, m)'\n"
      "set logscale y\n"
      "set format y '10^{%L}'\n"
      "set key center right\n"
      "plot 'bundle_adjustment_rig_frames.dat' every ::1 u 1:9 w lp pt 6 "
      "lc rgb 'red' t 'unconstrained', '' every ::1 u 1:11 w lp pt 7 "
      "lc rgb 'blue' t 'rig-constrained', '' every ::1 u 1:13 w lp pt 4 "
      "lc rgb 'dark-green' t 'baseline only'\n"
      "unset multiplot\n";
  return proxnlp::examples::RunGnuplot(dir, "bundle_adjustment_rig", script);
}

void PrintRow(const char* name, const Errors& e, int iterations,
              double seconds) {
  std::printf("%-26s %9.4f %9.4f %9.4f %+10.2e %9.1e %9.1e %5d %7.3f\n", name,
              e.trajectory_rms, e.trajectory_max, e.rotation_rms, e.scale_error,
              e.rig_violation, e.baseline_error, iterations, seconds);
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Stereo-rig bundle adjustment: plain (ceres::Solve) against "
      "rig-constrained (proxnlp::Solve), errors against ground truth.");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_num_frames < 3 || FLAGS_num_points < 10 ||
      !(FLAGS_baseline > 0.0)) {
    std::fprintf(stderr,
                 "Need num_frames >= 3, num_points >= 10, baseline > 0.\n");
    return 2;
  }

  Random random(static_cast<uint64_t>(FLAGS_seed));
  const Rig rig = MakeRig(FLAGS_baseline);
  const Scene truth = GenerateScene(rig, &random);
  Scene start = truth;
  PerturbStart(&random, &start);
  std::printf(
      "%d frames (%d cameras), %d points, %zu observations (%d outliers); "
      "baseline %.2f m, pixel noise %.1f px, Huber %.1f px\n\n",
      truth.num_frames(), 2 * truth.num_frames(), FLAGS_num_points,
      truth.observations.size(), truth.num_outliers, FLAGS_baseline,
      FLAGS_pixel_noise, FLAGS_huber_scale);
  bool ok = true;

  // 1. Plain bundle adjustment: every camera free but the first frame's.
  Scene unconstrained = start;
  ceres::Problem unconstrained_problem;
  BuildObjective(nullptr, &unconstrained, &unconstrained_problem);
  ceres::Solver::Summary ceres_summary;
  auto begin = std::chrono::steady_clock::now();
  ceres::Solve(CeresOptions(), &unconstrained_problem, &ceres_summary);
  const double unconstrained_seconds = Seconds(begin);
  if (!ceres_summary.IsSolutionUsable()) {
    std::printf("FAILED: unconstrained ceres::Solve: %s\n",
                ceres_summary.message.c_str());
    ok = false;
  }

  // 2. The same objective, and one 6-output rig equality per later frame.
  Scene constrained = start;
  double constrained_seconds = 0.0;
  const proxnlp::Solver::Summary summary = SolveWithRig(
      rig, /*baseline_only=*/false, &constrained, &constrained_seconds);
  if (summary.termination_type != proxnlp::TerminationType::CONVERGENCE) {
    std::printf("FAILED: rig-constrained proxnlp::Solve: %s\n",
                summary.message.c_str());
    ok = false;
  }

  // 3. The rig written into the residuals, the reference for solve 2.
  Scene reparametrised = start;
  ceres::Problem reparametrised_problem;
  BuildObjective(&rig, &reparametrised, &reparametrised_problem);
  ceres::Solver::Summary reparametrised_summary;
  begin = std::chrono::steady_clock::now();
  ceres::Solve(CeresOptions(), &reparametrised_problem,
               &reparametrised_summary);
  const double reparametrised_seconds = Seconds(begin);
  ApplyRig(rig, &reparametrised);
  if (!reparametrised_summary.IsSolutionUsable()) {
    std::printf("FAILED: reparametrised ceres::Solve: %s\n",
                reparametrised_summary.message.c_str());
    ok = false;
  }

  // 4. Only the baseline of every later frame known.
  Scene baseline_only = start;
  double baseline_seconds = 0.0;
  const proxnlp::Solver::Summary baseline_summary = SolveWithRig(
      rig, /*baseline_only=*/true, &baseline_only, &baseline_seconds);
  if (baseline_summary.termination_type !=
      proxnlp::TerminationType::CONVERGENCE) {
    std::printf("FAILED: baseline-constrained proxnlp::Solve: %s\n",
                baseline_summary.message.c_str());
    ok = false;
  }

  std::vector<std::vector<double>> position_errors(4), rig_violations(4);
  std::vector<double> unused_errors, unused_violations;
  const Errors initial =
      Compare(rig, truth, start, &unused_errors, &unused_violations);
  const Errors e_unconstrained = Compare(
      rig, truth, unconstrained, &position_errors[0], &rig_violations[0]);
  const Errors e_constrained =
      Compare(rig, truth, constrained, &position_errors[1], &rig_violations[1]);
  const Errors e_reparametrised = Compare(
      rig, truth, reparametrised, &position_errors[2], &rig_violations[2]);
  const Errors e_baseline = Compare(rig, truth, baseline_only,
                                    &position_errors[3], &rig_violations[3]);
  std::printf("%-26s %9s %9s %9s %10s %9s %9s %5s %7s\n", "solve", "traj RMS",
              "traj max", "rot RMS", "scale err", "rig viol", "baseline",
              "iters", "time s");
  std::printf("%-26s %9s %9s %9s %10s %9s %9s\n", "", "(m)", "(m)", "(deg)", "",
              "(rad, m)", "err (m)");
  PrintRow("start", initial, 0, 0.0);
  PrintRow("1 unconstrained (Ceres)", e_unconstrained,
           static_cast<int>(ceres_summary.iterations.size()) - 1,
           unconstrained_seconds);
  PrintRow("2 rig-constrained (proxnlp)", e_constrained, summary.num_iterations,
           constrained_seconds);
  PrintRow("3 rig in residuals (Ceres)", e_reparametrised,
           static_cast<int>(reparametrised_summary.iterations.size()) - 1,
           reparametrised_seconds);
  PrintRow("4 baseline only (proxnlp)", e_baseline,
           baseline_summary.num_iterations, baseline_seconds);

  // Solves 2 and 3 have the same minimiser: the largest difference of their
  // camera centres.
  double difference = 0.0;
  for (int i = 0; i < 2 * truth.num_frames(); ++i) {
    double a[3], b[3];
    Centre(constrained.cameras[i].q, constrained.cameras[i].t, a);
    Centre(reparametrised.cameras[i].q, reparametrised.cameras[i].t, b);
    difference = std::max(difference, Distance(a, b));
  }
  std::printf(
      "\ncosts: unconstrained %.6e, rig-constrained %.6e, rig in residuals "
      "%.6e, baseline only %.6e; solves 2 and 3 differ by %.1e m at most "
      "(camera centres)\n",
      ceres_summary.final_cost, summary.final_cost,
      reparametrised_summary.final_cost, baseline_summary.final_cost,
      difference);

  if (!FLAGS_plot_dir.empty()) {
    WritePlot(FLAGS_plot_dir, truth, {unconstrained, constrained},
              position_errors, rig_violations);
  }

  // [checks]
  if (!(e_baseline.baseline_error <= 1e-8)) {
    std::printf(
        "FAILED: the baseline-constrained solution violates the "
        "baseline by %.2e m\n",
        e_baseline.baseline_error);
    ok = false;
  }
  if (!(e_constrained.rig_violation <= 1e-8)) {
    std::printf(
        "FAILED: the rig-constrained solution violates the rig by "
        "%.2e\n",
        e_constrained.rig_violation);
    ok = false;
  }
  if (!(difference <= 1e-5)) {
    std::printf("FAILED: solves 2 and 3 differ by %.2e m\n", difference);
    ok = false;
  }
  if (FLAGS_expect_improvement &&
      (!(e_constrained.trajectory_rms < e_unconstrained.trajectory_rms) ||
       !(std::abs(e_constrained.scale_error) <
         std::abs(e_unconstrained.scale_error)))) {
    std::printf(
        "FAILED: the rig did not bring the trajectory and its scale "
        "closer to the truth\n");
    ok = false;
  }
  // [checks]
  return ok ? 0 : 1;
}
