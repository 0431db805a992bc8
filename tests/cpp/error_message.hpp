#pragma once
// The message of the std::invalid_argument a call throws, for tests that check what an error
// names (shared by the test files).
#include <stdexcept>
#include <string>

namespace gtsom_nav::testing {

template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no std::invalid_argument thrown>";
}

}  // namespace gtsom_nav::testing
