// The NODE model file: a bit-exact round trip, and every kind of damage rejected with a message that says
// which.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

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
  try {
    decode_model(b, "m.node");
  } catch (const ModelFormatError& e) {
    return e.what();
  }
  return "";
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
  return m;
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
  b[8] = 2;
  EXPECT_NE(decode_error(b).find("unsupported version 2"), std::string::npos) << decode_error(b);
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
