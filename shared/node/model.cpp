#include "node/model.hpp"

#include <zlib.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "fileio/atomic_file.hpp"

namespace ildvs::node {
namespace {

constexpr std::array<char, 8> kMagic{'I', 'L', 'D', 'V', 'S', 'N', 'O', 'D'};
constexpr std::size_t kPreambleBytes = 8 + 4 + 8;  // magic, version, total byte count
constexpr std::uint32_t kActivationReluLinearOutput = 1;
constexpr std::uint32_t kMaxWidth = 4096;
constexpr std::uint32_t kMaxLayers = 16;
constexpr std::uint32_t kMaxDemoGoals = 1024;
constexpr std::uint32_t kMaxDatasetName = 4096;

static_assert(std::endian::native == std::endian::little, "the model codec assumes a little-endian host");

class Writer {
 public:
  template <typename T>
  void put(T v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void u32(std::uint32_t v) { put(v); }
  void u64(std::uint64_t v) { put(v); }
  void f64(double v) { put(v); }
  void quat(const Eigen::Quaterniond& q) { f64(q.w()), f64(q.x()), f64(q.y()), f64(q.z()); }
  std::vector<std::uint8_t> bytes;
};

class Reader {
 public:
  Reader(std::span<const std::uint8_t> b, const std::string& source) : bytes_(b), source_(source) {}

  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::uint32_t u32(const char* what) { return get<std::uint32_t>(what); }
  std::uint64_t u64(const char* what) { return get<std::uint64_t>(what); }
  double f64(const char* what) {
    const double v = get<double>(what);
    if (!std::isfinite(v)) fail(std::string(what) + " is not finite");
    return v;
  }
  Eigen::Quaterniond unit_quat(const char* what) {
    const double w = f64(what), x = f64(what), y = f64(what), z = f64(what);
    const Eigen::Quaterniond q(w, x, y, z);
    if (std::abs(q.norm() - 1.0) > 1e-6)
      fail(std::string(what) + " is not a unit quaternion (norm " + std::to_string(q.norm()) + ")");
    return q;
  }
  // A bound: finite or ±infinity (unbounded), never NaN.
  double bound(const char* what) {
    const double v = get<double>(what);
    if (std::isnan(v)) fail(std::string(what) + " is NaN");
    return v;
  }
  double positive(const char* what) {
    const double v = f64(what);
    if (!(v > 0.0)) fail(std::string(what) + " must be positive, got " + std::to_string(v));
    return v;
  }
  std::string text(const char* what, std::uint32_t max_length) {
    const std::uint32_t n = u32(what);
    if (n > max_length) fail(std::string("sizes: ") + what + " claims " + std::to_string(n) + " bytes");
    need(n, what);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::size_t position() const { return pos_; }

  [[noreturn]] void fail(const std::string& what) const { throw ModelFormatError(source_ + ": " + what); }

 private:
  void need(std::size_t n, const char* what) const {
    if (n > remaining()) {
      fail(std::string("sizes: ") + what + " runs past the end of the data (offset " + std::to_string(pos_) +
           ")");
    }
  }
  std::span<const std::uint8_t> bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

void check_encodable(const NodeModel& m) {
  const auto& sizes = m.network.sizes();
  if (sizes.size() < 2 || sizes.size() > kMaxLayers + 1 || sizes.front() != kStateSize ||
      sizes.back() != kStateSize) {
    throw std::invalid_argument("model network must map " + std::to_string(kStateSize) + " to " +
                                std::to_string(kStateSize) + " values, has widths " + describe_sizes(sizes));
  }
  if (m.demo_samples < 2) throw std::invalid_argument("model needs at least 2 demonstration samples");
  if (m.training.dataset.size() > kMaxDatasetName) throw std::invalid_argument("dataset name too long");
  if (m.training.demo_goals.size() > kMaxDemoGoals) throw std::invalid_argument("too many demo goals");
  const StateEnvelope& e = m.envelope;
  for (int i = 0; i < kStateSize; ++i) {
    if (std::isnan(e.lower[i]) || std::isnan(e.upper[i]) || !(e.lower[i] <= e.upper[i]) ||
        !std::isfinite(e.margin[i]) || !(e.margin[i] > 0.0)) {
      throw std::invalid_argument("model envelope dimension " + std::to_string(i) +
                                  ": needs lower <= upper and a positive finite margin");
    }
  }
}

void write_envelope(Writer& w, const StateEnvelope& e) {
  for (const StateVector* v : {&e.lower, &e.upper, &e.margin}) {
    for (int i = 0; i < kStateSize; ++i)
      w.f64((*v)[i]);
  }
}

StateEnvelope read_envelope(Reader& r) {
  StateEnvelope e;
  for (int i = 0; i < kStateSize; ++i)
    e.lower[i] = r.bound("envelope lower bound");
  for (int i = 0; i < kStateSize; ++i)
    e.upper[i] = r.bound("envelope upper bound");
  for (int i = 0; i < kStateSize; ++i)
    e.margin[i] = r.positive("envelope margin");
  for (int i = 0; i < kStateSize; ++i) {
    if (!(e.lower[i] <= e.upper[i]) || e.lower[i] == std::numeric_limits<double>::infinity() ||
        e.upper[i] == -std::numeric_limits<double>::infinity()) {
      r.fail("envelope dimension " + std::to_string(i) + ": lower bound " + std::to_string(e.lower[i]) +
             " is not below upper bound " + std::to_string(e.upper[i]));
    }
  }
  return e;
}

}  // namespace

std::string to_string(OdeMethod m) {
  return m == OdeMethod::euler ? "euler" : "rk4";
}
std::string to_string(GoalMode m) {
  return m == GoalMode::task_mean ? "mean" : "per-demo";
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
  return static_cast<std::uint32_t>(::crc32_z(0UL, bytes.data(), bytes.size()));
}

std::vector<std::uint8_t> encode_model(const NodeModel& m) {
  check_encodable(m);
  Writer w;
  for (const char c : kMagic)
    w.put(c);
  w.u32(kModelFormatVersion);
  w.u64(0);  // total byte count, patched below
  w.u32(kStateSize);
  const auto& sizes = m.network.sizes();
  w.u32(static_cast<std::uint32_t>(sizes.size()));
  for (const int s : sizes)
    w.u32(static_cast<std::uint32_t>(s));
  w.u32(kActivationReluLinearOutput);
  w.u32(static_cast<std::uint32_t>(m.method));
  w.f64(m.feature_scale);
  w.f64(m.state.position_scale);
  w.f64(m.state.orientation_scale);
  w.f64(m.image_width);
  w.f64(m.image_height);
  w.f64(m.demo_rate_hz);
  w.u32(m.demo_samples);
  w.quat(m.state.goal);
  w.f64(m.desired_box_px.u_min), w.f64(m.desired_box_px.v_min), w.f64(m.desired_box_px.u_max),
      w.f64(m.desired_box_px.v_max);
  write_envelope(w, m.envelope);
  const auto& t = m.training;
  w.u32(static_cast<std::uint32_t>(t.goal_mode));
  w.u32(static_cast<std::uint32_t>(t.demo_goals.size()));
  for (const auto& q : t.demo_goals)
    w.quat(q);
  w.u64(t.seed);
  w.u64(t.iterations);
  w.u32(t.segment_length);
  w.u32(t.threads);
  w.f64(t.learning_rate);
  w.f64(t.lr_decay);
  w.f64(t.noise_features);
  w.f64(t.noise_position_cm);
  w.f64(t.noise_orientation_deg);
  w.u32(t.goal_hold);
  w.f64(t.initial_loss);
  w.f64(t.final_loss);
  w.u32(static_cast<std::uint32_t>(t.dataset.size()));
  w.bytes.insert(w.bytes.end(), t.dataset.begin(), t.dataset.end());
  w.u64(m.network.size());
  for (const float v : m.network.values())
    w.put(v);
  const std::uint64_t total = w.bytes.size() + sizeof(std::uint32_t);
  std::memcpy(w.bytes.data() + 12, &total, sizeof total);
  w.u32(crc32(w.bytes));
  return std::move(w.bytes);
}

NodeModel decode_model(std::span<const std::uint8_t> bytes, const std::string& source) {
  Reader r(bytes, source);
  const std::size_t magic_len = std::min(bytes.size(), kMagic.size());
  if (magic_len > 0 &&
      std::memcmp(bytes.data(), kMagic.data(), magic_len) != 0) {  // (an empty span's data() may be null)
    r.fail("bad magic: not an ildvs NODE model file");
  }
  if (bytes.size() < kPreambleBytes) {
    r.fail("truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the " +
           std::to_string(kPreambleBytes) + "-byte preamble");
  }
  for (std::size_t i = 0; i < kMagic.size(); ++i)
    r.get<char>("magic");
  const std::uint32_t version = r.u32("version");
  if (version == 1) {
    r.fail(
        "version 1 model file: it has no demonstration envelope (added in version 2, which this build "
        "reads); retrain it with `ildvs train` to get a version 2 file");
  }
  if (version != kModelFormatVersion) {
    r.fail("unsupported version " + std::to_string(version) + " (this build reads version " +
           std::to_string(kModelFormatVersion) + ")");
  }
  const std::uint64_t total = r.u64("byte count");
  if (total > bytes.size()) {
    r.fail("truncated: " + std::to_string(bytes.size()) + " of " + std::to_string(total) + " bytes");
  }
  if (total < bytes.size()) {
    r.fail("sizes: " + std::to_string(bytes.size() - total) + " bytes after the declared end (" +
           std::to_string(total) + " bytes)");
  }
  if (total < kPreambleBytes + sizeof(std::uint32_t))
    r.fail("sizes: declared byte count " + std::to_string(total));
  std::uint32_t stored_crc;
  std::memcpy(&stored_crc, bytes.data() + bytes.size() - 4, 4);
  const std::uint32_t computed_crc = crc32(bytes.first(bytes.size() - 4));
  if (stored_crc != computed_crc) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "checksum mismatch: stored CRC-32 0x%08x, computed 0x%08x", stored_crc,
                  computed_crc);
    r.fail(buf);
  }

  NodeModel m;
  const std::uint32_t state_size = r.u32("state size");
  if (state_size != kStateSize) {
    r.fail("sizes: state size " + std::to_string(state_size) + ", expected " + std::to_string(kStateSize));
  }
  const std::uint32_t width_count = r.u32("layer width count");
  if (width_count < 2 || width_count > kMaxLayers + 1) {
    r.fail("sizes: " + std::to_string(width_count) + " layer widths (2 to " + std::to_string(kMaxLayers + 1) +
           ")");
  }
  std::vector<int> sizes;
  for (std::uint32_t i = 0; i < width_count; ++i) {
    const std::uint32_t s = r.u32("layer width");
    if (s < 1 || s > kMaxWidth) r.fail("sizes: layer width " + std::to_string(s) + " out of [1, 4096]");
    sizes.push_back(static_cast<int>(s));
  }
  if (sizes.front() != kStateSize || sizes.back() != kStateSize) {
    r.fail("sizes: network " + describe_sizes(sizes) + " does not map the state to its rate (" +
           std::to_string(kStateSize) + " in and out)");
  }
  if (const std::uint32_t a = r.u32("activation"); a != kActivationReluLinearOutput) {
    r.fail("unknown activation code " + std::to_string(a) + " (1: ReLU hidden, linear output)");
  }
  const std::uint32_t method = r.u32("integration method");
  if (method > 1) r.fail("unknown integration method code " + std::to_string(method));
  m.method = static_cast<OdeMethod>(method);
  m.feature_scale = r.positive("feature scale");
  if (m.feature_scale != 100.0) {
    r.fail("feature scale " + std::to_string(m.feature_scale) +
           " (run-time NODE features are 100·box/image)");
  }
  m.state.position_scale = r.positive("position scale");
  m.state.orientation_scale = r.positive("orientation scale");
  m.image_width = r.positive("image width");
  m.image_height = r.positive("image height");
  m.demo_rate_hz = r.positive("demonstration rate");
  m.demo_samples = r.u32("demonstration samples");
  if (m.demo_samples < 2) r.fail("sizes: " + std::to_string(m.demo_samples) + " demonstration samples");
  m.state.goal = r.unit_quat("goal orientation");
  const double u0 = r.f64("desired box"), v0 = r.f64("desired box"), u1 = r.f64("desired box"),
               v1 = r.f64("desired box");
  m.desired_box_px = {u0, v0, u1, v1};
  if (!is_valid(m.desired_box_px)) r.fail("desired box is empty or inverted");
  m.envelope = read_envelope(r);

  auto& t = m.training;
  const std::uint32_t goal_mode = r.u32("goal mode");
  if (goal_mode > 1) r.fail("unknown goal mode code " + std::to_string(goal_mode));
  t.goal_mode = static_cast<GoalMode>(goal_mode);
  const std::uint32_t goal_count = r.u32("demo goal count");
  if (goal_count > kMaxDemoGoals) r.fail("sizes: " + std::to_string(goal_count) + " demo goals");
  for (std::uint32_t i = 0; i < goal_count; ++i)
    t.demo_goals.push_back(r.unit_quat("demo goal"));
  t.seed = r.u64("seed");
  t.iterations = r.u64("iterations");
  t.segment_length = r.u32("segment length");
  t.threads = r.u32("threads");
  t.learning_rate = r.f64("learning rate");
  t.lr_decay = r.f64("learning rate decay");
  if (t.lr_decay < 0.0 || t.lr_decay > 1.0) r.fail("learning rate decay share must be in [0, 1]");
  t.noise_features = r.f64("feature noise");
  t.noise_position_cm = r.f64("position noise");
  t.noise_orientation_deg = r.f64("orientation noise");
  if (t.noise_features < 0.0 || t.noise_position_cm < 0.0 || t.noise_orientation_deg < 0.0)
    r.fail("start noise amplitudes must not be negative");
  t.goal_hold = r.u32("goal hold");
  t.initial_loss = r.f64("initial loss");
  t.final_loss = r.f64("final loss");
  t.dataset = r.text("dataset name", kMaxDatasetName);

  // Sizes are checked against the file before the network is allocated: the widths alone could ask for
  // 16 x 4096² floats (1 GiB) from a file of a few bytes.
  std::uint64_t expected = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l)
    expected += static_cast<std::uint64_t>(sizes[l]) * static_cast<std::uint64_t>(sizes[l + 1]) +
                static_cast<std::uint64_t>(sizes[l + 1]);
  const std::uint64_t count = r.u64("parameter count");
  if (count != expected) {
    r.fail("sizes: " + std::to_string(count) + " parameters stored, network " + describe_sizes(sizes) +
           " has " + std::to_string(expected));
  }
  if (r.remaining() != count * sizeof(float) + sizeof(std::uint32_t)) {
    r.fail("sizes: " + std::to_string(r.remaining()) + " bytes left for " + std::to_string(count) +
           " float32 parameters and the checksum");
  }
  m.network = MlpParams<float>(sizes);
  for (std::uint64_t i = 0; i < count; ++i) {
    const float v = r.get<float>("parameters");
    if (!std::isfinite(v)) r.fail("parameter " + std::to_string(i) + " is not finite");
    m.network.data()[i] = v;
  }
  return m;
}

void save_model(const NodeModel& model, const std::string& path) {
  const auto bytes = encode_model(model);
  // Whole or not at all: a crash or a full disk mid-write must leave the previous model loadable.
  try {
    fileio::write_file_atomically(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("cannot write model file: ") + e.what());
  }
}

NodeModel load_model(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFormatError(path + ": cannot open model file");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  if (in.bad()) throw ModelFormatError(path + ": read error");
  return decode_model(bytes, path);
}

std::string describe_envelope(const StateEnvelope& e) {
  if (!e.bounded()) return "envelope: unbounded (no demonstrations behind this model)";
  std::ostringstream s;
  s.precision(3);
  s << "envelope (demonstrations' range, then margin):";
  const char* names[] = {"f", "p [cm]", "r"};
  const int offsets[] = {kFeatureOffset, kPositionOffset, kOrientationOffset, kStateSize};
  for (int b = 0; b < 3; ++b) {
    s << (b ? ";" : "") << " " << names[b];
    for (int i = offsets[b]; i < offsets[b + 1]; ++i)
      s << " [" << e.lower[i] << ", " << e.upper[i] << "]";
    // Margins are set per block by the trainer; list them one by one only if they differ.
    const auto margins = e.margin.segment(offsets[b], offsets[b + 1] - offsets[b]);
    if (margins.minCoeff() == margins.maxCoeff()) {
      s << " +" << margins[0];
    } else {
      for (Eigen::Index i = 0; i < margins.size(); ++i)
        s << (i ? "/" : " +") << margins[i];
    }
  }
  return s.str();
}

std::string describe(const NodeModel& m) {
  std::ostringstream s;
  const auto& t = m.training;
  const auto& q = m.state.goal;
  s << "network " << describe_sizes(m.network.sizes()) << " (ReLU, " << m.network.size() << " parameters), "
    << to_string(m.method) << " steps of dtau = 1/" << (m.demo_samples - 1) << "\n"
    << "time: " << m.demo_samples << " samples at " << m.demo_rate_hz
    << " Hz (dtau/dt = " << m.tau_per_second() << " 1/s); image " << m.image_width << "x" << m.image_height
    << " px\n"
    << "goal q_g (w x y z) " << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << " ("
    << to_string(t.goal_mode) << "); desired box [" << m.desired_box_px.u_min << ", "
    << m.desired_box_px.v_min << ", " << m.desired_box_px.u_max << ", " << m.desired_box_px.v_max << "] px\n"
    << "trained on '" << t.dataset << "': " << t.iterations << " iterations, segment " << t.segment_length
    << ", lr " << t.learning_rate << " (decay over the last " << t.lr_decay << "), start noise "
    << t.noise_features << " f, " << t.noise_position_cm << " cm, " << t.noise_orientation_deg
    << " deg, goal hold " << t.goal_hold << ", seed " << t.seed << ", " << t.threads
    << " thread(s); mean segment loss " << t.initial_loss << " -> " << t.final_loss << "\n"
    << describe_envelope(m.envelope);
  return s.str();
}

}  // namespace ildvs::node
