// Time of a complete proxnlp::Solve of Hock–Schittkowski problem 71 (problem
// construction excluded), with the iteration count as a counter. Run:
//
//   cmake -S . -B build-bench -DPROXNLP_BUILD_BENCHMARKS=ON
//   cmake --build build-bench --target hs71_benchmark
//   build-bench/benchmarks/hs71_benchmark --benchmark_repetitions=5
//
// The medians are the numbers to quote: the machines here are shared.

#include <benchmark/benchmark.h>

#include "proxnlp/proxnlp.h"

namespace {

struct Objective {
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    return true;
  }
};

struct ProductAtLeast25 {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = T(25.0) - x[0] * x[1] * x[2] * x[3];
    return true;
  }
};

struct SumOfSquaresIs40 {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3] - T(40.0);
    return true;
  }
};

void BM_Hs71(benchmark::State& state) {
  const auto linear_solver =
      static_cast<proxnlp::LinearSolverType>(state.range(0));
  double x[4];
  proxnlp::Problem problem;
  problem.AddObjectiveTerm(
      new proxnlp::AutoDiffFunction<Objective, 1, 4>(new Objective), x);
  const proxnlp::ConstraintBlockId product =
      problem.AddInequalityConstraintBlock(
          new proxnlp::AutoDiffFunction<ProductAtLeast25, 1, 4>(
              new ProductAtLeast25),
          x);
  const proxnlp::ConstraintBlockId sphere = problem.AddEqualityConstraintBlock(
      new proxnlp::AutoDiffFunction<SumOfSquaresIs40, 1, 4>(
          new SumOfSquaresIs40),
      x);
  for (int i = 0; i < 4; ++i) {
    problem.objective()->SetParameterLowerBound(x, i, 1.0);
    problem.objective()->SetParameterUpperBound(x, i, 5.0);
  }
  proxnlp::Solver::Options options;
  options.primal_tolerance = 1e-8;
  options.dual_tolerance = 1e-8;
  options.linear_solver_type = linear_solver;
  proxnlp::Solver::Summary summary;
  for (auto _ : state) {
    x[0] = 1.0, x[1] = 5.0, x[2] = 5.0, x[3] = 1.0;
    // A cold start every time: Solve wrote the multipliers back.
    problem.SetMultipliers(product, {0.0});
    problem.SetMultipliers(sphere, {0.0});
    proxnlp::Solve(options, &problem, &summary);
    if (summary.termination_type != proxnlp::TerminationType::CONVERGENCE) {
      state.SkipWithError(summary.message.c_str());
      break;
    }
  }
  state.counters["iterations"] = summary.num_iterations;
  state.counters["f"] = summary.final_cost;
}

}  // namespace

BENCHMARK(BM_Hs71)
    ->Arg(static_cast<int>(proxnlp::LinearSolverType::DENSE_LDLT))
    ->Arg(static_cast<int>(proxnlp::LinearSolverType::SPARSE_LDLT))
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
