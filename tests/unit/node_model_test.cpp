// The NODE model file: a bit-exact round trip, and every kind of damage rejected with a message that says
// which.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "error_message.hpp"
#include "node/model.hpp"
#include "node_test_model.hpp"

namespace ildvs::node {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Re-seals bytes whose content was edited on purpose, so the check under test is not pre-empted by the
// checksum.
void reseal(Bytes& b) {
  const std::uint32_t crc = crc32(std::span<const std::uint8_t>(b).first(b.size() - 4));
  std::memcpy(b.data() + b.size() - 4, &crc, 4);
}

std::string decode_error(const Bytes& b) {
  return test::error_message<ModelFormatError>([&] { decode_model(b, "m.node"); }, "");
}

NodeModel sample_model() {
  NodeModel m = testing::make_test_model(3);
  m.method = OdeMethod::rk4;
  m.training.goal_mode = GoalMode::per_demo;
  m.training.demo_goals = {Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5), Eigen::Quaterniond::Identity()};
  m.training.learning_rate = 5e-4;
  m.training.initial_loss = 1234.5;
  m.training.final_loss = 0.1 + 0.2;  // not exactly representable: checks doubles travel bit for bit
  m.training.segment_length = 30;
  m.training.threads = 2;
  m.demo_rate_hz = 40.0;
  m.demo_samples = 500;
  m.training.noise_features = 4.0;
  m.training.noise_position_cm = 1.5;
  m.training.noise_orientation_deg = 3.0;
  m.training.goal_hold = 20;
  m.envelope.lower << 10, 20, 30, 40, 30.0, -50.0, 5.0, -20, -10, -5;
  m.envelope.upper << 60, 70, 90, 95, 60.0, -0.5, 55.0, 10, 75, 20;
  m.envelope.margin << 25, 25, 25, 25, 10, 10, 10, 17.45, 17.45, 17.45;
  m.envelope.upper[9] += 0.1 + 0.2;  // not exactly representable either
  return m;
}

// Offset of the envelope in the file: everything before it has a fixed size for a given network depth
// (docs/node.md, version 2 layout).
std::size_t envelope_offset(const NodeModel& m) {
  const std::size_t widths = m.network.sizes().size();
  return 8 + 4 + 8 + 4 + 4 + 4 * widths + 4 + 4 + 3 * 8 + 2 * 8 + 8 + 4 + 4 * 8 + 4 * 8;
}

TEST(NodeModelFile, RoundTripIsBitExact) {
  const NodeModel m = sample_model();
  const Bytes bytes = encode_model(m);
  const NodeModel back = decode_model(bytes, "memory");
  EXPECT_EQ(encode_model(back), bytes);
  ASSERT_EQ(back.network.sizes(), m.network.sizes());
  EXPECT_EQ(std::memcmp(back.network.data(), m.network.data(), m.network.size() * sizeof(float)), 0);
  EXPECT_EQ(back.method, OdeMethod::rk4);
  EXPECT_EQ(back.training.goal_mode, GoalMode::per_demo);
  ASSERT_EQ(back.training.demo_goals.size(), 2u);
  EXPECT_EQ(back.training.demo_goals[0].coeffs(), m.training.demo_goals[0].coeffs());
  EXPECT_EQ(back.training.final_loss, m.training.final_loss);
  EXPECT_EQ(back.state.goal.coeffs(), m.state.goal.coeffs());
  EXPECT_EQ(back.desired_box_px.u_max, m.desired_box_px.u_max);
  EXPECT_EQ(back.training.dataset, "synthetic");
  EXPECT_EQ(back.tau_per_second(), 40.0 / 499.0);
  EXPECT_EQ(back.envelope.lower, m.envelope.lower);
  EXPECT_EQ(back.envelope.upper, m.envelope.upper);
  EXPECT_EQ(back.envelope.margin, m.envelope.margin);
  EXPECT_EQ(back.training.noise_position_cm, 1.5);
  EXPECT_EQ(back.training.noise_orientation_deg, 3.0);
  EXPECT_EQ(back.training.goal_hold, 20u);
}

TEST(NodeModelFile, EnvelopeSitsWhereTheLayoutSaysAndIsChecked) {
  const NodeModel m = sample_model();
  const Bytes good = encode_model(m);
  const std::size_t at = envelope_offset(m);
  double first_lower, last_margin;
  std::memcpy(&first_lower, good.data() + at, 8);
  std::memcpy(&last_margin, good.data() + at + 29 * 8, 8);
  EXPECT_EQ(first_lower, 10.0);
  EXPECT_EQ(last_margin, 17.45);
  auto with = [&](std::size_t index, double v) {  // envelope value `index` of 30 (lower, upper, margin)
    Bytes b = good;
    std::memcpy(b.data() + at + 8 * index, &v, 8);
    reseal(b);
    return decode_error(b);
  };
  EXPECT_NE(with(3, 96.0).find("envelope dimension 3: lower bound"), std::string::npos) << with(3, 96.0);
  EXPECT_NE(with(25, 0.0).find("envelope margin must be positive"), std::string::npos) << with(25, 0.0);
  EXPECT_NE(with(12, std::numeric_limits<double>::quiet_NaN()).find("envelope upper bound is NaN"),
            std::string::npos);
  EXPECT_NE(with(29, std::numeric_limits<double>::infinity()).find("envelope margin is not finite"),
            std::string::npos);
  // Unbounded dimensions (hand-built models) travel as infinities.
  const double inf = std::numeric_limits<double>::infinity();
  Bytes b = good;
  const double lower_inf = -inf, upper_inf = inf;
  std::memcpy(b.data() + at, &lower_inf, 8);
  std::memcpy(b.data() + at + 8 * 10, &upper_inf, 8);
  reseal(b);
  const NodeModel back = decode_model(b, "m.node");
  EXPECT_EQ(back.envelope.lower[0], -inf);
  EXPECT_EQ(back.envelope.upper[0], inf);
  EXPECT_FALSE(back.envelope.bounded());
  EXPECT_NE(with(0, inf).find("envelope dimension 0"), std::string::npos) << with(0, inf);
}

TEST(NodeModelFile, UnboundedEnvelopeOfAHandBuiltModelRoundTrips) {
  NodeModel m = sample_model();
  m.envelope = StateEnvelope{};
  const NodeModel back = decode_model(encode_model(m), "memory");
  EXPECT_FALSE(back.envelope.bounded());
  EXPECT_EQ(check_envelope(back.envelope, StateVector::Constant(1e9)).weight, 1.0);
  EXPECT_NE(describe(back).find("envelope: unbounded"), std::string::npos) << describe(back);
}

TEST(NodeModelFile, InvalidEnvelopeIsNotEncoded) {
  NodeModel m = sample_model();
  m.envelope.margin[4] = 0.0;
  EXPECT_THROW(encode_model(m), std::invalid_argument);
  m = sample_model();
  m.envelope.lower[2] = m.envelope.upper[2] + 1.0;
  EXPECT_THROW(encode_model(m), std::invalid_argument);
}

TEST(NodeModelFile, FileRoundTrip) {
  const auto path = std::filesystem::temp_directory_path() / "ildvs_test_model.node";
  const NodeModel m = sample_model();
  save_model(m, path.string());
  EXPECT_EQ(encode_model(load_model(path.string())), encode_model(m));
  std::filesystem::remove(path);
}

TEST(NodeModelFile, MissingFileNamesThePath) {
  try {
    load_model("/nonexistent/dir/model.node");
    FAIL() << "expected ModelFormatError";
  } catch (const ModelFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/model.node"), std::string::npos) << e.what();
  }
}

TEST(NodeModelFile, TruncatedFilesAreRejected) {
  const Bytes full = encode_model(sample_model());
  for (const std::size_t n : {std::size_t{0}, std::size_t{5}, std::size_t{19}, std::size_t{20},
                              std::size_t{200}, full.size() / 2, full.size() - 1}) {
    const Bytes cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
    const std::string msg = decode_error(cut);
    EXPECT_NE(msg.find("truncated"), std::string::npos) << n << " bytes: '" << msg << "'";
    EXPECT_EQ(msg.rfind("m.node: ", 0), 0u) << msg;
  }
}

TEST(NodeModelFile, WrongMagicIsRejected) {
  Bytes b = encode_model(sample_model());
  b[0] = 'X';
  EXPECT_NE(decode_error(b).find("bad magic"), std::string::npos) << decode_error(b);
  const Bytes text{'h', 'e', 'l', 'l', 'o'};
  EXPECT_NE(decode_error(text).find("bad magic"), std::string::npos);
}

TEST(NodeModelFile, WrongVersionIsRejected) {
  Bytes b = encode_model(sample_model());
  b[8] = 3;
  EXPECT_NE(decode_error(b).find("unsupported version 3 (this build reads version 2)"), std::string::npos)
      << decode_error(b);
}

// A version 1 file (issue 3's format, before the envelope) is refused with what to do about it. The bytes
// after the preamble do not matter: the version is checked first.
TEST(NodeModelFile, VersionOneFilesAreRefusedWithTheAdviceToRetrain) {
  Bytes b = encode_model(sample_model());
  b[8] = 1;
  const std::string msg = decode_error(b);
  EXPECT_EQ(msg.rfind("m.node: version 1 model file", 0), 0u) << msg;
  EXPECT_NE(msg.find("no demonstration envelope"), std::string::npos) << msg;
  EXPECT_NE(msg.find("retrain it with `ildvs train`"), std::string::npos) << msg;
}

TEST(NodeModelFile, ChecksumMismatchIsRejected) {
  Bytes b = encode_model(sample_model());
  b[b.size() - 100] ^= 0x01;  // one bit of one weight
  EXPECT_NE(decode_error(b).find("checksum mismatch"), std::string::npos) << decode_error(b);
}

TEST(NodeModelFile, TrailingBytesAreRejected) {
  Bytes b = encode_model(sample_model());
  b.push_back(0);
  EXPECT_NE(decode_error(b).find("after the declared end"), std::string::npos) << decode_error(b);
}

TEST(NodeModelFile, WrongSizesAreRejectedEvenWithAValidChecksum) {
  const Bytes good = encode_model(sample_model());
  // Layout: preamble (20 bytes), state size (u32 at 20), width count (u32 at 24), widths (u32 from 28).
  {
    Bytes b = good;
    b[20] = 11;  // state size
    reseal(b);
    EXPECT_NE(decode_error(b).find("sizes: state size 11"), std::string::npos) << decode_error(b);
  }
  {
    Bytes b = good;
    b[32] = 33;  // first hidden width 32 → 33: the stored parameters no longer fit
    reseal(b);
    EXPECT_NE(decode_error(b).find("sizes:"), std::string::npos) << decode_error(b);
  }
  {
    Bytes b = good;
    b[28] = 9;  // input width 10 → 9
    reseal(b);
    EXPECT_NE(decode_error(b).find("does not map the state"), std::string::npos) << decode_error(b);
  }
  {
    Bytes b = good;
    b[24] = 200;  // width count
    reseal(b);
    EXPECT_NE(decode_error(b).find("sizes: 200 layer widths"), std::string::npos) << decode_error(b);
  }
}

// Widths of 4096 declared by a small file: the sizes are compared with the file before the network is
// allocated (for 16 layers of 4096 that would be 1 GiB of floats for a few hundred bytes).
TEST(NodeModelFile, HugeDeclaredWidthsAreRejectedFromTheSizesAlone) {
  Bytes b = encode_model(sample_model());
  const std::uint32_t widths = b[24];
  for (std::uint32_t i = 1; i + 1 < widths; ++i) {
    const std::uint32_t wide = 4096;
    std::memcpy(b.data() + 28 + 4 * i, &wide, 4);
  }
  reseal(b);
  const std::string msg = decode_error(b);
  EXPECT_NE(msg.find("parameters stored, network 10-4096-"), std::string::npos) << msg;
}

// A write that fails half-way (here the file-size limit, as a full disk would) leaves the previous model
// whole and loadable, and no temporary behind.
TEST(NodeModelFile, AFailedSaveLeavesThePreviousModelWhole) {
  const auto dir = std::filesystem::temp_directory_path() / ("ildvs_model_save_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "model.node").string();
  const NodeModel old_model = sample_model();
  save_model(old_model, path);
  NodeModel bigger = testing::make_test_model(3, 64, 0.3);
  rlimit before{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &before), 0);
  std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead of killing the process
  rlimit small = before;
  small.rlim_cur = 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  try {
    save_model(bigger, path);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &before), 0);
  EXPECT_NE(error.find("cannot write model file: " + path + ": cannot write"), std::string::npos) << error;
  EXPECT_EQ(encode_model(load_model(path)), encode_model(old_model));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()),
            1);
  save_model(bigger, path);  // and with room it replaces the old one
  EXPECT_EQ(encode_model(load_model(path)), encode_model(bigger));
  std::filesystem::remove_all(dir);
}

TEST(NodeModelFile, NonFiniteParameterIsRejected) {
  Bytes b = encode_model(sample_model());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(b.data() + b.size() - 4 - sizeof(float), &nan, sizeof nan);  // the last parameter
  reseal(b);
  EXPECT_NE(decode_error(b).find("is not finite"), std::string::npos) << decode_error(b);
}

TEST(NodeModelFile, InconsistentModelIsNotEncoded) {
  NodeModel m = sample_model();
  m.network = MlpParams<float>({10, 8, 9});
  EXPECT_THROW(encode_model(m), std::invalid_argument);
}

TEST(NodeModelFile, Crc32MatchesTheStandardCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}), 0xCBF43926U);
}

}  // namespace
}  // namespace ildvs::node
