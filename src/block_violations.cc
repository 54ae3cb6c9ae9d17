#include "block_violations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace proxnlp::internal {
namespace {

struct BlockViolation {
  const FunctionBlock* block = nullptr;
  double violation = 0.0;
  int worst_output = 0;
};

std::string Format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2e", value);
  return buffer;
}

}  // namespace

std::string LargestViolationsText(const Program& program,
                                  const Eigen::VectorXd& normal) {
  std::vector<BlockViolation> violated;
  for (const FunctionBlock& block : program.constraint_blocks) {
    BlockViolation entry;
    entry.block = &block;
    for (int k = 0; k < block.num_rows; ++k) {
      const double value = std::abs(normal[block.row_offset + k]);
      if (value > entry.violation) {
        entry.violation = value;
        entry.worst_output = k;
      }
    }
    if (entry.violation > 0.0) violated.push_back(entry);
  }
  if (violated.empty()) return "";
  // Stable: blocks of equal violation keep the order the user added them.
  std::stable_sort(violated.begin(), violated.end(),
                   [](const BlockViolation& a, const BlockViolation& b) {
                     return a.violation > b.violation;
                   });
  const double largest = violated.front().violation;
  std::string text = "largest violation in ";
  for (size_t i = 0; i < violated.size() &&
                     i < static_cast<size_t>(kMaxNamedBlocks) &&
                     violated[i].violation >= 0.5 * largest;
       ++i) {
    if (i > 0) text += "; then ";
    const BlockViolation& entry = violated[i];
    // A bound block's rows are the bounded coordinates of its variable.
    const std::string where =
        entry.block->kind == FunctionKind::kBound
            ? " at coordinate " +
                  std::to_string(
                      entry.block->bounded_coordinates[entry.worst_output])
            : " at output " + std::to_string(entry.worst_output);
    text += entry.block->name + ": " + Format(entry.violation) + where;
  }
  return text;
}

}  // namespace proxnlp::internal
