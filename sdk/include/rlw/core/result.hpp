// rlw/core/result.hpp — Result<T>: either a value or an rlw::Error, and Status = Result<void>.
//
// Every fallible SDK call returns one of these instead of throwing (docs/conventions.md, "Errors": no
// exception inside the 4 ms cycle, typed errors everywhere). A Result is a plain value; it never allocates by itself.
#pragma once

#include <cassert>
#include <utility>
#include <variant>

#include "rlw/core/error.hpp"

namespace rlw {

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(const T& value) : state_(value) {}             // NOLINT(google-explicit-constructor)
  Result(T&& value) : state_(std::move(value)) {}       // NOLINT(google-explicit-constructor)
  Result(const Error& error) : state_(error) {}         // NOLINT(google-explicit-constructor)

  bool ok() const noexcept { return state_.index() == 0; }
  explicit operator bool() const noexcept { return ok(); }

  /// The value; only valid when ok().
  T& value() & { assert(ok()); return std::get<0>(state_); }
  const T& value() const& { assert(ok()); return std::get<0>(state_); }
  T&& value() && { assert(ok()); return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T&& operator*() && { return std::move(*this).value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  /// The error; only valid when !ok().
  const Error& error() const { assert(!ok()); return std::get<1>(state_); }

 private:
  std::variant<T, Error> state_;
};

/// The result of a call that returns nothing but can fail.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(const Error& error) : error_(error), ok_(false) {}  // NOLINT(google-explicit-constructor)

  static Result success() { return {}; }
  bool ok() const noexcept { return ok_; }
  explicit operator bool() const noexcept { return ok_; }
  const Error& error() const { assert(!ok_); return error_; }

 private:
  Error error_{ErrorKind::kInternal, ""};
  bool ok_ = true;
};

using Status = Result<void>;

}  // namespace rlw
