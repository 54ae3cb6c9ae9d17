// A Newton iteration allocates no heap memory once the first one has run
// (issue 21: real-time re-solves): the solver's vectors, the KKT solver's
// factor and refinement vectors, the evaluator's scratch and the line
// search's trials all live in workspaces sized by the first iteration.
//
// The test binary replaces malloc and its relatives (glibc lets a program
// define them; these forward to glibc's own) and counts the calls made
// between the iteration callbacks after the first iteration and the last
// one. A callback is user code, so everything between two of them is the
// solver's. Under AddressSanitizer, which supplies its own allocator, and
// outside glibc, the test is skipped.

#include <cstddef>
#include <cstdlib>
#include <vector>

#include "ceres/ceres.h"
#include "gtest/gtest.h"
#include "proxnlp/proxnlp.h"
#include "test_problems.h"

#if defined(__SANITIZE_ADDRESS__)
#define PROXNLP_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define PROXNLP_COUNT_ALLOCATIONS 0
#endif
#endif
#if !defined(PROXNLP_COUNT_ALLOCATIONS)
#if defined(__GLIBC__)
#define PROXNLP_COUNT_ALLOCATIONS 1
#else
#define PROXNLP_COUNT_ALLOCATIONS 0
#endif
#endif

namespace {

// Calls to the allocation functions while `counting`.
bool counting = false;
long num_allocations = 0;

}  // namespace

#if PROXNLP_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* pointer, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* pointer);

void* malloc(size_t size) noexcept {
  if (counting) ++num_allocations;
  return __libc_malloc(size);
}
void* calloc(size_t count, size_t size) noexcept {
  if (counting) ++num_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, size_t size) noexcept {
  if (counting) ++num_allocations;
  return __libc_realloc(pointer, size);
}
void* memalign(size_t alignment, size_t size) noexcept {
  if (counting) ++num_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(size_t alignment, size_t size) noexcept {
  if (counting) ++num_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** pointer, size_t alignment, size_t size) noexcept {
  if (counting) ++num_allocations;
  *pointer = __libc_memalign(alignment, size);
  return *pointer == nullptr ? 12 /* ENOMEM */ : 0;
}
void free(void* pointer) noexcept { __libc_free(pointer); }
}
#endif

namespace proxnlp {
namespace {

// Records the allocation count at each iteration's callback (the
// callback's own work is not counted), so that a test can read what the
// iterations between two callbacks allocated. Counting starts at the
// callback of iteration 1: the first iteration may size workspaces.
class AllocationCounter final : public IterationCallback {
 public:
  static constexpr int kMaxIterations = 512;

  CallbackReturnType operator()(const IterationSummary& summary) override {
    counting = false;
    last_iteration_ = summary.iteration;
    if (summary.iteration < kMaxIterations) {
      at_callback_[summary.iteration] = num_allocations;
    }
    counting = summary.iteration >= 1;
    return ceres::SOLVER_CONTINUE;
  }
  int last_iteration() const { return last_iteration_; }
  // Allocations made by iterations first + 1 … last (callbacks excluded).
  long Between(int first, int last) const {
    return at_callback_[last] - at_callback_[first];
  }

 private:
  long at_callback_[kMaxIterations] = {};
  int last_iteration_ = 0;
};

class PerIterationAllocationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!PROXNLP_COUNT_ALLOCATIONS) {
      GTEST_SKIP() << "allocations are counted only with glibc's malloc";
    }
  }

  // Solves and returns the allocations of iterations 2 … last − 1: all
  // but the first, which may size workspaces, and the last, which ends the
  // solve (its message). counted_iterations_ says how many that is.
  long CountedSolve(Solver::Options options, Problem* problem,
                    Solver::Summary* summary) {
    AllocationCounter counter;
    options.callbacks.insert(options.callbacks.begin(), &counter);
    num_allocations = 0;
    Solve(options, problem, summary);
    counting = false;
    const int last = counter.last_iteration() - 1;
    if (last < 1 || last >= AllocationCounter::kMaxIterations) {
      counted_iterations_ = 0;
      return -1;
    }
    counted_iterations_ = last - 1;
    return counter.Between(1, last);
  }

  int counted_iterations_ = 0;
};

// The counter itself: an allocation between two callbacks is seen.
class AllocatingCallback final : public IterationCallback {
 public:
  CallbackReturnType operator()(const IterationSummary& /*summary*/) override {
    kept_.push_back(new std::vector<double>(100, 1.0));
    return ceres::SOLVER_CONTINUE;
  }
  ~AllocatingCallback() override {
    for (std::vector<double>* v : kept_) delete v;
  }

 private:
  std::vector<std::vector<double>*> kept_;
};

TEST_F(PerIterationAllocationTest, TheCounterSeesAnAllocatingCallback) {
  testing::Hs71 hs71;
  Solver::Options options;
  AllocatingCallback allocating;
  options.callbacks.push_back(&allocating);
  Solver::Summary summary;
  const long allocations = CountedSolve(options, &hs71.problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE);
  ASSERT_GE(counted_iterations_, 2);
  // The counter's callback runs first, then the allocating one, whose
  // vector falls in the next interval.
  EXPECT_GE(allocations, counted_iterations_);
}

// The solvers whose iterations allocate nothing: the dense one (AUTO's
// choice for small problems) and the condensed sparse Cholesky (AUTO's for
// larger ones) while it does not fall back to the full system. That
// fallback is SPARSE_LDLT, Eigen's SimplicialLDLT, which copies the matrix
// at every factorisation.
const LinearSolverType kAllocationFreeSolvers[] = {
    LinearSolverType::DENSE_LDLT, LinearSolverType::SPARSE_CHOLESKY};

// HS71 with its bounds as hard parameter bounds (the binding-set
// re-solves) and as a box constraint block (active-set rounds by GMRES),
// cold and then re-solved warm. With hard bounds the condensed system of
// HS71 is too inaccurate at the end and SPARSE_CHOLESKY goes to its
// SPARSE_LDLT fallback, so that case is the dense solver's only.
TEST_F(PerIterationAllocationTest, Hs71AllocatesNothingAfterTheFirstIteration) {
  for (const bool bounds_as_block : {false, true}) {
    for (const LinearSolverType type : kAllocationFreeSolvers) {
      if (!bounds_as_block && type != LinearSolverType::DENSE_LDLT) continue;
      SCOPED_TRACE(std::string(bounds_as_block ? "box block, " : "bounds, ") +
                   ToString(type));
      testing::Hs71 hs71(testing::kHs71Start, bounds_as_block);
      Solver::Options options;
      options.linear_solver_type = type;
      options.primal_tolerance = 1e-10;
      options.dual_tolerance = 1e-10;
      Solver::Summary summary;
      const long allocations = CountedSolve(options, &hs71.problem, &summary);
      ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
          << summary.message;
      EXPECT_NEAR(summary.final_cost, testing::kHs71OptimalCost, 1e-7);
      ASSERT_GE(counted_iterations_, 3);
      EXPECT_EQ(allocations, 0) << "over iterations 2 to " << counted_iterations_ + 1;
      // A re-solve from the solution's neighbourhood: the same guarantee
      // with the structure and the warm start of the last solve.
      hs71.x[1] += 0.1;
      const long warm = CountedSolve(options, &hs71.problem, &summary);
      ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
          << summary.message;
      if (counted_iterations_ > 0) EXPECT_EQ(warm, 0);
    }
  }
}

// A least-squares chain (Ceres residual blocks with a Huber loss) with an
// equality and bounds: residual blocks, a loss, several blocks.
struct Step {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    r[0] = b[0] - a[0] - T(1.0);
    r[1] = b[1] - a[1] - T(0.5) * sin(a[0]);
    return true;
  }
};

struct Anchor {
  template <typename T>
  bool operator()(const T* a, T* c) const {
    c[0] = a[0] * a[0] + a[1] * a[1] - T(4.0);
    return true;
  }
};

TEST_F(PerIterationAllocationTest, AChainWithALossAllocatesNothing) {
  constexpr int kNumPoints = 12;
  for (const LinearSolverType type : kAllocationFreeSolvers) {
    SCOPED_TRACE(ToString(type));
    std::vector<std::vector<double>> points(kNumPoints,
                                            std::vector<double>{0.0, 0.0});
    for (int i = 0; i < kNumPoints; ++i) points[i][0] = 0.3 * i;
    ceres::Problem ceres_problem;
    for (int i = 0; i + 1 < kNumPoints; ++i) {
      ceres_problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<Step, 2, 2, 2>(new Step),
          new ceres::HuberLoss(0.5), points[i].data(), points[i + 1].data());
    }
    Problem problem(&ceres_problem);
    problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<Anchor, 1, 2>(new Anchor), {points[0].data()});
    ceres_problem.SetParameterUpperBound(points.back().data(), 1, 0.5);
    Solver::Options options;
    options.linear_solver_type = type;
    options.primal_tolerance = 1e-10;
    options.dual_tolerance = 1e-10;
    Solver::Summary summary;
    const long allocations = CountedSolve(options, &problem, &summary);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << summary.message;
    EXPECT_NEAR(points[0][0] * points[0][0] + points[0][1] * points[0][1], 4.0,
                1e-9);
    ASSERT_GE(counted_iterations_, 3);
    EXPECT_EQ(allocations, 0) << "over iterations 2 to " << counted_iterations_ + 1;
  }
}

// Without constraint rows: Gauss–Newton on Brown and Dennis's function
// takes rises, one of which the watchdog returns from (solver_test.cc,
// AnUnconstrainedRiseNotUndoneIsReturnedFrom); neither the watches nor the
// return allocate.
TEST_F(PerIterationAllocationTest, AnUnconstrainedReturnAllocatesNothing) {
  for (const LinearSolverType type : kAllocationFreeSolvers) {
    SCOPED_TRACE(ToString(type));
    testing::BrownDennisGaussNewton brown_dennis;
    Solver::Options options;
    options.linear_solver_type = type;
    options.max_num_iterations = 30;
    Solver::Summary summary;
    const long allocations = CountedSolve(options, &brown_dennis.problem, &summary);
    ASSERT_TRUE(summary.IsSolutionUsable()) << summary.message;
    ASSERT_GE(counted_iterations_, 20);
    EXPECT_EQ(allocations, 0) << "over iterations 2 to " << counted_iterations_ + 1;
  }
}

}  // namespace
}  // namespace proxnlp
