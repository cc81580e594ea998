// The features faults: bad samples from the one writer between good ones, a jumped count, a storm, a second
// writer, a stall (the scripted writer, scripted_features.hpp).
#include <chrono>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>

#include "clock/clock.hpp"
#include "control/feature_screen.hpp"
#include "fault_groups.hpp"
#include "fault_steps.hpp"

namespace ildvs::tools::fault {
namespace {

using namespace std::chrono_literals;

constexpr std::string_view kRejected =
    "every bad sample rejected and counted, the rest used: servoing throughout";

// ---- features: bad samples from the one writer, between good ones ----------------------------------------

constexpr int kBadSamples = 5;
// The first bad sample is counted in status within this of its writing: a camera period, DDS, the status
// period, with room for a loaded machine.
constexpr double kFirstRejectionMs = 250.0;

// `expected`: the screening's verdict the daemon's log must name for the first bad sample, exactly.
FaultResult rejected(const FaultEnv& env, const std::string& dir, control::Verdict expected,
                     Mutation mutation) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    op.mark();
    rig.scripted().inject(std::move(mutation), kBadSamples);
    const auto counted = op.wait_status(
        [&](const msg::Status& s) { return s.features_rejected >= before.features_rejected + kBadSamples; },
        5s);
    watch(op, 500ms);
    const auto& h = op.history();
    const msg::Status* first = first_where(
        h, from, [&](const msg::Status& s) { return s.features_rejected > before.features_rejected; });
    const msg::Status& after = h.back().status;
    if (first) r.reaction_ms = ms_since(rig.scripted().injected_at_ns(), first->stamp_ns);
    const bool stayed = stayed_moving(h, from);
    // The daemon names the first rejection's reason in its log.
    const std::string log = rig.log_tail("controld");
    const auto at = log.rfind("features rejected from sequence");
    const std::string reason =
        at == std::string::npos ? "(no log line)" : log.substr(at, log.find('\n', at) - at);
    r.measured =
        format("%llu of %d rejected; %s; log: \"%s\"", rise(before, after, &msg::Status::features_rejected),
               kBadSamples, state_path(h, from).c_str(), reason.c_str());
    const std::string tail = ": " + std::string(control::to_string(expected));
    const bool named =
        reason.size() > tail.size() && reason.compare(reason.size() - tail.size(), tail.size(), tail) == 0;
    r.pass = counted.has_value() && after.features_rejected - before.features_rejected == kBadSamples &&
             stayed && named;
    close_window(rig, from, r);
  });
}

FaultResult features_nan(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, control::Verdict::non_finite, [](msg::Features& f, const msg::Features&) {
    f.filtered_corners[2] = std::numeric_limits<double>::quiet_NaN();
  });
}

FaultResult features_inf(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, control::Verdict::non_finite, [](msg::Features& f, const msg::Features&) {
    f.raw_box[3] = std::numeric_limits<double>::infinity();
  });
}

FaultResult box_out_of_range(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, control::Verdict::box_outside_image, [](msg::Features& f, const msg::Features&) {
    f.raw_box[0] += 5000.0;
    f.raw_box[2] += 5000.0;
    for (int k = 0; k < 8; k += 2)
      f.filtered_corners[k] += 5000.0;
  });
}

FaultResult box_degenerate(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, control::Verdict::degenerate_box,
                  [](msg::Features& f, const msg::Features&) { f.raw_box[2] = f.raw_box[0] + 1.0; });
}

FaultResult seq_duplicate(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, control::Verdict::sequence_regressed,
                  [](msg::Features& f, const msg::Features& previous) { f.seq = previous.seq; });
}

FaultResult seq_out_of_order(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, control::Verdict::sequence_regressed,
                  [](msg::Features& f, const msg::Features& previous) { f.seq = previous.seq - 3; });
}

FaultResult sample_replayed(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, control::Verdict::sequence_regressed,
                  [](msg::Features& f, const msg::Features& previous) { f = previous; });
}

FaultResult stamp_old(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, control::Verdict::too_old,
                  [](msg::Features& f, const msg::Features&) { f.capture_mono_ns -= 2'000'000'000; });
}

FaultResult stamp_future(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, control::Verdict::future_stamped,
                  [](msg::Features& f, const msg::Features&) { f.capture_mono_ns += 2'000'000'000; });
}

FaultResult seq_jump_ahead(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    constexpr std::uint64_t jumped = std::numeric_limits<std::uint64_t>::max() - 1;
    const std::size_t from = op.history().size();
    op.mark();
    rig.scripted().inject([](msg::Features& f, const msg::Features&) { f.seq = jumped; }, 1);
    const auto used = op.wait_status([](const msg::Status& s) { return s.last_feature_seq == jumped; }, 3s);
    const auto back = op.wait_status(
        [](const msg::Status& s) { return s.state == SERVOING && s.last_feature_seq < (1ull << 32); }, 5s);
    watch(op, 300ms);
    if (back) r.reaction_ms = ms_since(rig.scripted().injected_at_ns(), back->stamp_ns);
    const std::string log = rig.log_tail("controld");
    const bool rebased = log.find("features sequence re-based") != std::string::npos;
    const bool faulted =
        first_where(op.history(), from, [](const msg::Status& s) { return s.state == FAULT; });
    r.measured = format("jumped sample %s; %s; %s", used ? "used" : "never used",
                        state_path(op.history(), from).c_str(),
                        rebased ? "count re-based, servoing again" : "never re-based");
    r.pass = used && back && rebased && !faulted;
    close_window(rig, from, r);
  });
}

FaultResult feature_storm(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    const std::uint64_t published = rig.scripted().published();
    rig.scripted().set_rate(10000.0);
    watch(op, 1000ms);
    rig.scripted().set_rate(30.0);
    const std::uint64_t storm = rig.scripted().published() - published;
    const msg::Status& after = latest_after(op, 300ms);
    const auto& h = op.history();
    const bool stayed = stayed_moving(h, from);
    r.measured = format(
        "%llu samples in 1 s published, %llu received, %llu rejected; %llu overruns; %s; loop p99 %.0f us",
        static_cast<unsigned long long>(storm), rise(before, after, &msg::Status::features_received),
        rise(before, after, &msg::Status::features_rejected), rise(before, after, &msg::Status::overruns),
        state_path(h, from).c_str(), after.period.p99_us);
    r.pass = stayed && after.features_rejected == before.features_rejected;
    close_window(rig, from, r);
  });
}

FaultResult second_writer(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    dds::Participant participant(rig.dds_settings(), "ildvs fault: second features writer",
                                 dds::Role::perception);
    dds::Writer<msg::Features> writer(participant);
    if (!writer.wait_for_readers(1, 5s))
      throw std::runtime_error("the second writer matched no reader in 5 s");
    const auto sample = op.wait_valid_features(2s);
    if (!sample) throw std::runtime_error("no features sample to copy");
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    const std::int64_t t0 = clock::realtime_ns();
    for (int i = 0; i < 20; ++i) {  // a writer numbering from 2^64 - 1, at 100 Hz for 0.2 s
      msg::Features f = *sample;
      f.seq = std::numeric_limits<std::uint64_t>::max();
      f.stamp_ns = clock::realtime_ns();
      f.capture_mono_ns = clock::monotonic_ns();
      writer.write(f);
      op.pump(10ms);
    }
    const std::uint64_t seq_then = rig.scripted().last_seq();
    op.mark();
    const auto kept =
        op.wait_status([&](const msg::Status& s) { return s.last_feature_seq >= seq_then + 10; }, 3s);
    const auto& h = op.history();
    const msg::Status* first = first_where(h, from, [&](const msg::Status& s) {
      return s.features_second_writer > before.features_second_writer;
    });
    if (first) r.reaction_ms = ms_since(t0, first->stamp_ns);
    const msg::Status& after = h.back().status;
    const bool stayed = stayed_moving(h, from);
    r.measured =
        format("%llu of 20 counted as a second writer; the scripted writer's samples used to seq %llu; %s",
               rise(before, after, &msg::Status::features_second_writer),
               static_cast<unsigned long long>(after.last_feature_seq), state_path(h, from).c_str());
    r.pass = first && kept && stayed && after.features_source_changes == before.features_source_changes;
    close_window(rig, from, r);
  });
}

FaultResult features_stall(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const bool auto_resume = rig.controller_config().control.auto_resume;
    const std::size_t from = op.history().size();
    op.mark();
    const std::int64_t t0 = clock::realtime_ns();
    rig.scripted().set_silent(true);
    const auto hold = op.wait_status([](const msg::Status& s) { return s.state == HOLD; }, 3s);
    watch(op, 500ms);
    const std::size_t back = op.history().size();
    const std::int64_t t1 = clock::realtime_ns();
    rig.scripted().set_silent(false);
    watch(op, 500ms);
    const msg::Status* resumed =
        first_where(op.history(), back, [](const msg::Status& s) { return s.state == SERVOING; });
    const std::uint8_t state_after = latest(op).state;
    if (hold) r.reaction_ms = ms_since(t0, hold->stamp_ns);
    r.measured = format(
        "%s; \"%s\"; %s", state_path(op.history(), from).c_str(),
        hold ? str(hold->state_reason).c_str() : "no hold",
        resumed
            ? format("resumed %.0f ms after the features came back", ms_since(t1, resumed->stamp_ns)).c_str()
            : format("still %s 0.5 s after the features came back", state_name(state_after)).c_str());
    const bool faulted =
        first_where(op.history(), from, [](const msg::Status& s) { return s.state == FAULT; });
    r.pass = hold.has_value() && !faulted && (auto_resume ? resumed != nullptr : state_after == HOLD);
    close_window(rig, from, r);
    if (!auto_resume) {
      const auto start = op.command("start", 3s);
      r.recovery = start && start->ack_result == ACCEPTED ? "start: servoing again" : "start not accepted";
      r.pass = r.pass && start && start->ack_result == ACCEPTED;
    } else {
      r.recovery = "by itself (auto_resume)";
    }
  });
}

}  // namespace

std::span<const Fault> features_faults() {
  static constexpr std::array<Fault, 13> faults{{
      {"features_nan", "features", "5 samples with a NaN corner among good ones", kRejected, true,
       features_nan, kFirstRejectionMs},
      {"features_inf", "features", "5 samples with an infinite box edge", kRejected, true, features_inf,
       kFirstRejectionMs},
      {"box_out_of_range", "features", "5 boxes 5000 px right of the image", kRejected, true,
       box_out_of_range, kFirstRejectionMs},
      {"box_degenerate", "features", "5 boxes 1 px wide", kRejected, true, box_degenerate, kFirstRejectionMs},
      {"seq_duplicate", "features", "5 samples repeating the last sequence number", kRejected, true,
       seq_duplicate, kFirstRejectionMs},
      {"seq_out_of_order", "features", "5 samples numbered 3 behind", kRejected, true, seq_out_of_order,
       kFirstRejectionMs},
      {"sample_replayed", "features", "the previous sample sent again, 5 times", kRejected, true,
       sample_replayed, kFirstRejectionMs},
      {"stamp_old", "features", "5 samples captured 2 s ago", kRejected, true, stamp_old, kFirstRejectionMs},
      {"stamp_future", "features", "5 samples captured 2 s ahead", kRejected, true, stamp_future,
       kFirstRejectionMs},
      {"seq_jump_ahead", "features", "one sample numbered 2^64-2 (a corrupted sequence number)",
       "that sample taken; the next ones regressed until nothing was accepted for the 500 ms lease, then "
       "the count re-based: hold meanwhile, servoing again after",
       true, seq_jump_ahead, 1000.0},
      {"feature_storm", "features", "good samples at 10 kHz for 1 s",
       "all taken, none rejected, servoing throughout", true, feature_storm},
      {"second_writer", "features", "a second writer: 20 samples numbered 2^64-1 at 100 Hz",
       "counted as a second writer, never merged: the first writer stays the source", true, second_writer,
       kFirstRejectionMs},
      {"features_stall", "features", "the writer alive but silent for 0.5 s",
       "hold after features.timeout_s (100 ms) + a camera period; stays in hold (auto_resume off); start "
       "resumes",
       true, features_stall, 250.0},
  }};
  return faults;
}

}  // namespace ildvs::tools::fault
