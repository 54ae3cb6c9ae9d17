#include "proxnlp/problem.h"

#include "problem_impl.h"

namespace proxnlp {

Problem::Problem() : Problem(nullptr, Options()) {}
Problem::Problem(const Options& options) : Problem(nullptr, options) {}
Problem::Problem(ceres::Problem* objective) : Problem(objective, Options()) {}
Problem::Problem(ceres::Problem* objective, const Options& options)
    : impl_(std::make_unique<internal::ProblemImpl>(objective, options)) {}
Problem::~Problem() = default;

ceres::Problem* Problem::objective() { return impl_->objective(); }
const ceres::Problem* Problem::objective() const { return impl_->objective(); }

ConstraintBlockId Problem::AddConstraintBlock(
    ceres::CostFunction* function, ConstraintSet* set,
    const std::vector<double*>& parameter_blocks) {
  return impl_->AddConstraintBlock(function, set, impl_->owns_user_sets(),
                                   parameter_blocks);
}

ConstraintBlockId Problem::AddEqualityConstraintBlock(
    ceres::CostFunction* function,
    const std::vector<double*>& parameter_blocks) {
  return impl_->AddConstraintBlock(function, new EqualitySet,
                                   /*owns_set=*/true, parameter_blocks);
}

ConstraintBlockId Problem::AddInequalityConstraintBlock(
    ceres::CostFunction* function,
    const std::vector<double*>& parameter_blocks) {
  return impl_->AddConstraintBlock(function, new NegativeOrthantSet,
                                   /*owns_set=*/true, parameter_blocks);
}

ObjectiveTermId Problem::AddObjectiveTerm(
    ceres::CostFunction* function,
    const std::vector<double*>& parameter_blocks) {
  return impl_->AddObjectiveTerm(function, parameter_blocks);
}

std::vector<double> Problem::GetMultipliers(ConstraintBlockId id) const {
  const internal::ConstraintBlock* block = impl_->FindConstraintBlock(id);
  return block == nullptr ? std::vector<double>() : block->multipliers();
}

void Problem::SetMultipliers(ConstraintBlockId id,
                             const std::vector<double>& multipliers) {
  impl_->SetMultipliers(id, multipliers);
}

int Problem::NumConstraintBlocks() const {
  return static_cast<int>(impl_->constraint_blocks().size());
}

int Problem::NumConstraints() const {
  int total = 0;
  for (const auto& block : impl_->constraint_blocks()) {
    total += block->num_outputs();
  }
  return total;
}

int Problem::NumObjectiveTerms() const {
  return static_cast<int>(impl_->objective_terms().size());
}

bool Problem::IsValid(std::string* error) const {
  const std::vector<std::string> errors = impl_->AllErrors();
  if (errors.empty()) return true;
  if (error != nullptr) {
    error->clear();
    for (const std::string& line : errors) {
      if (!error->empty()) *error += "\n";
      *error += line;
    }
  }
  return false;
}

}  // namespace proxnlp
