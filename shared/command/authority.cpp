#include "command/authority.hpp"

#include <algorithm>

namespace ildvs::command {

AuthorityVerdict CommandAuthority::check(Verb verb, std::string_view sender) const noexcept {
  if (verb == Verb::stop) return AuthorityVerdict::allowed;
  if (sender.empty()) return AuthorityVerdict::no_sender;
  // Compared at the bound the holder was stored with, so a sender longer than the wire allows still matches
  // itself.
  if (held() && sender.substr(0, max_sender_length) != holder()) return AuthorityVerdict::other_holder;
  return AuthorityVerdict::allowed;
}

void CommandAuthority::applied(Verb verb, std::string_view sender, bool accepted) noexcept {
  if (verb == Verb::stop) {
    length_ = 0;
    holder_[0] = '\0';
    return;
  }
  if (!accepted || held() || sender.empty()) return;
  length_ = std::min(sender.size(), max_sender_length);
  std::copy_n(sender.data(), length_, holder_.data());
  holder_[length_] = '\0';
}

}  // namespace ildvs::command
