#pragma once
// Error types of safe-ite. Every error carries a message that names the bad
// input and what was expected; the CLI catches them once and exits non-zero.

#include <stdexcept>
#include <string>

namespace safeite {

// Base of every error safe-ite throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// A caller passed a value outside what the API accepts (wrong size, NaN, out of range).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

// A configuration file or value is malformed (bad YAML, unknown key, wrong type).
class ConfigError : public Error {
 public:
  using Error::Error;
};

// A file could not be read or written, or its content is corrupt or foreign.
class IoError : public Error {
 public:
  using Error::Error;
};

// The physics or a numeric routine failed (NaN, divergence, non-positive-definite matrix).
class NumericError : public Error {
 public:
  using Error::Error;
};

// Talking to a robot (bridge process, TCP endpoint, operator) failed or timed out.
class RobotError : public Error {
 public:
  using Error::Error;
};

// An API was used out of order (tell() without ask(), resume of a finished run).
class StateError : public Error {
 public:
  using Error::Error;
};

}  // namespace safeite
