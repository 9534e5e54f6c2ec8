// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hf/assert.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace hf {

// === Errors for ordinary, expected failures (file import, document validation)

/// \brief What kind of user-facing failure an `Error` reports.
enum class ErrorCode {
  FileNotFound,   ///< a path names no readable file
  BadFormat,      ///< a file's bytes do not parse
  BadMesh,        ///< a mesh parses but is unusable (no faces, NaN, no scalp, ...)
  BadDocument,    ///< the hairstyle document violates its schema
  BadStroke,      ///< a sketched stroke cannot be turned into a curve
  BadParameter,   ///< a value out of its allowed range
  WriteFailed,    ///< an output file could not be written
};

/// \brief A user-facing failure: a code and a one-line message naming what is wrong.
struct Error {
  ErrorCode code = ErrorCode::BadFormat;
  std::string message;
};

/// \brief Thrown by `Expected::value()` on an error, carrying that error.
class BadExpectedAccess : public std::runtime_error {
 public:
  explicit BadExpectedAccess(Error e) : std::runtime_error(e.message), error_(std::move(e)) {}
  const Error& error() const noexcept { return error_; }

 private:
  Error error_;
};

/// \brief Tag wrapper that makes an `Expected` hold an error (like `std::unexpected`).
struct Unexpected {
  Error error;
};

/// \brief Builds an `Unexpected` from a code and message.
inline Unexpected makeError(ErrorCode code, std::string message) {
  return Unexpected{Error{code, std::move(message)}};
}

/// \brief A value or an `Error`; a small stand-in for C++23 `std::expected` with its member names.
///
/// `[[nodiscard]]`: a function returning an `Expected` reports a failure through it, so dropping
/// the result drops the error. Cast to `(void)` only where the failure is truly irrelevant.
template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : data_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Expected(Unexpected u) : data_(std::move(u.error)) {}  // NOLINT(google-explicit-constructor)

  bool has_value() const noexcept { return data_.index() == 0; }
  explicit operator bool() const noexcept { return has_value(); }

  /// \throws BadExpectedAccess when this holds an error.
  T& value() & {
    check();
    return std::get<0>(data_);
  }
  const T& value() const& {
    check();
    return std::get<0>(data_);
  }
  T&& value() && {
    check();
    return std::get<0>(std::move(data_));
  }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  /// \brief The error this holds.
  /// \pre `!has_value()` (checked by `HF_ASSERT`: a success has no error to report).
  const Error& error() const {
    HF_ASSERT(!has_value(), "Expected::error() called on a value");
    return std::get<1>(data_);
  }

  T value_or(T fallback) const& { return has_value() ? std::get<0>(data_) : std::move(fallback); }

 private:
  void check() const {
    if (!has_value()) throw BadExpectedAccess(std::get<1>(data_));
  }
  std::variant<T, Error> data_;
};

/// \brief `Expected<void>`: success or an `Error`.
template <>
class [[nodiscard]] Expected<void> {
 public:
  Expected() = default;
  Expected(Unexpected u) : error_(std::move(u.error)), ok_(false) {}  // NOLINT
  bool has_value() const noexcept { return ok_; }
  explicit operator bool() const noexcept { return ok_; }
  /// \throws BadExpectedAccess when this holds an error.
  void value() const {
    if (!ok_) throw BadExpectedAccess(error_);
  }
  /// \brief The error this holds.
  /// \pre `!has_value()` (checked by `HF_ASSERT`: a success has no error, and inventing one would
  /// report a failure that did not happen).
  const Error& error() const {
    HF_ASSERT(!ok_, "Expected<void>::error() called on a success");
    return error_;
  }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace hf
