// Frame codecs of both protocols: bit fields, E2E CRC and counter, pose frames, CANopen frames, EMCY, error
// frames.
#include <gtest/gtest.h>
#include <linux/can/error.h>

#include <array>
#include <cmath>
#include <string>

#include "bus/bit_packing.hpp"
#include "bus/canopen.hpp"
#include "bus/e2e.hpp"
#include "bus/emcy.hpp"
#include "bus/error_frames.hpp"
#include "bus/pose_protocol.hpp"
#include "bus/robot_bus.hpp"
#include "core/so3.hpp"

namespace ildvs::bus {
namespace {

TEST(BitPacking, IntelFieldsMatchHandComputedBytes) {
  std::array<std::uint8_t, 8> d{};
  put_bits(d, 4, 12, 0xABC);  // low nibble of byte 0 untouched, 0xC in the high nibble, 0xAB in byte 1
  EXPECT_EQ(d[0], 0xC0);
  EXPECT_EQ(d[1], 0xAB);
  put_bits(d, 13, 17, static_cast<std::uint64_t>(-1));  // all ones over bits 13..29
  EXPECT_EQ(get_bits(d, 13, 17), 0x1FFFFu);
  EXPECT_EQ(get_signed_bits(d, 13, 17), -1);
  EXPECT_EQ(get_bits(d, 30, 2), 0u);
  put_bits(d, 13, 17, 0x10000);  // the most negative 17-bit value
  EXPECT_EQ(get_signed_bits(d, 13, 17), -65536);
  EXPECT_EQ(d[1] & 0x0F, 0x0B);  // bits 8..12 are not written by a field starting at 13
}

TEST(E2e, Crc8J1850CheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc8_j1850({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}), 0x4B);
}

TEST(E2e, ProtectedFrameVerifiesAndAnyFlippedBitIsCaught) {
  CanFrame f;
  f.id = 0x110;
  f.len = 8;
  for (int i = 2; i < 8; ++i)
    f.data[i] = static_cast<std::uint8_t>(i * 37);
  e2e_protect(f, 9);
  EXPECT_TRUE(e2e_crc_ok(f));
  EXPECT_EQ(e2e_counter(f), 9);
  for (unsigned bit = 8; bit < 64; ++bit) {
    CanFrame g = f;
    g.data[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    EXPECT_FALSE(e2e_crc_ok(g)) << "bit " << bit;
  }
  CanFrame other_id = f;
  other_id.id = 0x111;  // the same payload under another identifier is not valid: the id is part of the CRC
  EXPECT_FALSE(e2e_crc_ok(other_id));
}

TEST(E2e, CounterCheckReportsSkipsAndRepeats) {
  CounterCheck c;
  EXPECT_EQ(c.check(14), CounterCheck::Result::first);
  EXPECT_EQ(c.check(15), CounterCheck::Result::in_sequence);
  EXPECT_EQ(c.check(0), CounterCheck::Result::in_sequence);  // wraps
  EXPECT_EQ(c.check(3), CounterCheck::Result::skipped);
  EXPECT_EQ(c.missed(), 2);
  EXPECT_EQ(c.check(3), CounterCheck::Result::repeated);
  c.reset();
  EXPECT_EQ(c.check(7), CounterCheck::Result::first);
}

Pose sample_pose() {
  Pose p;
  p.position = {0.4123, -0.2551, 0.6789};
  p.orientation = from_rotation_vector(Eigen::Vector3d(0.3, -2.1, 1.2));
  return p;
}

TEST(PoseProtocol, ClassicRoundTripWithinResolution) {
  pose::PoseFrames frames;
  ASSERT_TRUE(pose::encode_pose(sample_pose(), pose::Direction::target, false, 5, true, frames));
  ASSERT_EQ(frames.count, 2);
  EXPECT_EQ(frames.frames[0].id, pose::kTargetPositionId);
  EXPECT_EQ(frames.frames[1].id, pose::kTargetOrientationId);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(e2e_crc_ok(frames.frames[i]));
    EXPECT_EQ(e2e_counter(frames.frames[i]), 5);
    EXPECT_FALSE(frames.frames[i].fd);
  }
  EXPECT_TRUE(pose::decode_enable(frames.frames[0]));
  const Eigen::Vector3d p = pose::decode_position(frames.frames[0]);
  EXPECT_LE((p - sample_pose().position).cwiseAbs().maxCoeff(), pose::kClassicPositionScale / 2 + 1e-12);
  const Eigen::Quaterniond q = pose::decode_orientation(frames.frames[1]);
  EXPECT_LT(angle_between_deg(q, sample_pose().orientation), 0.01);
}

TEST(PoseProtocol, FdRoundTripIsMicrometreExact) {
  pose::PoseFrames frames;
  ASSERT_TRUE(pose::encode_pose(sample_pose(), pose::Direction::measured, true, 15, false, frames));
  ASSERT_EQ(frames.count, 1);
  const CanFrame& f = frames.frames[0];
  EXPECT_EQ(f.id, pose::kMeasuredFdId);
  EXPECT_EQ(f.len, 32);
  EXPECT_TRUE(f.fd && f.brs);
  const Pose back = pose::decode_pose_fd(f);
  EXPECT_LE((back.position - sample_pose().position).cwiseAbs().maxCoeff(), 0.5e-6 + 1e-12);
  EXPECT_LT(angle_between_deg(back.orientation, sample_pose().orientation), 1e-4);
}

TEST(PoseProtocol, UnrepresentableTargetsAreRefused) {
  pose::PoseFrames frames;
  Pose far = sample_pose();
  far.position.x() = 1.32;  // beyond ±1.31 m of the classic 17-bit field
  EXPECT_FALSE(pose::encode_pose(far, pose::Direction::target, false, 0, true, frames));
  EXPECT_EQ(frames.count, 0);
  EXPECT_TRUE(pose::encode_pose(far, pose::Direction::target, true, 0, true, frames));  // FD: ±2147 m
  Pose nan = sample_pose();
  nan.position.y() = std::nan("");
  EXPECT_FALSE(pose::encode_pose(nan, pose::Direction::target, true, 0, true, frames));
}

TEST(PoseProtocol, StatusRoundTrip) {
  pose::Status s{pose::RobotState::following, 0xBEEF, 11, 200};
  const CanFrame f = pose::encode_status(s, 3);
  EXPECT_TRUE(e2e_crc_ok(f));
  const pose::Status b = pose::decode_status(f);
  EXPECT_EQ(b.state, pose::RobotState::following);
  EXPECT_EQ(b.fault_bits, 0xBEEF);
  EXPECT_EQ(b.last_command_counter, 11);
  EXPECT_EQ(b.rejected_commands, 200);
}

TEST(PoseProtocol, AssemblerNeedsAllFramesOfOneCounter) {
  pose::FeedbackAssembler a(false);
  pose::PoseFrames c4, c5;
  ASSERT_TRUE(pose::encode_pose(sample_pose(), pose::Direction::measured, false, 4, false, c4));
  ASSERT_TRUE(pose::encode_pose(sample_pose(), pose::Direction::measured, false, 5, false, c5));
  EXPECT_FALSE(a.add(c4.frames[0]));
  EXPECT_FALSE(a.add(c4.frames[1]));
  EXPECT_FALSE(a.add(c5.frames[0]));  // counter 5 starts a new set: set 4 never got its status
  EXPECT_EQ(a.incomplete_sets(), 1u);
  EXPECT_FALSE(a.add(c5.frames[1]));
  const auto r = a.add(pose::encode_status({}, 5));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->counter, 5);
  EXPECT_LT((r->measured.position - sample_pose().position).norm(), 1e-4);
}

TEST(Canopen, PdoRoundTripsAndIds) {
  const CanFrame r = canopen::encode_rpdo1(3, {0x000F, -123456789}, false);
  EXPECT_EQ(r.id, 0x203u);
  EXPECT_EQ(r.len, 6);
  EXPECT_EQ(r.data[0], 0x0F);
  EXPECT_EQ(r.data[2], 0xEB);  // -123456789 = 0xF8A432EB, little endian
  EXPECT_EQ(r.data[5], 0xF8);
  const auto rb = canopen::decode_rpdo1(r, 3);
  ASSERT_TRUE(rb);
  EXPECT_EQ(rb->target_position, -123456789);
  EXPECT_FALSE(canopen::decode_rpdo1(r, 4));
  const CanFrame t = canopen::encode_tpdo1(7, {0x0627, 42}, true);
  EXPECT_EQ(t.id, 0x187u);
  EXPECT_TRUE(t.fd);
  const auto tb = canopen::decode_tpdo1(t, 7);
  ASSERT_TRUE(tb);
  EXPECT_EQ(tb->statusword, 0x0627);
  EXPECT_EQ(tb->position_actual, 42);
}

TEST(Canopen, NmtSyncHeartbeat) {
  const CanFrame n = canopen::encode_nmt(canopen::NmtCommand::start, 0);
  EXPECT_EQ(n.id, 0u);
  EXPECT_EQ(n.data[0], 0x01);
  EXPECT_EQ(canopen::decode_nmt(n, 5), canopen::NmtCommand::start);  // node 0 addresses everyone
  EXPECT_FALSE(canopen::decode_nmt(canopen::encode_nmt(canopen::NmtCommand::start, 4), 5));
  EXPECT_EQ(canopen::decode_sync(canopen::encode_sync(240)), 240);
  EXPECT_EQ(canopen::next_sync_counter(240), 1);
  const CanFrame hb = canopen::encode_heartbeat(16, canopen::NmtState::operational);
  EXPECT_EQ(hb.id, 0x710u);
  EXPECT_EQ(canopen::decode_heartbeat(hb, 16), canopen::NmtState::operational);
  EXPECT_FALSE(canopen::decode_heartbeat(hb, 15));
}

TEST(Canopen, DriveStatesFromStatuswords) {
  using canopen::DriveState;
  EXPECT_EQ(canopen::drive_state(0x0250), DriveState::switch_on_disabled);
  EXPECT_EQ(canopen::drive_state(0x0231), DriveState::ready_to_switch_on);
  EXPECT_EQ(canopen::drive_state(0x0233), DriveState::switched_on);
  EXPECT_EQ(canopen::drive_state(0x0237), DriveState::operation_enabled);
  EXPECT_EQ(canopen::drive_state(0x0217), DriveState::quick_stop_active);
  EXPECT_EQ(canopen::drive_state(0x021F), DriveState::fault_reaction_active);
  EXPECT_EQ(canopen::drive_state(0x0218), DriveState::fault);
  EXPECT_EQ(canopen::controlword_towards_enabled(DriveState::switch_on_disabled), canopen::kControlShutdown);
  EXPECT_EQ(canopen::controlword_towards_enabled(DriveState::ready_to_switch_on), canopen::kControlSwitchOn);
  EXPECT_EQ(canopen::controlword_towards_enabled(DriveState::switched_on), canopen::kControlEnableOperation);
}

TEST(Canopen, EmergencyDecodingAndMeaning) {
  canopen::Emergency e{5, 0x2310, 0x03, {1, 2, 3, 4, 5}};
  const CanFrame f = canopen::encode_emergency(e);
  EXPECT_EQ(f.id, 0x085u);
  const auto d = canopen::decode_emergency(f);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->node, 5);
  EXPECT_EQ(d->error_code, 0x2310);
  EXPECT_EQ(d->error_register, 0x03);
  EXPECT_EQ(d->manufacturer[4], 5);
  EXPECT_EQ(canopen::describe_emergency(0x2310), "continuous over-current");
  EXPECT_EQ(canopen::describe_emergency(0x8611), "following error");
  EXPECT_EQ(canopen::describe_emergency(0x2399), "current error");  // unknown code: its class
  EXPECT_EQ(canopen::describe_emergency(0x8199), "communication error");
  EXPECT_FALSE(canopen::emergency_is_error(0x0000));
  EXPECT_FALSE(canopen::decode_emergency(canopen::encode_sync(1)));  // 0x080 is SYNC, not node 0's EMCY
}

TEST(ErrorFrames, BusOffAndErrorPassiveAreFaultsWarningsAreNot) {
  EXPECT_EQ(faults_from_error_frame(make_error_frame(CAN_ERR_BUSOFF)), bus_fault_bus_off);
  EXPECT_EQ(faults_from_error_frame(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE)),
            bus_fault_error_passive);
  EXPECT_EQ(faults_from_error_frame(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE)),
            bus_fault_error_passive);
  EXPECT_EQ(faults_from_error_frame(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING)), bus_fault_none);
  EXPECT_EQ(faults_from_error_frame(make_error_frame(CAN_ERR_PROT)), bus_fault_none);
  EXPECT_EQ(faults_from_error_frame(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW)),
            bus_fault_io_error);
  CanFrame data = make_error_frame(CAN_ERR_BUSOFF);
  data.error = false;  // the same bits in a data frame's id mean nothing
  EXPECT_EQ(faults_from_error_frame(data), bus_fault_none);
}

}  // namespace
}  // namespace ildvs::bus
