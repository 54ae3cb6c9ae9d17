// Pose-graph benchmark: proxnlp against Ceres (unconstrained) and against
// IPOPT (constrained) on the g2o datasets.
//
// Unconstrained (default): every dataset is solved by ceres::Solve
// (Levenberg–Marquardt, SPARSE_NORMAL_CHOLESKY) and by proxnlp::Solve
// (GAUSS_NEWTON Hessian, the default linear solver choice) on the same
// ceres::Problem: relative-pose residuals weighted by the square root of the
// information matrices, rotations as unit quaternions on
// ceres::EigenQuaternionManifold (3D) or headings θ (2D), pose 0 constant.
//
// Constrained (--constrained): rotations become angle-axis vectors (3D) so
// that IPOPT, which works in ambient coordinates, and proxnlp solve the same
// problem over the same variables:
//   - sphere2500: every position on one common sphere whose centre and
//     radius are variables: ‖p_i − c‖² − r² = 0 for all 2500 poses (the
//     sphere starts at the algebraic least-squares fit to the start);
//   - parking-garage: per-pose height bounds, |z_i − z_i⁰| ≤ --height_band
//     around each pose's height in the file (a barometer-like prior), as
//     parameter bounds of the ceres::Problem.
// Both solvers use the Gauss–Newton Hessian (no constraint curvature).
// The unconstrained Ceres solve of the same dataset is the time reference.
//
// Every solve runs in its own forked child process (common/forked_run.h):
// peak memory is the child's getrusage ru_maxrss, its resident set at the
// fork (the parent's pages: the parsed dataset, the libraries) is printed
// beside it, and the wall time is a steady clock around the Solve call
// alone (problem construction excluded for every solver).
//
// Usage:
//   pose_graph_benchmark [--datasets=all | --dataset=sphere2500]
//                        [--constrained] [--num_threads=1]
//                        [--time_limit=600] [--data_dir=DIR]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ceres/ceres.h"
#include "common/forked_run.h"
#include "common/timed_solve.h"
#include "gflags/gflags.h"
#include "pose_graph/g2o_reader.h"
#include "pose_graph/noisy_start.h"
#include "pose_graph/pose_graph_problem.h"
#include "pose_graph/pose_graph_residuals.h"
#include "proxnlp/proxnlp.h"
#ifdef PROXNLP_HAVE_IPOPT
#include "common/ipopt_least_squares.h"
#endif

DEFINE_string(data_dir, PROXNLP_G2O_DIR, "Directory of the g2o files.");
DEFINE_string(datasets, "",
              "Comma-separated dataset names (file names without .g2o), or "
              "'all' for every dataset of the chosen mode.");
DEFINE_string(dataset, "", "One dataset name (shorthand for --datasets).");
DEFINE_bool(constrained, false,
            "Run the constrained variants (sphere2500, parking-garage) "
            "against IPOPT instead of the unconstrained comparison.");
DEFINE_int32(num_threads, 1, "Threads for both solvers.");
DEFINE_double(time_limit, 600.0,
              "Time limit of each solve in seconds (passed to each solver; "
              "the child is killed at 3x this + 2 min).");
DEFINE_int32(max_num_iterations, 200, "Iteration limit of Ceres and proxnlp.");
DEFINE_int32(ipopt_max_num_iterations, 3000, "Iteration limit of IPOPT.");
DEFINE_string(proxnlp_linear_solver, "AUTO",
              "proxnlp LinearSolverType by name (AUTO picks the sparse "
              "solver for these sizes).");
DEFINE_double(primal_tolerance, 1e-6, "proxnlp primal tolerance.");
DEFINE_double(dual_tolerance, 1e-6, "proxnlp dual tolerance.");
DEFINE_double(ipopt_tolerance, 1e-6, "IPOPT tol.");
DEFINE_double(height_band, 0.05,
              "parking-garage: each pose's height stays within this of its "
              "height in the file.");
DEFINE_int32(repetitions, 1,
             "Run each solve this many times (each in a fresh child, the "
             "solvers taking turns) and report the run of median wall time, "
             "to damp the noise of a shared machine.");
DEFINE_double(ceres_function_tolerance, 1e-6,
              "Ceres function_tolerance (Ceres's default is 1e-6).");
DEFINE_double(proxnlp_function_tolerance, 1e-6,
              "proxnlp function_tolerance: on the unconstrained problems and "
              "parking-garage's height bounds the same stopping rule as "
              "Ceres's (0 disables it; sphere2500's equalities ignore it).");
DEFINE_string(proxnlp_hessian, "GAUSS_NEWTON",
              "proxnlp hessian_approximation: GAUSS_NEWTON or EXACT.");
DEFINE_bool(proxnlp_finite_difference_residual_hessians, false,
            "With --proxnlp_hessian=EXACT: the residual blocks' second-order "
            "terms by finite differences of their Jacobians "
            "(expert.finite_difference_residual_hessians).");
DEFINE_bool(progress, false, "Print the solvers' per-iteration output.");
DEFINE_double(start_rotation_noise, 0.0,
              "Big-noise start: the dataset's start re-chained as odometry "
              "with this standard deviation (rad) of each step's rotation "
              "error (0: the dataset's own start). See noisy_start.h.");
DEFINE_double(start_translation_noise, 0.0,
              "Big-noise start: standard deviation of each step's "
              "translation error, relative to the step's length.");
DEFINE_int32(start_noise_seed, 1, "Seed of the big-noise start.");
DEFINE_bool(skip_ceres, false, "Constrained mode: skip the Ceres reference.");
DEFINE_bool(skip_ipopt, false, "Constrained mode: skip IPOPT.");
DEFINE_bool(ipopt_constraint_curvature, false,
            "Constrained mode: give IPOPT the exact constraint Hessians "
            "(λ-weighted) on top of Gauss–Newton, instead of the same "
            "Hessian model as proxnlp's GAUSS_NEWTON.");

namespace proxnlp::benchmarks {
namespace {

const std::vector<std::string> kUnconstrainedDatasets = {
    "sphere2500", "parking-garage", "torus3D", "smallGrid3D", "intel",
    "manhattan",  "city10000",      "MIT",     "CSAIL"};
const std::vector<std::string> kConstrainedDatasets = {"sphere2500",
                                                       "parking-garage"};

bool ParseLinearSolver(const std::string& name, LinearSolverType* type) {
  for (int k = 0; k < 16; ++k) {
    const auto candidate = static_cast<LinearSolverType>(k);
    if (name == ToString(candidate)) {
      *type = candidate;
      return true;
    }
  }
  return false;
}

// --- The solvers -------------------------------------------------------------

void RunCeres(ceres::Problem* problem, SolveRecord* record) {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.max_solver_time_in_seconds = FLAGS_time_limit;
  options.num_threads = FLAGS_num_threads;
  options.function_tolerance = FLAGS_ceres_function_tolerance;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  options.logging_type =
      FLAGS_progress ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  ceres::Solver::Summary summary;
  TimedSolve(options, problem, &summary, record);
  SetStatus(ceres::TerminationTypeToString(summary.termination_type), record);
}

Solver::Options ProxnlpOptions() {
  Solver::Options options;
  options.hessian_approximation = FLAGS_proxnlp_hessian == "EXACT"
                                      ? HessianApproximation::EXACT
                                      : HessianApproximation::GAUSS_NEWTON;
  options.expert.finite_difference_residual_hessians =
      FLAGS_proxnlp_finite_difference_residual_hessians;
  ParseLinearSolver(FLAGS_proxnlp_linear_solver, &options.linear_solver_type);
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.max_solver_time_in_seconds = FLAGS_time_limit;
  options.num_threads = FLAGS_num_threads;
  options.primal_tolerance = FLAGS_primal_tolerance;
  options.dual_tolerance = FLAGS_dual_tolerance;
  options.function_tolerance = FLAGS_proxnlp_function_tolerance;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  return options;
}

void RunProxnlp(Problem* problem, SolveRecord* record) {
  Solver::Summary summary;
  TimedSolve(ProxnlpOptions(), problem, &summary, record);
  SetStatus(std::string(ToString(summary.termination_type)) + "/" +
                ToString(summary.linear_solver_type_used),
            record);
  if (!record->converged && FLAGS_progress) {
    std::printf("proxnlp: %s\n", summary.message.c_str());
  }
}

// --- Datasets ----------------------------------------------------------------

struct Dataset {
  std::string name;
  int dimension = 0;
  PoseGraph2d graph2d;
  PoseGraph3d graph3d;
  int num_poses() const {
    return dimension == 2 ? static_cast<int>(graph2d.poses.size())
                          : static_cast<int>(graph3d.poses.size());
  }
  int num_edges() const {
    return dimension == 2 ? static_cast<int>(graph2d.edges.size())
                          : static_cast<int>(graph3d.edges.size());
  }
};

bool LoadDataset(const std::string& name, Dataset* dataset,
                 std::string* error) {
  const std::string filename = FLAGS_data_dir + "/" + name + ".g2o";
  dataset->name = name;
  dataset->dimension = G2oDimension(filename, error);
  StartNoise noise;
  noise.rotation_sigma = FLAGS_start_rotation_noise;
  noise.translation_sigma = FLAGS_start_translation_noise;
  noise.seed = static_cast<uint64_t>(FLAGS_start_noise_seed);
  const bool noisy = noise.rotation_sigma > 0.0 || noise.translation_sigma > 0.0;
  if (noisy) {
    char suffix[96];
    std::snprintf(suffix, sizeof(suffix), " (noisy start %g rad, %g, seed %d)",
                  noise.rotation_sigma, noise.translation_sigma,
                  FLAGS_start_noise_seed);
    dataset->name += suffix;
  }
  if (dataset->dimension == 2) {
    if (!ReadG2o(filename, &dataset->graph2d, error)) return false;
    if (noisy) ChainNoisyOdometry(noise, &dataset->graph2d);
    return true;
  }
  if (dataset->dimension == 3) {
    if (!ReadG2o(filename, &dataset->graph3d, error)) return false;
    if (noisy) ChainNoisyOdometry(noise, &dataset->graph3d);
    return true;
  }
  return false;
}

// Builds the unconstrained problem of the dataset (quaternions in 3D) and
// runs `solve` on it.
template <typename Solve>
void WithUnconstrainedProblem(const Dataset& dataset, Solve solve) {
  ceres::Problem problem;
  if (dataset.dimension == 2) {
    PoseGraphVariables2d variables(dataset.graph2d);
    variables.AddToProblem(dataset.graph2d, &problem);
    solve(&problem);
  } else {
    PoseGraphVariables3d variables(dataset.graph3d, Rotation3d::kQuaternion);
    variables.AddToProblem(dataset.graph3d, &problem);
    solve(&problem);
  }
}

// Of --repetitions forked runs of each of `solves`, the one of median wall
// time per solver (the upper median for an even count). The solvers take
// turns within each round, so that every solver's runs sample the same
// stretches of a shared machine's speed, which drifts over minutes (one
// solver's five runs in a row and then the other's made the ratio swing
// between 1.7 and 2.3 on parking-garage). A failed child is reported at
// once, for its solver.
std::vector<SolveRecord> RunInterleaved(
    const std::vector<std::function<void(SolveRecord*)>>& solves) {
  const double kill_after = 3.0 * FLAGS_time_limit + 120.0;
  std::vector<std::vector<SolveRecord>> records(solves.size());
  std::vector<bool> failed(solves.size(), false);
  for (int k = 0; k < std::max(1, FLAGS_repetitions); ++k) {
    for (size_t i = 0; i < solves.size(); ++i) {
      if (failed[i]) continue;
      records[i].push_back(RunForked(solves[i], kill_after));
      if (!records[i].back().child_ok) failed[i] = true;
    }
  }
  std::vector<SolveRecord> medians;
  for (size_t i = 0; i < solves.size(); ++i) {
    std::vector<SolveRecord>& runs = records[i];
    if (failed[i]) {
      medians.push_back(runs.back());
      continue;
    }
    std::sort(runs.begin(), runs.end(),
              [](const SolveRecord& a, const SolveRecord& b) {
                return a.wall_time_in_seconds < b.wall_time_in_seconds;
              });
    medians.push_back(runs[runs.size() / 2]);
  }
  return medians;
}

// --- Tables ------------------------------------------------------------------

std::string Cell(const SolveRecord& r) {
  char buffer[256];
  if (!r.child_ok) {
    std::snprintf(buffer, sizeof(buffer), "%s | | | | ", r.status);
  } else {
    std::snprintf(buffer, sizeof(buffer),
                  "%.10e | %d | %.3f | %.1f (%.1f) | %s", r.final_cost,
                  r.num_iterations, r.wall_time_in_seconds, r.peak_rss_in_mib,
                  r.peak_rss_in_mib - r.start_rss_in_mib, r.status);
  }
  return buffer;
}

double Ratio(double a, double b) { return b > 0.0 ? a / b : NAN; }

void RunUnconstrained(const std::vector<std::string>& names) {
  std::printf(
      "\nUnconstrained pose graphs: Ceres (LM, SPARSE_NORMAL_CHOLESKY) vs "
      "proxnlp (GAUSS_NEWTON, linear solver %s), %d thread(s).\n"
      "Memory: peak RSS of the solve's child process in MiB (increase over "
      "the RSS at the fork).\n\n",
      FLAGS_proxnlp_linear_solver.c_str(), FLAGS_num_threads);
  std::printf(
      "| dataset | poses | edges | Ceres cost | it | time s | peak MiB | "
      "status | proxnlp cost | it | time s | peak MiB | status | "
      "cost rel. diff | time ratio | memory ratio |\n"
      "|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---|---:|"
      "---:|---:|\n");
  for (const std::string& name : names) {
    Dataset dataset;
    std::string error;
    if (!LoadDataset(name, &dataset, &error)) {
      std::printf("| %s | error: %s |\n", name.c_str(), error.c_str());
      continue;
    }
    const std::vector<SolveRecord> records = RunInterleaved(
        {[&](SolveRecord* record) {
           WithUnconstrainedProblem(dataset, [&](ceres::Problem* problem) {
             RunCeres(problem, record);
           });
         },
         [&](SolveRecord* record) {
           WithUnconstrainedProblem(dataset, [&](ceres::Problem* problem) {
             Problem wrapped(problem);
             RunProxnlp(&wrapped, record);
           });
         }});
    const SolveRecord& ceres_record = records[0];
    const SolveRecord& proxnlp_record = records[1];
    std::printf(
        "| %s | %d | %d | %s | %s | %+.2e | %.2f | %.2f |\n", dataset.name.c_str(),
        dataset.num_poses(), dataset.num_edges(), Cell(ceres_record).c_str(),
        Cell(proxnlp_record).c_str(),
        (proxnlp_record.final_cost - ceres_record.final_cost) /
            ceres_record.final_cost,
        Ratio(proxnlp_record.wall_time_in_seconds,
              ceres_record.wall_time_in_seconds),
        Ratio(proxnlp_record.peak_rss_in_mib, ceres_record.peak_rss_in_mib));
    std::fflush(stdout);
  }
}

// --- Constrained variants
// ------------------------------------------------------

// The sphere (centre, radius) through the points in the algebraic
// least-squares sense ‖p‖² = 2 cᵀp + d, d = r² − ‖c‖² (linear in c, d).
void FitSphere(PoseGraphVariables3d* variables, double sphere[4]) {
  const int n = variables->num_poses();
  Eigen::MatrixXd a(n, 4);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Map<const Eigen::Vector3d> p(variables->position(i));
    a.row(i) << 2.0 * p.transpose(), 1.0;
    b[i] = p.squaredNorm();
  }
  const Eigen::Vector4d x = a.colPivHouseholderQr().solve(b);
  sphere[0] = x[0];
  sphere[1] = x[1];
  sphere[2] = x[2];
  sphere[3] = std::sqrt(std::max(0.0, x[3] + x.head<3>().squaredNorm()));
}

// The constrained problem of a dataset over angle-axis rotations: the
// ceres::Problem (with the height bounds for parking-garage) and the
// constraint blocks (for sphere2500), for either solver.
class ConstrainedPoseGraph {
 public:
  explicit ConstrainedPoseGraph(const Dataset& dataset)
      : name_(dataset.name),
        variables_(dataset.graph3d, Rotation3d::kAngleAxis) {
    variables_.AddToProblem(dataset.graph3d, &problem_);
    if (name_ == "sphere2500") {
      FitSphere(&variables_, sphere_);
      problem_.AddParameterBlock(sphere_, 4);
    } else {
      for (int i = 1; i < variables_.num_poses(); ++i) {
        const double z = variables_.position(i)[2];
        problem_.SetParameterLowerBound(variables_.position(i), 2,
                                        z - FLAGS_height_band);
        problem_.SetParameterUpperBound(variables_.position(i), 2,
                                        z + FLAGS_height_band);
        bounds_.push_back({z - FLAGS_height_band, z + FLAGS_height_band});
      }
    }
  }

  bool has_sphere() const { return name_ == "sphere2500"; }
  ceres::Problem* problem() { return &problem_; }
  PoseGraphVariables3d* variables() { return &variables_; }
  double* sphere() { return sphere_; }

  std::string Describe() {
    char buffer[256];
    if (has_sphere()) {
      std::snprintf(buffer, sizeof(buffer),
                    "%d equalities ‖p−c‖²=r², start c=(%.3f,%.3f,%.3f) r=%.3f",
                    variables_.num_poses(), sphere_[0], sphere_[1], sphere_[2],
                    sphere_[3]);
    } else {
      std::snprintf(buffer, sizeof(buffer), "%zu height bounds ±%.3g",
                    bounds_.size(), FLAGS_height_band);
    }
    return buffer;
  }

  // Largest violation of the constraints at the current values, and (for
  // the bounds) how many are active within 1e-6.
  double MaxViolation(int* num_active) {
    double violation = 0.0;
    *num_active = 0;
    if (has_sphere()) {
      for (int i = 0; i < variables_.num_poses(); ++i) {
        const double* p = variables_.position(i);
        double d2 = 0.0;
        for (int k = 0; k < 3; ++k) {
          d2 += (p[k] - sphere_[k]) * (p[k] - sphere_[k]);
        }
        violation = std::max(violation, std::abs(d2 - sphere_[3] * sphere_[3]));
      }
      *num_active = variables_.num_poses();
    } else {
      for (size_t k = 0; k < bounds_.size(); ++k) {
        const double z = variables_.position(static_cast<int>(k) + 1)[2];
        violation =
            std::max({violation, bounds_[k].first - z, z - bounds_[k].second});
        if (z < bounds_[k].first + 1e-6 || z > bounds_[k].second - 1e-6) {
          ++*num_active;
        }
      }
    }
    return violation;
  }

 private:
  std::string name_;
  PoseGraphVariables3d variables_;
  ceres::Problem problem_;
  double sphere_[4] = {0.0, 0.0, 0.0, 1.0};
  std::vector<std::pair<double, double>> bounds_;
};

void RunConstrainedProxnlp(const Dataset& dataset, SolveRecord* record) {
  ConstrainedPoseGraph graph(dataset);
  Problem problem(graph.problem());
  if (graph.has_sphere()) {
    for (int i = 0; i < graph.variables()->num_poses(); ++i) {
      problem.AddEqualityConstraintBlock(
          new AutoDiffFunction<OnCommonSphere, 1, 3, 4>(new OnCommonSphere),
          {graph.variables()->position(i), graph.sphere()});
    }
  }
  RunProxnlp(&problem, record);
  int num_active = 0;
  record->max_violation = graph.MaxViolation(&num_active);
  if (!graph.has_sphere()) {
    SetStatus(std::string(record->status) + ", " + std::to_string(num_active) +
                  " active",
              record);
  }
}

#ifdef PROXNLP_HAVE_IPOPT
void RunConstrainedIpopt(const Dataset& dataset, SolveRecord* record) {
  ConstrainedPoseGraph graph(dataset);
  std::vector<std::unique_ptr<ceres::CostFunction>> functions;
  std::vector<IpoptConstraint> constraints;
  if (graph.has_sphere()) {
    for (int i = 0; i < graph.variables()->num_poses(); ++i) {
      // The same function type as proxnlp's (it also has exact Hessians,
      // used only with --ipopt_constraint_curvature).
      functions.emplace_back(
          new AutoDiffFunction<OnCommonSphere, 1, 3, 4>(new OnCommonSphere));
      constraints.push_back({functions.back().get(),
                             {graph.variables()->position(i), graph.sphere()},
                             {0.0},
                             {0.0}});
    }
  }
  IpoptRunOptions options;
  options.max_num_iterations = FLAGS_ipopt_max_num_iterations;
  options.tolerance = FLAGS_ipopt_tolerance;
  options.max_cpu_time_in_seconds = FLAGS_time_limit;
  options.max_wall_time_in_seconds = FLAGS_time_limit;
  options.print_level = FLAGS_progress ? 5 : 0;
  options.constraint_curvature = FLAGS_ipopt_constraint_curvature;
  IpoptRunSummary summary;
  std::string error;
  const auto begin = std::chrono::steady_clock::now();
  if (!SolveWithIpopt(options, graph.problem(), constraints, &summary,
                      &error)) {
    SetStatus("error: " + error, record);
    return;
  }
  record->wall_time_in_seconds = SecondsSince(begin);
  record->final_cost = summary.final_cost;
  record->num_iterations = summary.num_iterations;
  record->converged = summary.converged;
  int num_active = 0;
  record->max_violation = graph.MaxViolation(&num_active);
  SetStatus(
      summary.status + (graph.has_sphere()
                            ? std::string()
                            : ", " + std::to_string(num_active) + " active"),
      record);
}
#endif

void RunConstrained(const std::vector<std::string>& names) {
  std::printf(
      "\nConstrained pose graphs (angle-axis rotations, Gauss–Newton "
      "Hessian in both): proxnlp vs IPOPT; reference: the unconstrained "
      "Ceres solve (quaternions) of the same dataset. %d thread(s).\n\n",
      FLAGS_num_threads);
  std::printf(
      "| dataset | constraints | Ceres unconstrained time s | proxnlp cost | "
      "it | time s | peak MiB | status | violation | IPOPT cost | it | "
      "time s | peak MiB | status | violation | proxnlp / Ceres time | "
      "IPOPT / proxnlp time |\n"
      "|---|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---|"
      "---:|---:|---:|\n");
  for (const std::string& name : names) {
    Dataset dataset;
    std::string error;
    if (!LoadDataset(name, &dataset, &error)) {
      std::printf("| %s | error: %s |\n", name.c_str(), error.c_str());
      continue;
    }
    if (dataset.dimension != 3 ||
        (name != "sphere2500" && name != "parking-garage")) {
      std::printf("| %s | no constrained variant |\n", name.c_str());
      continue;
    }
    // The solvers that run, in turns (RunInterleaved), and where each
    // record goes.
    SolveRecord ceres_record;
    SetStatus("skipped", &ceres_record);
    SolveRecord proxnlp_record;
    SolveRecord ipopt_record;
    SetStatus(FLAGS_skip_ipopt ? "skipped" : "IPOPT not built", &ipopt_record);
    std::vector<std::function<void(SolveRecord*)>> solves;
    std::vector<SolveRecord*> targets;
    if (!FLAGS_skip_ceres) {
      solves.push_back([&](SolveRecord* record) {
        WithUnconstrainedProblem(dataset, [&](ceres::Problem* problem) {
          RunCeres(problem, record);
        });
      });
      targets.push_back(&ceres_record);
    }
    solves.push_back(
        [&](SolveRecord* record) { RunConstrainedProxnlp(dataset, record); });
    targets.push_back(&proxnlp_record);
#ifdef PROXNLP_HAVE_IPOPT
    if (!FLAGS_skip_ipopt) {
      solves.push_back(
          [&](SolveRecord* record) { RunConstrainedIpopt(dataset, record); });
      targets.push_back(&ipopt_record);
    }
#endif
    const std::vector<SolveRecord> records = RunInterleaved(solves);
    for (size_t i = 0; i < records.size(); ++i) *targets[i] = records[i];
    const std::string description = ConstrainedPoseGraph(dataset).Describe();
    std::printf("| %s | %s | %.3f | %s | %.1e | %s | %.1e | %.2f | %.2f |\n",
                name.c_str(), description.c_str(),
                ceres_record.wall_time_in_seconds, Cell(proxnlp_record).c_str(),
                proxnlp_record.max_violation, Cell(ipopt_record).c_str(),
                ipopt_record.max_violation,
                Ratio(proxnlp_record.wall_time_in_seconds,
                      ceres_record.wall_time_in_seconds),
                Ratio(ipopt_record.wall_time_in_seconds,
                      proxnlp_record.wall_time_in_seconds));
    std::fflush(stdout);
  }
}

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

}  // namespace
}  // namespace proxnlp::benchmarks

int main(int argc, char** argv) {
  using namespace proxnlp::benchmarks;
  gflags::SetUsageMessage(
      "Pose-graph benchmark: proxnlp vs Ceres (unconstrained) and vs IPOPT "
      "(--constrained) on the g2o datasets.");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  proxnlp::LinearSolverType type;
  if (!ParseLinearSolver(FLAGS_proxnlp_linear_solver, &type)) {
    std::fprintf(stderr, "Unknown --proxnlp_linear_solver=%s\n",
                 FLAGS_proxnlp_linear_solver.c_str());
    return 2;
  }
  std::string list = FLAGS_dataset.empty() ? FLAGS_datasets : FLAGS_dataset;
  std::vector<std::string> names;
  if (list.empty() || list == "all") {
    names = FLAGS_constrained ? kConstrainedDatasets : kUnconstrainedDatasets;
  } else {
    names = SplitCommas(list);
  }
  if (FLAGS_constrained) {
    RunConstrained(names);
  } else {
    RunUnconstrained(names);
  }
  return 0;
}
