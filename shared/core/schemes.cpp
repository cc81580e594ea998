#include "core/schemes.hpp"

#include <cmath>

#include "core/frames.hpp"

namespace ildvs {
namespace {

bool quaternion_ok(const Eigen::Quaterniond& q) {
  return q.coeffs().allFinite() && std::abs(q.squaredNorm() - 1.0) < 1e-6;
}

SchemeOutput failed(Status status, SchemeOutput out = {}) {
  out.velocity_base.setZero();
  out.velocity_camera.setZero();
  out.sigma_camera.setZero();
  out.status = status;
  out.law.status = status;
  return out;
}

}  // namespace

SchemeOutput compute_scheme(const SchemeInput& in, const SchemeParams& p) {
  SchemeOutput out;
  if (!in.features.allFinite() || !in.desired.allFinite() || !in.sigma_base.allFinite() ||
      !in.hidden_base.allFinite() || !quaternion_ok(in.base_R_ee)) {
    return failed(Status::non_finite_input);
  }
  if (!quaternion_ok(p.ee_T_cam.orientation) || !p.ee_T_cam.position.allFinite()) {
    return failed(Status::invalid_parameters);
  }
  out.error = in.features - in.desired;
  out.law.eta = out.error.norm();

  if (p.scheme == Scheme::iil) {
    out.velocity_base = in.sigma_base;
    out.velocity_camera = base_to_camera(in.sigma_base, p.ee_T_cam, in.base_R_ee);
    return out;
  }

  const InteractionResult L = p.interaction == InteractionModel::squared_box
                                  ? squared_box_interaction(in.raw_box, p.camera, p.depth)
                                  : corner_interaction(in.features, p.camera, p.depth);
  if (L.status != Status::ok) return failed(L.status, out);
  out.depth_m = L.depth_m;

  if (p.scheme == Scheme::ildvs && p.split == SigmaSplit::paper) {
    // The orientation is σ's (the NODE's): the law moves the camera's origin only and compensates the image
    // motion σ's rotation causes.
    out.sigma_camera = base_to_camera(in.sigma_base, p.ee_T_cam, in.base_R_ee);
    // A pure translation of the end effector moves the camera's origin by the same vector.
    const Eigen::Vector3d hidden_cam = (in.base_R_ee * p.ee_T_cam.orientation).conjugate() * in.hidden_base;
    out.law = translation_law(out.error, L.L, out.sigma_camera.head<3>(), out.sigma_camera.tail<3>(), p.law,
                              hidden_cam);
  } else {
    if (p.scheme == Scheme::ildvs) out.sigma_camera = base_to_camera(in.sigma_base, p.ee_T_cam, in.base_R_ee);
    out.law = primary_law(out.error, L.L, out.sigma_camera, p.law);
  }
  if (out.law.status != Status::ok) return failed(out.law.status, out);
  out.velocity_camera = out.law.velocity;
  out.velocity_base = camera_to_base(out.law.velocity, p.ee_T_cam, in.base_R_ee);
  return out;
}

}  // namespace ildvs
