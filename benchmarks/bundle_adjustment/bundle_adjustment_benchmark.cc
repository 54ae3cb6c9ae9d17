// Bundle-adjustment benchmark: proxnlp against ceres::Solve on problems
// shaped like the BAL datasets (Agarwal et al., "Bundle adjustment in the
// large"), with a Huber loss on every reprojection residual: synthetic ones
// at each of --sizes, or a BAL file (--bal_file, bal_reader.h).
//
// The generator puts the cameras along a gently curving path, each with
// BAL's 9 parameters (angle-axis rotation, translation, focal length, radial
// distortion k1, k2: Snavely's camera model, which looks down −z), and the
// points in front of them; a point is observed by every camera that sees it
// within the image with probability --visibility. A share of the points
// (--plane_fraction) lies on a known tilted plane. Observations get Gaussian
// pixel noise (--pixel_noise); a share of them (--outlier_ratio) are moved
// by 20 to 80 pixels instead. The solves start from the true scene perturbed
// by --start_noise (rotations in radians, positions in scene units, focal
// lengths relatively).
//
// Gauge: camera 0's pose is constant and camera 1's x translation too (the
// scale); every intrinsic stays free.
//
// Solves, each in a forked child (its peak RSS is its own): ceres::Solve
// (Levenberg–Marquardt) unconstrained with each of --ceres_solvers, and
// proxnlp::Solve on each of --variants:
//   none      unconstrained;
//   baseline  the distance between the centres of the last two cameras is
//             its true value (a stereo rig);
//   rig_pose  the relative rotation and translation of those two cameras
//             are their true values (six equalities);
//   plane     the points generated on the plane stay on it (one equality
//             per point: each couples a single point, which stays in the
//             Schur elimination group);
//   heights   each camera's height (its centre's y) within --height_margin
//             of its true value (a BoxSet per camera).
// Each row gives the final cost and its relative difference from the first
// Ceres solver's, iterations, wall time, peak memory, their ratios to that
// solver's, the largest constraint violation, and the status (with the
// linear solver proxnlp used).
//
// Usage:
//   bundle_adjustment_benchmark [--sizes=8x500,12x1000,16x2000]
//       [--bal_file=problem.txt] [--variants=none,baseline,...]
//       [--proxnlp_linear_solver=AUTO] [--repetitions=1] [--progress]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "ceres/ceres.h"
#include "bundle_adjustment/bal_reader.h"
#include "ceres/rotation.h"
#include "common/forked_run.h"
#include "common/timed_solve.h"
#include "gflags/gflags.h"
#include "proxnlp/proxnlp.h"

DEFINE_string(sizes, "8x500,12x1000,16x2000",
              "Comma-separated synthetic sizes, cameras x points (at least 3 "
              "cameras each), e.g. 100x50000.");
DEFINE_string(bal_file, "",
              "A BAL file to solve instead of the synthetic sizes.");
DEFINE_string(variants, "none,baseline,rig_pose,plane,heights",
              "Problems solved by proxnlp: none (unconstrained), baseline "
              "(two-camera rig baseline), rig_pose (the rig's relative "
              "rotation and translation), plane (a tenth of the points on a "
              "known plane), heights (camera heights bounded).");
DEFINE_string(ceres_solvers,
              "SPARSE_SCHUR,ITERATIVE_SCHUR,SPARSE_NORMAL_CHOLESKY",
              "Ceres linear solvers run on the unconstrained problem.");
DEFINE_double(plane_fraction, 0.1,
              "Share of the synthetic points generated on the known plane.");
DEFINE_double(height_margin, 0.01,
              "heights: each camera's height stays within this of its true "
              "value (scene units).");
DEFINE_double(time_limit, 120.0,
              "Wall-time limit of each solve in seconds (the child is killed "
              "at twice this).");
DEFINE_int32(seed, 1, "Seed of the generator.");
DEFINE_int32(repetitions, 1,
             "Run each solve this many times; the time is the median.");
DEFINE_double(visibility, 0.7,
              "Probability that a camera which sees a point observes it.");
DEFINE_double(pixel_noise, 0.5, "Standard deviation of the pixel noise.");
DEFINE_double(outlier_ratio, 0.05,
              "Share of the observations that are "
              "outliers (moved by 20 to 80 pixels).");
DEFINE_double(huber_scale, 2.0, "Huber loss scale, in pixels.");
DEFINE_double(start_noise, 0.02,
              "Perturbation of the start: rotations (rad), positions (scene "
              "units; points get 5x this), focal lengths (relative).");
DEFINE_string(hessian, "EXACT",
              "proxnlp HessianApproximation: EXACT or GAUSS_NEWTON.");
DEFINE_int32(max_num_iterations, 500, "Iteration limit of both solvers.");
DEFINE_double(ceres_function_tolerance, 1e-6, "Ceres function_tolerance.");
DEFINE_double(proxnlp_function_tolerance, 1e-6,
              "proxnlp function_tolerance (unconstrained solve only; 1e-6 is "
              "the default of Solver::Options and Ceres's; 0 stops on the "
              "dual tolerance alone).");
DEFINE_double(primal_tolerance, 1e-8,
              "proxnlp primal tolerance (|baseline error|, scene units).");
DEFINE_double(dual_tolerance, 1e-4,
              "proxnlp dual tolerance (pixels² per parameter unit): 1e-6, "
              "the default of Solver::Options, is below what rounding "
              "allows for these scales from about 20 cameras on.");
DEFINE_bool(second_order_residuals, false,
            "proxnlp's reprojection residuals are proxnlp::AutoDiffFunctions, "
            "so that EXACT also has their curvature ρ′ Σ r_k ∇²r_k (Ceres "
            "keeps ceres::AutoDiffCostFunction).");
DEFINE_bool(finite_difference_residual_hessians, false,
            "With --hessian=EXACT: Solver::Options::Expert::"
            "finite_difference_residual_hessians, the curvature ρ′ Σ r_k "
            "∇²r_k of the ceres::AutoDiffCostFunction residuals by "
            "differences of their Jacobians.");
DEFINE_double(mu_init, proxnlp::Solver::Options().mu_init,
              "proxnlp Solver::Options::mu_init.");
DEFINE_double(objective_scaling_max_gradient,
              proxnlp::Solver::Options().expert.objective_scaling_max_gradient,
              "proxnlp Solver::Options::Expert::objective_scaling_max_gradient.");
DEFINE_string(proxnlp_linear_solver, "AUTO",
              "proxnlp's linear_solver_type: AUTO, SPARSE_SCHUR, "
              "SPARSE_CHOLESKY or SPARSE_LDLT.");
DEFINE_bool(progress, false, "Print the solvers' per-iteration output.");
DEFINE_bool(full_reports, false, "Print proxnlp's FullReport of each solve.");

namespace proxnlp::benchmarks {
namespace {

constexpr int kCameraSize = 9;
constexpr int kPointSize = 3;
// The known plane n·X + d = 0 of the "plane" variant, (n_x, n_y, n_z, d),
// tilted and 6 units in front of the path.
constexpr double kPlane[4] = {0.0, 0.3, 1.0, 6.0};

// --- The scene
// ------------------------------------------------------------------

struct Observation {
  int camera;
  int point;
  double pixel[2];
};

struct Scene {
  std::vector<double> cameras;  // kCameraSize per camera
  std::vector<double> points;   // kPointSize per point
  std::vector<Observation> observations;
  double* camera(int i) { return cameras.data() + kCameraSize * i; }
  double* point(int j) { return points.data() + kPointSize * j; }
  int num_cameras() const {
    return static_cast<int>(cameras.size()) / kCameraSize;
  }
  int num_points() const {
    return static_cast<int>(points.size()) / kPointSize;
  }
};

// Snavely's model: p = R(ω)X + t, pixel = f·(1 + k1‖q‖² + k2‖q‖⁴)·q with
// q = −(p_x, p_y)/p_z. False when the point is behind the camera.
template <typename T>
bool Project(const T* camera, const T* point, T* pixel) {
  T p[3];
  ceres::AngleAxisRotatePoint(camera, point, p);
  for (int i = 0; i < 3; ++i) p[i] += camera[3 + i];
  const T qx = -p[0] / p[2];
  const T qy = -p[1] / p[2];
  const T r2 = qx * qx + qy * qy;
  const T distortion = 1.0 + r2 * (camera[7] + camera[8] * r2);
  pixel[0] = camera[6] * distortion * qx;
  pixel[1] = camera[6] * distortion * qy;
  return p[2] < 0.0;
}

// Camera centre −R(ω)ᵀt = R(−ω)(−t).
template <typename T>
void Centre(const T* camera, T* centre) {
  const T minus_omega[3] = {-camera[0], -camera[1], -camera[2]};
  const T minus_t[3] = {-camera[3], -camera[4], -camera[5]};
  ceres::AngleAxisRotatePoint(minus_omega, minus_t, centre);
}

// Fixed arithmetic on a 64-bit Mersenne twister, so that a seed gives the
// same scene everywhere (the standard distributions are
// implementation-defined).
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

// The true scene and its observations.
Scene GenerateScene(int num_cameras, int num_points, int num_plane_points,
                    double visibility, Random* random) {
  Scene scene;
  scene.cameras.resize(kCameraSize * num_cameras);
  for (int i = 0; i < num_cameras; ++i) {
    double* camera = scene.camera(i);
    // Centres one unit apart along x on a gentle curve, rotations small.
    const double centre[3] = {1.0 * i, 0.3 * std::sin(0.5 * i),
                              0.2 * std::cos(0.3 * i)};
    for (int k = 0; k < 3; ++k) camera[k] = random->Uniform(-0.05, 0.05);
    double rotated[3];
    ceres::AngleAxisRotatePoint(camera, centre, rotated);
    for (int k = 0; k < 3; ++k) camera[3 + k] = -rotated[k];
    camera[6] = random->Uniform(450.0, 550.0);
    camera[7] = random->Uniform(-0.1, 0.1);
    camera[8] = random->Uniform(-0.02, 0.02);
  }
  // Points in a slab 4 to 8 units in front of the path (−z), observed
  // within a 1000 × 1000 pixel image; each kept point is seen twice or more.
  const double x_min = -2.0, x_max = num_cameras + 1.0;
  while (scene.num_points() < num_points) {
    double point[3] = {random->Uniform(x_min, x_max),
                       random->Uniform(-2.5, 2.5),
                       random->Uniform(-8.0, -4.0)};
    // The first points lie on the known plane (a wall, a floor).
    if (scene.num_points() < num_plane_points) {
      point[2] = -(kPlane[3] + kPlane[1] * point[1]) / kPlane[2];
    }
    std::vector<Observation> seen;
    for (int i = 0; i < num_cameras; ++i) {
      Observation observation{i, scene.num_points(), {0.0, 0.0}};
      if (!Project(scene.camera(i), point, observation.pixel)) continue;
      if (std::abs(observation.pixel[0]) > 500.0 ||
          std::abs(observation.pixel[1]) > 500.0) {
        continue;
      }
      if (random->Uniform(0.0, 1.0) >= visibility) continue;
      seen.push_back(observation);
    }
    if (seen.size() < 2) continue;
    scene.points.insert(scene.points.end(), point, point + 3);
    scene.observations.insert(scene.observations.end(), seen.begin(),
                              seen.end());
  }
  return scene;
}

// Noise and outliers on the observations.
void CorruptObservations(double pixel_noise, double outlier_ratio,
                         Random* random, Scene* scene) {
  for (Observation& observation : scene->observations) {
    const bool outlier = random->Uniform(0.0, 1.0) < outlier_ratio;
    for (double& coordinate : observation.pixel) {
      if (outlier) {
        const double offset = random->Uniform(20.0, 80.0);
        coordinate += random->Uniform(0.0, 1.0) < 0.5 ? -offset : offset;
      } else {
        coordinate += pixel_noise * random->Normal();
      }
    }
  }
}

// The start: the true scene perturbed, except the gauge (camera 0's pose,
// the x of camera 1's centre). A camera's rotation and centre are perturbed
// apart, each by `noise`: adding noise to t = −R c instead would move the
// centre of a camera far along the path by ‖c‖ times the rotation noise
// (2 units at the 100th camera, behind the points it sees).
void PerturbStart(double noise, Random* random, Scene* scene) {
  for (int i = 0; i < scene->num_cameras(); ++i) {
    double* camera = scene->camera(i);
    if (i == 0) {
      camera[6] *= 1.0 + noise * random->Normal();
      continue;
    }
    double centre[3];
    Centre(camera, centre);
    for (int k = 0; k < 3; ++k) camera[k] += noise * random->Normal();
    for (int k = 0; k < 3; ++k) {
      if (i == 1 && k == 0) continue;
      centre[k] += noise * random->Normal();
    }
    double rotated[3];
    ceres::AngleAxisRotatePoint(camera, centre, rotated);
    for (int k = 0; k < 3; ++k) camera[3 + k] = -rotated[k];
    camera[6] *= 1.0 + noise * random->Normal();
  }
  for (double& coordinate : scene->points) {
    coordinate += 5.0 * noise * random->Normal();
  }
}

// --- The problem
// ------------------------------------------------------------------

struct Reprojection {
  Reprojection(double u, double v) : u(u), v(v) {}
  template <typename T>
  bool operator()(const T* camera, const T* point, T* residuals) const {
    T pixel[2];
    Project(camera, point, pixel);
    residuals[0] = pixel[0] - u;
    residuals[1] = pixel[1] - v;
    return true;
  }
  double u, v;
};

// ‖centre(a) − centre(b)‖ − baseline.
struct Baseline {
  explicit Baseline(double baseline) : baseline(baseline) {}
  template <typename T>
  bool operator()(const T* a, const T* b, T* c) const {
    using std::sqrt;
    T ca[3], cb[3];
    Centre(a, ca);
    Centre(b, cb);
    T squared = T(0.0);
    for (int k = 0; k < 3; ++k) squared += (ca[k] - cb[k]) * (ca[k] - cb[k]);
    c[0] = sqrt(squared) - baseline;
    return true;
  }
  double baseline;
};

double CentreDistance(const double* a, const double* b) {
  double ca[3], cb[3];
  Centre(a, ca);
  Centre(b, cb);
  return std::sqrt((ca[0] - cb[0]) * (ca[0] - cb[0]) +
                   (ca[1] - cb[1]) * (ca[1] - cb[1]) +
                   (ca[2] - cb[2]) * (ca[2] - cb[2]));
}

// The residual blocks and the gauge of `scene` (its parameters are the
// problem's) in `problem`; with `second_order`, the residuals are
// proxnlp::AutoDiffFunctions.
void BuildObjective(Scene* scene, bool second_order, ceres::Problem* problem) {
  for (const Observation& observation : scene->observations) {
    Reprojection* functor =
        new Reprojection(observation.pixel[0], observation.pixel[1]);
    ceres::CostFunction* residual =
        second_order
            ? static_cast<ceres::CostFunction*>(
                  new AutoDiffFunction<Reprojection, 2, kCameraSize,
                                       kPointSize>(functor))
            : new ceres::AutoDiffCostFunction<Reprojection, 2, kCameraSize,
                                              kPointSize>(functor);
    problem->AddResidualBlock(residual, new ceres::HuberLoss(FLAGS_huber_scale),
                              scene->camera(observation.camera),
                              scene->point(observation.point));
  }
  problem->SetManifold(scene->camera(0), new ceres::SubsetManifold(
                                             kCameraSize, {0, 1, 2, 3, 4, 5}));
  problem->SetManifold(scene->camera(1),
                       new ceres::SubsetManifold(kCameraSize, {3}));
}

// --- Constraints and solves
// ----------------------------------------------------------

// The rig's relative pose: with p_b = R_rel p_a + t_rel mapping camera a's
// frame into camera b's, the vector part of q_true⁻¹ q_rel (zero exactly
// when the rotations agree, near them) and t_rel − t_true: six equalities.
struct RelativePose {
  RelativePose(const double* q_true, const double* t_true) {
    for (int k = 0; k < 4; ++k) q_true_inverse[k] = k == 0 ? q_true[0] : -q_true[k];
    for (int k = 0; k < 3; ++k) t[k] = t_true[k];
  }
  template <typename T>
  static void Relative(const T* a, const T* b, T* q_rel, T* t_rel) {
    T q_a[4], q_b[4];
    ceres::AngleAxisToQuaternion(a, q_a);
    ceres::AngleAxisToQuaternion(b, q_b);
    const T q_a_inverse[4] = {q_a[0], -q_a[1], -q_a[2], -q_a[3]};
    ceres::QuaternionProduct(q_b, q_a_inverse, q_rel);
    T rotated[3];
    ceres::QuaternionRotatePoint(q_rel, a + 3, rotated);
    for (int k = 0; k < 3; ++k) t_rel[k] = b[3 + k] - rotated[k];
  }
  template <typename T>
  bool operator()(const T* a, const T* b, T* c) const {
    T q_rel[4], t_rel[3];
    Relative(a, b, q_rel, t_rel);
    T q_inverse[4];
    for (int k = 0; k < 4; ++k) q_inverse[k] = T(q_true_inverse[k]);
    T q_error[4];
    ceres::QuaternionProduct(q_inverse, q_rel, q_error);
    for (int k = 0; k < 3; ++k) c[k] = q_error[1 + k];
    for (int k = 0; k < 3; ++k) c[3 + k] = t_rel[k] - t[k];
    return true;
  }
  double q_true_inverse[4];
  double t[3];
};

// The signed distance of a point to the known plane.
struct OnPlane {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    using std::sqrt;
    const double norm = std::sqrt(kPlane[0] * kPlane[0] +
                                  kPlane[1] * kPlane[1] + kPlane[2] * kPlane[2]);
    c[0] = (kPlane[0] * x[0] + kPlane[1] * x[1] + kPlane[2] * x[2] + kPlane[3]) /
           norm;
    return true;
  }
};

// A camera's height: its centre's y coordinate.
struct Height {
  template <typename T>
  bool operator()(const T* camera, T* c) const {
    T centre[3];
    Centre(camera, centre);
    c[0] = centre[1];
    return true;
  }
};

// What the constrained variants need from the true scene.
struct Truth {
  double baseline = 0.0;
  double rig_rotation[4] = {1.0, 0.0, 0.0, 0.0};
  double rig_translation[3] = {0.0, 0.0, 0.0};
  std::vector<double> heights;
  int num_plane_points = 0;
};

Truth MeasureTruth(Scene* truth, int num_plane_points) {
  Truth t;
  const int n = truth->num_cameras();
  t.baseline = CentreDistance(truth->camera(n - 2), truth->camera(n - 1));
  RelativePose::Relative(truth->camera(n - 2), truth->camera(n - 1),
                         t.rig_rotation, t.rig_translation);
  for (int i = 0; i < n; ++i) {
    double height = 0.0;
    Height()(truth->camera(i), &height);
    t.heights.push_back(height);
  }
  t.num_plane_points = num_plane_points;
  return t;
}

// The largest violation of `variant`'s constraints at `scene`.
double MaxViolation(const std::string& variant, const Truth& truth,
                    Scene* scene) {
  const int n = scene->num_cameras();
  double worst = 0.0;
  if (variant == "baseline") {
    worst = std::abs(CentreDistance(scene->camera(n - 2), scene->camera(n - 1)) -
                     truth.baseline);
  } else if (variant == "rig_pose") {
    double c[6];
    RelativePose(truth.rig_rotation, truth.rig_translation)(
        scene->camera(n - 2), scene->camera(n - 1), c);
    for (double v : c) worst = std::max(worst, std::abs(v));
  } else if (variant == "plane") {
    for (int j = 0; j < truth.num_plane_points; ++j) {
      double c = 0.0;
      OnPlane()(scene->point(j), &c);
      worst = std::max(worst, std::abs(c));
    }
  } else if (variant == "heights") {
    for (int i = 1; i < n; ++i) {
      double height = 0.0;
      Height()(scene->camera(i), &height);
      worst = std::max(worst, std::abs(height - truth.heights[i]) -
                                  FLAGS_height_margin);
    }
  }
  return worst;
}

void SolveWithCeres(const std::string& solver, Scene* scene,
                    SolveRecord* record) {
  ceres::Problem problem;
  BuildObjective(scene, /*second_order=*/false, &problem);
  ceres::Solver::Options options;
  ceres::StringToLinearSolverType(solver, &options.linear_solver_type);
  options.preconditioner_type = ceres::SCHUR_JACOBI;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.max_solver_time_in_seconds = FLAGS_time_limit;
  options.function_tolerance = FLAGS_ceres_function_tolerance;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  ceres::Solver::Summary summary;
  TimedSolve(options, &problem, &summary, record);
  SetStatus(ceres::TerminationTypeToString(summary.termination_type), record);
}

void SolveWithProxnlp(const std::string& variant, const Truth& truth,
                      Scene* scene, SolveRecord* record) {
  ceres::Problem objective;
  BuildObjective(scene, FLAGS_second_order_residuals, &objective);
  Problem problem(&objective);
  const int n = scene->num_cameras();
  if (variant == "baseline") {
    problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<Baseline, 1, kCameraSize, kCameraSize>(
            new Baseline(truth.baseline)),
        {scene->camera(n - 2), scene->camera(n - 1)});
  } else if (variant == "rig_pose") {
    problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<RelativePose, 6, kCameraSize, kCameraSize>(
            new RelativePose(truth.rig_rotation, truth.rig_translation)),
        {scene->camera(n - 2), scene->camera(n - 1)});
  } else if (variant == "plane") {
    for (int j = 0; j < truth.num_plane_points; ++j) {
      problem.AddEqualityConstraintBlock(
          new AutoDiffFunction<OnPlane, 1, kPointSize>(new OnPlane),
          {scene->point(j)});
    }
  } else if (variant == "heights") {
    // Camera 0 is the gauge: its pose is constant.
    for (int i = 1; i < n; ++i) {
      problem.AddConstraintBlock(
          new AutoDiffFunction<Height, 1, kCameraSize>(new Height),
          new BoxSet({truth.heights[i] - FLAGS_height_margin},
                     {truth.heights[i] + FLAGS_height_margin}),
          {scene->camera(i)});
    }
  }
  Solver::Options options;
  options.hessian_approximation = FLAGS_hessian == "GAUSS_NEWTON"
                                      ? HessianApproximation::GAUSS_NEWTON
                                      : HessianApproximation::EXACT;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.max_solver_time_in_seconds = FLAGS_time_limit;
  options.primal_tolerance = FLAGS_primal_tolerance;
  options.dual_tolerance = FLAGS_dual_tolerance;
  options.function_tolerance = FLAGS_proxnlp_function_tolerance;
  options.expert.finite_difference_residual_hessians =
      FLAGS_finite_difference_residual_hessians;
  options.mu_init = FLAGS_mu_init;
  options.expert.objective_scaling_max_gradient =
      FLAGS_objective_scaling_max_gradient;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  for (LinearSolverType type :
       {LinearSolverType::AUTO, LinearSolverType::SPARSE_SCHUR,
        LinearSolverType::SPARSE_CHOLESKY, LinearSolverType::SPARSE_LDLT}) {
    if (FLAGS_proxnlp_linear_solver == ToString(type)) {
      options.linear_solver_type = type;
    }
  }
  Solver::Summary summary;
  TimedSolve(options, &problem, &summary, record);
  if (FLAGS_full_reports) std::printf("%s\n", summary.FullReport().c_str());
  record->max_violation = MaxViolation(variant, truth, scene);
  SetStatus(std::string(ToString(summary.termination_type)) + " " +
                ToString(summary.linear_solver_type_used),
            record);
}

// Runs `solve` --repetitions times, each in a forked child from the same
// start; the record of the run with the median time.
SolveRecord Repeat(const Scene& start,
                   const std::function<void(Scene*, SolveRecord*)>& solve) {
  std::vector<SolveRecord> records;
  for (int k = 0; k < std::max(1, FLAGS_repetitions); ++k) {
    records.push_back(RunForked(
        [&](SolveRecord* record) {
          Scene scene = start;
          solve(&scene, record);
        },
        2.0 * FLAGS_time_limit + 10.0));
  }
  std::sort(records.begin(), records.end(),
            [](const SolveRecord& a, const SolveRecord& b) {
              return a.wall_time_in_seconds < b.wall_time_in_seconds;
            });
  return records[records.size() / 2];
}

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : text + ",") {
    if (c == ',') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  return parts;
}

// A BAL file as a scene; its observations keep BAL's pixel convention,
// which is Snavely's model's.
bool SceneFromBal(const std::string& path, Scene* scene) {
  BalProblem bal;
  std::string error;
  if (!ReadBalProblem(path, &bal, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return false;
  }
  scene->cameras = bal.cameras;
  scene->points = bal.points;
  for (const BalObservation& o : bal.observations) {
    scene->observations.push_back(Observation{o.camera, o.point, {o.x, o.y}});
  }
  return scene->num_cameras() >= 3;
}

void PrintRow(const std::string& solver, const std::string& problem,
              const SolveRecord& r, const SolveRecord& reference) {
  std::printf(
      "| %-22s | %-9s | %15.9e | %9.1e | %4d | %8.3f | %5.2f / %5.2f | %5.2f | "
      "%7.1f | %5.2f | %8.1e | %s |\n",
      solver.c_str(), problem.c_str(), r.final_cost,
      (r.final_cost - reference.final_cost) / reference.final_cost,
      r.num_iterations, r.wall_time_in_seconds, r.evaluation_time_in_seconds,
      r.linear_solver_time_in_seconds,
      r.wall_time_in_seconds / reference.wall_time_in_seconds,
      r.peak_rss_in_mib, r.peak_rss_in_mib / reference.peak_rss_in_mib,
      r.max_violation, r.status);
}

void RunScene(const std::string& title, const Scene& start,
              const Truth& truth) {
  std::printf("\n%s\n\n", title.c_str());
  std::printf(
      "| solver                 | problem   | final cost      | rel. cost | "
      " it  | time (s) | eval / linear | ×time | MiB     | ×mem  | max viol "
      "| status |\n"
      "|------------------------|-----------|-----------------|-----------|"
      "------|----------|---------------|-------|---------|-------|----------"
      "|--------|\n");
  SolveRecord reference;
  bool have_reference = false;
  for (const std::string& solver : Split(FLAGS_ceres_solvers)) {
    const SolveRecord r = Repeat(start, [&](Scene* s, SolveRecord* record) {
      SolveWithCeres(solver, s, record);
    });
    if (!have_reference) {
      reference = r;
      have_reference = true;
    }
    PrintRow("Ceres " + solver, "none", r, reference);
  }
  for (const std::string& variant : Split(FLAGS_variants)) {
    const SolveRecord r = Repeat(start, [&](Scene* s, SolveRecord* record) {
      SolveWithProxnlp(variant, truth, s, record);
    });
    PrintRow("proxnlp " + FLAGS_proxnlp_linear_solver, variant, r,
             have_reference ? reference : r);
  }
  std::fflush(stdout);
}

int Run() {
  std::printf(
      "Bundle adjustment, Huber %g px, proxnlp %s (primal tolerance %g), "
      "ratios against the first Ceres solver; times are medians of %d "
      "forked runs, memory is each child's peak RSS.\n",
      FLAGS_huber_scale, FLAGS_hessian.c_str(), FLAGS_primal_tolerance,
      std::max(1, FLAGS_repetitions));
  if (!FLAGS_bal_file.empty()) {
    Scene scene;
    if (!SceneFromBal(FLAGS_bal_file, &scene)) return 1;
    // The BAL file's own parameters are the start and stand for the truth
    // of the constraints; the first points are taken as on the plane only
    // if they are.
    Truth truth = MeasureTruth(&scene, 0);
    RunScene(FLAGS_bal_file + ": " + std::to_string(scene.num_cameras()) +
                 " cameras, " + std::to_string(scene.num_points()) +
                 " points, " + std::to_string(scene.observations.size()) +
                 " observations",
             scene, truth);
    return 0;
  }
  for (const std::string& size : Split(FLAGS_sizes)) {
    int num_cameras = 0;
    int num_points = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &num_cameras, &num_points) != 2 ||
        num_cameras < 3 || num_points < 1) {
      std::fprintf(stderr, "bad size %s: need CAMERASxPOINTS, >= 3 cameras\n",
                   size.c_str());
      return 1;
    }
    Random random(static_cast<uint64_t>(FLAGS_seed));
    const int num_plane_points =
        static_cast<int>(FLAGS_plane_fraction * num_points);
    Scene truth = GenerateScene(num_cameras, num_points, num_plane_points,
                                FLAGS_visibility, &random);
    CorruptObservations(FLAGS_pixel_noise, FLAGS_outlier_ratio, &random,
                        &truth);
    const Truth measured = MeasureTruth(&truth, num_plane_points);
    Scene start = truth;
    PerturbStart(FLAGS_start_noise, &random, &start);
    RunScene(std::to_string(num_cameras) + " cameras, " +
                 std::to_string(truth.num_points()) + " points (" +
                 std::to_string(num_plane_points) + " on the plane), " +
                 std::to_string(truth.observations.size()) +
                 " observations, seed " + std::to_string(FLAGS_seed),
             start, measured);
  }
  return 0;
}

}  // namespace
}  // namespace proxnlp::benchmarks

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "proxnlp vs ceres::Solve on BAL-shaped bundle adjustment, with rig, "
      "plane and height constraints");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  return proxnlp::benchmarks::Run();
}
