/// \file
/// proxnlp: equality and inequality constraints for Ceres Solver problems,
/// solved by the ProxNLP primal-dual augmented Lagrangian method.
///
/// Umbrella header.

/// \namespace proxnlp
/// The public API: Problem and its constraint blocks, the ConstraintSets,
/// AutoDiffFunction, DynamicAutoDiffFunction and SecondOrderFunction,
/// Solver::Options, Solver::Summary and Solve.

#ifndef PROXNLP_PROXNLP_H_
#define PROXNLP_PROXNLP_H_

#include "proxnlp/autodiff_function.h"
#include "proxnlp/constraint_set.h"
#include "proxnlp/dynamic_autodiff_function.h"
#include "proxnlp/iteration_callback.h"
#include "proxnlp/problem.h"
#include "proxnlp/se2_manifold.h"
#include "proxnlp/se3_manifold.h"
#include "proxnlp/second_order_function.h"
#include "proxnlp/so3_manifold.h"
#include "proxnlp/solver.h"
#include "proxnlp/types.h"

#endif  // PROXNLP_PROXNLP_H_
