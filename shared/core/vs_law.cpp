#include "core/vs_law.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace ildvs {
namespace {

// L⁺ and I − L⁺L from one eigen-decomposition of the 6×6 LᵀL: cheaper than an SVD of the 8×6 L, and both come
// out consistent (the null-space projector is exactly the span of the discarded directions).
struct PseudoInverse {
  Eigen::Matrix<double, 6, 8> pinv;
  Matrix6d null_projector;
};

PseudoInverse pseudo_inverse(const InteractionMatrix& L, double tolerance) {
  const Matrix6d ltl = L.transpose() * L;
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(ltl);
  const Vector6d d = eig.eigenvalues();  // squared singular values, ascending
  const Matrix6d& V = eig.eigenvectors();
  const double cut = tolerance * tolerance * d(5);
  Vector6d inv_d;
  Vector6d null_mask;
  for (int i = 0; i < 6; ++i) {
    const bool kept = d(i) > cut && d(i) > 0.0;
    inv_d(i) = kept ? 1.0 / d(i) : 0.0;
    null_mask(i) = kept ? 0.0 : 1.0;
  }
  return {V * inv_d.asDiagonal() * V.transpose() * L.transpose(), V * null_mask.asDiagonal() * V.transpose()};
}

}  // namespace

bool is_valid(const LawParams& p) {
  auto finite = [](double x) { return std::isfinite(x); };
  return finite(p.lambda) && finite(p.e0_px) && finite(p.e1_px) && finite(p.guard_ratio) &&
         finite(p.pinv_tolerance) && p.lambda > 0.0 && p.e0_px >= 0.0 && p.e0_px < p.e1_px &&
         p.guard_ratio > 0.0 && p.guard_ratio < 1.0 && p.pinv_tolerance > 0.0 && p.pinv_tolerance < 1.0;
}

double switch_alpha(double eta, double e0, double e1) {
  if (eta < e0) return 0.0;
  if (eta > e1) return 1.0;
  return 1.0 / (1.0 + std::exp(-12.0 * (eta - e0) / (e1 - e0) + 6.0));
}

Twist classic_law(const CornerFeatures& e, const InteractionMatrix& L, const Twist& sigma, double lambda,
                  double tolerance) {
  const PseudoInverse p = pseudo_inverse(L, tolerance);
  return -lambda * (p.pinv * e) + p.null_projector * sigma;
}

Matrix6d large_projector(const CornerFeatures& e, const InteractionMatrix& L) {
  const Vector6d lte = L.transpose() * e;
  return Matrix6d::Identity() - (lte * lte.transpose()) / lte.squaredNorm();
}

Twist large_projection_law(const CornerFeatures& e, const InteractionMatrix& L, const Twist& sigma,
                           double lambda) {
  const Vector6d lte = L.transpose() * e;
  const double g = lte.squaredNorm();
  const double eta2 = e.squaredNorm();
  // P_η σ = σ − Lᵀe (eᵀL σ)/g, without forming the 6×6 projector.
  return -lambda * (eta2 / g) * lte + (sigma - lte * (lte.dot(sigma) / g));
}

LawResult primary_law(const CornerFeatures& e, const InteractionMatrix& L, const Twist& sigma,
                      const LawParams& params) {
  LawResult r;
  if (!is_valid(params)) {
    r.status = Status::invalid_parameters;
    return r;
  }
  if (!e.allFinite() || !L.allFinite() || !sigma.allFinite()) {
    r.status = Status::non_finite_input;
    return r;
  }
  r.eta = e.norm();
  const Vector6d lte = L.transpose() * e;
  r.g = lte.squaredNorm();
  r.alpha = params.primary == PrimaryLaw::switched ? switch_alpha(r.eta, params.e0_px, params.e1_px) : 0.0;
  r.guard_active = !(r.g > params.guard_ratio * r.eta * r.eta * L.squaredNorm()) || r.eta == 0.0;

  const bool use_large = r.alpha > 0.0 && !r.guard_active;
  const bool use_classic = r.alpha < 1.0 || !use_large;
  Twist v = Twist::Zero();
  if (use_large) v += (use_classic ? r.alpha : 1.0) * large_projection_law(e, L, sigma, params.lambda);
  if (use_classic) {
    v += (use_large ? 1.0 - r.alpha : 1.0) * classic_law(e, L, sigma, params.lambda, params.pinv_tolerance);
  }
  r.branch = use_large && use_classic ? LawBranch::blended
             : use_large              ? LawBranch::large_projection
                                      : LawBranch::classic;
  if (!v.allFinite()) {
    r.status = Status::non_finite_output;
    return r;
  }
  r.velocity = v;
  return r;
}

}  // namespace ildvs
