// Bus-load arithmetic and the start-up check (docs/design.md §4.2).
#include <gtest/gtest.h>

#include "bus/bus_settings.hpp"
#include "kinematics/franka_panda.hpp"

namespace ildvs::bus {
namespace {

BusSettings joint_settings(int joints) {
  BusSettings s;
  s.protocol = Protocol::joint;
  s.joint.chain = kinematics::franka_panda();
  s.joint.chain.joints.resize(joints);
  for (int i = 0; i < joints; ++i)
    s.joint.node_ids.push_back(static_cast<std::uint8_t>(i + 1));
  return s;
}

TEST(BusLoad, ClassicFrameBitsWorstCase) {
  EXPECT_EQ(classic_frame_bits(8, false), 135u);  // docs/design.md §4.2: 111 (no stuffing) to 135 bits
  EXPECT_EQ(classic_frame_bits(0, false), 55u);
  EXPECT_EQ(classic_frame_bits(8, true), 160u);
  EXPECT_DOUBLE_EQ(frame_time_s({8, false, false, false, 1}, {1e6, 0}), 135e-6);
}

TEST(BusLoad, FdDataPhaseAtTheDataBitrate) {
  const FrameShape fd8{8, true, true, false, 1};
  // 34 arbitration-phase bits at 1 Mbit/s + 113 data-phase bits at 5 Mbit/s.
  EXPECT_NEAR(frame_time_s(fd8, {1e6, 5e6}), 34e-6 + 113 / 5e6, 1e-12);
  // Without bit-rate switch the whole frame runs at the nominal rate: longer than a classic 8-byte frame.
  EXPECT_GT(frame_time_s({8, true, false, false, 1}, {1e6, 5e6}), 135e-6);
  // 64 bytes at 5 Mbit/s take less than a quarter of a millisecond.
  EXPECT_LT(frame_time_s({64, true, true, false, 1}, {1e6, 5e6}), 0.25e-3);
}

TEST(BusLoad, SevenJointsOnClassicCanAt1kHzIsRefusedWithTheNumbers) {
  const BusSettings s = joint_settings(7);
  const BusLoad l = bus_load(s);
  EXPECT_FALSE(l.fits);
  EXPECT_NEAR(l.frames_per_cycle, 15.07, 0.01);  // SYNC + 7 RPDO + 7 TPDO + heartbeats
  // 14 PDOs of 6 bytes (115 bits each), a SYNC and 7 heartbeats per 100 cycles (65 bits each) at 1 Mbit/s.
  EXPECT_NEAR(l.load, (14 * 115 + 65 + 0.07 * 65) / 1000.0, 1e-9);
  const std::string why = check_settings(s);
  EXPECT_NE(why.find("cannot carry"), std::string::npos) << why;
  EXPECT_NE(why.find("joint mode, 7 drives, classic CAN at 1 Mbit/s, 1000 Hz"), std::string::npos) << why;
  EXPECT_NE(why.find("% load, limit 90 %"), std::string::npos) << why;
}

TEST(BusLoad, SevenJointsFitOnCanFdOrAtALowerRate) {
  BusSettings fd = joint_settings(7);
  fd.can_fd = true;
  fd.bitrates = {1e6, 5e6};
  EXPECT_TRUE(bus_load(fd).fits) << bus_load(fd).load;
  EXPECT_EQ(check_settings(fd), "");
  BusSettings slow = joint_settings(7);
  slow.cycle_rate_hz = 500;
  EXPECT_TRUE(bus_load(slow).fits);
  slow.cycle_rate_hz = 600;
  EXPECT_FALSE(bus_load(slow).fits);
}

TEST(BusLoad, PoseModeFitsClassicCanAt1kHz) {
  BusSettings s;
  const BusLoad l = bus_load(s);
  EXPECT_TRUE(l.fits);
  EXPECT_NEAR(l.load, (135.0 * 5 + 65 + 65 * 0.01) / 1000.0, 1e-3);  // 5 data frames, SYNC, heartbeat/100
}

TEST(BusSettingsCheck, InconsistentJointConfigsAreNamed) {
  BusSettings s = joint_settings(7);
  s.can_fd = true;
  s.bitrates = {1e6, 5e6};
  s.joint.node_ids.pop_back();
  EXPECT_NE(check_settings(s).find("6 node ids for 7 joints"), std::string::npos);
  s.joint.node_ids.push_back(1);
  EXPECT_NE(check_settings(s).find("node id 1 appears twice"), std::string::npos);
  s.joint.node_ids.back() = 7;
  s.joint.chain.joints[2].max = -5;
  EXPECT_NE(check_settings(s).find("joint 3: min"), std::string::npos);
}

}  // namespace
}  // namespace ildvs::bus
