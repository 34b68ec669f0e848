// The .ksa analysis cache: exact round trip, and every stale, truncated or corrupt file refused.

#include <doctest/doctest.h>

#include <filesystem>

#include "core/io/analysis_cache.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// The CMU library analysed once for all cases of this file.
const LibraryAnalysis& cmu_analysis() {
  static const LibraryAnalysis analysis = [] {
    Result<LibraryAnalysis> a = analyze_library({KS_CMU_BVH});
    REQUIRE(a.ok());
    return std::move(a).value();
  }();
  return analysis;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("what is not a cache is refused: missing, empty, foreign, other version") {
  CHECK_FALSE(load_analysis("/no/such/file.ksa").ok());
  CHECK_FALSE(decode_analysis("", "x.ksa").ok());
  CHECK_FALSE(decode_analysis("HIERARCHY\nROOT Hips\n{\n", "x.ksa").ok());
  KS_REQUIRE_DATA(test::cmu_bvh("01_01.bvh"));
  std::string bytes = encode_analysis(cmu_analysis(), 42);
  bytes[8] = static_cast<char>(kAnalysisCacheVersion + 1);  // the version field follows the magic
  Result<CachedAnalysis> r = decode_analysis(bytes, "x.ksa");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("version") != std::string::npos);
}

TEST_CASE("encode then decode gives back every column bit for bit") {
  KS_REQUIRE_DATA(test::cmu_bvh("01_01.bvh"));
  const LibraryAnalysis& a = cmu_analysis();
  REQUIRE(a.candidates.size() > 0);
  Result<CachedAnalysis> r = decode_analysis(encode_analysis(a, 0x1234), "cmu.ksa");
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  CHECK(r->key == 0x1234);
  REQUIRE(r->clips.size() == a.clips.size());
  for (size_t i = 0; i < a.clips.size(); ++i) {
    CHECK(r->clips[i].path == a.clips[i].path);
    CHECK(r->clips[i].frames == a.clips[i].frames);
    CHECK(r->clips[i].scale == a.clips[i].scale);
  }
  const CandidateTable &x = a.candidates, &y = r->candidates;
  CHECK(same_bits(x.src_clip, y.src_clip));
  CHECK(same_bits(x.src_frame, y.src_frame));
  CHECK(same_bits(x.dst_clip, y.dst_clip));
  CHECK(same_bits(x.dst_frame, y.dst_frame));
  CHECK(same_bits(x.posture, y.posture));
  CHECK(same_bits(x.theta, y.theta));
  CHECK(same_bits(x.s_body, y.s_body));
  CHECK(same_bits(x.s_space, y.s_space));
  CHECK(r->style_stats.mean == a.style_stats.mean);
  CHECK(r->distance_max == a.distance_max);
  CHECK(r->warnings == a.warnings);
}

TEST_CASE("every truncation and flipped bytes all over the file are detected") {
  KS_REQUIRE_DATA(test::cmu_bvh("01_01.bvh"));
  const std::string bytes = encode_analysis(cmu_analysis(), 7);
  // Truncations: every length in the header region, then a spread over the payload.
  for (size_t n = 0; n < 64; ++n) CHECK_FALSE(decode_analysis(bytes.substr(0, n), "t.ksa").ok());
  for (size_t n = 64; n < bytes.size(); n += bytes.size() / 97 + 1)
    CHECK_FALSE(decode_analysis(bytes.substr(0, n), "t.ksa").ok());
  CHECK_FALSE(decode_analysis(bytes + "x", "t.ksa").ok());
  // One flipped byte anywhere except the key (bytes 12-19, which only says what inputs it is for).
  int flipped = 0;
  for (size_t i = 0; i < bytes.size(); i += (i < 64 ? 1 : bytes.size() / 211 + 1)) {
    if (i >= 12 && i < 20) continue;
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x5a);
    CAPTURE(i);
    CHECK_FALSE(decode_analysis(bad, "f.ksa").ok());
    ++flipped;
  }
  CHECK(flipped > 200);
}

TEST_CASE("the key follows the inputs' contents and the parameters") {
  KS_REQUIRE_DATA(test::cmu_bvh("01_01.bvh"));
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "ks_key_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(test::cmu_bvh("01_01.bvh"), dir / "a.bvh");
  LibraryAnalysisOptions options;
  Result<uint64_t> k1 = analysis_key({dir.string()}, options);
  REQUIRE(k1.ok());
  CHECK(*analysis_key({dir.string()}, options) == *k1);  // deterministic
  options.min_posture = 0.6;
  CHECK(*analysis_key({dir.string()}, options) != *k1);
  options.min_posture = 0.5;
  {
    std::string text = test::read_text((dir / "a.bvh").string());
    text[text.size() - 3] = text[text.size() - 3] == '1' ? '2' : '1';  // one digit of the last frame
    std::ofstream((dir / "a.bvh").string(), std::ios::binary) << text;
  }
  CHECK(*analysis_key({dir.string()}, options) != *k1);
  CHECK_FALSE(analysis_key({(dir / "missing").string()}, options).ok());
  fs::remove_all(dir);
}

TEST_CASE("save and load through a file") {
  KS_REQUIRE_DATA(test::cmu_bvh("01_01.bvh"));
  const std::string path = (std::filesystem::temp_directory_path() / "ks_cache_test.ksa").string();
  REQUIRE(save_analysis(path, cmu_analysis(), 99).ok());
  Result<CachedAnalysis> r = load_analysis(path);
  REQUIRE(r.ok());
  CHECK(r->candidates.size() == cmu_analysis().candidates.size());
  std::filesystem::remove(path);
}
