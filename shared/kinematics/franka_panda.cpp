#include "kinematics/franka_panda.hpp"

#include <numbers>

namespace ildvs::kinematics {

KinematicChain franka_panda() {
  constexpr double pi = std::numbers::pi;
  KinematicChain c;
  c.name = "franka_panda";
  c.convention = DhConvention::modified;
  //            a        d      alpha   offset  min      max      max_velocity
  c.joints = {{0.0, 0.333, 0.0, 0.0, -2.8973, 2.8973, 2.1750},
              {0.0, 0.0, -pi / 2, 0.0, -1.7628, 1.7628, 2.1750},
              {0.0, 0.316, pi / 2, 0.0, -2.8973, 2.8973, 2.1750},
              {0.0825, 0.0, pi / 2, 0.0, -3.0718, -0.0698, 2.1750},
              {-0.0825, 0.384, -pi / 2, 0.0, -2.8973, 2.8973, 2.6100},
              {0.0, 0.0, pi / 2, 0.0, -0.0175, 3.7525, 2.6100},
              {0.088, 0.0, pi / 2, 0.0, -2.8973, 2.8973, 2.6100}};
  c.flange_T_tool.position = {0.0, 0.0, 0.107};
  return c;
}

JointVector franka_panda_ready() {
  constexpr double pi = std::numbers::pi;
  JointVector q(7);
  q << 0.0, -pi / 4, 0.0, -3 * pi / 4, 0.0, pi / 2, pi / 4;
  return q;
}

}  // namespace ildvs::kinematics
