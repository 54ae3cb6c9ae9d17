// What a Solve builds from the problem's structure: the Program, the
// evaluator (block layout, sparsity patterns of H and J) and the KKT solver
// (fill-reducing ordering, symbolic factorisation). These cost more than a
// converged re-solve's evaluation and factorisation together, so the
// Problem keeps the last one, and the next Solve reuses it when the
// structure and the options that shaped it are the same. Any structural
// change (a block added or removed, a block made constant or variable, a
// manifold or a bound changed) makes the next Solve build a new one.

#ifndef PROXNLP_SRC_SOLVE_STRUCTURE_H_
#define PROXNLP_SRC_SOLVE_STRUCTURE_H_

#include <memory>
#include <typeinfo>
#include <vector>

#include "evaluator.h"
#include "kkt_solver.h"
#include "program.h"

namespace proxnlp::internal {

struct SolveStructure {
  // Takes `built`, and the types of its manifolds while they are alive.
  explicit SolveStructure(Program&& built);
  // Not copyable: the evaluator refers to the program.
  SolveStructure(const SolveStructure&) = delete;
  SolveStructure& operator=(const SolveStructure&) = delete;

  // True when everything built here serves `fresh`: the same variables
  // (user memory, sizes, manifold object and its type), the same blocks in
  // the same order (function, loss, set, second-order source, parameters,
  // rows, bounded coordinates and bound values, names). Only addresses of
  // the objects this structure saw are compared, never what they hold,
  // since the user may have deleted them since.
  bool Serves(const Program& fresh) const;

  Program program;
  // typeid of each variable's manifold (null: Euclidean): an address may be
  // reused by a manifold of another type, and the evaluator chose each
  // manifold's curvature by its type.
  std::vector<const std::type_info*> manifold_types;
  EvaluatorOptions evaluator_options;
  KktSolverOptions kkt_options;
  std::unique_ptr<Evaluator> evaluator;
  std::unique_ptr<KktSolver> kkt_solver;
};

bool SameEvaluatorOptions(const EvaluatorOptions& a, const EvaluatorOptions& b);
bool SameKktSolverOptions(const KktSolverOptions& a, const KktSolverOptions& b);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_SOLVE_STRUCTURE_H_
