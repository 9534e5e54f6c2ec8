// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <stdexcept>
#include <string>

namespace hf {

// === Typed exceptions for unexpected failures deep inside algorithms

/// \brief Base of every exception HairFlow's core throws.
class Exception : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief An algorithm was handed input it cannot work with (a degenerate mesh, absurd sizes).
class InvalidInput : public Exception {
 public:
  using Exception::Exception;
};

/// \brief An iterative step failed to produce a result.
class SolverFailure : public Exception {
 public:
  using Exception::Exception;
};

/// \brief Reading or writing a file failed in a way the caller could not have checked.
class IoFailure : public Exception {
 public:
  using Exception::Exception;
};

/// \brief Work was cancelled through a `ProgressSink`.
class Cancelled : public Exception {
 public:
  Cancelled() : Exception("cancelled") {}
};

}  // namespace hf
