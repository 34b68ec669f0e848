#include "core/analysis/style_library.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <numeric>
#include <string>

namespace ks {
namespace {

ThreadPool& pool_of(const StyleLibraryOptions& o) {
  return o.pool ? *o.pool : shared_thread_pool();
}

}  // namespace

Result<LibraryStyle> analyze_library_style(std::span<const CanonicalMotion> clips,
                                           const StyleLibraryOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (clips.empty()) return Error{"the library has no clip"};
  if (Status s = validate_style_options(o.style); !s) return s.error();
  LibraryStyle lib;
  lib.features.resize(clips.size());
  std::vector<Error> errors(clips.size());
  std::vector<char> failed(clips.size(), 0);
  auto run = [&](const std::function<void(int64_t)>& body) {
    return pool_of(o).parallel_for(
        static_cast<int64_t>(clips.size()), [&](int64_t c, int) { body(c); }, o.cancel);
  };
  const bool done = run([&](int64_t c) {
    Result<LmaFeatures> f = compute_lma_features(clips[c], o.lma);
    if (f) {
      lib.features[c] = std::move(*f);
    } else {
      errors[c] = f.error();
      failed[c] = 1;
    }
  });
  if (!done) return Error{"style analysis cancelled"};
  for (size_t c = 0; c < clips.size(); ++c) {
    if (failed[c]) return Error{"clip " + std::to_string(c) + ": " + errors[c].message};
  }
  std::vector<const LmaFeatures*> pointers;
  for (const LmaFeatures& f : lib.features) pointers.push_back(&f);
  Result<ZScoreStats> stats = fit_zscore(pointers, o.scaling);
  if (!stats) return stats.error();
  lib.stats = *stats;
  lib.vectors.resize(clips.size());
  const bool scored = run([&](int64_t c) {
    Result<StyleVectors> v = style_vectors(lib.features[c], lib.stats, o.style);
    if (v) {
      lib.vectors[c] = std::move(*v);
    } else {
      errors[c] = v.error();
      failed[c] = 1;
    }
  });
  if (!scored) return Error{"style analysis cancelled"};
  for (size_t c = 0; c < clips.size(); ++c) {
    if (failed[c]) return Error{"clip " + std::to_string(c) + ": " + errors[c].message};
  }
  lib.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return lib;
}

Result<StyleVectors> score_example(const CanonicalMotion& clip, const LibraryStyle& library,
                                   const StyleLibraryOptions& o) {
  Result<LmaFeatures> f = compute_lma_features(clip, o.lma);
  if (!f) return f.error();
  return style_vectors(*f, library.stats, o.style);
}

Status fill_style_columns(CandidateTable& table, std::span<const StyleVectors> vectors,
                          const StyleLibraryOptions& o) {
  if (Status s = validate_candidate_table(table); !s) return s;
  if (Status s = validate_style_options(o.style); !s) return s;
  const size_t n = table.size();
  const int clips = static_cast<int>(vectors.size());
  for (size_t k = 0; k < n; ++k) {
    if (table.src_clip[k] < 0 || table.src_clip[k] >= clips || table.dst_clip[k] < 0 ||
        table.dst_clip[k] >= clips) {
      return Error{"candidate " + std::to_string(k) + " names a clip outside the library"};
    }
    if (vectors[table.src_clip[k]].row_of_frame(table.src_frame[k]) < 0 ||
        vectors[table.dst_clip[k]].row_of_frame(table.dst_frame[k]) < 0) {
      return Error{"candidate " + std::to_string(k) + " names a frame without a valid LMA window"};
    }
  }
  // Rows are sorted by source frame, so rows of one clip pair are scattered; batch them by
  // (source clip, destination clip) and run one batch per item.
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  auto key = [&](size_t k) { return std::pair(table.src_clip[k], table.dst_clip[k]); };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  std::vector<size_t> batch_start;
  for (size_t i = 0; i < n; ++i) {
    if (i == 0 || key(order[i]) != key(order[i - 1])) batch_start.push_back(i);
  }
  batch_start.push_back(n);
  std::array<std::vector<float>, kStyleComponentCount> s;
  for (auto& column : s) column.resize(n);
  std::vector<char> failed(batch_start.size(), 0);
  const bool done = pool_of(o).parallel_for(
      static_cast<int64_t>(batch_start.size()) - 1,
      [&](int64_t b, int) {
        const size_t lo = batch_start[b], hi = batch_start[b + 1];
        std::vector<WindowPair> pairs(hi - lo);
        for (size_t i = lo; i < hi; ++i)
          pairs[i - lo] = {table.src_frame[order[i]], table.dst_frame[order[i]]};
        Result<PairSimilarities> r = pair_similarities(
            vectors[table.src_clip[order[lo]]], vectors[table.dst_clip[order[lo]]], pairs, o.style);
        if (!r) {
          failed[b] = 1;
          return;
        }
        for (int c = 0; c < kStyleComponentCount; ++c) {
          for (size_t i = lo; i < hi; ++i) s[c][order[i]] = static_cast<float>(r->s[c][i - lo]);
        }
      },
      o.cancel);
  if (!done) return Error{"style similarity cancelled"};
  if (std::find(failed.begin(), failed.end(), 1) != failed.end()) {
    return Error{"style vectors of the library do not share one component layout"};
  }
  table.s_body = std::move(s[0]);
  table.s_effort = std::move(s[1]);
  table.s_shape = std::move(s[2]);
  table.s_space = std::move(s[3]);
  return Ok{};
}

Result<std::vector<StyleVectors>> library_style_vectors(std::span<const CanonicalMotion> clips,
                                                        const ZScoreStats& stats,
                                                        const StyleLibraryOptions& o) {
  if (stats.window_count <= 0) {
    return Error{"style guide: the library has no style statistics (analysed without style?)"};
  }
  if (Status s = validate_style_options(o.style); !s) return s.error();
  std::vector<StyleVectors> out(clips.size());
  std::vector<Error> errors(clips.size());
  std::vector<char> failed(clips.size(), 0);
  // One result slot per clip, so the outcome does not depend on the thread count.
  ThreadPool& pool = o.pool ? *o.pool : shared_thread_pool();
  const bool done = pool.parallel_for(
      static_cast<int64_t>(clips.size()),
      [&](int64_t c, int) {
        Result<LmaFeatures> f = compute_lma_features(clips[c], o.lma);
        Result<StyleVectors> v =
            f ? style_vectors(*f, stats, o.style) : Result<StyleVectors>(f.error());
        if (v) {
          out[c] = std::move(*v);
        } else {
          errors[c] = v.error();
          failed[c] = 1;
        }
      },
      o.cancel);
  if (!done) return Error{"style guide: cancelled"};
  for (size_t c = 0; c < clips.size(); ++c) {
    if (failed[c])
      return Error{"style guide: clip " + std::to_string(c) + ": " + errors[c].message};
  }
  return out;
}

}  // namespace ks
