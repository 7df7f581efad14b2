#pragma once
// The message of the exception of type E that fn throws, or "(no exception)": tests check that an
// error names the file, key or value.

#include <exception>
#include <string>

namespace anyact::testing {

template <typename E = std::exception, typename Fn>
std::string MessageOf(Fn fn) {
  try {
    fn();
  } catch (const E& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace anyact::testing
