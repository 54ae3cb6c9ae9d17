// How the loss function ρ of a residual block enters ∇F and the Hessian
// model. The block adds ½ρ(s), s = ‖r‖², to F; its gradient is ρ′Jᵀr and
// its Hessian
//
//     Jᵀ(ρ′I + 2ρ″rrᵀ)J + ρ′ Σ_k r_k ∇²r_k.
//
// Ceres's correction (Triggs et al., "Bundle adjustment — a modern
// synthesis", §4.3) scales r and J so that J̃ᵀr̃ = ρ′Jᵀr, and J̃ᵀJ̃ is the
// first term when ρ″ ≥ 0; when ρ″ < 0 (Huber and Cauchy beyond their knee,
// Soft-L1, Arctan, Tukey) it keeps J̃ = √ρ′ J and drops 2ρ″ JᵀrrᵀJ. That
// model majorises the loss, which makes it safe far from a solution, but
// iterating on it is reweighted least squares, which converges linearly,
// slowly where a point is held mostly by residuals beyond the knee. Under
// EXACT the dropped term comes back as the rank-one matrix β·2ρ″ggᵀ,
// g = Jᵀr, with a weight β ∈ [0, 1] that LossCurvatureDamping raises to 1
// once the reweighted steps make slow, safe progress (at β = 1 the block's
// Hessian is exact, indefinite for Cauchy beyond the knee: the KKT solver's
// inertia correction handles that). The ρ′ Σ r_k ∇²r_k term is the
// evaluator's, for SecondOrderFunction blocks.

#ifndef PROXNLP_SRC_ROBUST_LOSS_HESSIAN_H_
#define PROXNLP_SRC_ROBUST_LOSS_HESSIAN_H_

namespace proxnlp::internal {

struct LossCorrection {
  // r̃ = residual_scaling · r.
  double residual_scaling = 1.0;
  // J̃ = sqrt_rho1 · (I − alpha_sq_norm · rrᵀ) J.
  double sqrt_rho1 = 1.0;
  double alpha_sq_norm = 0.0;
  // w of the rank-one term w·ggᵀ added to J̃ᵀJ̃: β·2ρ″ where the correction
  // drops ρ″ < 0, else 0.
  double curvature = 0.0;
};

// The correction for ρ(s), ρ′(s), ρ″(s) = rho[0..2] at s = squared_norm,
// with the dropped curvature at weight β = `curvature_weight` (0: Ceres's
// correction alone, as under GAUSS_NEWTON).
LossCorrection MakeLossCorrection(const double rho[3], double squared_norm,
                                  double curvature_weight);

// Corrects one parameter's tangent Jacobian J (rows × cols, row-major) in
// place, r being the block's uncorrected residuals. With a nonzero
// curvature, also writes g = Jᵀr (J before the correction) into
// loss_gradient[0, cols).
void CorrectJacobian(const LossCorrection& correction, const double* residuals,
                     int rows, int cols, double* jacobian,
                     double* loss_gradient);

// The weight β = 1 − θ of the loss curvature along a solve, a damping θ
// updated after every accepted step as Levenberg–Marquardt updates its
// own: θ starts at 1 (Ceres's model, whose steps are safe far from a
// solution); a full step that lowered the merit but lowered F by less than
// kSlowProgress of |F|, or raised it (reweighted least squares in its
// linear tail), multiplies θ by kDecrease; a step the line search had to
// shorten, or that did not lower the merit, multiplies it by kIncrease, up
// to 1; any other step leaves it.
class LossCurvatureDamping {
 public:
  static constexpr double kSlowProgress = 1e-2;
  static constexpr double kDecrease = 0.3;
  static constexpr double kIncrease = 10.0;

  // step_size: the accepted α; merit_decrease and cost_decrease: the merit
  // and F at the iterate minus those at the accepted point; cost: F at the
  // iterate.
  void Update(double step_size, double merit_decrease, double cost_decrease,
              double cost);
  double weight() const { return 1.0 - theta_; }

 private:
  double theta_ = 1.0;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_ROBUST_LOSS_HESSIAN_H_
