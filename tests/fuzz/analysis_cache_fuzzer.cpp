// Fuzzes the analysis cache reader (.ksa). Each input is read twice: as it is, which is where
// truncated and bit-flipped files end (the header's size and checksum refuse them), and with the
// header's payload size and checksum made to fit, so that the layout behind the checksum is
// fuzzed too. Any bytes give a cache or an Error, never a crash, a hang or an exception; a cache
// that reads must give a motion graph or an Error, as `kinesphere-cli graph` builds one.

#include <cstring>
#include <vector>

#include "core/base/byte_stream.h"
#include "core/graph/motion_graph.h"
#include "core/io/analysis_cache.h"
#include "tests/fuzz/fuzz_target.h"

namespace cache_fuzz {

// Magic (8 bytes), version (4), key (8), then the payload's size and checksum (8 each).
constexpr size_t kSizeAt = 8 + 4 + 8, kHeaderBytes = kSizeAt + 8 + 8;

void read_and_build(const std::string& bytes) {
  ks::Result<ks::CachedAnalysis> cached = ks::decode_analysis(bytes, "fuzz.ksa");
  if (!cached) return;
  std::vector<int32_t> frames;
  for (const ks::LibraryClip& clip : cached->clips) frames.push_back(clip.frames);
  (void)ks::build_motion_graph(cached->candidates, frames, ks::GraphParams{});
}

}  // namespace cache_fuzz

void ks::fuzz::analysis_cache(const std::uint8_t* data, std::size_t size) {
  std::string bytes = ks::fuzz::text_of(data, size);
  cache_fuzz::read_and_build(bytes);
  if (bytes.size() < cache_fuzz::kHeaderBytes) return;
  const std::string_view payload = std::string_view(bytes).substr(cache_fuzz::kHeaderBytes);
  const uint64_t payload_size = payload.size(), checksum = ks::hash64(payload);
  std::memcpy(bytes.data() + cache_fuzz::kSizeAt, &payload_size, 8);
  std::memcpy(bytes.data() + cache_fuzz::kSizeAt + 8, &checksum, 8);
  cache_fuzz::read_and_build(bytes);
}

KS_FUZZ_ENTRY(analysis_cache)
