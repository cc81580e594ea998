#include "command/command.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "clock/clock.hpp"
#include "core/box_features.hpp"

namespace ildvs::command {
namespace {

constexpr std::array<std::string_view, 7> kVerbs{"arm",        "start",      "stop",       "reset",
                                                 "set_scheme", "set_target", "set_desired"};

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::vector<std::string_view> split_words(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i]))
      ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i]))
      ++i;
    if (i > start) words.push_back(s.substr(start, i - start));
  }
  return words;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && is_space(s.back()))
    s.remove_suffix(1);
  return s;
}

std::string quoted(std::string_view s) {
  return "'" + std::string(s) + "'";
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

ValidationResult fail(std::string message) {
  return {std::nullopt, std::move(message)};
}

std::optional<std::string> parse_number(std::string_view word, double& out) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size()) return quoted(word) + " is not a number";
  if (!std::isfinite(v)) return quoted(word) + " is not finite";
  out = v;
  return std::nullopt;
}

ValidationResult with(const CommandText& t, Verb verb, Command c) {
  return {ValidatedCommand{t.request_id, t.seq, verb, c}, {}};
}

ValidationResult parse_set_scheme(const CommandText& t, const std::vector<std::string_view>& words) {
  if (words.empty() || words.size() > 2) {
    return fail("set_scheme: needs a scheme (dvs|iil|ildvs) and optionally a split (paper|full), got " +
                std::to_string(words.size()) + " arguments");
  }
  SetScheme s;
  if (words[0] == "dvs") {
    s.scheme = Scheme::dvs;
  } else if (words[0] == "iil") {
    s.scheme = Scheme::iil;
  } else if (words[0] == "ildvs") {
    s.scheme = Scheme::ildvs;
  } else {
    return fail("set_scheme: unknown scheme " + quoted(words[0]) + " (expected dvs, iil or ildvs)");
  }
  if (words.size() == 2) {
    if (words[1] == "paper") {
      s.split = SigmaSplit::paper;
    } else if (words[1] == "full") {
      s.split = SigmaSplit::full;
    } else {
      return fail("set_scheme: unknown split " + quoted(words[1]) + " (expected paper or full)");
    }
  }
  return with(t, Verb::set_scheme, s);
}

ValidationResult parse_set_target(const CommandText& t) {
  const std::string_view label = trim(t.args);
  if (label.empty()) return fail("set_target: needs the detector class label to track, e.g. cup");
  if (label.size() > SetTarget::max_length) {
    return fail("set_target: label is " + std::to_string(label.size()) + " characters, at most " +
                std::to_string(SetTarget::max_length));
  }
  for (const char c : label) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return fail("set_target: label has a control character");
  }
  SetTarget s;
  label.copy(s.label.data(), label.size());
  return with(t, Verb::set_target, s);
}

ValidationResult parse_set_desired(const CommandText& t, const std::vector<std::string_view>& words,
                                   const ValidationLimits& limits) {
  if (words.size() != 4 && words.size() != 8) {
    return fail(
        "set_desired: needs 4 numbers (u_min v_min u_max v_max) or 8 (corners u1 v1 .. u4 v4) in pixels, "
        "got " +
        std::to_string(words.size()));
  }
  std::array<double, 8> v{};
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (auto err = parse_number(words[i], v[i])) {
      return fail("set_desired: argument " + std::to_string(i + 1) + " " + *err);
    }
  }
  Box box;
  if (words.size() == 4) {
    box = {v[0], v[1], v[2], v[3]};
  } else {
    box = {v[0], v[1], v[4], v[5]};  // C1 = (u_min, v_min), C3 = (u_max, v_max)
    // C2 = (u_min, v_max), C4 = (u_max, v_min): anything else is not a box and the law would chase a shape
    // that the detector can never produce.
    const std::array<std::pair<const char*, std::pair<double, double>>, 4> checks{{
        {"u2 must equal u1", {v[2], v[0]}},
        {"v2 must equal v3", {v[3], v[5]}},
        {"u4 must equal u3", {v[6], v[4]}},
        {"v4 must equal v1", {v[7], v[1]}},
    }};
    for (const auto& [what, pair] : checks) {
      if (std::abs(pair.first - pair.second) > 1e-6) {
        return fail(std::string("set_desired: corners do not form a box in C1..C4 order: ") + what + " (" +
                    number_text(pair.first) + " vs " + number_text(pair.second) + ")");
      }
    }
  }
  if (!(box.u_min < box.u_max)) {
    return fail("set_desired: u_min " + number_text(box.u_min) + " must be below u_max " +
                number_text(box.u_max));
  }
  if (!(box.v_min < box.v_max)) {
    return fail("set_desired: v_min " + number_text(box.v_min) + " must be below v_max " +
                number_text(box.v_max));
  }
  // A desired box is a squared box: the square of a goal the border clips reaches beyond the image (the cup
  // task's does), so it is held to the features' sanity bound, one image size beyond each border.
  const double w = limits.image_width, h = limits.image_height;
  if (limits.image_width > 0 && (box.u_min < -w || box.u_max > 2.0 * w)) {
    return fail("set_desired: u range [" + number_text(box.u_min) + ", " + number_text(box.u_max) +
                "] is more than an image width (" + number_text(w) + ") beyond the image");
  }
  if (limits.image_height > 0 && (box.v_min < -h || box.v_max > 2.0 * h)) {
    return fail("set_desired: v range [" + number_text(box.v_min) + ", " + number_text(box.v_max) +
                "] is more than an image height (" + number_text(h) + ") beyond the image");
  }
  return with(t, Verb::set_desired, SetDesired{corner_features(box)});
}

// The verb's arguments; the stamp has been judged.
ValidationResult validate_arguments(const CommandText& t, Verb verb, const ValidationLimits& limits) {
  const auto words = split_words(t.args);
  switch (verb) {
    case Verb::arm:
    case Verb::start:
    case Verb::stop:
    case Verb::reset:
      if (!words.empty()) {
        return fail(std::string(to_string(verb)) + ": takes no arguments, got " + quoted(trim(t.args)));
      }
      if (verb == Verb::arm) return with(t, verb, Arm{});
      if (verb == Verb::start) return with(t, verb, Start{});
      if (verb == Verb::stop) return with(t, verb, Stop{});
      return with(t, verb, Reset{});
    case Verb::set_scheme:
      return parse_set_scheme(t, words);
    case Verb::set_target:
      return parse_set_target(t);
    case Verb::set_desired:
      return parse_set_desired(t, words, limits);
  }
  return fail("unreachable");
}

}  // namespace

std::string_view to_string(Verb verb) {
  return kVerbs[static_cast<std::size_t>(verb)];
}

std::optional<Verb> parse_verb(std::string_view text) {
  for (std::size_t i = 0; i < kVerbs.size(); ++i) {
    if (kVerbs[i] == text) return static_cast<Verb>(i);
  }
  return std::nullopt;
}

std::string verb_usage() {
  return "  arm                                  idle -> armed\n"
         "  start                                armed -> servoing\n"
         "  stop                                 decelerate to zero, -> idle\n"
         "  reset                                clear a latched fault\n"
         "  set_scheme dvs|iil|ildvs [paper|full]\n"
         "                                       control scheme and sigma split\n"
         "  set_target LABEL                     detector class to track, e.g. cup\n"
         "  set_desired U_MIN V_MIN U_MAX V_MAX  desired box in pixels (or its 8 corner coordinates)\n";
}

ValidationResult validate_command(const CommandText& t, std::int64_t now_ns, const ValidationLimits& limits) {
  const auto verb = parse_verb(t.verb);
  if (!verb) {
    std::string list;
    for (const auto v : kVerbs)
      list += (list.empty() ? "" : ", ") + std::string(v);
    return fail("unknown verb " + quoted(t.verb) + " (expected one of " + list + ")");
  }
  const std::int64_t age_ns = clock::elapsed_ns(now_ns, t.stamp_ns);
  const double age_s = static_cast<double>(age_ns) * 1e-9;
  const bool too_old = age_ns > limits.max_age_ns;
  const bool too_new = clock::elapsed_ns(t.stamp_ns, now_ns) > limits.max_future_ns;
  if (*verb != Verb::stop) {
    if (too_old) {
      return fail(std::string(to_string(*verb)) + ": command is " + number_text(age_s) + " s old (at most " +
                  number_text(static_cast<double>(limits.max_age_ns) * 1e-9) + " s): not applied");
    }
    if (too_new) {
      return fail(std::string(to_string(*verb)) + ": command is stamped " + number_text(-age_s) +
                  " s in the future (sender's clock is off): not applied");
    }
  }
  ValidationResult r = validate_arguments(t, *verb, limits);
  if (r.command) {
    r.command->age_ns = age_ns;
    r.command->stamp_out_of_range = too_old || too_new;
  }
  return r;
}

}  // namespace ildvs::command
