// Exceptions of the Helmsman framework. Every tool's main() maps them to a message
// and an exit code (see tools/cli/main.cpp); code never logs-and-returns.
//
// Each class has its destructor defined in libhelmsman (src/errors.cpp): that makes the
// library the one home of their vtables and type_info. A plugin (built with hidden
// visibility) that throws one then uses the library's vtable, not a private copy, so the
// exception stays valid after the plugin is unloaded while it propagates.
#pragma once
#include <stdexcept>
#include <string>

namespace helmsman {

// Base of all Helmsman errors; what() is the complete, user-facing message.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~Error() override;
};

// Bad input in a configuration or data file. Message format:
//   file:line:col: error: key.path: what is wrong; what is allowed
class ConfigError : public Error {
 public:
  using Error::Error;
  ~ConfigError() override;
};

// A plugin library could not be loaded or registered; the message names the library path.
class PluginError : public Error {
 public:
  using Error::Error;
  ~PluginError() override;
};

// NaN, Inf or blow-up during a run; the message holds the simulated time and the state.
class NumericalError : public Error {
 public:
  using Error::Error;
  ~NumericalError() override;
};

// A broken invariant inside Helmsman itself (a bug).
class InternalError : public Error {
 public:
  using Error::Error;
  ~InternalError() override;
};

}  // namespace helmsman
