#pragma once
// Reproducible random draws: std::mt19937_64 (its output sequence is fixed by the standard) with
// bounded integer and unit-interval draws implemented here, because the standard library's
// distributions differ between implementations.

#include <cstdint>
#include <random>

namespace ks {

/// A seeded generator whose draws are the same on every platform.
class SeededRandom {
 public:
  /// Starts the stream for `seed`.
  explicit SeededRandom(uint64_t seed) : engine_(seed) {}
  /// The next raw 64-bit value.
  uint64_t next() { return engine_(); }
  /// An unbiased integer in [0, n) (0 when n is 0), by rejecting the top partial range.
  uint64_t below(uint64_t n) {
    if (n <= 1) return 0;
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // multiple of n; reject values ≥ it
    uint64_t x;
    do {
      x = engine_();
    } while (x >= limit);
    return x % n;
  }
  /// An unbiased integer in [lo, hi] (lo when hi < lo).
  int64_t between(int64_t lo, int64_t hi) {
    if (hi <= lo) return lo;
    return lo + static_cast<int64_t>(below(static_cast<uint64_t>(hi - lo) + 1));
  }
  /// A double in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace ks
