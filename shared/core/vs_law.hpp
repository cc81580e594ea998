// The primary visual-servoing task: the classic law, the large-projection law on the error norm
// (Marey & Chaumette, ICRA 2010) and the smooth switch between them (docs/design.md §3.3). All twists are
// camera-frame.
#pragma once

#include "core/types.hpp"
#include "names/enum_names.hpp"

namespace ildvs {

enum class PrimaryLaw : std::uint8_t {
  switched,  // large projection far from the goal, classic near it (the IL-DVS law)
  classic,   // classic IBVS only; σ is then (nearly) ignored with 8 features of full rank
};
inline constexpr names::EnumName<PrimaryLaw> primary_law_names[] = {{PrimaryLaw::switched, "switched"},
                                                                    {PrimaryLaw::classic, "classic"}};
static_assert(names::enum_names_complete(primary_law_names, PrimaryLaw::classic));

struct LawParams {
  double lambda = 0.5;  // gain, 1/s
  double e0_px = 25.0;  // below: classic law (α = 0)
  double e1_px = 50.0;  // above: large-projection law (α = 1)
  PrimaryLaw primary = PrimaryLaw::switched;
  // Large-projection guard: the law is undefined when g = ‖Lᵀe‖² → 0 (e = 0 or e in ker Lᵀ). It is taken as
  // zero when g ≤ guard_ratio · η² · ‖L‖_F², a scale-free test since g ≤ η²‖L‖_F² always holds.
  double guard_ratio = 1e-10;
  // Singular values of L below pinv_tolerance · σ_max are treated as zero in L⁺ and in the null-space
  // projector.
  double pinv_tolerance = 1e-7;
};

// λ > 0, 0 ≤ e0 < e1, guard and tolerance in (0, 1), all finite.
bool is_valid(const LawParams& params);

// α(η): 0 below e0, 1 above e1, the logistic 1/(1 + exp(−12(η − e0)/(e1 − e0) + 6)) in between.
double switch_alpha(double eta, double e0, double e1);

// Which law produced the velocity.
enum class LawBranch : std::uint8_t { none, classic, large_projection, blended };

struct LawResult {
  Twist velocity = Twist::Zero();  // camera frame
  double eta = 0.0;                // ‖e‖, pixels
  double alpha = 0.0;              // weight of the large-projection law
  double g = 0.0;                  // eᵀ L Lᵀ e
  LawBranch branch = LawBranch::none;
  bool guard_active = false;  // g too small: the large-projection part fell back to the classic law
  Status status = Status::ok;
};

// v_e = −λ L⁺ e + (I − L⁺L) σ.
Twist classic_law(const CornerFeatures& error, const InteractionMatrix& L, const Twist& sigma, double lambda,
                  double pinv_tolerance);

// P_η = I − Lᵀe eᵀL / g. Precondition: g > 0.
Matrix6d large_projector(const CornerFeatures& error, const InteractionMatrix& L);

// v_η = −λ (η²/g) Lᵀe + P_η σ. Precondition: g > 0.
Twist large_projection_law(const CornerFeatures& error, const InteractionMatrix& L, const Twist& sigma,
                           double lambda);

// The full primary law, with the guard. NaN/Inf anywhere in the inputs gives status non_finite_input and a
// zero velocity; the result is never non-finite.
LawResult primary_law(const CornerFeatures& error, const InteractionMatrix& L, const Twist& sigma,
                      const LawParams& params);

// The primary task solved over the camera's translation only, with its rotation ω imposed from outside (the
// paper's split: a box carries no orientation, so the orientation comes from the NODE). The features' motion
// is ė = L_v v + L_ω ω (L_v, L_ω: the linear and angular columns of L), and ω's part L_ω ω is a known
// feed-forward the translation cancels, so the promise of the 6-D law survives:
//   large projection: v_η = −a (λη² + eᵀL_ω ω)/g_v + (I₃ − a aᵀ/g_v) σ_v,  a = L_vᵀe, g_v = ‖a‖²
//                     ⇒ η̇ = −λη whatever σ_v and ω are;
//   classic:          v_e = −L_v⁺ (λe + L_ω ω) + (I₃ − L_v⁺L_v) σ_v      ⇒ ė = −λe in L_v's range;
// blended by α(η) and guarded (g_v → 0) like primary_law. The result's velocity is the 6-D camera twist
// (v, ω); `g` reports g_v. sigma_v and omega are camera-frame.
// hidden_v: a linear velocity (camera frame) that acts only where the classic branch leaves translation free,
// through (1 − α)(I₃ − L_v⁺L_v): the directions the features cannot see (a box the border clips, with the
// squared_box model) near the goal. It never touches the large projection or what the features can see.
LawResult translation_law(const CornerFeatures& error, const InteractionMatrix& L,
                          const Eigen::Vector3d& sigma_v, const Eigen::Vector3d& omega,
                          const LawParams& params, const Eigen::Vector3d& hidden_v = Eigen::Vector3d::Zero());

inline constexpr names::EnumName<LawBranch> law_branch_names[] = {
    {LawBranch::none, "none"},
    {LawBranch::classic, "classic"},
    {LawBranch::large_projection, "large_projection"},
    {LawBranch::blended, "blended"}};
static_assert(names::enum_names_complete(law_branch_names, LawBranch::blended));

constexpr std::string_view to_string(LawBranch b) {
  return names::enum_name(law_branch_names, b);
}

}  // namespace ildvs
