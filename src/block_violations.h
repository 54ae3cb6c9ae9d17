// Which constraint blocks are violated most, in words, for the messages
// that report an infeasible problem.

#ifndef PROXNLP_SRC_BLOCK_VIOLATIONS_H_
#define PROXNLP_SRC_BLOCK_VIOLATIONS_H_

#include <string>

#include "Eigen/Core"
#include "program.h"

namespace proxnlp::internal {

// `normal` = c − Π_C(c) in the user's units (one entry per constraint row
// of `program`, bounds included). Names the blocks whose violation
// ‖normal_b‖∞ is at least half the largest, the largest first, at most
// kMaxNamedBlocks of them, each with its violation and worst output, e.g.
// "largest violation in constraint block #2 (EqualitySet): 5.00e-01 at
// output 0". Blocks are named as in every other message (FunctionBlock::
// name). Empty when nothing is violated.
std::string LargestViolationsText(const Program& program,
                                  const Eigen::VectorXd& normal);

inline constexpr int kMaxNamedBlocks = 3;

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_BLOCK_VIOLATIONS_H_
