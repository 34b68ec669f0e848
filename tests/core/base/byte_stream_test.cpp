// hash64, the checksum of analysis files and the content key of their inputs: every single-bit
// change, every length and every seed gives another value; pieces chain.

#include "core/base/byte_stream.h"

#include <doctest/doctest.h>

#include <set>
#include <string>

using namespace ks;

TEST_CASE("hash64 changes with every flipped bit, every length and the seed") {
  // 77 bytes: two full 32-byte blocks, one 8-byte word and a 5-byte tail, so every path of
  // the hash is covered.
  std::string bytes;
  for (int i = 0; i < 77; ++i) bytes += static_cast<char>(i * 37 + 11);
  const uint64_t h = hash64(bytes);
  std::set<uint64_t> seen = {h};
  for (size_t at = 0; at < bytes.size(); ++at) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string flipped = bytes;
      flipped[at] = static_cast<char>(flipped[at] ^ (1 << bit));
      seen.insert(hash64(flipped));
    }
  }
  CHECK(seen.size() == 1 + 77 * 8);  // all distinct

  // Zero bytes of every length from 0 to 100 all differ: the length is mixed in.
  std::set<uint64_t> lengths;
  for (size_t n = 0; n <= 100; ++n) lengths.insert(hash64(std::string(n, '\0')));
  CHECK(lengths.size() == 101);

  CHECK(hash64(bytes, 1) != h);
  CHECK(hash64(bytes) == h);  // deterministic
  // Chained pieces depend on where the cut is.
  CHECK(hash64("bc", hash64("a")) != hash64("c", hash64("ab")));
}
