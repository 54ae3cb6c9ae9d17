#include "mpc/small_problem_benchmark.h"

#include <cmath>
#include <memory>

#include "hs/hs_046_085.h"
#include "hs/hs_evaluation.h"
#include "hs/proxnlp_driver.h"
#include "mpc/dense_qp.h"
#include "mpc/sample_statistics.h"
#include "proxnlp/proxnlp.h"
#ifdef PROXNLP_HAVE_IPOPT
#include "IpIpoptApplication.hpp"
#include "IpSolveStatistics.hpp"
#include "hs/ipopt_driver.h"
#include "mpc/dense_qp_ipopt.h"
#endif

namespace proxnlp::benchmarks {
namespace {

using proxnlp_hs::Tp071;

// f* of HS71 (tests/test_problems.h, examples/hs071.cc).
constexpr double kHs71OptimalCost = 17.0140172891519;

// One (problem, solver) pair of the round-robin: Solve() solves once from
// the problem's start and returns the seconds it took; Finish() fills the
// result from the last solve.
class Contestant {
 public:
  Contestant(std::string problem, std::string solver, bool wall_clock)
      : wall_clock_(wall_clock) {
    result_.problem = std::move(problem);
    result_.solver = std::move(solver);
  }
  virtual ~Contestant() = default;

  void SolveAndRecord() {
    const double start = ClockSeconds(wall_clock_);
    const bool ok = Solve();
    seconds_.push_back(ClockSeconds(wall_clock_) - start);
    if (!ok) ++result_.num_failed;
  }

  SmallProblemResult Finish() {
    result_.num_solves = static_cast<int>(seconds_.size());
    result_.median_us = 1e6 * Median(seconds_);
    result_.evaluation_us = 1e6 * Median(evaluation_seconds_);
    result_.linear_solver_us = 1e6 * Median(linear_solver_seconds_);
    result_.summary_total_us = 1e6 * Median(summary_seconds_);
    FillLastSolve(&result_);
    return result_;
  }

 protected:
  // Solves once; true on the solver's success status.
  virtual bool Solve() = 0;
  virtual void FillLastSolve(SmallProblemResult* result) = 0;

  void RecordSummary(const Solver::Summary& summary) {
    evaluation_seconds_.push_back(summary.evaluation_time_in_seconds);
    linear_solver_seconds_.push_back(summary.linear_solver_time_in_seconds);
    summary_seconds_.push_back(summary.total_time_in_seconds);
  }

 private:
  bool wall_clock_;
  SmallProblemResult result_;
  std::vector<double> seconds_;
  std::vector<double> evaluation_seconds_;
  std::vector<double> linear_solver_seconds_;
  std::vector<double> summary_seconds_;
};

class ProxnlpHs71 final : public Contestant {
 public:
  ProxnlpHs71(bool wall_clock, std::string solver)
      : Contestant("HS71", std::move(solver), wall_clock),
        options_(proxnlp_hs::BenchmarkProxnlpOptions()) {
    namespace hs = proxnlp_hs::internal;
    const auto lower = Tp071::LowerBounds();
    const auto upper = Tp071::UpperBounds();
    problem_.objective()->AddParameterBlock(x_, 4);
    for (int i = 0; i < 4; ++i) {
      problem_.objective()->SetParameterLowerBound(x_, i, lower[i]);
      problem_.objective()->SetParameterUpperBound(x_, i, upper[i]);
    }
    problem_.AddObjectiveTerm(
        new AutoDiffFunction<hs::ObjectiveAdapter<Tp071>, 1, 4>(
            new hs::ObjectiveAdapter<Tp071>),
        x_);
    equality_ = problem_.AddEqualityConstraintBlock(
        new AutoDiffFunction<hs::EqualityAdapter<Tp071>, 1, 4>(
            new hs::EqualityAdapter<Tp071>),
        x_);
    inequality_ = problem_.AddInequalityConstraintBlock(
        new AutoDiffFunction<hs::InequalityAdapter<Tp071>, 1, 4>(
            new hs::InequalityAdapter<Tp071>),
        x_);
  }

 protected:
  bool Solve() override {
    const auto start = Tp071::StartingPoint();
    std::copy(start.begin(), start.end(), x_);
    // Solve wrote the last multipliers back; a cold start has none.
    problem_.SetMultipliers(equality_, {0.0});
    problem_.SetMultipliers(inequality_, {0.0});
    proxnlp::Solve(options_, &problem_, &summary_);
    RecordSummary(summary_);
    return summary_.termination_type == TerminationType::CONVERGENCE;
  }

  void FillLastSolve(SmallProblemResult* result) override {
    result->iterations = summary_.num_iterations;
    result->status = ToString(summary_.termination_type);
    result->full_report = summary_.FullReport();
    result->cost_error = Tp071::Objective(x_) - kHs71OptimalCost;
    result->max_violation = proxnlp_hs::MaxViolation<Tp071>(x_);
  }

 private:
  double x_[4];
  Problem problem_;
  ConstraintBlockId equality_;
  ConstraintBlockId inequality_;
  Solver::Options options_;
  Solver::Summary summary_;
};

class ProxnlpQp final : public Contestant {
 public:
  ProxnlpQp(const DenseQp* qp, bool wall_clock, std::string solver)
      : Contestant("dense QP", std::move(solver), wall_clock),
        qp_(qp),
        x_(qp->n, 0.0),
        options_(proxnlp_hs::BenchmarkProxnlpOptions()) {
    equality_ = AddDenseQp(*qp, x_.data(), &problem_);
  }

 protected:
  bool Solve() override {
    std::fill(x_.begin(), x_.end(), 0.0);
    problem_.SetMultipliers(equality_, std::vector<double>(qp_->m, 0.0));
    proxnlp::Solve(options_, &problem_, &summary_);
    RecordSummary(summary_);
    return summary_.termination_type == TerminationType::CONVERGENCE;
  }

  void FillLastSolve(SmallProblemResult* result) override {
    result->iterations = summary_.num_iterations;
    result->status = ToString(summary_.termination_type);
    result->full_report = summary_.FullReport();
    result->cost_error = qp_->Cost(x_.data()) - qp_->optimal_cost;
    result->max_violation = qp_->MaxViolation(x_.data());
  }

 private:
  const DenseQp* qp_;
  std::vector<double> x_;
  Problem problem_;
  ConstraintBlockId equality_;
  Solver::Options options_;
  Solver::Summary summary_;
};

#ifdef PROXNLP_HAVE_IPOPT
// IPOPT's part: one application, one new TNLP per solve (a TNLP carries the
// solution of its solve), as hs/ipopt_driver.h does.
class IpoptContestant : public Contestant {
 public:
  IpoptContestant(std::string problem, bool wall_clock)
      : Contestant(std::move(problem), "IPOPT", wall_clock),
        app_(proxnlp_hs::NewBenchmarkIpoptApplication()) {}

 protected:
  virtual Ipopt::SmartPtr<Ipopt::TNLP> NewTnlp() = 0;
  virtual double CostError(const std::vector<double>& x) const = 0;
  virtual double MaxViolation(const std::vector<double>& x) const = 0;
  virtual const std::vector<double>& Solution(Ipopt::TNLP* tnlp) const = 0;

  bool Solve() override {
    if (Ipopt::IsNull(app_)) return false;
    tnlp_ = NewTnlp();
    status_ = app_->OptimizeTNLP(tnlp_);
    return status_ == Ipopt::Solve_Succeeded;
  }

  void FillLastSolve(SmallProblemResult* result) override {
    result->evaluation_us = result->linear_solver_us =
        result->summary_total_us = NAN;
    if (Ipopt::IsNull(app_) || Ipopt::IsNull(tnlp_)) {
      result->status = "no IPOPT application";
      return;
    }
    result->status = proxnlp_hs::IpoptStatusName(status_);
    result->iterations = Ipopt::IsValid(app_->Statistics())
                             ? app_->Statistics()->IterationCount()
                             : -1;
    const std::vector<double>& x = Solution(Ipopt::GetRawPtr(tnlp_));
    result->cost_error = x.empty() ? NAN : CostError(x);
    result->max_violation = x.empty() ? NAN : MaxViolation(x);
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp_;
  Ipopt::ApplicationReturnStatus status_ = Ipopt::Internal_Error;
};

class IpoptHs71 final : public IpoptContestant {
 public:
  explicit IpoptHs71(bool wall_clock) : IpoptContestant("HS71", wall_clock) {}

 protected:
  using Tnlp = proxnlp_hs::internal::HsTnlp<Tp071>;
  Ipopt::SmartPtr<Ipopt::TNLP> NewTnlp() override { return new Tnlp; }
  double CostError(const std::vector<double>& x) const override {
    return Tp071::Objective(x.data()) - kHs71OptimalCost;
  }
  double MaxViolation(const std::vector<double>& x) const override {
    return proxnlp_hs::MaxViolation<Tp071>(x.data());
  }
  const std::vector<double>& Solution(Ipopt::TNLP* tnlp) const override {
    return static_cast<Tnlp*>(tnlp)->solution();
  }
};

class IpoptQp final : public IpoptContestant {
 public:
  IpoptQp(const DenseQp* qp, bool wall_clock)
      : IpoptContestant("dense QP", wall_clock), qp_(qp) {}

 protected:
  Ipopt::SmartPtr<Ipopt::TNLP> NewTnlp() override {
    return new DenseQpTnlp(qp_);
  }
  double CostError(const std::vector<double>& x) const override {
    return qp_->Cost(x.data()) - qp_->optimal_cost;
  }
  double MaxViolation(const std::vector<double>& x) const override {
    return qp_->MaxViolation(x.data());
  }
  const std::vector<double>& Solution(Ipopt::TNLP* tnlp) const override {
    return static_cast<DenseQpTnlp*>(tnlp)->solution();
  }

 private:
  const DenseQp* qp_;
};
#endif

}  // namespace

std::vector<SmallProblemResult> RunSmallProblems(
    const SmallProblemOptions& options) {
  const DenseQp qp(options.qp_num_variables, options.qp_num_constraints,
                   options.qp_seed);
  const bool wall = options.wall_clock;
  std::vector<std::unique_ptr<Contestant>> contestants;
  contestants.push_back(std::make_unique<ProxnlpHs71>(wall, "proxnlp"));
#ifdef PROXNLP_HAVE_IPOPT
  contestants.push_back(std::make_unique<IpoptHs71>(wall));
#endif
  contestants.push_back(std::make_unique<ProxnlpQp>(&qp, wall, "proxnlp"));
#ifdef PROXNLP_HAVE_IPOPT
  contestants.push_back(std::make_unique<IpoptQp>(&qp, wall));
#endif
  for (int r = 0; r < options.repetitions; ++r) {
    for (auto& contestant : contestants) contestant->SolveAndRecord();
  }
  std::vector<SmallProblemResult> results;
  for (auto& contestant : contestants) results.push_back(contestant->Finish());
  // proxnlp once more, each problem in a loop of its own, as a control loop
  // runs it: the round-robin above puts IPOPT's solve, which touches far
  // more memory, between two of proxnlp's.
  std::vector<std::unique_ptr<Contestant>> alone;
  alone.push_back(std::make_unique<ProxnlpHs71>(wall, "proxnlp, alone"));
  alone.push_back(std::make_unique<ProxnlpQp>(&qp, wall, "proxnlp, alone"));
  for (auto& contestant : alone) {
    for (int r = 0; r < options.repetitions; ++r) contestant->SolveAndRecord();
    results.push_back(contestant->Finish());
  }
  return results;
}

}  // namespace proxnlp::benchmarks
