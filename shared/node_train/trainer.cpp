#include "node_train/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "core/rng.hpp"
#include "node_train/adam.hpp"
#include "node_train/fork_join.hpp"
#include "node_train/segment_loss.hpp"

namespace ildvs::node_train {
namespace {

using Trajectory = SegmentLoss<float>::Trajectory;

std::vector<int> network_sizes(const TrainOptions& o) {
  std::vector<int> sizes{node::kStateSize};
  sizes.insert(sizes.end(), o.hidden.begin(), o.hidden.end());
  sizes.push_back(node::kStateSize);
  return sizes;
}

void check_options(const TrainingData& data, const TrainOptions& o) {
  if (data.demos.empty()) throw std::invalid_argument("no demonstrations to train on");
  if (o.segment_length < 2 || o.segment_length > data.samples()) {
    throw std::invalid_argument("segment length " + std::to_string(o.segment_length) + " must be in [2, " +
                                std::to_string(data.samples()) + "]");
  }
  if (o.threads < 1) throw std::invalid_argument("threads must be at least 1");
  for (const double a : {o.start_noise.features, o.start_noise.position_cm, o.start_noise.orientation_deg}) {
    if (!(a >= 0.0) || !std::isfinite(a)) throw std::invalid_argument("start noise must be finite and >= 0");
  }
  if (!(o.lr_decay >= 0.0) || !(o.lr_decay <= 1.0)) throw std::invalid_argument("lr decay must be in [0, 1]");
  if (o.goal_hold < 0 || o.goal_hold > 100000)
    throw std::invalid_argument("goal hold must be in [0, 100000]");
  if (!(o.learning_rate > 0) || !std::isfinite(o.learning_rate)) {
    throw std::invalid_argument("learning rate must be positive");
  }
  for (const int w : o.hidden) {
    if (w < 1 || w > 4096) throw std::invalid_argument("hidden widths must be in [1, 4096]");
  }
}

// Thread i of n takes demonstrations [first(i), first(i + 1)).
int first_demo(int i, int n, int demos) {
  return i * demos / n;
}

// The demonstrations in float, each followed by `hold` copies of its final sample.
std::vector<Trajectory> float_demos(const TrainingData& data, int hold = 0) {
  std::vector<Trajectory> out;
  for (const auto& d : data.demos) {
    Trajectory t(node::kStateSize, d.cols() + hold);
    t.leftCols(d.cols()) = d.cast<float>();
    for (int k = 0; k < hold; ++k)
      t.col(d.cols() + k) = d.col(d.cols() - 1).cast<float>();
    out.push_back(std::move(t));
  }
  return out;
}

// The largest offset of each state dimension (state units) for the start noise.
Eigen::Matrix<float, node::kStateSize, 1> noise_amplitudes(const StartNoise& n, const node::StateMap& map) {
  Eigen::Matrix<float, node::kStateSize, 1> a;
  a.segment<4>(node::kFeatureOffset).setConstant(static_cast<float>(n.features));
  a.segment<3>(node::kPositionOffset)
      .setConstant(static_cast<float>(map.position_scale * n.position_cm / 100.0));
  a.segment<3>(node::kOrientationOffset)
      .setConstant(
          static_cast<float>(map.orientation_scale * 0.5 * n.orientation_deg * std::numbers::pi / 180.0));
  return a;
}

// 1, then linearly down to 0 over the last lr_decay share of the iterations (iteration `it` counts from 0).
double learning_rate_scale(const TrainOptions& o, std::uint64_t it) {
  const double n = static_cast<double>(o.iterations);
  const double decay_start = n * (1.0 - o.lr_decay);
  const double at = static_cast<double>(it);
  if (o.lr_decay <= 0.0 || at < decay_start) return 1.0;
  return (n - at) / (n - decay_start);
}

}  // namespace

node::MlpParams<float> initial_network(const TrainOptions& o) {
  node::MlpParams<float> p(network_sizes(o));
  Rng rng(o.seed);
  for (int l = 0; l < p.layer_count(); ++l) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(p.sizes()[l]));
    auto w = p.weight(l);
    for (Eigen::Index i = 0; i < w.size(); ++i)
      w.data()[i] = static_cast<float>(rng.uniform(-bound, bound));
    auto b = p.bias(l);
    for (Eigen::Index i = 0; i < b.size(); ++i)
      b[i] = static_cast<float>(rng.uniform(-bound, bound));
  }
  return p;
}

double mean_segment_loss(const node::MlpParams<float>& network, const TrainingData& data, int segment_length,
                         node::OdeMethod method, int threads) {
  const std::vector<Trajectory> demos = float_demos(data);
  std::vector<const Trajectory*> all;
  for (const auto& d : demos)
    all.push_back(&d);
  const int starts = data.samples() - segment_length + 1;
  if (starts < 1) throw std::invalid_argument("segment longer than the demonstrations");
  const int n = std::clamp(threads, 1, starts);
  const float h = static_cast<float>(1.0 / (data.samples() - 1));
  std::vector<double> sums(static_cast<std::size_t>(n), 0.0);
  ForkJoin pool(n);
  pool.run([&](int i) {
    SegmentLoss<float> loss(network.sizes(), data.demo_count(), segment_length, method);
    for (int t0 = first_demo(i, n, starts); t0 < first_demo(i + 1, n, starts); ++t0) {
      sums[static_cast<std::size_t>(i)] += loss.evaluate(network, all, t0, h, nullptr);
    }
  });
  double total = 0.0;
  for (const double s : sums)
    total += s;
  return total / starts;
}

node::NodeModel make_model(const node::MlpParams<float>& network, const TrainingData& data,
                           const TrainOptions& o) {
  node::NodeModel m;
  m.network = network;
  m.method = o.method;
  m.state = data.map;
  m.image_width = data.options.image_width;
  m.image_height = data.options.image_height;
  m.demo_rate_hz = data.options.rate_hz;
  m.demo_samples = static_cast<std::uint32_t>(data.samples());
  m.desired_box_px = data.desired_box_px;
  m.envelope = demo_envelope(data, o.envelope);
  auto& t = m.training;
  t.dataset = std::filesystem::path(data.source).filename().string();
  t.goal_mode = data.options.goal_mode;
  if (t.goal_mode == node::GoalMode::per_demo) {
    for (const auto& map : data.demo_maps)
      t.demo_goals.push_back(map.goal);
  }
  t.seed = o.seed;
  t.iterations = o.iterations;
  t.segment_length = static_cast<std::uint32_t>(o.segment_length);
  t.threads = static_cast<std::uint32_t>(std::min(o.threads, data.demo_count()));
  t.learning_rate = o.learning_rate;
  t.lr_decay = o.lr_decay;
  t.noise_features = o.start_noise.features;
  t.noise_position_cm = o.start_noise.position_cm;
  t.noise_orientation_deg = o.start_noise.orientation_deg;
  t.goal_hold = static_cast<std::uint32_t>(o.goal_hold);
  return m;
}

TrainResult train(const TrainingData& data, const TrainOptions& o, const TrainProgress& progress) {
  check_options(data, o);
  const int threads = std::min(o.threads, data.demo_count());
  const int demo_count = data.demo_count();
  const std::vector<Trajectory> demos = float_demos(data, o.goal_hold);
  node::MlpParams<float> params = initial_network(o);

  struct Worker {
    SegmentLoss<float> loss;
    node::MlpParams<float> gradient;
    std::vector<const Trajectory*> demos;
    SegmentLoss<float>::Matrix offsets;  // start noise of its demonstrations
    float value = 0.0f;
  };
  std::vector<Worker> workers;
  for (int i = 0; i < threads; ++i) {
    const int lo = first_demo(i, threads, demo_count), hi = first_demo(i + 1, threads, demo_count);
    Worker w{SegmentLoss<float>(params.sizes(), hi - lo, o.segment_length, o.method),
             node::MlpParams<float>(params.sizes()),
             {},
             SegmentLoss<float>::Matrix::Zero(node::kStateSize, hi - lo),
             0.0f};
    for (int d = lo; d < hi; ++d)
      w.demos.push_back(&demos[static_cast<std::size_t>(d)]);
    workers.push_back(std::move(w));
  }

  TrainResult result;
  result.model = make_model(params, data, o);
  result.model.training.initial_loss = mean_segment_loss(params, data, o.segment_length, o.method, threads);
  result.loss.reserve(o.iterations);

  ForkJoin pool(threads);
  Adam adam(params.size(), AdamOptions{o.learning_rate});
  Rng rng(o.seed ^ 0x5EED5EED5EED5EEDULL);  // starts: a stream apart from the initial weights
  // Start noise: a third stream, so the starts (and with zero noise, the whole run) are as without it.
  Rng noise_rng(o.seed ^ 0x0A15E0A15E0A15EULL);
  const bool noisy = o.start_noise.any();
  const Eigen::Matrix<float, node::kStateSize, 1> amplitude = noise_amplitudes(o.start_noise, data.map);
  const int starts = data.samples() + o.goal_hold - o.segment_length + 1;
  const float h = static_cast<float>(1.0 / (data.samples() - 1));
  const std::size_t n = params.size();
  float* const theta = params.data();
  const auto t_start = std::chrono::steady_clock::now();
  for (std::uint64_t it = 0; it < o.iterations; ++it) {
    const int t0 = static_cast<int>(rng.below(static_cast<std::uint64_t>(starts)));
    if (noisy) {  // drawn here, demonstration by demonstration, so the draws do not depend on the threads
      for (auto& w : workers) {
        for (Eigen::Index b = 0; b < w.offsets.cols(); ++b) {
          for (int j = 0; j < node::kStateSize; ++j)
            w.offsets(j, b) = amplitude[j] * static_cast<float>(noise_rng.uniform(-1.0, 1.0));
        }
      }
    }
    pool.run([&](int i) {
      Worker& w = workers[static_cast<std::size_t>(i)];
      w.value = w.loss.evaluate(params, w.demos, t0, h, &w.gradient, noisy ? &w.offsets : nullptr);
    });
    adam.begin_step(learning_rate_scale(o, it));
    // Sum the gradients in thread order and step, each thread on its own slice of the parameters.
    pool.run([&](int i) {
      const std::size_t lo = n * static_cast<std::size_t>(i) / static_cast<std::size_t>(threads);
      const std::size_t hi = n * static_cast<std::size_t>(i + 1) / static_cast<std::size_t>(threads);
      float* g = workers[0].gradient.data();
      for (int k = 1; k < threads; ++k) {
        const float* gk = workers[static_cast<std::size_t>(k)].gradient.data();
        for (std::size_t j = lo; j < hi; ++j)
          g[j] += gk[j];
      }
      adam.update(theta, g, lo, hi);
    });
    float loss = 0.0f;
    for (const auto& w : workers)
      loss += w.value;
    result.loss.push_back(loss);
    if (!std::isfinite(loss)) {
      throw std::runtime_error("training diverged at iteration " + std::to_string(it + 1) + " (loss " +
                               std::to_string(loss) + ")");
    }
    if (progress) progress(it + 1, loss, params);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  result.model.network = params;
  result.model.training.final_loss = mean_segment_loss(params, data, o.segment_length, o.method, threads);
  return result;
}

}  // namespace ildvs::node_train
