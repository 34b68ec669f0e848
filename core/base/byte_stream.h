#pragma once
// Little binary writer and bounds-checked reader for Kinesphere's own cache files. Values are
// stored in the machine's byte order (the cache is a local file, rebuilt if it does not match).

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/base/huge_pages.h"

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
  /// Overwrites the bytes of `value` at `offset`, which an earlier put wrote (a placeholder).
  template <class T>
  void put_at(size_t offset, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(bytes_.data() + offset, &value, sizeof(T));
  }
  /// Makes room for `n` bytes in all, advised onto huge pages, so a large output is neither
  /// copied as it grows nor faulted in 4 KiB at a time.
  void reserve(size_t n) {
    if (n <= bytes_.capacity()) return;
    std::string grown;
    grown.reserve(n);
    advise_huge_pages(grown.data(), n);
    grown.append(bytes_);
    bytes_.swap(grown);
  }
  /// Number of bytes written so far.
  size_t size() const { return bytes_.size(); }
  /// The bytes written so far.
  const std::string& bytes() const { return bytes_; }
  /// Hands the bytes over, leaving the writer empty.
  std::string take() { return std::move(bytes_); }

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
    std::vector<T> values;
    resize_on_huge_pages(values, n);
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
    if (n == 0) return true;  // an empty array's data() may be null, which memcpy must not get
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

/// A fast 64-bit hash of `bytes`, continued from `seed` (chain calls to hash several pieces).
/// Not cryptographic: it detects corruption and changed inputs. Four independent lanes take
/// eight bytes each per step (a multiply, a rotation and a multiply per word, all bijective, so
/// changing any one word always changes its lane), which runs at memory speed instead of one
/// dependent multiply per byte; the length and the tail bytes are mixed in at the end.
inline uint64_t hash64(std::string_view bytes, uint64_t seed = 0) {
  constexpr uint64_t k1 = 0x9e3779b185ebca87ull, k2 = 0xc2b2ae3d27d4eb4full;
  constexpr uint64_t k3 = 0x165667b19e3779f9ull;
  auto rotl = [](uint64_t x, int r) { return (x << r) | (x >> (64 - r)); };
  auto round = [&](uint64_t lane, uint64_t word) { return rotl(lane + word * k2, 31) * k1; };
  auto word_at = [&](size_t at) {
    uint64_t w;
    std::memcpy(&w, bytes.data() + at, 8);
    return w;
  };
  uint64_t lane[4] = {seed + k1 + k2, seed + k2, seed, seed - k1};
  size_t at = 0;
  for (; at + 32 <= bytes.size(); at += 32) {
    for (int i = 0; i < 4; ++i) lane[i] = round(lane[i], word_at(at + 8 * i));
  }
  uint64_t h = rotl(lane[0], 1) + rotl(lane[1], 7) + rotl(lane[2], 12) + rotl(lane[3], 18);
  for (int i = 0; i < 4; ++i) h = (h ^ round(0, lane[i])) * k1 + k3;
  h += bytes.size();
  for (; at + 8 <= bytes.size(); at += 8) h = rotl(h ^ round(0, word_at(at)), 27) * k1 + k3;
  for (; at < bytes.size(); ++at) {
    h = rotl(h ^ (static_cast<unsigned char>(bytes[at]) * k3), 11) * k1;
  }
  // Final avalanche: every input bit reaches every output bit.
  h ^= h >> 33;
  h *= k2;
  h ^= h >> 29;
  h *= k3;
  h ^= h >> 32;
  return h;
}

}  // namespace ks
