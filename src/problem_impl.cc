#include "problem_impl.h"

#include <cmath>
#include <sstream>

#include "glog/logging.h"
#include "solve_structure.h"

namespace proxnlp::internal {

ProblemImpl::ProblemImpl(ceres::Problem* borrowed,
                         const Problem::Options& options)
    : options_(options) {
  if (borrowed == nullptr) {
    owned_objective_ = std::make_unique<ceres::Problem>();
    objective_ = owned_objective_.get();
  } else {
    objective_ = borrowed;
  }
}

ProblemImpl::~ProblemImpl() {
  // Before the functions and sets it refers to.
  solve_structure_.reset();
  for (ceres::CostFunction* function : owned_functions_) delete function;
  for (ConstraintSet* set : owned_sets_) delete set;
}

void ProblemImpl::RecordError(const std::string& error) {
  LOG(ERROR) << "proxnlp: " << error;
  errors_.push_back(error);
}

void ProblemImpl::TakeFunction(ceres::CostFunction* function) {
  if (function != nullptr &&
      options_.function_ownership == ceres::TAKE_OWNERSHIP) {
    owned_functions_.insert(function);
  }
}

void ProblemImpl::TakeSet(ConstraintSet* set, bool owns_set) {
  if (set != nullptr && owns_set) owned_sets_.insert(set);
}

bool ProblemImpl::CheckAndRegisterParameterBlocks(
    const ceres::CostFunction& function, const std::vector<double*>& blocks,
    std::string* error) {
  const std::vector<int32_t>& sizes = function.parameter_block_sizes();
  std::ostringstream message;
  if (sizes.size() != blocks.size()) {
    message << "the function expects " << sizes.size()
            << " parameter blocks but " << blocks.size() << " were given";
    *error = message.str();
    return false;
  }
  for (size_t i = 0; i < blocks.size(); ++i) {
    if (blocks[i] == nullptr) {
      message << "parameter block " << i << " is null";
      *error = message.str();
      return false;
    }
    if (sizes[i] <= 0) {
      message << "parameter block " << i << " has size " << sizes[i]
              << " (must be positive)";
      *error = message.str();
      return false;
    }
    for (size_t j = 0; j < i; ++j) {
      if (blocks[j] == blocks[i]) {
        message << "parameter blocks " << j << " and " << i
                << " are the same block (duplicates are not allowed)";
        *error = message.str();
        return false;
      }
    }
    if (objective_->HasParameterBlock(blocks[i]) &&
        objective_->ParameterBlockSize(blocks[i]) != sizes[i]) {
      message << "parameter block " << i << " has size " << sizes[i]
              << " in the function but size "
              << objective_->ParameterBlockSize(blocks[i])
              << " in the ceres::Problem";
      *error = message.str();
      return false;
    }
  }
  // Ceres aborts when a new block overlaps a known one in memory; check the
  // new blocks against each other and against the problem's blocks first.
  std::vector<double*> known;
  objective_->GetParameterBlocks(&known);
  for (size_t i = 0; i < blocks.size(); ++i) {
    if (objective_->HasParameterBlock(blocks[i])) continue;
    const double* begin = blocks[i];
    const double* end = begin + sizes[i];
    auto overlaps = [&](const double* other, int other_size) {
      return begin < other + other_size && other < end;
    };
    for (double* other : known) {
      if (overlaps(other, objective_->ParameterBlockSize(other))) {
        message << "parameter block " << i
                << " overlaps in memory a block of the ceres::Problem";
        *error = message.str();
        return false;
      }
    }
    for (size_t j = 0; j < blocks.size(); ++j) {
      if (j != i && overlaps(blocks[j], sizes[j])) {
        message << "parameter blocks " << i << " and " << j
                << " overlap in memory";
        *error = message.str();
        return false;
      }
    }
  }
  for (size_t i = 0; i < blocks.size(); ++i) {
    if (!objective_->HasParameterBlock(blocks[i])) {
      objective_->AddParameterBlock(blocks[i], sizes[i]);
    }
  }
  return true;
}

ConstraintBlock* ProblemImpl::AddConstraintBlock(
    ceres::CostFunction* function, ConstraintSet* set, bool owns_set,
    const std::vector<double*>& blocks) {
  TakeFunction(function);
  TakeSet(set, owns_set);
  const std::string prefix = "AddConstraintBlock: constraint block #" +
                             std::to_string(++num_constraint_block_calls_) +
                             (set != nullptr ? " (" + set->Name() + ")" : "") +
                             ": ";
  if (function == nullptr) {
    RecordError(prefix + "the function is null");
    return nullptr;
  }
  if (set == nullptr) {
    RecordError(prefix + "the constraint set is null");
    return nullptr;
  }
  if (function->num_residuals() <= 0) {
    RecordError(prefix + "the function has " +
                std::to_string(function->num_residuals()) +
                " outputs (must be at least 1)");
    return nullptr;
  }
  std::string error;
  if (!set->IsCompatible(function->num_residuals(), &error)) {
    RecordError(prefix + "the set does not fit the function's " +
                std::to_string(function->num_residuals()) +
                " outputs: " + error);
    return nullptr;
  }
  if (!CheckAndRegisterParameterBlocks(*function, blocks, &error)) {
    RecordError(prefix + error);
    return nullptr;
  }
  constraint_blocks_.push_back(
      std::make_unique<ConstraintBlock>(function, set, blocks));
  constraint_block_set_.insert(constraint_blocks_.back().get());
  return constraint_blocks_.back().get();
}

ObjectiveTerm* ProblemImpl::AddObjectiveTerm(
    ceres::CostFunction* function, const std::vector<double*>& blocks) {
  TakeFunction(function);
  const std::string prefix = "AddObjectiveTerm: objective term #" +
                             std::to_string(++num_objective_term_calls_) + ": ";
  if (function == nullptr) {
    RecordError(prefix + "the function is null");
    return nullptr;
  }
  if (function->num_residuals() != 1) {
    RecordError(prefix + "the function has " +
                std::to_string(function->num_residuals()) +
                " outputs (an objective term must have exactly 1)");
    return nullptr;
  }
  std::string error;
  if (!CheckAndRegisterParameterBlocks(*function, blocks, &error)) {
    RecordError(prefix + error);
    return nullptr;
  }
  objective_terms_.push_back(std::make_unique<ObjectiveTerm>(function, blocks));
  return objective_terms_.back().get();
}

void ProblemImpl::SetMultipliers(ConstraintBlockId id,
                                 const std::vector<double>& multipliers) {
  ConstraintBlock* block = FindConstraintBlock(id);
  if (block == nullptr) {
    unknown_id_multiplier_error_ =
        "SetMultipliers: the id is not a constraint block of this problem";
    LOG(ERROR) << "proxnlp: " << unknown_id_multiplier_error_;
    return;
  }
  // Named as the solver names it in every other message: by its position
  // among the accepted blocks, with its set.
  int number = 1;
  while (constraint_blocks_[number - 1].get() != block) ++number;
  const std::string prefix = "SetMultipliers: constraint block #" +
                             std::to_string(number) + " (" +
                             block->set()->Name() + "): ";
  std::string error;
  if (static_cast<int>(multipliers.size()) != block->num_outputs()) {
    error = prefix + std::to_string(multipliers.size()) +
            " multipliers given for a constraint block with " +
            std::to_string(block->num_outputs()) +
            " outputs (one multiplier per output is required)";
  } else {
    for (size_t k = 0; k < multipliers.size(); ++k) {
      if (!std::isfinite(multipliers[k])) {
        error = prefix + "multiplier " + std::to_string(k) +
                " is not finite (every multiplier must be finite)";
        break;
      }
    }
  }
  if (!error.empty()) {
    LOG(ERROR) << "proxnlp: " << error;
    block->set_multiplier_error(std::move(error));
    return;
  }
  block->set_multiplier_error("");
  unknown_id_multiplier_error_.clear();
  block->multipliers() = multipliers;
}

std::vector<std::string> ProblemImpl::AllErrors() const {
  std::vector<std::string> all = errors_;
  for (const auto& block : constraint_blocks_) {
    if (!block->multiplier_error().empty()) {
      all.push_back(block->multiplier_error());
    }
  }
  if (!unknown_id_multiplier_error_.empty()) {
    all.push_back(unknown_id_multiplier_error_);
  }
  return all;
}

ConstraintBlock* ProblemImpl::FindConstraintBlock(ConstraintBlockId id) const {
  return constraint_block_set_.count(id) ? id : nullptr;
}

}  // namespace proxnlp::internal
