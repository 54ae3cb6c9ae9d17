// Solver::Options::linear_solver_ordering translated for the Schur solver:
// the tangent columns of the parameter blocks in the ordering's lowest
// group, checked against the rule that makes them eliminable by their
// block-diagonal inverses (no two of them in one function block).

#ifndef PROXNLP_SRC_LINEAR_SOLVER_ORDERING_H_
#define PROXNLP_SRC_LINEAR_SOLVER_ORDERING_H_

#include <string>
#include <vector>

#include "ceres/ordered_groups.h"
#include "program.h"

namespace proxnlp::internal {

// Fills `columns` (one entry per tangent column of `program`, true for an
// eliminated one) from the lowest group of `ordering`. Blocks the program
// holds as constants are skipped. False, with `error` naming the block and
// the rule, when a block is not a parameter block of the problem or two
// eliminated blocks share a function block.
bool EliminatedColumnsOfOrdering(
    const ceres::ParameterBlockOrdering& ordering, const Program& program,
    std::vector<bool>* columns, std::string* error);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_LINEAR_SOLVER_ORDERING_H_
