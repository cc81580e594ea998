// Who may command the controller: one operator at a time (docs/design.md §5.5). Pure and allocation-free: the
// RT thread asks it before applying each command and tells it what the controller accepted.
//
//   - A stop is accepted from anyone, always: whoever sees the robot do something wrong must be able to stop
//   it.
//     An applied stop also releases the authority, so a stop is how another operator takes over.
//   - Otherwise the first operator whose command the controller accepts holds the authority; commands from
//     anyone else are refused, naming the holder, until a stop releases it.
//   - A command without a sender is refused (a stop excepted): the authority could not be attributed.
// Operators are told apart by the command's `sender` field, a name their tool chooses. With DDS Security on,
// only the operator identity may write commands at all; `sender` is not checked against it, because Cyclone
// 0.10.2 does not tell a reader which identity wrote a sample.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "command/command.hpp"

namespace ildvs::command {

enum class AuthorityVerdict : std::uint8_t {
  allowed,       // the sender holds the authority, nobody does, or the verb is a stop
  other_holder,  // another operator holds it
  no_sender,     // the command names no sender
};

class CommandAuthority {
 public:
  static constexpr std::size_t max_sender_length = 63;  // = Command_.sender's bound

  // May `sender` apply `verb` now? Changes nothing.
  AuthorityVerdict check(Verb verb, std::string_view sender) const noexcept;

  // The controller was given `verb` from `sender` (after check() allowed it) and `accepted` it or not: a stop
  // releases the authority either way; any other accepted verb takes it if nobody holds it.
  void applied(Verb verb, std::string_view sender, bool accepted) noexcept;

  bool held() const noexcept { return length_ > 0; }
  std::string_view holder() const noexcept { return {holder_.data(), length_}; }

 private:
  std::array<char, max_sender_length + 1> holder_{};
  std::size_t length_ = 0;
};

}  // namespace ildvs::command
