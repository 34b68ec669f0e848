// The .ksa analysis cache: exact round trip, and every stale, truncated or corrupt file refused.

#include <doctest/doctest.h>

#include <filesystem>

#include "core/base/byte_stream.h"
#include "core/io/analysis_cache.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

const AnalysisRecipe& cmu_recipe() {
  static const AnalysisRecipe recipe = make_recipe({KS_CMU_BVH}, {});
  return recipe;
}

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
  KS_REQUIRE_CMU();
  std::string bytes = encode_analysis(cmu_analysis(), cmu_recipe(), 42);
  bytes[8] = static_cast<char>(kAnalysisCacheVersion + 1);  // the version field follows the magic
  Result<CachedAnalysis> r = decode_analysis(bytes, "x.ksa");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("version") != std::string::npos);
}

TEST_CASE("a cache claiming more frames than a library may hold, or fewer than none, is refused") {
  KS_REQUIRE_CMU();
  LibraryAnalysis huge = cmu_analysis();
  REQUIRE(huge.clips.size() == 3);
  for (auto& c : huge.clips) c.frames = 4'000'000;  // 12 million in all
  Result<CachedAnalysis> r = decode_analysis(encode_analysis(huge, cmu_recipe(), 1), "h.ksa");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message ==
        "h.ksa: holds 12000000 frames, more than the 10000000 a library may have");
  LibraryAnalysis negative = cmu_analysis();
  negative.clips[1].frames = -5;
  r = decode_analysis(encode_analysis(negative, cmu_recipe(), 1), "n.ksa");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message == "n.ksa: corrupt analysis file (a clip's frame count)");
}

TEST_CASE("encode then decode gives back every column bit for bit") {
  KS_REQUIRE_CMU();
  const LibraryAnalysis& a = cmu_analysis();
  REQUIRE(a.candidates.size() > 0);
  Result<CachedAnalysis> r = decode_analysis(encode_analysis(a, cmu_recipe(), 0x1234), "cmu.ksa");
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
  CHECK(same_bits(x.distance, y.distance));
  CHECK(same_bits(x.theta, y.theta));
  CHECK(same_bits(x.x0, y.x0));
  CHECK(same_bits(x.z0, y.z0));
  CHECK(same_bits(x.posture, y.posture));
  CHECK(same_bits(x.s_body, y.s_body));
  CHECK(same_bits(x.s_effort, y.s_effort));
  CHECK(same_bits(x.s_shape, y.s_shape));
  CHECK(same_bits(x.s_space, y.s_space));
  CHECK(r->style_stats.stddev == a.style_stats.stddev);
  CHECK(r->style_stats.window_count == a.style_stats.window_count);
  CHECK(r->clips[0].name == a.clips[0].name);
  CHECK(r->clips[0].source_fps == a.clips[0].source_fps);
  CHECK(r->recipe.inputs == cmu_recipe().inputs);
  CHECK(r->recipe.min_posture == cmu_recipe().min_posture);
  // Deterministic: encoding again gives the same bytes.
  CHECK(encode_analysis(a, cmu_recipe(), 0x1234) == encode_analysis(a, cmu_recipe(), 0x1234));
  CHECK(r->style_stats.mean == a.style_stats.mean);
  CHECK(r->distance_max == a.distance_max);
  CHECK(r->warnings == a.warnings);
}

TEST_CASE("every truncation and flipped bytes all over the file are detected") {
  KS_REQUIRE_CMU();
  const std::string bytes = encode_analysis(cmu_analysis(), cmu_recipe(), 7);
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

TEST_CASE("the key follows the inputs' contents and every parameter, stale caches are refused") {
  KS_REQUIRE_CMU();
  namespace fs = std::filesystem;
  const fs::path dir = test::temp_path("key_test");
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(test::cmu_bvh("01_01.bvh"), dir / "a.bvh");
  const AnalysisRecipe base = make_recipe({dir.string()}, {});
  const uint64_t k1 = analysis_key(base);
  CHECK(analysis_key(base) == k1);  // deterministic
  AnalysisRecipe r = base;
  r.min_posture = 0.6;
  CHECK(analysis_key(r) != k1);
  r = base;
  r.scale = 0.01;
  CHECK(analysis_key(r) != k1);
  r = base;
  r.up = UpAxis::z;
  CHECK(analysis_key(r) != k1);
  r = base;
  r.style = false;
  CHECK(analysis_key(r) != k1);
  r = base;
  r.overrides.joints[Role::chest] = "Spine";
  CHECK(analysis_key(r) != k1);
  r = base;
  r.mirror = true;
  CHECK(analysis_key(r) != k1);
  r = base;
  r.candidates_per_frame = 16;
  CHECK(analysis_key(r) != k1);
  r = base;
  r.inputs.push_back((dir / "missing").string());  // a missing input changes the key too
  CHECK(analysis_key(r) != k1);

  // A cache of this folder is fresh until a file changes.
  const std::string ksa = test::temp_path("key_test.ksa");
  REQUIRE(save_analysis(ksa, cmu_analysis(), base, k1).ok());
  CHECK(load_fresh_analysis(ksa).ok());
  {
    std::string text = test::read_text((dir / "a.bvh").string());
    text[text.size() - 3] =
        text[text.size() - 3] == '1' ? '2' : '1';  // one digit of the last frame
    std::ofstream((dir / "a.bvh").string(), std::ios::binary) << text;
  }
  CHECK(analysis_key(base) != k1);
  Result<CachedAnalysis> stale = load_fresh_analysis(ksa);
  REQUIRE_FALSE(stale.ok());
  CHECK(stale.error().message.find("stale") != std::string::npos);
  CHECK(load_analysis(ksa).ok());  // intact, only out of date
  fs::remove_all(dir);
  fs::remove(ksa);
}

TEST_CASE("save and load through a file") {
  KS_REQUIRE_CMU();
  const std::string path = test::temp_path("cache_test.ksa");
  REQUIRE(save_analysis(path, cmu_analysis(), cmu_recipe(), analysis_key(cmu_recipe())).ok());
  Result<CachedAnalysis> r = load_fresh_analysis(path);
  REQUIRE(r.ok());
  CHECK(r->candidates.size() == cmu_analysis().candidates.size());
  std::filesystem::remove(path);
}

TEST_CASE("a mirrored library's cache says which entries mirror which file") {
  KS_REQUIRE_CMU();
  LibraryAnalysisOptions options;
  options.mirror = true;
  const std::string file = test::cmu_bvh("01_01.bvh");
  Result<LibraryAnalysis> a = analyze_library({file}, options);
  REQUIRE_MESSAGE(a.ok(), (a.ok() ? "" : a.error().message));
  REQUIRE(a->clips.size() == 2);
  const AnalysisRecipe recipe = make_recipe({file}, options);
  CHECK(recipe.mirror);
  CHECK(recipe_options(recipe).mirror);
  Result<CachedAnalysis> r = decode_analysis(encode_analysis(*a, recipe, 9), "mirror.ksa");
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  CHECK(r->recipe.mirror);
  REQUIRE(r->clips.size() == 2);
  CHECK_FALSE(r->clips[0].mirror);
  CHECK(r->clips[1].mirror);
  CHECK(r->clips[1].path == file);
  CHECK(r->clips[1].name == "01_01 (mirror)");
  CHECK(r->clips[1].frames == r->clips[0].frames);
  CHECK(r->candidates.size() == a->candidates.size());
}

TEST_CASE("the candidate budget is part of the recipe a cache keeps") {
  KS_REQUIRE_CMU();
  LibraryAnalysisOptions options;
  options.candidates_per_frame = 7;
  const AnalysisRecipe recipe = make_recipe({test::cmu_bvh("01_01.bvh")}, options);
  CHECK(recipe.candidates_per_frame == 7);
  CHECK(recipe_options(recipe).candidates_per_frame == 7);
  Result<CachedAnalysis> r = decode_analysis(encode_analysis(cmu_analysis(), recipe, 5), "k.ksa");
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  CHECK(r->recipe.candidates_per_frame == 7);
}

TEST_CASE("a version 2 cache, from before mirrored copies, is still read") {
  // The version 2 layout, written out field by field: a recipe, one clip, an empty table.
  ByteWriter w;
  w.put<uint64_t>(1);
  w.put_string("lib/a.bvh");
  w.put<double>(0.5);  // posture floor
  w.put<uint8_t>(1);   // style
  w.put<double>(0.0);  // scale
  w.put<int32_t>(0);   // up y
  w.put<uint64_t>(0);  // joint map overrides
  w.put<uint64_t>(1);  // clips
  w.put_string("lib/a.bvh");
  w.put_string("a");
  w.put<int32_t>(40);    // frames
  w.put<double>(120.0);  // source fps
  w.put<double>(0.01);   // scale
  for (int column = 0; column < 13; ++column) w.put<uint64_t>(0);
  w.put<int32_t>(0);  // z-score scaling
  w.put(ZScoreStats{}.mean);
  w.put(ZScoreStats{}.stddev);
  w.put<int64_t>(0);    // windows
  w.put<double>(0.25);  // distance range
  w.put<double>(4.0);
  w.put<int64_t>(12);  // window pairs
  w.put<uint64_t>(0);  // warnings
  ByteWriter file;
  file.put(std::array<char, 8>{'K', 'S', 'A', 'N', 'A', 'L', 'Y', 'Z'});
  file.put<uint32_t>(2);
  file.put<uint64_t>(77);
  file.put<uint64_t>(w.bytes().size());
  file.put<uint64_t>(hash64(w.bytes()));
  Result<CachedAnalysis> r = decode_analysis(file.bytes() + w.bytes(), "old.ksa");
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  CHECK(r->key == 77);
  CHECK_FALSE(r->recipe.mirror);
  REQUIRE(r->clips.size() == 1);
  CHECK(r->clips[0].name == "a");
  CHECK(r->clips[0].frames == 40);
  CHECK(r->clips[0].scale == 0.01);
  CHECK_FALSE(r->clips[0].mirror);
  CHECK(r->distance_max == 4.0);
  CHECK(r->window_pairs == 12);
  // Version 1 and a version from the future are refused.
  for (uint32_t version : {1u, kAnalysisCacheVersion + 1}) {
    std::string bytes = file.bytes() + w.bytes();
    std::memcpy(bytes.data() + 8, &version, sizeof version);
    Result<CachedAnalysis> refused = decode_analysis(bytes, "old.ksa");
    REQUIRE_FALSE(refused.ok());
    CHECK(test::contains(refused.error().message, "old.ksa: analysis file version"));
  }
}
