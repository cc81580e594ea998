// A pose as the wire carries it (Status_.pose_measured: x, y, z in metres, then qw, qx, qy, qz), read in one
// place. The quaternion is as sent, not normalised: a controller without robot feedback yet sends zeros, and
// each reader decides what to do with that.
#pragma once

#include "core/types.hpp"

namespace ildvs::dds {

inline Pose pose_from_wire(const double (&w)[7]) {
  return {Eigen::Vector3d(w[0], w[1], w[2]), Eigen::Quaterniond(w[3], w[4], w[5], w[6])};
}

}  // namespace ildvs::dds
