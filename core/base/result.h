#pragma once
// Result<T>: a value or an Error, so bad input crosses module boundaries as a value.

#include <string>
#include <utility>
#include <variant>

namespace ks {

/// What went wrong, as one line a user can act on ("file.bvh:12: expected 96 values, found 40").
struct Error {
  /// The complete one-line message, including file and line where they are known.
  std::string message;
};

/// Marker value for results that carry no data, used as Result<Ok>.
struct Ok {};

/// Either a value of type T or an Error. Check ok() before value().
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}
  Result(Error error) : data_(std::move(error)) {}

  /// True when the result holds a value.
  bool ok() const { return data_.index() == 0; }
  explicit operator bool() const { return ok(); }

  /// The value; only valid when ok().
  T& value() & { return std::get<0>(data_); }
  const T& value() const& { return std::get<0>(data_); }
  T&& value() && { return std::get<0>(std::move(data_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  /// The error; only valid when !ok().
  const Error& error() const { return std::get<1>(data_); }

 private:
  std::variant<T, Error> data_;
};

using Status = Result<Ok>;

}  // namespace ks
