// The three control schemes of the paper (docs/design.md §3.4) as one function that the daemon, the
// simulators and the offline tools all call: features + desired features + σ + parameters in, end-effector
// base twist out.
#pragma once

#include "core/camera.hpp"
#include "core/interaction.hpp"
#include "core/vs_law.hpp"
#include "names/enum_names.hpp"

namespace ildvs {

enum class Scheme : std::uint8_t {
  dvs,    // visual servoing only: σ = 0
  iil,    // imitation only: the NODE's σ drives the robot open-loop
  ildvs,  // the switched law with the NODE's σ as secondary task
};

// How σ enters the IL-DVS law (docs/design.md §3.4). A box carries no orientation, so in the paper the
// orientation is the NODE's alone: `paper` solves the primary task over the camera's translation with σ's
// rotation imposed (core translation_law: σ's angular part goes to the robot untouched and its image motion
// is compensated, so η still decays at λ), and projects σ's linear part into that task's null space. `full`
// projects the whole 6-D σ into the 6-D law; the classic law's null space is empty for 4 corners and 6 DOF,
// so σ, orientation included, is cut off once the law switches to classic near the goal.
enum class SigmaSplit : std::uint8_t { paper, full };

struct SchemeParams {
  Scheme scheme = Scheme::ildvs;
  SigmaSplit split = SigmaSplit::paper;
  LawParams law;
  CameraIntrinsics camera;
  DepthPolicy depth;
  InteractionModel interaction = InteractionModel::corner_points;
  Pose ee_T_cam;  // hand-eye extrinsics
};

struct SchemeInput {
  CornerFeatures features = CornerFeatures::Zero();  // s, pixels
  CornerFeatures desired = CornerFeatures::Zero();   // s*, pixels
  Twist sigma_base = Twist::Zero();                  // secondary task: end-effector base twist (NODE)
  // Paper split only: an end-effector linear velocity (base frame) for what the features cannot see near the
  // goal (translation_law's hidden_v): the pull towards the NODE's belief position.
  Eigen::Vector3d hidden_base = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_R_ee = Eigen::Quaterniond::Identity();  // measured end-effector orientation
  // The detector's box the features came from (the squared_box interaction model needs it; ignored
  // otherwise).
  Box raw_box;
};

struct SchemeOutput {
  Twist velocity_base = Twist::Zero();    // end-effector base twist to command (before the safety gate)
  Twist velocity_camera = Twist::Zero();  // the same motion as a camera body twist
  Twist sigma_camera = Twist::Zero();     // σ as the law received it, camera frame
  CornerFeatures error = CornerFeatures::Zero();  // e = s − s*
  LawResult law;                                  // η, α, g, branch (η is filled for every scheme)
  double depth_m = 0.0;
  Status status = Status::ok;
};

SchemeOutput compute_scheme(const SchemeInput& input, const SchemeParams& params);

inline constexpr names::EnumName<Scheme> scheme_names[] = {
    {Scheme::dvs, "dvs"}, {Scheme::iil, "iil"}, {Scheme::ildvs, "ildvs"}};
static_assert(names::enum_names_complete(scheme_names, Scheme::ildvs));

constexpr std::string_view to_string(Scheme s) {
  return names::enum_name(scheme_names, s);
}

inline constexpr names::EnumName<SigmaSplit> sigma_split_names[] = {{SigmaSplit::paper, "paper"},
                                                                    {SigmaSplit::full, "full"}};
static_assert(names::enum_names_complete(sigma_split_names, SigmaSplit::full));

constexpr std::string_view to_string(SigmaSplit s) {
  return names::enum_name(sigma_split_names, s);
}

}  // namespace ildvs
