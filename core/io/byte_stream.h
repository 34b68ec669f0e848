#pragma once
// Little binary writer and bounds-checked reader for Kinesphere's own cache files. Values are
// stored in the machine's byte order (the cache is a local file, rebuilt if it does not match).

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace ks {

/// Appends plain values, strings and arrays to a byte buffer.
class ByteWriter {
 public:
  /// Appends the bytes of a trivially copyable value.
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  /// Appends a length-prefixed string.
  void put_string(std::string_view s) {
    put<uint64_t>(s.size());
    bytes_.append(s);
  }
  /// Appends a length-prefixed array of trivially copyable values.
  template <class T>
  void put_array(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<uint64_t>(values.size());
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  /// The bytes written so far.
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

/// Reads what ByteWriter wrote. Every read checks the remaining size; after the first failed
/// read ok() is false and all further reads return zero values.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}

  /// Reads one trivially copyable value.
  template <class T>
  T get() {
    T value{};
    if (!take(&value, sizeof(T))) return T{};
    return value;
  }
  /// Reads a length-prefixed string of at most `max_size` bytes.
  std::string get_string(size_t max_size = 1 << 20) {
    const uint64_t n = get<uint64_t>();
    if (n > max_size || n > remaining()) return fail<std::string>();
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  /// Reads a length-prefixed array; fails when its size exceeds what is left of the input.
  template <class T>
  std::vector<T> get_array() {
    const uint64_t n = get<uint64_t>();
    if (n > remaining() / sizeof(T)) return fail<std::vector<T>>();
    std::vector<T> values(n);
    take(values.data(), n * sizeof(T));
    return values;
  }
  /// True while every read so far succeeded.
  bool ok() const { return ok_; }
  /// True when every byte was consumed.
  bool at_end() const { return pos_ == bytes_.size(); }
  /// Bytes not read yet.
  size_t remaining() const { return bytes_.size() - pos_; }

 private:
  bool take(void* out, size_t n) {
    if (!ok_ || n > remaining()) {
      ok_ = false;
      return false;
    }
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  template <class T>
  T fail() {
    ok_ = false;
    return T{};
  }

  std::string_view bytes_;
  size_t pos_ = 0;
  bool ok_ = true;
};

/// 64-bit FNV-1a hash, continued from `seed` (chain calls to hash several pieces).
inline uint64_t fnv1a64(std::string_view bytes, uint64_t seed = 0xcbf29ce484222325ull) {
  uint64_t h = seed;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace ks
