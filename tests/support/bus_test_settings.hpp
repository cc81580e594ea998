// The bus settings the bus tests and benchmarks share: pose mode on classic CAN or CAN FD, and joint mode for
// the seven-joint Franka Panda on CAN FD (seven joints do not fit on classic CAN at 1 kHz).
#pragma once

#include "bus/bus_settings.hpp"
#include "kinematics/franka_panda.hpp"

namespace ildvs::test {

inline bus::BusSettings pose_bus_settings(bool can_fd) {
  bus::BusSettings s;
  s.protocol = bus::Protocol::pose;
  s.can_fd = can_fd;
  s.bitrates = {1e6, can_fd ? 5e6 : 0.0};
  return s;
}

inline bus::BusSettings joint_bus_settings() {
  bus::BusSettings s;
  s.protocol = bus::Protocol::joint;
  s.can_fd = true;
  s.bitrates = {1e6, 5e6};
  s.joint.chain = kinematics::franka_panda();
  s.joint.node_ids = {1, 2, 3, 4, 5, 6, 7};
  return s;
}

}  // namespace ildvs::test
