#pragma once
// What a test most often asks of a refusal: its message. One helper for every test binary.

#include <string>

#include "safeite/core/error.hpp"

namespace safeite::testing {

// The message of the E that `f` throws, "" if it throws nothing (another exception propagates, so
// that the test fails on it).
template <class E = Error, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace safeite::testing
