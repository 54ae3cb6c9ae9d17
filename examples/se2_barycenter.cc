// The barycenter of three planar poses on the Lie group SE(2) (the seed
// paper's first example, fig. 1):
//
//   minimize over g ∈ SE(2)   F(g) = Σᵢ ½ ‖Log(g⁻¹ gᵢ)‖²,
//
// with the pose g = (x, y, θ) on proxnlp::SE2Manifold, and the same problem
// with the barycenter's position held in a disc, ‖(x, y) − c‖² ≤ R², which
// shows an inequality constraint on a manifold block.
//
// The residuals Log(g⁻¹ gᵢ) are written with templated math in one functor;
// with the EXACT Hessian (the residuals are proxnlp::AutoDiffFunctions) each
// iteration is a Newton step, with GAUSS_NEWTON a Gauss–Newton step.
//
// Independent checks, in plain double through SE2Manifold's own Plus and
// Minus (not the functor): the gradient of F at the solution by central
// differences on the tangent space must vanish; with the disc, the KKT
// conditions ∇F + λ∇c = 0, λ ≥ 0, c = 0 must hold with the solver's
// multiplier. The program exits with 1 if a check fails.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "ceres/problem.h"
#include "gflags/gflags.h"
#include "plotting.h"
#include "proxnlp/proxnlp.h"

DEFINE_double(disc_radius, 0.8,
              "Radius R of the disc around the first pose's position that "
              "holds the constrained barycenter.");
DEFINE_double(tolerance, 1e-10, "Primal and dual tolerance of the solves.");
DEFINE_bool(progress, false, "Print one line per iteration.");
DEFINE_string(plot_dir, "",
              "If set, write the data tables and se2_barycenter.png there.");

namespace {

using Pose = std::array<double, 3>;  // (x, y, θ), as SE2Manifold stores it

// Three poses with different headings (positions in m, headings in rad);
// the paper does not list the poses of its figure.
constexpr std::array<Pose, 3> kPoses = {
    {{0.0, 0.0, 0.0}, {3.0, 0.5, 1.2}, {1.0, 2.5, -0.9}}};

// [functor]
// r = Log(g⁻¹ gᵢ) ∈ se(2), coordinates (ρ_x, ρ_y, φ) as SE2Manifold::Minus
// computes them: the relative pose (R(φ), t) with t = R(θ)ᵀ (tᵢ − t_g) and
// φ the principal heading difference, then ρ = V(φ)⁻¹ t with
//
//   V(φ)⁻¹ = [[a, φ/2], [−φ/2, a]],   a = (φ/2) cot(φ/2).
struct LogToTarget {
  explicit LogToTarget(const Pose& target_pose) : target(target_pose) {}

  template <typename T>
  bool operator()(const T* g, T* r) const {
    using std::abs;
    using std::atan2;
    using std::cos;
    using std::sin;
    const T c = cos(g[2]);
    const T s = sin(g[2]);
    const T dx = target[0] - g[0];
    const T dy = target[1] - g[1];
    const T u = c * dx + s * dy;
    const T v = -s * dx + c * dy;
    const T dtheta = target[2] - g[2];
    const T phi = atan2(sin(dtheta), cos(dtheta));
    const T half = 0.5 * phi;
    // a = (φ/2) cot(φ/2) is 0/0 at φ = 0: its series there.
    T a;
    if (abs(phi) < 1e-4) {
      a = 1.0 - phi * phi / 12.0;
    } else {
      a = half * cos(half) / sin(half);
    }
    r[0] = a * u + half * v;
    r[1] = -half * u + a * v;
    r[2] = phi;
    return true;
  }

  Pose target;
};

// ‖(x, y) − centre‖² − R² ≤ 0: the position in a disc.
struct InsideDisc {
  InsideDisc(double centre_x, double centre_y, double disc_radius)
      : cx(centre_x), cy(centre_y), radius(disc_radius) {}

  template <typename T>
  bool operator()(const T* g, T* c) const {
    c[0] =
        (g[0] - cx) * (g[0] - cx) + (g[1] - cy) * (g[1] - cy) - radius * radius;
    return true;
  }

  double cx, cy, radius;
};
// [functor]

// [problem]
// One residual block per pose, all on the single SE(2) block g.
void AddBarycenterCost(ceres::Problem* objective, double* g) {
  for (const Pose& pose : kPoses) {
    objective->AddResidualBlock(
        new proxnlp::AutoDiffFunction<LogToTarget, 3, 3>(new LogToTarget(pose)),
        nullptr, g);
  }
  objective->SetManifold(g, new proxnlp::SE2Manifold);
}
// [problem]

// --- Independent checks (plain double, SE2Manifold's Plus and Minus) -------

// The manifold the solver uses, for Plus and Minus in plain double.
const proxnlp::SE2Manifold& Manifold() {
  static const auto* const manifold = new proxnlp::SE2Manifold;
  return *manifold;
}

double Cost(const Pose& g) {
  double cost = 0.0;
  for (const Pose& pose : kPoses) {
    double r[3];
    Manifold().Minus(pose.data(), g.data(), r);
    cost += 0.5 * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  }
  return cost;
}

double DiscConstraint(const Pose& g) {
  const double dx = g[0] - kPoses[0][0];
  const double dy = g[1] - kPoses[0][1];
  return dx * dx + dy * dy - FLAGS_disc_radius * FLAGS_disc_radius;
}

// ∂/∂δ f(g ⊞ δ) at δ = 0 by central differences: the gradient in the
// tangent coordinates the solver measures the dual infeasibility in.
std::array<double, 3> TangentGradient(
    const std::function<double(const Pose&)>& f, const Pose& g) {
  constexpr double kStep = 1e-6;
  std::array<double, 3> gradient;
  for (int j = 0; j < 3; ++j) {
    double delta[3] = {0.0, 0.0, 0.0};
    Pose plus, minus;
    delta[j] = kStep;
    Manifold().Plus(g.data(), delta, plus.data());
    delta[j] = -kStep;
    Manifold().Plus(g.data(), delta, minus.data());
    gradient[j] = (f(plus) - f(minus)) / (2.0 * kStep);
  }
  return gradient;
}

double MaxAbs(const std::array<double, 3>& v) {
  return std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
}

// Σᵢ Log(g⁻¹ gᵢ): zero at the group's exponential barycenter, which is not
// the minimiser of F on SE(2) when the headings differ (see the docs page).
std::array<double, 3> SumOfLogs(const Pose& g) {
  std::array<double, 3> sum = {0.0, 0.0, 0.0};
  for (const Pose& pose : kPoses) {
    double r[3];
    Manifold().Minus(pose.data(), g.data(), r);
    for (int j = 0; j < 3; ++j) sum[j] += r[j];
  }
  return sum;
}

// The point where Σᵢ Log(g⁻¹ gᵢ) = 0, by the fixed-point iteration
// g ← g ⊞ (1/n) Σᵢ Log(g⁻¹ gᵢ), which converges for poses this close.
Pose ExponentialBarycenter() {
  Pose e = {0.0, 0.0, 0.0};
  for (int iteration = 0; iteration < 1000; ++iteration) {
    std::array<double, 3> step = SumOfLogs(e);
    for (double& s : step) s /= static_cast<double>(kPoses.size());
    Manifold().Plus(e.data(), step.data(), e.data());
    if (MaxAbs(step) < 1e-15) break;
  }
  return e;
}

// The residuals as the functor computes them against SE2Manifold::Minus:
// the largest difference over the poses.
double FunctorAgainstManifold(const Pose& g) {
  double difference = 0.0;
  for (const Pose& pose : kPoses) {
    double from_functor[3], from_manifold[3];
    const LogToTarget functor(pose);
    functor(g.data(), from_functor);
    Manifold().Minus(pose.data(), g.data(), from_manifold);
    for (int j = 0; j < 3; ++j) {
      difference =
          std::max(difference, std::abs(from_functor[j] - from_manifold[j]));
    }
  }
  return difference;
}

struct Outcome {
  Pose g;
  proxnlp::Solver::Summary summary;
  double multiplier = 0.0;  // of the disc, when there is one
};

Outcome SolveBarycenter(proxnlp::HessianApproximation hessian, bool disc) {
  Outcome outcome;
  outcome.g = {0.0, 0.0, 0.0};  // start at the identity
  // [solve]
  ceres::Problem objective;
  AddBarycenterCost(&objective, outcome.g.data());
  proxnlp::Problem problem(&objective);
  proxnlp::ConstraintBlockId disc_id = nullptr;
  if (disc) {
    disc_id = problem.AddInequalityConstraintBlock(
        new proxnlp::AutoDiffFunction<InsideDisc, 1, 3>(
            new InsideDisc(kPoses[0][0], kPoses[0][1], FLAGS_disc_radius)),
        outcome.g.data());
  }
  proxnlp::Solver::Options options;
  options.hessian_approximation = hessian;
  options.primal_tolerance = FLAGS_tolerance;
  options.dual_tolerance = FLAGS_tolerance;
  // The two Hessians are compared at solutions of the same accuracy: only
  // the KKT test ends these solves, not Ceres's function and parameter
  // tolerances.
  options.function_tolerance = 0.0;
  options.parameter_tolerance = 0.0;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  proxnlp::Solve(options, &problem, &outcome.summary);
  // [solve]
  if (disc) {
    const std::vector<double> lambda = problem.GetMultipliers(disc_id);
    outcome.multiplier = lambda.empty() ? NAN : lambda[0];
  }
  return outcome;
}

// Points g ⊞ s·Log(g⁻¹ gᵢ), s ∈ [0, 1]: the one-parameter subgroup from g to
// gᵢ, a circular arc in the plane.
void AppendGeodesic(const Pose& g, const Pose& target,
                    std::vector<std::vector<double>>* rows) {
  double r[3];
  Manifold().Minus(target.data(), g.data(), r);
  for (int k = 0; k <= 40; ++k) {
    const double s = k / 40.0;
    const double delta[3] = {s * r[0], s * r[1], s * r[2]};
    Pose point;
    Manifold().Plus(g.data(), delta, point.data());
    rows->push_back({point[0], point[1]});
  }
}

// A triangle pointing along the heading, as a closed polygon.
void AppendTriangle(const Pose& g, double size,
                    std::vector<std::vector<double>>* rows) {
  const double c = std::cos(g[2]), s = std::sin(g[2]);
  const double body[4][2] = {{size, 0.0},
                             {-0.6 * size, 0.5 * size},
                             {-0.6 * size, -0.5 * size},
                             {size, 0.0}};
  for (const auto& p : body) {
    rows->push_back({g[0] + c * p[0] - s * p[1], g[1] + s * p[0] + c * p[1]});
  }
}

bool WritePlot(const std::string& dir, const Pose& free, const Pose& held,
               const Pose& exponential) {
  // gnuplot draws a blank row as a break between polygons or curves; a row
  // of no numbers is written as an empty line.
  std::vector<std::vector<double>> poses, free_pose, held_pose,
      exponential_pose, free_arcs, held_arcs;
  for (const Pose& pose : kPoses) {
    AppendTriangle(pose, 0.25, &poses);
    poses.push_back({});
    AppendGeodesic(free, pose, &free_arcs);
    free_arcs.push_back({});
    AppendGeodesic(held, pose, &held_arcs);
    held_arcs.push_back({});
  }
  AppendTriangle(free, 0.25, &free_pose);
  AppendTriangle(held, 0.25, &held_pose);
  AppendTriangle(exponential, 0.25, &exponential_pose);
  namespace ex = proxnlp::examples;
  if (!ex::WriteTable(dir + "/se2_barycenter_poses.dat", "x y (triangles)",
                      poses) ||
      !ex::WriteTable(dir + "/se2_barycenter_free.dat", "x y (triangle)",
                      free_pose) ||
      !ex::WriteTable(dir + "/se2_barycenter_held.dat", "x y (triangle)",
                      held_pose) ||
      !ex::WriteTable(dir + "/se2_barycenter_exponential.dat", "x y (triangle)",
                      exponential_pose) ||
      !ex::WriteTable(dir + "/se2_barycenter_free_geodesics.dat",
                      "x y (arcs g Exp(s Log(g^-1 g_i)))", free_arcs) ||
      !ex::WriteTable(dir + "/se2_barycenter_held_geodesics.dat",
                      "x y (arcs g Exp(s Log(g^-1 g_i)))", held_arcs)) {
    return false;
  }
  char disc[160];
  std::snprintf(disc, sizeof(disc),
                "set object 1 circle at %.17g,%.17g size %.17g fc rgb "
                "'#e8e8f8' fs solid 1.0 noborder behind\n",
                kPoses[0][0], kPoses[0][1], FLAGS_disc_radius);
  std::string labels;
  for (size_t i = 0; i < kPoses.size(); ++i) {
    char label[96];
    std::snprintf(label, sizeof(label),
                  "set label 'g_%zu' at %.17g,%.17g offset 1.2,1.2\n", i + 1,
                  kPoses[i][0], kPoses[i][1]);
    labels += label;
  }
  const std::string script =
      std::string(disc) + labels +
      "set terminal pngcairo size 800,820 font ',11'\n"
      "set output 'se2_barycenter.png'\n"
      "set size ratio -1\n"
      "set grid\n"
      "set key outside below maxrows 3\n"
      "set xlabel 'x (m)'\n"
      "set ylabel 'y (m)'\n"
      "set xrange [-1.2:3.6]\n"
      "set yrange [-1.2:3.2]\n"
      "plot 'se2_barycenter_free_geodesics.dat' u 1:2 w l lw 1.5 "
      "lc rgb '#1f77b4' dt 2 t 'geodesics from the barycenter', "
      "'se2_barycenter_held_geodesics.dat' u 1:2 w l lw 1.5 "
      "lc rgb '#d62728' dt 3 t 'geodesics from the held barycenter', "
      "'se2_barycenter_poses.dat' u 1:2 w filledcurves closed "
      "lc rgb '#333333' t 'poses g_i', "
      "'se2_barycenter_free.dat' u 1:2 w filledcurves closed "
      "lc rgb '#1f77b4' t 'barycenter', "
      "'se2_barycenter_held.dat' u 1:2 w filledcurves closed "
      "lc rgb '#d62728' t 'barycenter held in the disc', "
      "'se2_barycenter_exponential.dat' u 1:2 w l lw 2 "
      "lc rgb '#2ca02c' t 'exponential barycenter (Σ Log = 0)', "
      "NaN w filledcurves lc rgb '#e8e8f8' t 'disc'\n";
  return ex::RunGnuplot(dir, "se2_barycenter", script);
}

void PrintPose(const char* name, const Pose& g) {
  std::printf("%s = (%.10f, %.10f, %.10f)\n", name, g[0], g[1], g[2]);
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Barycenter of three SE(2) poses, free and held in a disc; prints the "
      "FullReports and checks the optimality conditions.");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (!(FLAGS_disc_radius > 0.0) || !(FLAGS_tolerance > 0.0)) {
    std::cerr << "Need positive disc_radius and tolerance.\n";
    return 2;
  }

  const Outcome newton =
      SolveBarycenter(proxnlp::HessianApproximation::EXACT, false);
  std::cout << "=== Barycenter, EXACT Hessian (Newton) ===\n"
            << newton.summary.FullReport() << "\n";
  const Outcome gauss_newton =
      SolveBarycenter(proxnlp::HessianApproximation::GAUSS_NEWTON, false);
  std::cout << "=== Barycenter, GAUSS_NEWTON Hessian ===\n"
            << gauss_newton.summary.BriefReport() << "\n\n";
  const Outcome held =
      SolveBarycenter(proxnlp::HessianApproximation::EXACT, true);
  std::cout << "=== Barycenter held in the disc, EXACT Hessian ===\n"
            << held.summary.FullReport() << "\n";

  const Pose& g = newton.g;
  // [checks]
  const std::array<double, 3> gradient = TangentGradient(Cost, g);
  const std::array<double, 3> held_gradient = TangentGradient(Cost, held.g);
  const std::array<double, 3> disc_gradient =
      TangentGradient(DiscConstraint, held.g);
  std::array<double, 3> lagrangian_gradient;
  for (int j = 0; j < 3; ++j) {
    lagrangian_gradient[j] =
        held_gradient[j] + held.multiplier * disc_gradient[j];
  }
  // [checks]
  const double gn_distance = std::max({std::abs(gauss_newton.g[0] - g[0]),
                                       std::abs(gauss_newton.g[1] - g[1]),
                                       std::abs(gauss_newton.g[2] - g[2])});
  const std::array<double, 3> sum_of_logs = SumOfLogs(g);
  const Pose exponential = ExponentialBarycenter();

  PrintPose("barycenter g", g);
  std::printf(
      "  F(g) = %.12f; %d Newton iterations (%.3f ms), %d "
      "Gauss-Newton iterations (%.3f ms), the two differ by %.1e\n",
      Cost(g), newton.summary.num_iterations,
      1e3 * newton.summary.total_time_in_seconds,
      gauss_newton.summary.num_iterations,
      1e3 * gauss_newton.summary.total_time_in_seconds, gn_distance);
  std::printf("  tangent gradient of F by central differences: %.2e\n",
              MaxAbs(gradient));
  std::printf("  functor residuals vs SE2Manifold::Minus: %.2e\n",
              FunctorAgainstManifold(g));
  std::printf(
      "  Σ Log(g⁻¹ gᵢ) = (%.6f, %.6f, %.6f): not zero, g is not the "
      "exponential barycenter\n",
      sum_of_logs[0], sum_of_logs[1], sum_of_logs[2]);
  PrintPose("exponential barycenter e (Σ Log(e⁻¹ gᵢ) = 0)", exponential);
  std::printf("  F(e) = %.12f, |Σ Log(e⁻¹ gᵢ)| = %.1e\n", Cost(exponential),
              MaxAbs(SumOfLogs(exponential)));
  PrintPose("held in the disc", held.g);
  std::printf(
      "  F = %.12f; %d iterations (%.3f ms); disc constraint %.2e, "
      "multiplier %.10f\n",
      Cost(held.g), held.summary.num_iterations,
      1e3 * held.summary.total_time_in_seconds, DiscConstraint(held.g),
      held.multiplier);
  std::printf("  tangent gradient of F + λ c by central differences: %.2e\n",
              MaxAbs(lagrangian_gradient));

  if (!FLAGS_plot_dir.empty()) {
    WritePlot(FLAGS_plot_dir, g, held.g, exponential);
  }

  // Central differences of step 1e-6 are accurate to about 1e-9 here.
  constexpr double kGradientTolerance = 1e-7;
  bool ok = true;
  for (const Outcome* outcome : {&newton, &gauss_newton, &held}) {
    if (outcome->summary.termination_type !=
        proxnlp::TerminationType::CONVERGENCE) {
      std::printf("FAILED: a solve did not converge (%s)\n",
                  outcome->summary.message.c_str());
      ok = false;
    }
  }
  if (!(MaxAbs(gradient) <= kGradientTolerance)) {
    std::printf("FAILED: the gradient of F does not vanish at g\n");
    ok = false;
  }
  if (!(Cost(g) < Cost(exponential) && Cost(g) <= Cost(held.g) + 1e-12)) {
    std::printf(
        "FAILED: F(g) is above F at the held or the exponential barycenter\n");
    ok = false;
  }
  if (!(gn_distance <= 1e-7)) {
    std::printf("FAILED: Newton and Gauss-Newton disagree\n");
    ok = false;
  }
  // KKT of c(g) ≤ 0: feasible, λ ≥ 0, λ c = 0, ∇F + λ∇c = 0. With the
  // default radius the disc is active (λ > 0); a disc that holds the free
  // barycenter gives λ = 0 and the free solution.
  const double c_held = DiscConstraint(held.g);
  if (!(c_held <= 1e-8) || !(held.multiplier >= 0.0) ||
      !(std::abs(held.multiplier * c_held) <= 1e-8) ||
      !(MaxAbs(lagrangian_gradient) <= kGradientTolerance)) {
    std::printf("FAILED: the KKT conditions of the held barycenter\n");
    ok = false;
  }
  return ok ? 0 : 1;
}
