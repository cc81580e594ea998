// The message a function's error carries, for the tests that check what a parser or loader says.
#pragma once

#include <string>
#include <utility>

namespace ildvs::test {

// The what() of the E that `f` throws, or `none` when it throws nothing (an exception of another type escapes
// to the test).
template <typename E, typename F>
std::string error_message(F&& f, std::string none = "(no error)") {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  }
  return none;
}

}  // namespace ildvs::test
