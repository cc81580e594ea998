// Operator commands to the controller: validating a received command (verb + argument text, as it arrives on
// rt/ildvs/command) into a typed command, or into an error that names what is wrong. Pure: no DDS, no clock,
// no allocation in the result (it may cross into the RT thread by value).
//
//   verb          arguments                       effect (in the controller, issue 5)
//   arm           -                               idle -> armed
//   start         -                               armed -> servoing
//   stop          -                               decelerate to zero, -> idle
//   reset         -                               clear a latched fault, -> idle
//   set_scheme    dvs|iil|ildvs [paper|full]      control scheme and how sigma enters the law (docs/design.md
//   §3.4) set_target    LABEL                           detector class to track, e.g. cup or "cell phone"
//   set_desired   U_MIN V_MIN U_MAX V_MAX         desired box s* in pixels
//                 | U1 V1 U2 V2 U3 V3 U4 V4        or its corners C1..C4 (must form that box)
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "core/schemes.hpp"
#include "core/types.hpp"

namespace ildvs::command {

enum class Verb : std::uint8_t { arm, start, stop, reset, set_scheme, set_target, set_desired };

struct Arm {};
struct Start {};
struct Stop {};
struct Reset {};
struct SetScheme {
  Scheme scheme = Scheme::ildvs;
  std::optional<SigmaSplit> split;  // absent: keep the current split
};
struct SetTarget {
  static constexpr std::size_t max_length = 63;  // = Features_.class_label's bound
  std::array<char, max_length + 1> label{};      // NUL-terminated, fixed size so the command never allocates
  std::string_view text() const { return label.data(); }
};
struct SetDesired {
  CornerFeatures corners = CornerFeatures::Zero();  // s*, pixels, C1..C4
};

using Command = std::variant<Arm, Start, Stop, Reset, SetScheme, SetTarget, SetDesired>;

// The fields of a received Command_ sample that validation looks at.
struct CommandText {
  std::uint64_t request_id = 0;
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;  // the sender's CLOCK_REALTIME
  std::string_view verb;
  std::string_view args;
};

struct ValidationLimits {
  // Commands are reliable and transient-local, so a restarted controller may receive old ones: reject those
  // older than this, and those stamped further ahead than `max_future_ns` (a wrong clock). Never a stop: an
  // operator laptop with a clock 3 s behind, or an NTP step on the robot PC, must not make a stop "not
  // applied" while the robot moves (docs/design.md §5.5). A stop's age is reported (ValidatedCommand::age_ns)
  // for the log, never a reason to refuse it.
  std::int64_t max_age_ns = 2'000'000'000;
  std::int64_t max_future_ns = 500'000'000;
  // Image size for set_desired bounds; 0 skips the check (size not yet known).
  double image_width = 0.0;
  double image_height = 0.0;
};

struct ValidatedCommand {
  std::uint64_t request_id = 0;
  std::uint64_t seq = 0;
  Verb verb = Verb::arm;
  Command command;
  // The receiver's clock minus the sender's stamp (negative: stamped in the future), saturated.
  std::int64_t age_ns = 0;
  // The stamp was outside [now − max_age, now + max_future]: refused for any verb but a stop, which is
  // applied anyway; the daemon logs it.
  bool stamp_out_of_range = false;
};

struct ValidationResult {
  std::optional<ValidatedCommand> command;  // set when valid
  std::string error;                        // why not, naming the verb, the argument and the problem

  bool ok() const { return command.has_value(); }
};

// now_ns: the receiver's CLOCK_REALTIME, for the age check.
ValidationResult validate_command(const CommandText& text, std::int64_t now_ns,
                                  const ValidationLimits& limits = {});

std::string_view to_string(Verb verb);
std::optional<Verb> parse_verb(std::string_view text);
// One line per verb with its arguments, for --help texts.
std::string verb_usage();

}  // namespace ildvs::command
