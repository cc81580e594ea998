#include "core/vs_law.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace ildvs {
namespace {

// L⁺ and I − L⁺L from one eigen-decomposition of the small LᵀL: cheaper than an SVD of L, and both come out
// consistent (the null-space projector is exactly the span of the discarded directions).
template <int Cols>
struct PseudoInverse {
  Eigen::Matrix<double, Cols, 8> pinv;
  Eigen::Matrix<double, Cols, Cols> null_projector;
};

template <int Cols>
PseudoInverse<Cols> pseudo_inverse(const Eigen::Matrix<double, 8, Cols>& L, double tolerance) {
  using Square = Eigen::Matrix<double, Cols, Cols>;
  using Vector = Eigen::Matrix<double, Cols, 1>;
  const Square ltl = L.transpose() * L;
  const Eigen::SelfAdjointEigenSolver<Square> eig(ltl);
  const Vector d = eig.eigenvalues();  // squared singular values, ascending
  const Square& V = eig.eigenvectors();
  const double cut = tolerance * tolerance * d(Cols - 1);
  Vector inv_d;
  Vector null_mask;
  for (int i = 0; i < Cols; ++i) {
    const bool kept = d(i) > cut && d(i) > 0.0;
    inv_d(i) = kept ? 1.0 / d(i) : 0.0;
    null_mask(i) = kept ? 0.0 : 1.0;
  }
  return {V * inv_d.asDiagonal() * V.transpose() * L.transpose(), V * null_mask.asDiagonal() * V.transpose()};
}

// The switch shared by both primary laws: which branches run and with which weights.
struct Blend {
  bool use_large = false;
  bool use_classic = false;
  double w_large = 0.0;
  double w_classic = 0.0;
  LawBranch branch = LawBranch::none;
};

Blend blend(double alpha, bool guard_active) {
  Blend b;
  b.use_large = alpha > 0.0 && !guard_active;
  b.use_classic = alpha < 1.0 || !b.use_large;
  b.w_large = b.use_classic ? alpha : 1.0;
  b.w_classic = b.use_large ? 1.0 - alpha : 1.0;
  b.branch = b.use_large && b.use_classic ? LawBranch::blended
             : b.use_large                ? LawBranch::large_projection
                                          : LawBranch::classic;
  return b;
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
  const PseudoInverse<6> p = pseudo_inverse<6>(L, tolerance);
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
  if (!is_valid(params)) return failure<LawResult>(Status::invalid_parameters);
  if (!e.allFinite() || !L.allFinite() || !sigma.allFinite()) {
    return failure<LawResult>(Status::non_finite_input);
  }
  r.eta = e.norm();
  const Vector6d lte = L.transpose() * e;
  r.g = lte.squaredNorm();
  r.alpha = params.primary == PrimaryLaw::switched ? switch_alpha(r.eta, params.e0_px, params.e1_px) : 0.0;
  r.guard_active = !(r.g > params.guard_ratio * r.eta * r.eta * L.squaredNorm()) || r.eta == 0.0;

  const Blend b = blend(r.alpha, r.guard_active);
  Twist v = Twist::Zero();
  if (b.use_large) v += b.w_large * large_projection_law(e, L, sigma, params.lambda);
  if (b.use_classic) v += b.w_classic * classic_law(e, L, sigma, params.lambda, params.pinv_tolerance);
  r.branch = b.branch;
  if (!v.allFinite()) {
    r.status = Status::non_finite_output;
    return r;
  }
  r.velocity = v;
  return r;
}

LawResult translation_law(const CornerFeatures& e, const InteractionMatrix& L, const Eigen::Vector3d& sigma_v,
                          const Eigen::Vector3d& omega, const LawParams& params,
                          const Eigen::Vector3d& hidden_v) {
  LawResult r;
  if (!is_valid(params)) return failure<LawResult>(Status::invalid_parameters);
  if (!e.allFinite() || !L.allFinite() || !sigma_v.allFinite() || !omega.allFinite() ||
      !hidden_v.allFinite()) {
    return failure<LawResult>(Status::non_finite_input);
  }
  const Eigen::Matrix<double, 8, 3> Lv = L.leftCols<3>();
  const CornerFeatures rotation_rate = L.rightCols<3>() * omega;  // ė caused by ω alone
  r.eta = e.norm();
  const Eigen::Vector3d a = Lv.transpose() * e;
  r.g = a.squaredNorm();
  r.alpha = params.primary == PrimaryLaw::switched ? switch_alpha(r.eta, params.e0_px, params.e1_px) : 0.0;
  r.guard_active = !(r.g > params.guard_ratio * r.eta * r.eta * Lv.squaredNorm()) || r.eta == 0.0;

  const Blend b = blend(r.alpha, r.guard_active);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (b.use_large) {
    const double along = (params.lambda * r.eta * r.eta + e.dot(rotation_rate)) / r.g;
    v += b.w_large * (-along * a + (sigma_v - a * (a.dot(sigma_v) / r.g)));
  }
  if (b.use_classic) {
    const PseudoInverse<3> p = pseudo_inverse<3>(Lv, params.pinv_tolerance);
    v += b.w_classic *
         (-(p.pinv * (params.lambda * e + rotation_rate)) + p.null_projector * (sigma_v + hidden_v));
  }
  r.branch = b.branch;
  if (!v.allFinite()) {
    r.status = Status::non_finite_output;
    return r;
  }
  r.velocity << v, omega;
  return r;
}

}  // namespace ildvs
