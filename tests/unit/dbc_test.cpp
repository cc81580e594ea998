// config/ildvs.dbc and the codecs describe the same frames: every frame kind the controller or the simulated
// robot encodes is in the DBC with its length and FD flag, and each DBC signal decodes to the value that was
// encoded.
#include "bus/dbc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "bus/canopen.hpp"
#include "bus/e2e.hpp"
#include "bus/pose_protocol.hpp"
#include "core/so3.hpp"
#include "error_message.hpp"

namespace ildvs::bus {
namespace {

const dbc::Database& database() {
  static const dbc::Database db = dbc::load_file(ILDVS_SOURCE_DIR "/config/ildvs.dbc");
  return db;
}

double signal(const CanFrame& f, const std::string& name) {
  const dbc::Message* m = database().message(f.id);
  if (!m) throw std::runtime_error("frame id " + std::to_string(f.id) + " is not in the DBC");
  const dbc::Signal* s = m->signal(name);
  if (!s) throw std::runtime_error(m->name + " has no signal " + name);
  return dbc::physical_value(*s, f);
}

void expect_layout(const CanFrame& f) {
  const dbc::Message* m = database().message(f.id);
  ASSERT_NE(m, nullptr) << "id 0x" << std::hex << f.id;
  EXPECT_EQ(m->length, f.len) << m->name;
  EXPECT_EQ(m->fd, f.fd) << m->name;
}

Pose pose_a() {
  Pose p;
  p.position = {0.5012, -0.3307, 0.2219};
  p.orientation = from_rotation_vector(Eigen::Vector3d(-1.1, 0.4, 2.6));
  return p;
}

TEST(Dbc, PoseFramesMatchTheDbcLayout) {
  for (bool fd : {false, true}) {
    for (auto dir : {pose::Direction::target, pose::Direction::measured}) {
      pose::PoseFrames frames;
      ASSERT_TRUE(pose::encode_pose(pose_a(), dir, fd, 13, true, frames));
      const Eigen::Vector3d phi = rotation_vector(pose_a().orientation);
      const double pos_res = fd ? pose::kFdPositionScale : pose::kClassicPositionScale;
      const double rot_res = fd ? pose::kFdRotationScale : pose::kClassicRotationScale;
      for (std::uint8_t i = 0; i < frames.count; ++i) {
        const CanFrame& f = frames.frames[i];
        SCOPED_TRACE(database().message(f.id) ? database().message(f.id)->name : "unknown");
        expect_layout(f);
        EXPECT_EQ(signal(f, "Counter"), 13);
        EXPECT_EQ(signal(f, "CRC"), e2e_crc(f));
        const bool has_position = fd || i == 0;
        const bool has_rotation = fd || i == 1;
        if (has_position) {
          EXPECT_NEAR(signal(f, "X"), pose_a().position.x(), pos_res);
          EXPECT_NEAR(signal(f, "Y"), pose_a().position.y(), pos_res);
          EXPECT_NEAR(signal(f, "Z"), pose_a().position.z(), pos_res);
          if (dir == pose::Direction::target) {
            EXPECT_EQ(signal(f, "Enable"), 1);
          }
        }
        if (has_rotation) {
          EXPECT_NEAR(signal(f, "RotX"), phi.x(), rot_res);
          EXPECT_NEAR(signal(f, "RotY"), phi.y(), rot_res);
          EXPECT_NEAR(signal(f, "RotZ"), phi.z(), rot_res);
        }
      }
    }
  }
}

TEST(Dbc, StatusSyncNmtHeartbeatMatch) {
  const CanFrame st = pose::encode_status({pose::RobotState::holding, 0x1234, 9, 17}, 6);
  expect_layout(st);
  EXPECT_EQ(signal(st, "State"), 1);
  EXPECT_EQ(signal(st, "FaultBits"), 0x1234);
  EXPECT_EQ(signal(st, "LastCommandCounter"), 9);
  EXPECT_EQ(signal(st, "RejectedCommands"), 17);
  EXPECT_EQ(signal(st, "Counter"), 6);
  const CanFrame sync = canopen::encode_sync(77);
  expect_layout(sync);
  EXPECT_EQ(signal(sync, "SYNC_Counter"), 77);
  const CanFrame nmt = canopen::encode_nmt(canopen::NmtCommand::reset_node, 4);
  expect_layout(nmt);
  EXPECT_EQ(signal(nmt, "NMT_Command"), 0x81);
  EXPECT_EQ(signal(nmt, "NMT_Node"), 4);
  const CanFrame hb = canopen::encode_heartbeat(16, canopen::NmtState::pre_operational);
  expect_layout(hb);
  EXPECT_EQ(signal(hb, "NMT_State"), 0x7F);
}

TEST(Dbc, Cia402FramesOfEveryDriveMatch) {
  for (std::uint8_t node = 1; node <= 7; ++node) {
    SCOPED_TRACE(static_cast<int>(node));
    const CanFrame r = canopen::encode_rpdo1(node, {0x000F, -2000000 + node}, false);
    expect_layout(r);
    EXPECT_EQ(signal(r, "Controlword"), 0x000F);
    EXPECT_EQ(signal(r, "TargetPosition"), -2000000 + node);
    const CanFrame t = canopen::encode_tpdo1(node, {0x0237, 1500000 + node}, false);
    expect_layout(t);
    EXPECT_EQ(signal(t, "Statusword"), 0x0237);
    EXPECT_EQ(signal(t, "PositionActual"), 1500000 + node);
    const CanFrame e = canopen::encode_emergency({node, 0x8611, 0x21, {0xAA, 0, 0, 0, 0x01}});
    expect_layout(e);
    EXPECT_EQ(signal(e, "ErrorCode"), 0x8611);
    EXPECT_EQ(signal(e, "ErrorRegister"), 0x21);
    EXPECT_EQ(signal(e, "ManufacturerError"), 0xAA + std::ldexp(1.0, 32));
    const CanFrame h = canopen::encode_heartbeat(node, canopen::NmtState::operational);
    expect_layout(h);
    EXPECT_EQ(signal(h, "NMT_State"), 5);
  }
}

TEST(Dbc, EveryDbcMessageIsOneTheCodecsProduce) {
  // The reverse direction: no stale message in the DBC that nothing sends any more.
  std::set<std::uint32_t> produced = {canopen::kNmtId,
                                      canopen::kSyncId,
                                      pose::kTargetPositionId,
                                      pose::kTargetOrientationId,
                                      pose::kTargetFdId,
                                      pose::kMeasuredPositionId,
                                      pose::kMeasuredOrientationId,
                                      pose::kMeasuredFdId,
                                      pose::kStatusId,
                                      canopen::kHeartbeatBase + 16};
  for (std::uint32_t n = 1; n <= 7; ++n) {
    for (std::uint32_t base :
         {canopen::kEmcyBase, canopen::kTpdo1Base, canopen::kRpdo1Base, canopen::kHeartbeatBase}) {
      produced.insert(base + n);
    }
  }
  std::set<std::uint32_t> described;
  for (const auto& m : database().messages)
    described.insert(m.id);
  EXPECT_EQ(described, produced);
}

TEST(Dbc, ParseErrorsNameTheLine) {
  try {
    dbc::parse(
        "BO_ 256 Good: 8 Controller\n SG_ A : 0|8@1+ (1,0) [0|255] \"\" Robot\n SG_ B : 60|8@1+ (1,0) [0|1] "
        "\"\" X\n",
        "bad.dbc");
    FAIL() << "expected a DbcError";
  } catch (const dbc::DbcError& e) {
    EXPECT_STREQ(e.what(), "bad.dbc:3: signal B does not fit in 8 bytes");
  }
  EXPECT_THROW(dbc::parse(" SG_ A : 0|8@1+ (1,0) [0|255] \"\" Robot\n"), dbc::DbcError);
  EXPECT_THROW(dbc::parse("BO_ 1 A: 9 X\n"), dbc::DbcError);
}

std::string parse_error(const std::string& text) {
  return test::error_message<dbc::DbcError>([&] { dbc::parse(text, "x.dbc"); });
}

// Numbers a hand-edited or hostile file can hold: a start bit of 2³²−1 used to wrap start + length to 0 and
// "fit" (then the codec read far outside the frame); numbers beyond the integer or double range threw
// std::out_of_range without a line. Each is now a DbcError naming the line and the field.
TEST(Dbc, NumbersOutOfRangeAreErrorsNotWrapsOrStrayExceptions) {
  const std::string bo = "BO_ 256 M: 8 Controller\n";
  EXPECT_EQ(parse_error(bo + " SG_ A : 4294967295|1@1+ (1,0) [0|1] \"\" R\n"),
            "x.dbc:2: start bit 4294967295 out of range (at most 512)");
  EXPECT_EQ(parse_error(bo + " SG_ A : 0|99999999999999999999@1+ (1,0) [0|1] \"\" R\n"),
            "x.dbc:2: length 99999999999999999999 out of range (at most 64)");
  EXPECT_EQ(parse_error(bo + " SG_ A : 504|8@1+ (1,0) [0|1] \"\" R\n"),
            "x.dbc:2: signal A does not fit in 8 bytes");
  EXPECT_EQ(parse_error(bo + " SG_ A : 0|8@1+ (1e999,0) [0|1] \"\" R\n"),
            "x.dbc:2: factor '1e999' is not a finite number");
  EXPECT_EQ(parse_error(bo + " SG_ A : 0|8@1+ (e,0) [0|1] \"\" R\n"),
            "x.dbc:2: factor 'e' is not a finite number");
  EXPECT_EQ(parse_error("BO_ 99999999999 M: 8 C\n"),
            "x.dbc:1: message id 99999999999 out of range (at most 4294967295)");
  EXPECT_EQ(parse_error(bo + "BA_ \"VFrameFormat\" BO_ 256 99999999999;\n"),
            "x.dbc:2: frame format 99999999999 out of range (at most 4294967295)");
}

}  // namespace
}  // namespace ildvs::bus
