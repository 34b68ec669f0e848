#include "core/io/analysis_cache.h"

#include <filesystem>

#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/byte_stream.h"
#include "core/base/read_file.h"

namespace ks {

namespace {

constexpr char kMagic[8] = {'K', 'S', 'A', 'N', 'A', 'L', 'Y', 'Z'};
constexpr std::uintmax_t kMaxCacheBytes = std::uintmax_t{8} << 30;
constexpr size_t kHeaderSize = sizeof(kMagic) + 4 + 8 + 8 + 8;

}  // namespace

AnalysisRecipe make_recipe(const std::vector<std::string>& inputs,
                           const LibraryAnalysisOptions& options) {
  AnalysisRecipe r;
  r.inputs = inputs;
  r.min_posture = options.min_posture;
  r.candidates_per_frame = options.candidates_per_frame;
  r.style = options.style;
  r.scale = options.load.scale;
  r.up = options.load.up;
  r.overrides = options.load.overrides;
  r.mirror = options.mirror;
  return r;
}

LibraryAnalysisOptions recipe_options(const AnalysisRecipe& r) {
  LibraryAnalysisOptions o;
  o.min_posture = r.min_posture;
  o.candidates_per_frame = r.candidates_per_frame;
  o.style = r.style;
  o.load.scale = r.scale;
  o.load.up = r.up;
  o.load.overrides = r.overrides;
  o.mirror = r.mirror;
  return o;
}

namespace {

// Hashes a length before its bytes, so ("a", "bc") and ("ab", "c") differ.
uint64_t hash_piece(std::string_view bytes, uint64_t h) {
  const uint64_t n = bytes.size();
  h = hash64(std::string_view(reinterpret_cast<const char*>(&n), sizeof n), h);
  return hash64(bytes, h);
}

}  // namespace

uint64_t analysis_key(const AnalysisRecipe& recipe) {
  std::vector<std::string> missing;
  const std::vector<std::string> paths = find_bvh_files(recipe.inputs, missing);
  uint64_t h =
      hash_piece("kinesphere analysis " + std::to_string(kAnalysisMathsVersion), hash64(""));
  for (const std::string& m : missing) h = hash_piece("missing " + m, h);
  for (const std::string& p : paths) {
    h = hash_piece(p, h);
    Result<std::string> bytes = read_file(p, BvhLimits{}.max_file_bytes);
    h = hash_piece(bytes ? *bytes : "unreadable " + bytes.error().message, h);
  }
  std::ostringstream params;
  params.precision(17);
  params << "scale=" << recipe.scale << " up=" << static_cast<int>(recipe.up)
         << " min_posture=" << recipe.min_posture << " style=" << recipe.style;
  for (const auto& [role, joint] : recipe.overrides.joints)
    params << ' ' << role_name(role) << '=' << joint;
  if (recipe.mirror) params << " mirror";  // absent otherwise, so older keys stay as they were
  if (recipe.candidates_per_frame != 0)
    params << " candidates_per_frame=" << recipe.candidates_per_frame;  // likewise
  return hash_piece(params.str(), h);
}

std::string encode_analysis(const LibraryAnalysis& a, const AnalysisRecipe& recipe, uint64_t key) {
  // One buffer, reserved once for the columns: the header's size and hash are written last
  // into placeholders, so the 100+ MB body is never copied behind a separate header.
  ByteWriter w;
  size_t column_bytes = 0;
  for_each_column(a.candidates, [&](const auto& col) {
    column_bytes += sizeof(uint64_t) + col.size() * sizeof(col[0]);
  });
  w.reserve(column_bytes + (size_t{1} << 20));
  w.put(kMagic);
  w.put<uint32_t>(kAnalysisCacheVersion);
  w.put<uint64_t>(key);
  const size_t size_at = w.size();
  w.put<uint64_t>(0);
  w.put<uint64_t>(0);
  const size_t body = w.size();
  w.put<uint64_t>(recipe.inputs.size());
  for (const std::string& in : recipe.inputs) w.put_string(in);
  w.put<double>(recipe.min_posture);
  w.put<uint8_t>(recipe.style);
  w.put<double>(recipe.scale);
  w.put<int32_t>(static_cast<int32_t>(recipe.up));
  w.put<uint64_t>(recipe.overrides.joints.size());
  for (const auto& [role, joint] : recipe.overrides.joints) {
    w.put<int32_t>(static_cast<int32_t>(role));
    w.put_string(joint);
  }
  w.put<uint8_t>(recipe.mirror);
  w.put<int32_t>(recipe.candidates_per_frame);
  w.put<uint64_t>(a.clips.size());
  for (const LibraryClip& c : a.clips) {
    w.put_string(c.path);
    w.put_string(c.name);
    w.put<int32_t>(c.frames);
    w.put<double>(c.source_fps);
    w.put<double>(c.scale);
    w.put<uint8_t>(c.mirror);
  }
  for_each_column(a.candidates, [&](const auto& col) { w.put_array(col); });
  w.put<int32_t>(static_cast<int32_t>(a.style_stats.scaling));
  w.put(a.style_stats.mean);
  w.put(a.style_stats.stddev);
  w.put<int64_t>(a.style_stats.window_count);
  w.put<double>(a.distance_min);
  w.put<double>(a.distance_max);
  w.put<int64_t>(a.window_pairs);
  w.put<uint64_t>(a.warnings.size());
  for (const std::string& s : a.warnings) w.put_string(s);

  const std::string_view payload = std::string_view(w.bytes()).substr(body);
  w.put_at<uint64_t>(size_at, payload.size());
  w.put_at<uint64_t>(size_at + sizeof(uint64_t), hash64(payload));
  return w.take();
}

namespace {

// What a decoded cache must hold beyond its layout: clips of zero frames or more, no more frames
// in all than a library may have (a graph is sized by them), and a rectangular candidate table
// that refers to existing clips and frames.
Status check_contents(const CachedAnalysis& out, const std::string& name) {
  int64_t frames = 0;
  for (const LibraryClip& c : out.clips) {
    if (c.frames < 0) return Error{name + ": corrupt analysis file (a clip's frame count)"};
    frames += c.frames;
  }
  if (frames > kMaxLibraryFrames) {
    return Error{name + ": holds " + std::to_string(frames) + " frames, more than the " +
                 std::to_string(kMaxLibraryFrames) + " a library may have"};
  }
  const CandidateTable& t = out.candidates;
  const auto clips = static_cast<int64_t>(out.clips.size());
  bool consistent = true;
  for_each_column(t, [&](const auto& col) { consistent &= col.size() == t.size(); });
  for (size_t k = 0; consistent && k < t.size(); ++k) {
    consistent = t.src_clip[k] >= 0 && t.src_clip[k] < clips && t.dst_clip[k] >= 0 &&
                 t.dst_clip[k] < clips && t.src_frame[k] >= 0 &&
                 t.src_frame[k] < out.clips[t.src_clip[k]].frames && t.dst_frame[k] >= 0 &&
                 t.dst_frame[k] < out.clips[t.dst_clip[k]].frames;
  }
  if (!consistent) return Error{name + ": corrupt analysis file (candidate table)"};
  return Ok{};
}

}  // namespace

Result<CachedAnalysis> decode_analysis(std::string_view bytes, const std::string& name) {
  if (bytes.size() < kHeaderSize || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    return Error{name + ": not a Kinesphere analysis file"};
  ByteReader h(bytes.substr(sizeof(kMagic), kHeaderSize - sizeof(kMagic)));
  const uint32_t version = h.get<uint32_t>();
  if (version < kOldestAnalysisCacheVersion || version > kAnalysisCacheVersion)
    return Error{name + ": analysis file version " + std::to_string(version) +
                 ", this program reads " + std::to_string(kOldestAnalysisCacheVersion) + " to " +
                 std::to_string(kAnalysisCacheVersion) + " (re-run the analysis)"};
  const bool has_mirror = version >= 3;  // mirrored copies came with version 3
  const bool has_budget = version >= 4;  // and the candidate budget with version 4
  CachedAnalysis out;
  out.key = h.get<uint64_t>();
  const uint64_t size = h.get<uint64_t>();
  const uint64_t checksum = h.get<uint64_t>();
  std::string_view payload = bytes.substr(kHeaderSize);
  if (payload.size() != size)
    return Error{name + ": truncated or extended analysis file (" + std::to_string(payload.size()) +
                 " of " + std::to_string(size) + " bytes)"};
  if (hash64(payload) != checksum)
    return Error{name + ": corrupt analysis file (checksum mismatch)"};

  ByteReader r(payload);
  const uint64_t inputs = r.get<uint64_t>();
  for (uint64_t i = 0; i < inputs && r.ok(); ++i) out.recipe.inputs.push_back(r.get_string());
  out.recipe.min_posture = r.get<double>();
  out.recipe.style = r.get<uint8_t>() != 0;
  out.recipe.scale = r.get<double>();
  const int32_t up = r.get<int32_t>();
  out.recipe.up = up == 1 ? UpAxis::z : UpAxis::y;
  const uint64_t overrides = r.get<uint64_t>();
  for (uint64_t i = 0; i < overrides && r.ok(); ++i) {
    const int32_t role = r.get<int32_t>();
    std::string joint = r.get_string();
    if (role < 0 || role >= kRoleCount) return Error{name + ": corrupt analysis file (joint map)"};
    out.recipe.overrides.joints[static_cast<Role>(role)] = std::move(joint);
  }
  if (up != 0 && up != 1) return Error{name + ": corrupt analysis file (up axis)"};
  if (has_mirror) out.recipe.mirror = r.get<uint8_t>() != 0;
  if (has_budget) out.recipe.candidates_per_frame = r.get<int32_t>();
  if (out.recipe.candidates_per_frame < 0)
    return Error{name + ": corrupt analysis file (candidates per frame)"};
  const uint64_t clips = r.get<uint64_t>();
  if (clips > r.remaining()) return Error{name + ": corrupt analysis file (clip count)"};
  for (uint64_t i = 0; i < clips && r.ok(); ++i) {
    LibraryClip c;
    c.path = r.get_string();
    c.name = r.get_string();
    c.frames = r.get<int32_t>();
    c.source_fps = r.get<double>();
    c.scale = r.get<double>();
    if (has_mirror) c.mirror = r.get<uint8_t>() != 0;
    out.clips.push_back(std::move(c));
  }
  for_each_column(out.candidates, [&](auto& col) {
    col = r.get_array<typename std::decay_t<decltype(col)>::value_type>();
  });
  const int32_t scaling = r.get<int32_t>();
  if (scaling < 0 || scaling > static_cast<int32_t>(FeatureScaling::raw))
    return Error{name + ": corrupt analysis file (feature scaling)"};
  out.style_stats.scaling = static_cast<FeatureScaling>(scaling);
  out.style_stats.mean = r.get<decltype(out.style_stats.mean)>();
  out.style_stats.stddev = r.get<decltype(out.style_stats.stddev)>();
  out.style_stats.window_count = r.get<int64_t>();
  out.distance_min = r.get<double>();
  out.distance_max = r.get<double>();
  out.window_pairs = r.get<int64_t>();
  const uint64_t warnings = r.get<uint64_t>();
  for (uint64_t i = 0; i < warnings && r.ok(); ++i) out.warnings.push_back(r.get_string());
  if (!r.ok() || !r.at_end()) return Error{name + ": corrupt analysis file (layout)"};
  if (Status checked = check_contents(out, name); !checked) return checked.error();
  return out;
}

Status save_analysis(const std::string& path, const LibraryAnalysis& analysis,
                     const AnalysisRecipe& recipe, uint64_t key) {
  return write_file_atomically(path, encode_analysis(analysis, recipe, key));
}

Result<CachedAnalysis> load_analysis(const std::string& path) {
  Result<std::string> bytes = read_file(path, kMaxCacheBytes);
  if (!bytes) return bytes.error();
  return decode_analysis(*bytes, path);
}

}  // namespace ks

namespace ks {

bool is_fresh(const CachedAnalysis& cached) {
  return analysis_key(cached.recipe) == cached.key;
}

Error stale_analysis_error(const std::string& path, const AnalysisRecipe& recipe) {
  std::string message = path +
                        ": stale analysis: its BVH files or folders changed since it was made "
                        "(run analyze again)";
  for (const std::string& input : recipe.inputs) {
    std::error_code ec;
    if (std::filesystem::exists(input, ec)) continue;
    // A relative input is read from the working folder: from another folder it is missing and
    // the cache looks stale although nothing changed.
    if (std::filesystem::path(input).is_relative()) {
      return Error{message + "; its input " + input +
                   " is relative to the folder analyze ran in: run from there, or analyse with "
                   "absolute paths"};
    }
    return Error{message + "; its input " + input + " is gone (moved, renamed or deleted?)"};
  }
  return Error{message};
}

Result<CachedAnalysis> load_fresh_analysis(const std::string& path) {
  Result<CachedAnalysis> cached = load_analysis(path);
  if (!cached) return cached;
  if (!is_fresh(*cached)) return stale_analysis_error(path, cached->recipe);
  return cached;
}

}  // namespace ks
