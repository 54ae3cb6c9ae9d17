#include "bound_projection.h"

#include <algorithm>

#include "proxnlp/constraint_set.h"

namespace proxnlp::internal {

BoundProjection::BoundProjection(const Program& program) {
  for (const FunctionBlock& block : program.constraint_blocks) {
    if (block.kind != FunctionKind::kBound) continue;
    const VariableBlock& variable =
        program.variables[block.parameters[0].variable];
    if (variable.manifold != nullptr) continue;
    const auto* box = static_cast<const BoxSet*>(block.set);
    for (size_t k = 0; k < block.bounded_coordinates.size(); ++k) {
      const int coordinate = block.bounded_coordinates[k];
      coordinates_.push_back({variable.ambient_offset + coordinate,
                              variable.tangent_offset + coordinate,
                              block.row_offset + static_cast<int>(k),
                              box->lower()[k], box->upper()[k]});
    }
  }
}

bool BoundProjection::Project(Eigen::VectorXd* x) const {
  bool moved = false;
  for (const Coordinate& c : coordinates_) {
    const double clamped = std::clamp((*x)[c.ambient], c.lower, c.upper);
    if (clamped != (*x)[c.ambient]) {
      (*x)[c.ambient] = clamped;
      moved = true;
    }
  }
  return moved;
}

}  // namespace proxnlp::internal
