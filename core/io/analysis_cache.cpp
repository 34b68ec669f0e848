#include "core/io/analysis_cache.h"

#include <fstream>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/byte_stream.h"

namespace ks {

namespace {

constexpr char kMagic[8] = {'K', 'S', 'A', 'N', 'A', 'L', 'Y', 'Z'};
constexpr size_t kHeaderSize = sizeof(kMagic) + 4 + 8 + 8 + 8;

Result<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open file"};
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Error{path + ": read error"};
  return ss.str();
}

// Columns in a fixed order, shared by the writer and the reader.
template <class Table, class F>
void for_each_int_column(Table& t, F f) {
  f(t.src_clip), f(t.src_frame), f(t.dst_clip), f(t.dst_frame);
}
template <class Table, class F>
void for_each_float_column(Table& t, F f) {
  f(t.distance), f(t.theta), f(t.x0), f(t.z0), f(t.posture), f(t.s_body), f(t.s_effort), f(t.s_shape),
      f(t.s_space);
}

}  // namespace

Result<uint64_t> analysis_key(const std::vector<std::string>& inputs, const LibraryAnalysisOptions& options) {
  std::vector<std::string> errors;
  const std::vector<std::string> paths = find_bvh_files(inputs, errors);
  if (!errors.empty()) return Error{errors.front()};
  uint64_t h = fnv1a64("kinesphere analysis " + std::to_string(kAnalysisCacheVersion));
  for (const std::string& p : paths) {
    Result<std::string> bytes = read_file(p);
    if (!bytes) return bytes.error();
    h = fnv1a64(p, h);
    h = fnv1a64(*bytes, h);
  }
  std::ostringstream params;
  params.precision(17);
  params << "scale=" << options.load.scale << " up=" << static_cast<int>(options.load.up)
         << " min_posture=" << options.min_posture << " style=" << options.style;
  for (const auto& [role, joint] : options.load.overrides.joints) params << ' ' << role_name(role) << '=' << joint;
  return fnv1a64(params.str(), h);
}

std::string encode_analysis(const LibraryAnalysis& a, uint64_t key) {
  ByteWriter w;
  w.put<uint64_t>(a.clips.size());
  for (const LibraryClip& c : a.clips) {
    w.put_string(c.path);
    w.put_string(c.name);
    w.put<int32_t>(c.frames);
    w.put<double>(c.source_fps);
    w.put<double>(c.scale);
  }
  for_each_int_column(a.candidates, [&](const auto& col) { w.put_array(col); });
  for_each_float_column(a.candidates, [&](const auto& col) { w.put_array(col); });
  w.put<int32_t>(static_cast<int32_t>(a.style_stats.scaling));
  w.put(a.style_stats.mean);
  w.put(a.style_stats.stddev);
  w.put<int64_t>(a.style_stats.window_count);
  w.put<double>(a.distance_min);
  w.put<double>(a.distance_max);
  w.put<int64_t>(a.window_pairs);
  w.put(a.seconds);
  w.put<uint64_t>(a.warnings.size());
  for (const std::string& s : a.warnings) w.put_string(s);

  ByteWriter header;
  header.put(kMagic);
  header.put<uint32_t>(kAnalysisCacheVersion);
  header.put<uint64_t>(key);
  header.put<uint64_t>(w.bytes().size());
  header.put<uint64_t>(fnv1a64(w.bytes()));
  return header.bytes() + w.bytes();
}

Result<CachedAnalysis> decode_analysis(std::string_view bytes, const std::string& name) {
  if (bytes.size() < kHeaderSize || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    return Error{name + ": not a Kinesphere analysis file"};
  ByteReader h(bytes.substr(sizeof(kMagic), kHeaderSize - sizeof(kMagic)));
  const uint32_t version = h.get<uint32_t>();
  if (version != kAnalysisCacheVersion)
    return Error{name + ": analysis file version " + std::to_string(version) + ", this program needs " +
                 std::to_string(kAnalysisCacheVersion) + " (re-run the analysis)"};
  CachedAnalysis out;
  out.key = h.get<uint64_t>();
  const uint64_t size = h.get<uint64_t>();
  const uint64_t checksum = h.get<uint64_t>();
  std::string_view payload = bytes.substr(kHeaderSize);
  if (payload.size() != size)
    return Error{name + ": truncated or extended analysis file (" + std::to_string(payload.size()) + " of " +
                 std::to_string(size) + " bytes)"};
  if (fnv1a64(payload) != checksum) return Error{name + ": corrupt analysis file (checksum mismatch)"};

  ByteReader r(payload);
  const uint64_t clips = r.get<uint64_t>();
  if (clips > r.remaining()) return Error{name + ": corrupt analysis file (clip count)"};
  for (uint64_t i = 0; i < clips && r.ok(); ++i) {
    LibraryClip c;
    c.path = r.get_string();
    c.name = r.get_string();
    c.frames = r.get<int32_t>();
    c.source_fps = r.get<double>();
    c.scale = r.get<double>();
    out.clips.push_back(std::move(c));
  }
  for_each_int_column(out.candidates, [&](auto& col) { col = r.get_array<int32_t>(); });
  for_each_float_column(out.candidates, [&](auto& col) { col = r.get_array<float>(); });
  out.style_stats.scaling = static_cast<FeatureScaling>(r.get<int32_t>());
  out.style_stats.mean = r.get<decltype(out.style_stats.mean)>();
  out.style_stats.stddev = r.get<decltype(out.style_stats.stddev)>();
  out.style_stats.window_count = r.get<int64_t>();
  out.distance_min = r.get<double>();
  out.distance_max = r.get<double>();
  out.window_pairs = r.get<int64_t>();
  out.seconds = r.get<AnalysisTimings>();
  const uint64_t warnings = r.get<uint64_t>();
  for (uint64_t i = 0; i < warnings && r.ok(); ++i) out.warnings.push_back(r.get_string());
  if (!r.ok() || !r.at_end()) return Error{name + ": corrupt analysis file (layout)"};

  // The table must be rectangular and refer to existing clips and frames.
  const CandidateTable& t = out.candidates;
  bool consistent = true;
  for_each_int_column(t, [&](const auto& col) { consistent &= col.size() == t.size(); });
  for_each_float_column(t, [&](const auto& col) { consistent &= col.size() == t.size(); });
  for (size_t k = 0; consistent && k < t.size(); ++k) {
    consistent = t.src_clip[k] >= 0 && t.src_clip[k] < static_cast<int64_t>(clips) && t.dst_clip[k] >= 0 &&
                 t.dst_clip[k] < static_cast<int64_t>(clips) && t.src_frame[k] >= 0 &&
                 t.src_frame[k] < out.clips[t.src_clip[k]].frames && t.dst_frame[k] >= 0 &&
                 t.dst_frame[k] < out.clips[t.dst_clip[k]].frames;
  }
  if (!consistent) return Error{name + ": corrupt analysis file (candidate table)"};
  return out;
}

Status save_analysis(const std::string& path, const LibraryAnalysis& analysis, uint64_t key) {
  return write_file_atomically(path, encode_analysis(analysis, key));
}

Result<CachedAnalysis> load_analysis(const std::string& path) {
  Result<std::string> bytes = read_file(path);
  if (!bytes) return bytes.error();
  return decode_analysis(*bytes, path);
}

}  // namespace ks
