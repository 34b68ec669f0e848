#include "core/analysis/pair_heatmap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "core/analysis/posture_distance.h"
#include "core/analysis/style.h"

namespace ks {
namespace {

constexpr int kPoints = kWindowLength * kRoleCount;  // 560 points per window cloud
// Cell rows per pool item: large enough for an efficient GEMM, small enough that two threads
// share a 256-row heatmap evenly and a cancel is seen within a few milliseconds.
constexpr int kRowsPerBlock = 16;

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The sample windows of one axis, packed so that the three window sums of the closed form are
// dot products of rows: xz = [x…, z…], rot = [z…, −x…] and y = [y…] over the 560 points, with x
// and z centred on the window's own mean (the optimal translation then vanishes, and the sums
// stay small, which keeps the products accurate). norm is Σ‖p‖² of the centred cloud.
struct PackedWindows {
  RowMatrix xz, rot, y;
  std::vector<double> norm;
};

PackedWindows pack_windows(const CanonicalMotion& m, const HeatmapAxis& axis) {
  PackedWindows p;
  p.xz.resize(axis.cells, 2 * kPoints);
  p.rot.resize(axis.cells, 2 * kPoints);
  p.y.resize(axis.cells, kPoints);
  p.norm.assign(static_cast<size_t>(axis.cells), 0.0);
  for (int r = 0; r < axis.cells; ++r) {
    const std::span<const Vec3> w = window_points(m, axis.sample_frame(r));
    double mx = 0.0, mz = 0.0;
    for (const Vec3& q : w) {
      mx += q.x();
      mz += q.z();
    }
    mx /= kPoints;
    mz /= kPoints;
    double norm = 0.0;
    for (int k = 0; k < kPoints; ++k) {
      const double x = w[k].x() - mx, y = w[k].y(), z = w[k].z() - mz;
      p.xz(r, k) = x;
      p.xz(r, kPoints + k) = z;
      p.rot(r, k) = z;
      p.rot(r, kPoints + k) = -x;
      p.y(r, k) = y;
      norm += x * x + y * y + z * z;
    }
    p.norm[static_cast<size_t>(r)] = norm;
  }
  return p;
}

Status check_style_covers(const StyleVectors& v, const CanonicalMotion& m, const char* name) {
  const int first = first_anchor(), last = first_anchor() + anchor_count(m.frame_count) - 1;
  if (v.row_of_frame(first) < 0 || v.row_of_frame(last) < 0) {
    return Error{std::string("the style vectors of clip ") + name +
                 " do not cover its valid windows (made from another clip?)"};
  }
  return Ok{};
}

bool in_band(const PairHeatmap& h, int row, int col) {
  return h.same_clip &&
         std::abs(h.axis_a.sample_frame(row) - h.axis_b.sample_frame(col)) < kSameClipBand;
}

float weighted(const std::array<float, kStyleComponentCount>& s, const StyleWeights& w) {
  if (std::isnan(s[0])) return kNaN;
  std::array<double, kStyleComponentCount> d;
  for (int c = 0; c < kStyleComponentCount; ++c) d[c] = s[c];
  return static_cast<float>(combined_similarity(d, w));
}

}  // namespace

int HeatmapAxis::cell_of_frame(int frame) const {
  if (frame < first_frame || frame >= first_frame + anchor_count) return -1;
  return (frame - first_frame) / stride;
}

int HeatmapAxis::last_frame_of_cell(int cell) const {
  return std::min(first_frame + (cell + 1) * stride, first_frame + anchor_count) - 1;
}

int HeatmapAxis::sample_frame(int cell) const {
  return (first_frame_of_cell(cell) + last_frame_of_cell(cell)) / 2;
}

HeatmapAxis make_heatmap_axis(int frame_count, int max_cells) {
  HeatmapAxis axis;
  axis.first_frame = first_anchor();
  axis.anchor_count = anchor_count(frame_count);
  if (axis.anchor_count == 0 || max_cells < 1) {
    axis.anchor_count = 0;
    return axis;
  }
  axis.stride = (axis.anchor_count + max_cells - 1) / max_cells;
  axis.cells = (axis.anchor_count + axis.stride - 1) / axis.stride;
  return axis;
}

Result<std::vector<HeatmapCandidate>> pair_candidates(const CandidateTable& table, int32_t clip_a,
                                                      int32_t clip_b) {
  if (Status s = validate_candidate_table(table); !s) return s.error();
  // Rows are sorted by source clip: find that clip's run, then filter by destination.
  const auto begin = std::lower_bound(table.src_clip.begin(), table.src_clip.end(), clip_a);
  const auto end = std::upper_bound(begin, table.src_clip.end(), clip_a);
  std::vector<HeatmapCandidate> out;
  for (size_t k = static_cast<size_t>(begin - table.src_clip.begin());
       k < static_cast<size_t>(end - table.src_clip.begin()); ++k) {
    if (table.dst_clip[k] != clip_b) continue;
    HeatmapCandidate c;
    c.row = static_cast<int32_t>(k);
    c.frame_a = table.src_frame[k];
    c.frame_b = table.dst_frame[k];
    c.posture = table.posture[k];
    c.s = {table.s_body[k], table.s_effort[k], table.s_shape[k], table.s_space[k]};
    out.push_back(c);
  }
  return out;
}

Status validate_pair_heatmap_input(const PairHeatmapInput& in) {
  if (in.a == nullptr || in.b == nullptr) return Error{"the heatmap needs two clips"};
  if (Status s = validate_posture_motion(*in.a, "A"); !s) return s;
  if (Status s = validate_posture_motion(*in.b, "B"); !s) return s;
  if ((in.style_a == nullptr) != (in.style_b == nullptr)) {
    return Error{"style vectors must be given for both clips or for neither"};
  }
  if (in.style_a != nullptr) {
    if (Status s = validate_style_options(in.style); !s) return s;
    if (Status s = check_style_covers(*in.style_a, *in.a, "A"); !s) return s;
    if (Status s = check_style_covers(*in.style_b, *in.b, "B"); !s) return s;
    for (int c = 0; c < kStyleComponentCount; ++c) {
      if (in.style_a->unit[c].cols() != in.style_b->unit[c].cols() ||
          in.style_a->unit[c].rows() != in.style_a->rows() ||
          in.style_b->unit[c].rows() != in.style_b->rows()) {
        return Error{"the style vectors of the two clips have different component layouts"};
      }
    }
  }
  if (!std::isfinite(in.distance_min) || !std::isfinite(in.distance_max) ||
      in.distance_min > in.distance_max) {
    return Error{"the library's posture distance range is empty or not finite"};
  }
  if (in.max_cells < 1 || in.max_cells > 4096) {
    return Error{"heatmap cells per side must be in [1, 4096], got " +
                 std::to_string(in.max_cells)};
  }
  const HeatmapAxis ax = make_heatmap_axis(in.a->frame_count, in.max_cells);
  const HeatmapAxis bx = make_heatmap_axis(in.b->frame_count, in.max_cells);
  for (size_t k = 0; k < in.candidates.size(); ++k) {
    const HeatmapCandidate& c = in.candidates[k];
    if (ax.cell_of_frame(c.frame_a) < 0 || bx.cell_of_frame(c.frame_b) < 0) {
      return Error{"candidate " + std::to_string(k) + " (" + std::to_string(c.frame_a) + " -> " +
                   std::to_string(c.frame_b) + ") is not a pair of valid windows of the clips"};
    }
  }
  return Ok{};
}

Result<PairHeatmap> compute_pair_heatmap(const PairHeatmapInput& in) {
  if (Status s = validate_pair_heatmap_input(in); !s) return s.error();
  const auto start = std::chrono::steady_clock::now();
  PairHeatmap h;
  h.clip_a = in.clip_a;
  h.clip_b = in.clip_b;
  h.same_clip = in.same_clip;
  h.axis_a = make_heatmap_axis(in.a->frame_count, in.max_cells);
  h.axis_b = make_heatmap_axis(in.b->frame_count, in.max_cells);
  h.has_style = in.style_a != nullptr;
  h.weights = in.weights;
  const int rows = h.rows(), cols = h.cols();
  const size_t cells = static_cast<size_t>(rows) * cols;
  h.distance.assign(cells, kNaN);
  h.posture.assign(cells, kNaN);
  if (h.has_style) {
    for (auto& s : h.style) s.assign(cells, kNaN);
    h.similarity.assign(cells, kNaN);
  }

  const PackedWindows pa = pack_windows(*in.a, h.axis_a);
  const PackedWindows pb = pack_windows(*in.b, h.axis_b);
  const double range = in.distance_max - in.distance_min;
  const int blocks = (rows + kRowsPerBlock - 1) / kRowsPerBlock;
  ThreadPool& pool = in.pool != nullptr ? *in.pool : shared_thread_pool();

  auto run_block = [&](int64_t item, int /*worker*/) {
    const int r0 = static_cast<int>(item) * kRowsPerBlock;
    const int nr = std::min(kRowsPerBlock, rows - r0);
    // Σ xx′ + zz′ + yy′ split in its rotation part (c1) and y part (c3); c2 = Σ xz′ − zx′.
    const RowMatrix c1 = pa.xz.middleRows(r0, nr) * pb.xz.transpose();
    const RowMatrix c2 = pa.xz.middleRows(r0, nr) * pb.rot.transpose();
    const RowMatrix c3 = pa.y.middleRows(r0, nr) * pb.y.transpose();
    std::vector<WindowPair> pairs;
    std::vector<size_t> pair_cell;
    for (int i = 0; i < nr; ++i) {
      const int r = r0 + i;
      for (int c = 0; c < cols; ++c) {
        if (in_band(h, r, c)) continue;
        const size_t k = h.index(r, c);
        const double d =
            std::max(0.0, pa.norm[static_cast<size_t>(r)] + pb.norm[static_cast<size_t>(c)] -
                              2.0 * c3(i, c) - 2.0 * std::hypot(c1(i, c), c2(i, c)));
        h.distance[k] = static_cast<float>(d);
        h.posture[k] = static_cast<float>(range > 0.0 ? 1.0 - (d - in.distance_min) / range : 1.0);
        if (h.has_style) {
          pairs.push_back({h.axis_a.sample_frame(r), h.axis_b.sample_frame(c)});
          pair_cell.push_back(k);
        }
      }
    }
    if (!h.has_style || pairs.empty()) return;
    // Validated above: every sample frame has a style window, so this cannot fail.
    Result<PairSimilarities> s = pair_similarities(*in.style_a, *in.style_b, pairs, in.style);
    if (!s) return;
    for (size_t p = 0; p < pairs.size(); ++p) {
      std::array<float, kStyleComponentCount> v;
      for (int c = 0; c < kStyleComponentCount; ++c)
        v[c] = h.style[c][pair_cell[p]] = static_cast<float>(s->s[c][p]);
      h.similarity[pair_cell[p]] = weighted(v, h.weights);
    }
  };
  if (!pool.parallel_for(blocks, run_block, in.cancel, in.progress)) {
    PairHeatmap cancelled;
    cancelled.cancelled = true;
    return cancelled;
  }

  h.candidates = in.candidates;
  for (HeatmapCandidate& c : h.candidates) {
    c.cell_a = h.axis_a.cell_of_frame(c.frame_a);
    c.cell_b = h.axis_b.cell_of_frame(c.frame_b);
    c.similarity = h.has_style ? weighted(c.s, h.weights) : kNaN;
  }
  h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return h;
}

void reweight_pair_heatmap(PairHeatmap& h, const StyleWeights& weights) {
  h.weights = weights;
  if (!h.has_style) return;
  for (size_t k = 0; k < h.similarity.size(); ++k) {
    h.similarity[k] =
        weighted({h.style[0][k], h.style[1][k], h.style[2][k], h.style[3][k]}, weights);
  }
  for (HeatmapCandidate& c : h.candidates) c.similarity = weighted(c.s, weights);
}

}  // namespace ks
