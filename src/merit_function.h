// The pdAL merit function of the ProxNLP paper for one subproblem (μ, λ_e
// and the proximal centre x_e fixed), its x-gradient and its directional
// derivative:
//
//   M(x, λ) = F(x) + ‖Π_N(s)‖²/(2μ) + ‖Π_N(s) − μλ‖²/(2μ) + ρ/2 ‖x ⊖ x_e‖²,
//   s = c(x) + μλ_e,
//
// with Π_N(s) = s − prox_{μh}(s) and, for penalty blocks, h(prox_{μh}(s))
// added (the value part of the Moreau envelope).

#ifndef PROXNLP_SRC_MERIT_FUNCTION_H_
#define PROXNLP_SRC_MERIT_FUNCTION_H_

#include <vector>

#include "Eigen/Core"
#include "constraint_projector.h"
#include "evaluator.h"
#include "hard_bounds.h"

namespace proxnlp::internal {

// What the BCL outer loop fixes for a subproblem.
struct Subproblem {
  double mu = 0.0;
  Eigen::VectorXd lambda_e;
  Eigen::VectorXd x_e;
};

// The constraints at an iterate, shifted for a subproblem.
struct ShiftedConstraints {
  Eigen::VectorXd shifted;      // s = c + μλ_e
  Eigen::VectorXd normal;       // Π_N(s), 0 on hard-bound rows
  Eigen::VectorXd lambda_plus;  // λ⁺ = Π_N(s)/μ, the first-order estimate
  std::vector<bool> active;     // rows where Π_N is locally the identity
};

// The minimizer's point: x (ambient), λ, and its constraints shifted for
// the current subproblem.
struct Iterate {
  Eigen::VectorXd x;
  Eigen::VectorXd lambda;
  ShiftedConstraints shifted;
};

class MeritFunction {
 public:
  using Vector = Eigen::VectorXd;

  // `evaluator` is read at the iterate (gradient, Jacobian) and for ⊖.
  MeritFunction(ConstraintProjector* projector, const Evaluator& evaluator,
                const HardBounds& bounds, double rho)
      : projector_(projector),
        evaluator_(evaluator),
        bounds_(bounds),
        rho_(rho) {
    const auto n = evaluator.gradient().size();
    const auto m = evaluator.constraints().size();
    for (Vector* v : {&scratch_.proximal_gradient,
                      &scratch_.lagrangian_gradient, &scratch_.gradient,
                      &scratch_.moved}) {
      v->resize(n);
    }
    for (Vector* v : {&scratch_.weights, &scratch_.shifted, &scratch_.normal}) {
      v->resize(m);
    }
  }

  // s, Π_N(s), λ⁺ and the active set from c; also the Π_N Jacobians of
  // the projector's dense blocks.
  void Shift(const Subproblem& subproblem, const Vector& c,
             ShiftedConstraints* shifted) const;

  // M at (F = cost, c, λ, x).
  double Value(const Subproblem& subproblem, double cost, const Vector& c,
               const Vector& lambda, const Vector& x) const;

  // The three gradients below return a reference to a buffer of the
  // merit function, which the next call of the same method overwrites:
  // copy the result to keep it. (Buffers, not new vectors, so that a Newton
  // iteration allocates nothing.)

  // ρ (x ⊖ x_e): the gradient of the proximal term (zero without).
  const Vector& ProximalGradient(const Subproblem& subproblem,
                                 const Vector& x) const;

  // ∇F + Jᵀλ (+ the proximal term) at the evaluator's point x.
  const Vector& LagrangianGradient(const Subproblem& subproblem,
                                   const Vector& lambda,
                                   const Vector& x) const;

  // ∇_x M at the evaluator's point x, whose shifted constraints are
  // `shifted`: ∇F + Jᵀ(λ⁺ + P(λ⁺ − λ)) (+ prox), P = ∂Π_N/∂s.
  const Vector& Gradient(const Subproblem& subproblem,
                         const ShiftedConstraints& shifted,
                         const Vector& lambda, const Vector& x) const;

  // ∇M · (dx, dλ), with ∇_λ M = −μ(λ⁺ − λ).
  double DirectionalDerivative(const Subproblem& subproblem,
                               const ShiftedConstraints& shifted,
                               const Vector& lambda, const Vector& x,
                               const Vector& dx, const Vector& dlambda) const;

  // The slope along the path Π_box(x + α dx) at α = 0: the coordinates at a
  // bound that dx pushes outwards do not move.
  double ProjectedDirectionalDerivative(const Subproblem& subproblem,
                                        const ShiftedConstraints& shifted,
                                        const Vector& lambda, const Vector& x,
                                        const Vector& dx,
                                        const Vector& dlambda) const;

  // Not const: the projector keeps scratch space for its active sets.
  ConstraintProjector& projector() const { return *projector_; }
  const Evaluator& evaluator() const { return evaluator_; }
  const HardBounds& bounds() const { return bounds_; }
  double rho() const { return rho_; }

 private:
  ConstraintProjector* projector_;
  const Evaluator& evaluator_;
  const HardBounds& bounds_;
  const double rho_;
  // The buffers of the methods above (the merit function is used by one
  // thread; its methods are logically const).
  struct Scratch {
    Vector proximal_gradient;
    Vector lagrangian_gradient;
    Vector gradient;
    Vector weights;
    Vector shifted;
    Vector normal;
    Vector moved;
  };
  mutable Scratch scratch_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_MERIT_FUNCTION_H_
