// Bundle-adjustment benchmark: proxnlp against ceres::Solve on synthetic
// problems shaped like the BAL datasets (Agarwal et al., "Bundle adjustment
// in the large"), with a Huber loss on every reprojection residual.
//
// The generator puts --num_cameras cameras along a gently curving path, each
// with BAL's 9 parameters (angle-axis rotation, translation, focal length,
// radial distortion k1, k2: Snavely's camera model, which looks down −z), and
// --num_points points in front of them; a point is observed by every camera
// that sees it within the image with probability --visibility.
// Observations get Gaussian pixel noise (--pixel_noise); a share of them
// (--outlier_ratio) are moved by 20 to 80 pixels instead. The solves start
// from the true scene perturbed by --start_noise (rotations in radians,
// positions in scene units, focal lengths relatively).
//
// Gauge: camera 0's pose is constant and camera 1's x translation too (the
// scale); every intrinsic stays free (SubsetManifolds, camera 0 and 1 held
// at their true values). The constrained problem adds one equality: the
// distance between the centres of the last two cameras is their true
// baseline (a stereo rig), a proxnlp::AutoDiffFunction.
//
// Three solves of the same problem from the same start: ceres::Solve
// (Levenberg–Marquardt, SPARSE_SCHUR) unconstrained, proxnlp::Solve
// unconstrained and proxnlp::Solve constrained. The table gives each one's
// final cost, iterations, median wall time over --repetitions and status,
// and the ratios of proxnlp's iterations and times to Ceres's.
//
// Usage:
//   bundle_adjustment_benchmark [--num_cameras=10] [--num_points=400]
//                               [--seed=1] [--repetitions=1]
//                               [--hessian=EXACT] [--progress]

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
#include "ceres/rotation.h"
#include "gflags/gflags.h"
#include "proxnlp/proxnlp.h"

DEFINE_int32(num_cameras, 10, "Number of cameras (at least 3).");
DEFINE_int32(num_points, 400, "Number of points.");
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
DEFINE_double(primal_tolerance, 1e-6,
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
DEFINE_bool(progress, false, "Print the solvers' per-iteration output.");

namespace proxnlp::benchmarks {
namespace {

constexpr int kCameraSize = 9;
constexpr int kPointSize = 3;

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
Scene GenerateScene(int num_cameras, int num_points, double visibility,
                    Random* random) {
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
    const double point[3] = {random->Uniform(x_min, x_max),
                             random->Uniform(-2.5, 2.5),
                             random->Uniform(-8.0, -4.0)};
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
// camera 1's x translation).
void PerturbStart(double noise, Random* random, Scene* scene) {
  for (int i = 0; i < scene->num_cameras(); ++i) {
    double* camera = scene->camera(i);
    for (int k = 0; k < 6; ++k) {
      if (i == 0 || (i == 1 && k == 3)) continue;
      camera[k] += noise * random->Normal();
    }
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

// --- Solves
// -----------------------------------------------------------------------

struct Result {
  double cost = 0.0;
  int iterations = 0;
  double seconds = 0.0;  // median
  std::string status;
  std::string message;
  double violation = 0.0;  // |baseline error| at the solution
};

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double SecondsSince(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
      .count();
}

// Runs `solve` on a fresh copy of `start` --repetitions times; the last
// run's result with the median time.
Result Repeat(const Scene& start, double true_baseline,
              const std::function<Result(Scene*)>& solve) {
  std::vector<double> seconds;
  Result result;
  for (int k = 0; k < std::max(1, FLAGS_repetitions); ++k) {
    Scene scene = start;
    const auto begin = std::chrono::steady_clock::now();
    result = solve(&scene);
    seconds.push_back(SecondsSince(begin));
    const int n = scene.num_cameras();
    result.violation =
        std::abs(CentreDistance(scene.camera(n - 2), scene.camera(n - 1)) -
                 true_baseline);
  }
  result.seconds = Median(seconds);
  return result;
}

Result SolveWithCeres(Scene* scene) {
  ceres::Problem problem;
  BuildObjective(scene, /*second_order=*/false, &problem);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_SCHUR;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.function_tolerance = FLAGS_ceres_function_tolerance;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  Result result;
  result.cost = summary.final_cost;
  result.iterations =
      summary.num_successful_steps + summary.num_unsuccessful_steps;
  result.status = ceres::TerminationTypeToString(summary.termination_type);
  if (summary.termination_type != ceres::CONVERGENCE) {
    result.message = summary.message;
  }
  return result;
}

Result SolveWithProxnlp(Scene* scene, bool constrained, double true_baseline) {
  ceres::Problem objective;
  BuildObjective(scene, FLAGS_second_order_residuals, &objective);
  Problem problem(&objective);
  const int n = scene->num_cameras();
  if (constrained) {
    problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<Baseline, 1, kCameraSize, kCameraSize>(
            new Baseline(true_baseline)),
        {scene->camera(n - 2), scene->camera(n - 1)});
  }
  Solver::Options options;
  options.hessian_approximation = FLAGS_hessian == "GAUSS_NEWTON"
                                      ? HessianApproximation::GAUSS_NEWTON
                                      : HessianApproximation::EXACT;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.primal_tolerance = FLAGS_primal_tolerance;
  options.dual_tolerance = FLAGS_dual_tolerance;
  options.function_tolerance = FLAGS_proxnlp_function_tolerance;
  options.expert.finite_difference_residual_hessians =
      FLAGS_finite_difference_residual_hessians;
  options.mu_init = FLAGS_mu_init;
  options.expert.objective_scaling_max_gradient =
      FLAGS_objective_scaling_max_gradient;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  Result result;
  result.cost = summary.final_cost;
  result.iterations = summary.num_iterations;
  result.status = ToString(summary.termination_type);
  if (summary.termination_type != TerminationType::CONVERGENCE) {
    result.message = summary.message;
  }
  return result;
}

void PrintRow(const char* solver, const char* problem, const Result& r) {
  std::printf("| %-18s | %-13s | %14.8e | %5d | %9.4f | %9.2e | %-16s |\n",
              solver, problem, r.cost, r.iterations, r.seconds, r.violation,
              r.status.c_str());
}

void PrintMessage(const char* solver, const char* problem, const Result& r) {
  if (!r.message.empty()) {
    std::printf("%s, %s: %s\n", solver, problem, r.message.c_str());
  }
}

int Run() {
  if (FLAGS_num_cameras < 3 || FLAGS_num_points < 1) {
    std::fprintf(stderr, "need --num_cameras >= 3 and --num_points >= 1\n");
    return 1;
  }
  Random random(static_cast<uint64_t>(FLAGS_seed));
  Scene truth = GenerateScene(FLAGS_num_cameras, FLAGS_num_points,
                              FLAGS_visibility, &random);
  CorruptObservations(FLAGS_pixel_noise, FLAGS_outlier_ratio, &random, &truth);
  const int n = truth.num_cameras();
  const double true_baseline =
      CentreDistance(truth.camera(n - 2), truth.camera(n - 1));
  double truth_cost = 0.0;
  {
    Scene scene = truth;
    ceres::Problem problem;
    BuildObjective(&scene, /*second_order=*/false, &problem);
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &truth_cost, nullptr,
                     nullptr, nullptr);
  }
  Scene start = truth;
  PerturbStart(FLAGS_start_noise, &random, &start);

  std::printf(
      "Bundle adjustment: %d cameras, %d points, %zu observations "
      "(seed %d, pixel noise %g, outliers %g, Huber %g px), proxnlp %s, "
      "cost at the true scene %.8e\n\n",
      n, truth.num_points(), truth.observations.size(), FLAGS_seed,
      FLAGS_pixel_noise, FLAGS_outlier_ratio, FLAGS_huber_scale,
      FLAGS_hessian.c_str(), truth_cost);
  const Result ceres = Repeat(start, true_baseline, SolveWithCeres);
  const Result unconstrained = Repeat(start, true_baseline, [&](Scene* s) {
    return SolveWithProxnlp(s, /*constrained=*/false, true_baseline);
  });
  const Result constrained = Repeat(start, true_baseline, [&](Scene* s) {
    return SolveWithProxnlp(s, /*constrained=*/true, true_baseline);
  });
  std::printf(
      "| solver             | problem       | final cost     |  it   | time "
      "(s)  "
      "| |baseline error| | status           |\n"
      "|--------------------|---------------|----------------|-------|---------"
      "--"
      "|-----------|------------------|\n");
  PrintRow("Ceres SPARSE_SCHUR", "unconstrained", ceres);
  PrintRow("proxnlp", "unconstrained", unconstrained);
  PrintRow("proxnlp", "1 equality", constrained);
  PrintMessage("Ceres", "unconstrained", ceres);
  PrintMessage("proxnlp", "unconstrained", unconstrained);
  PrintMessage("proxnlp", "1 equality", constrained);
  std::printf(
      "\nproxnlp / Ceres: iterations %.2f (unconstrained), %.2f (1 equality); "
      "time %.2f, %.2f\n",
      static_cast<double>(unconstrained.iterations) / ceres.iterations,
      static_cast<double>(constrained.iterations) / ceres.iterations,
      unconstrained.seconds / ceres.seconds,
      constrained.seconds / ceres.seconds);
  return 0;
}

}  // namespace
}  // namespace proxnlp::benchmarks

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "proxnlp vs ceres::Solve on synthetic BAL-shaped bundle adjustment");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  return proxnlp::benchmarks::Run();
}
