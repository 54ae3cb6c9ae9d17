#include "proxnlp/solver.h"


#include "minimizer.h"
#include "preprocessor.h"
#include "problem_impl.h"
#include "program.h"
#include "wall_time.h"

namespace proxnlp {
namespace {

// The solution and its multipliers into the user's blocks, or, when the
// solve left nothing usable, the user's values back (iterates may have been
// written into them for the callbacks).
void WriteBack(const internal::PreprocessedProblem& preprocessed,
               const internal::MinimizerResult& result,
               const Solver::Summary& summary) {
  const internal::Program& program = preprocessed.structure->program;
  if (!summary.IsSolutionUsable() ||
      result.x.size() != preprocessed.x0.size()) {
    if (preprocessed.options.update_state_every_iteration) {
      internal::ScatterState(program, preprocessed.user_state.data());
    }
    return;
  }
  internal::ScatterState(program, result.x.data());
  for (const internal::FunctionBlock& block : program.constraint_blocks) {
    if (block.source == nullptr) continue;
    std::vector<double>& multipliers = block.source->multipliers();
    for (int k = 0; k < block.num_rows; ++k) {
      multipliers[k] = result.multipliers[block.row_offset + k];
    }
  }
}

}  // namespace

void Solve(const Solver::Options& options, Problem* problem,
           Solver::Summary* summary) {
  if (summary == nullptr) return;
  const double start = internal::WallTimeInSeconds();
  *summary = Solver::Summary();
  summary->hessian_approximation = options.hessian_approximation;
  summary->linear_solver_type_given = options.linear_solver_type;
  summary->num_threads_given = options.num_threads;
  auto fail = [&](const std::string& message) {
    summary->termination_type = TerminationType::FAILURE;
    summary->message = message;
    summary->total_time_in_seconds = internal::WallTimeInSeconds() - start;
  };
  if (problem == nullptr) return fail("Problem is null.");

  internal::PreprocessedProblem preprocessed;
  std::string error;
  if (!internal::Preprocess(options, problem, &preprocessed, summary, &error)) {
    return fail(error);
  }
  const double minimizer_start = internal::WallTimeInSeconds();
  summary->preprocessor_time_in_seconds = minimizer_start - start;

  internal::MinimizerResult result;
  internal::SolveStructure& structure = *preprocessed.structure;
  internal::Minimize(preprocessed.options, structure.program,
                     structure.evaluator.get(), structure.kkt_solver.get(),
                     preprocessed.scaling,
                     preprocessed.x0, preprocessed.lambda0,
                     preprocessed.start_evaluated, start, summary, &result);
  summary->minimizer_time_in_seconds =
      internal::WallTimeInSeconds() - minimizer_start;
  summary->evaluation_time_in_seconds =
      structure.evaluator->time_in_seconds();
  WriteBack(preprocessed, result, *summary);
  summary->total_time_in_seconds = internal::WallTimeInSeconds() - start;
}

}  // namespace proxnlp
