// The similarity heatmap of two clips: binning, invalid inputs, cell values against the
// brute-force window distance and the style similarity of the sample pairs, the same-clip
// band, candidate placement, live reweighting and graph marks, cancellation and thread-count
// independence, on CMU clips and hand-made motions.

#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "core/analysis/library_analysis.h"
#include "core/analysis/pair_heatmap.h"
#include "core/analysis/posture_distance.h"
#include "core/analysis/style_library.h"
#include "core/graph/heatmap_kept.h"
#include "core/graph/motion_graph.h"
#include "tests/core/analysis/posture_test_motions.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// The CMU library analysed once for every test case that reads it, with its style vectors.
struct CmuLibrary {
  LibraryAnalysis analysis;
  std::vector<StyleVectors> vectors;
};

const CmuLibrary& cmu_library() {
  static const CmuLibrary lib = [] {
    CmuLibrary out;
    Result<LibraryAnalysis> r = analyze_library({KS_CMU_BVH});
    REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
    out.analysis = std::move(r).value();
    Result<std::vector<StyleVectors>> v =
        library_style_vectors(out.analysis.canonical, out.analysis.style_stats);
    REQUIRE_MESSAGE(v.ok(), (v.ok() ? "" : v.error().message));
    out.vectors = std::move(v).value();
    return out;
  }();
  return lib;
}

PairHeatmapInput cmu_input(const CmuLibrary& lib, int a, int b) {
  PairHeatmapInput in;
  in.a = &lib.analysis.canonical[static_cast<size_t>(a)];
  in.b = &lib.analysis.canonical[static_cast<size_t>(b)];
  in.clip_a = a;
  in.clip_b = b;
  in.same_clip = a == b;
  in.style_a = &lib.vectors[static_cast<size_t>(a)];
  in.style_b = &lib.vectors[static_cast<size_t>(b)];
  in.distance_min = lib.analysis.distance_min;
  in.distance_max = lib.analysis.distance_max;
  Result<std::vector<HeatmapCandidate>> c = pair_candidates(lib.analysis.candidates, a, b);
  REQUIRE(c.ok());
  in.candidates = std::move(c).value();
  return in;
}

// P of a window pair with the library's range, as the candidates define it.
double posture_of(double d, double dmin, double dmax) {
  return dmax > dmin ? 1.0 - (d - dmin) / (dmax - dmin) : 1.0;
}

bool same_bits(const std::vector<float>& x, const std::vector<float>& y) {
  if (x.size() != y.size()) return false;
  for (size_t k = 0; k < x.size(); ++k) {
    if (std::isnan(x[k]) != std::isnan(y[k])) return false;
    if (!std::isnan(x[k]) && x[k] != y[k]) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("pair heatmap rejects every invalid input") {
  const CanonicalMotion m = test::synthetic_motion(1, 80);
  const CanonicalMotion short_clip = test::synthetic_motion(2, 30);
  PairHeatmapInput good;
  good.a = &m;
  good.b = &m;
  good.distance_max = 1.0;
  REQUIRE(validate_pair_heatmap_input(good).ok());

  PairHeatmapInput in = good;
  in.a = nullptr;
  CHECK_FALSE(validate_pair_heatmap_input(in).ok());
  in = good;
  in.b = &short_clip;
  CHECK_FALSE(validate_pair_heatmap_input(in).ok());
  in = good;
  in.distance_min = 2.0;  // min > max
  CHECK_FALSE(validate_pair_heatmap_input(in).ok());
  in = good;
  in.distance_max = std::nan("");
  CHECK_FALSE(validate_pair_heatmap_input(in).ok());
  in = good;
  in.max_cells = 0;
  CHECK_FALSE(validate_pair_heatmap_input(in).ok());
  in.max_cells = 5000;
  CHECK_FALSE(validate_pair_heatmap_input(in).ok());
  in = good;
  StyleVectors v;
  in.style_a = &v;  // only one clip's vectors
  CHECK_FALSE(validate_pair_heatmap_input(in).ok());
  in.style_b = &v;  // vectors that cover no window
  CHECK_FALSE(validate_pair_heatmap_input(in).ok());
  in = good;
  HeatmapCandidate c;
  c.frame_a = 5;  // no full window
  c.frame_b = 20;
  in.candidates.push_back(c);
  CHECK_FALSE(validate_pair_heatmap_input(in).ok());
  CHECK_FALSE(compute_pair_heatmap(in).ok());
}

TEST_CASE("anchors are binned into at most G cells that cover every anchor once") {
  for (int frames : {35, 36, 100, 290, 291, 2000, 7000}) {
    for (int g : {1, 7, 256}) {
      const HeatmapAxis axis = make_heatmap_axis(frames, g);
      CAPTURE(frames);
      CAPTURE(g);
      REQUIRE(axis.anchor_count == anchor_count(frames));
      CHECK(axis.cells >= 1);
      CHECK(axis.cells <= g);
      int expected_cell = 0;
      for (int f = first_anchor(); f < first_anchor() + axis.anchor_count; ++f) {
        const int cell = axis.cell_of_frame(f);
        CHECK((cell == expected_cell || cell == expected_cell + 1));
        expected_cell = cell;
        CHECK(axis.first_frame_of_cell(cell) <= f);
        CHECK(f <= axis.last_frame_of_cell(cell));
      }
      CHECK(expected_cell == axis.cells - 1);
      for (int c = 0; c < axis.cells; ++c) CHECK(axis.cell_of_frame(axis.sample_frame(c)) == c);
      CHECK(axis.cell_of_frame(first_anchor() - 1) == -1);
      CHECK(axis.cell_of_frame(first_anchor() + axis.anchor_count) == -1);
    }
  }
  CHECK(make_heatmap_axis(34, 256).cells == 0);
}

TEST_CASE("hand-made motions: a moved copy matches itself on the diagonal, the band is empty") {
  const CanonicalMotion a = test::synthetic_motion(7, 384, 0.002);  // 350 anchors, stride 7
  const CanonicalMotion b = test::transformed(a, 1.1, 2.0, -3.0);
  PairHeatmapInput in;
  in.a = &a;
  in.b = &b;
  in.distance_max = 10.0;
  in.max_cells = 50;
  Result<PairHeatmap> h = compute_pair_heatmap(in);
  REQUIRE(h.ok());
  REQUIRE(h->rows() == 50);
  REQUIRE(h->cols() == 50);
  CHECK_FALSE(h->has_style);
  CHECK(h->similarity.empty());
  for (int r = 0; r < h->rows(); ++r) {
    CHECK(std::abs(h->distance[h->index(r, r)]) < 1e-6);
    CHECK(h->posture[h->index(r, r)] == doctest::Approx(1.0).epsilon(1e-6));
  }
  // Sampled cells against the double brute force.
  for (int r = 0; r < h->rows(); r += 7) {
    for (int c = 0; c < h->cols(); c += 5) {
      const auto d = window_distance(a, h->axis_a.sample_frame(r), b, h->axis_b.sample_frame(c));
      REQUIRE(d.ok());
      CHECK(h->distance[h->index(r, c)] == doctest::Approx(d->distance).epsilon(1e-5));
    }
  }

  // The same clip with itself: sample pairs closer than 35 frames are not transitions.
  in.b = &a;
  in.same_clip = true;
  Result<PairHeatmap> self = compute_pair_heatmap(in);
  REQUIRE(self.ok());
  int band = 0;
  for (int r = 0; r < self->rows(); ++r) {
    for (int c = 0; c < self->cols(); ++c) {
      const bool near =
          std::abs(self->axis_a.sample_frame(r) - self->axis_b.sample_frame(c)) < kSameClipBand;
      CHECK(std::isnan(self->posture[self->index(r, c)]) == near);
      band += near ? 1 : 0;
    }
  }
  CHECK(band > 0);
}

TEST_CASE("CMU cells equal the brute-force window distance and style of their sample pairs") {
  KS_REQUIRE_CMU();
  const CmuLibrary& lib = cmu_library();
  REQUIRE(lib.analysis.canonical.size() >= 2);
  PairHeatmapInput in = cmu_input(lib, 0, 1);
  Result<PairHeatmap> h = compute_pair_heatmap(in);
  REQUIRE_MESSAGE(h.ok(), (h.ok() ? "" : h.error().message));
  REQUIRE(h->has_style);
  CHECK(h->rows() <= kHeatmapDefaultCells);
  CHECK(h->cols() <= kHeatmapDefaultCells);
  const double dmin = lib.analysis.distance_min, dmax = lib.analysis.distance_max;
  int checked = 0;
  for (int r = 0; r < h->rows(); r += 17) {
    for (int c = 0; c < h->cols(); c += 23) {
      const int fa = h->axis_a.sample_frame(r), fb = h->axis_b.sample_frame(c);
      const auto d = window_distance(*in.a, fa, *in.b, fb);
      REQUIRE(d.ok());
      const size_t k = h->index(r, c);
      CHECK(h->distance[k] == doctest::Approx(d->distance).epsilon(1e-5));
      CHECK(h->posture[k] == doctest::Approx(posture_of(d->distance, dmin, dmax)).epsilon(1e-5));
      const auto s = window_similarity(*in.style_a, fa, *in.style_b, fb);
      REQUIRE(s.ok());
      for (int comp = 0; comp < kStyleComponentCount; ++comp) {
        CHECK(h->style[comp][k] == doctest::Approx((*s)[comp]).epsilon(1e-6));
      }
      CHECK(h->similarity[k] == doctest::Approx(combined_similarity(*s, in.weights)).epsilon(1e-6));
      ++checked;
    }
  }
  CHECK(checked >= 100);
  // Every cell of two library clips lies in the library's P range, up to the analysis's float.
  for (float p : h->posture) {
    CHECK(p >= -1e-4f);
    CHECK(p <= 1.0f + 1e-4f);
  }
}

TEST_CASE("CMU candidates sit in the cells of their frames with their table values") {
  KS_REQUIRE_CMU();
  const CmuLibrary& lib = cmu_library();
  const CandidateTable& table = lib.analysis.candidates;
  const int clips = static_cast<int>(lib.analysis.canonical.size());
  size_t total = 0;
  for (int a = 0; a < clips; ++a) {
    for (int b = 0; b < clips; ++b) {
      PairHeatmapInput in = cmu_input(lib, a, b);
      in.max_cells = 64;  // strides > 1, so cells hold several anchors
      Result<PairHeatmap> h = compute_pair_heatmap(in);
      REQUIRE(h.ok());
      total += h->candidates.size();
      for (const HeatmapCandidate& c : h->candidates) {
        REQUIRE(c.row >= 0);
        REQUIRE(static_cast<size_t>(c.row) < table.size());
        CHECK(table.src_clip[c.row] == a);
        CHECK(table.dst_clip[c.row] == b);
        CHECK(table.src_frame[c.row] == c.frame_a);
        CHECK(table.dst_frame[c.row] == c.frame_b);
        REQUIRE(c.cell_a >= 0);
        REQUIRE(c.cell_b >= 0);
        CHECK(h->axis_a.first_frame_of_cell(c.cell_a) <= c.frame_a);
        CHECK(c.frame_a <= h->axis_a.last_frame_of_cell(c.cell_a));
        CHECK(h->axis_b.first_frame_of_cell(c.cell_b) <= c.frame_b);
        CHECK(c.frame_b <= h->axis_b.last_frame_of_cell(c.cell_b));
        CHECK(c.posture == table.posture[c.row]);
        CHECK(c.s[0] == table.s_body[c.row]);
        CHECK(c.s[3] == table.s_space[c.row]);
        const std::array<double, 4> s = {c.s[0], c.s[1], c.s[2], c.s[3]};
        CHECK(c.similarity == doctest::Approx(combined_similarity(s, in.weights)).epsilon(1e-6));
      }
      // The candidates' P uses the same mapping as the cells: check a few against the closed form.
      for (size_t i = 0; i < h->candidates.size(); i += 25) {
        const HeatmapCandidate& c = h->candidates[i];
        const auto d = window_distance(*in.a, c.frame_a, *in.b, c.frame_b);
        REQUIRE(d.ok());
        CHECK(c.posture == doctest::Approx(posture_of(d->distance, lib.analysis.distance_min,
                                                      lib.analysis.distance_max))
                               .epsilon(1e-4));
      }
    }
  }
  CHECK(total == table.size());
}

TEST_CASE("reweighting and graph marks follow the sliders without recomputing") {
  KS_REQUIRE_CMU();
  const CmuLibrary& lib = cmu_library();
  Result<PairHeatmap> h = compute_pair_heatmap(cmu_input(lib, 0, 1));
  REQUIRE(h.ok());
  StyleWeights w;
  w.w = {1.0, 0.0, 0.0, 0.0};
  reweight_pair_heatmap(*h, w);
  for (size_t k = 0; k < h->similarity.size(); k += 101) {
    if (std::isnan(h->style[0][k])) continue;
    CHECK(h->similarity[k] == doctest::Approx(h->style[0][k]).epsilon(1e-6));
  }
  for (const HeatmapCandidate& c : h->candidates) CHECK(c.similarity == doctest::Approx(c.s[0]));

  // Kept marks equal the kept transitions the graph itself lists from clip 0 to clip 1.
  std::vector<int32_t> frames;
  for (const LibraryClip& c : lib.analysis.clips) frames.push_back(c.frames);
  MotionGraphBuilder builder;
  REQUIRE(builder.set_library(lib.analysis.candidates, frames).ok());
  for (double t_mg : {0.9, 0.7}) {
    GraphParams params;
    params.t_mg = t_mg;
    params.method = GraphMethod::mg;
    MotionGraph graph;
    REQUIRE(builder.build(params, graph).ok());
    std::set<int32_t> kept_rows;
    for (int32_t v = 0; v < graph.node_count(); ++v) {
      if (graph.node_clip(v) != 0) continue;
      graph.for_each_transition(v, [&](int32_t k) {
        if (graph.library->dst_clip[k] == 1) kept_rows.insert(graph.library->row[k]);
      });
    }
    const std::vector<uint8_t> kept = heatmap_candidates_kept(*h, graph);
    REQUIRE(kept.size() == h->candidates.size());
    size_t marked = 0;
    for (size_t i = 0; i < kept.size(); ++i) {
      CHECK((kept[i] != 0) == (kept_rows.count(h->candidates[i].row) == 1));
      marked += kept[i];
    }
    CHECK(marked == kept_rows.size());
    MESSAGE("T_MG " << t_mg << ": " << marked << " of " << kept.size() << " candidates kept");
  }
}

TEST_CASE("pair heatmap does not depend on the thread count and stops when cancelled") {
  KS_REQUIRE_CMU();
  const CmuLibrary& lib = cmu_library();
  ThreadPool one(1), two(2), three(3);
  PairHeatmapInput in = cmu_input(lib, 1, 2);
  in.pool = &one;
  Result<PairHeatmap> a = compute_pair_heatmap(in);
  in.pool = &two;
  StageProgress progress;
  in.progress = &progress;
  Result<PairHeatmap> b = compute_pair_heatmap(in);
  in.pool = &three;
  in.progress = nullptr;
  Result<PairHeatmap> c = compute_pair_heatmap(in);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(c.ok());
  CHECK(progress.fraction() == 1.0);
  for (const PairHeatmap* other : {&*b, &*c}) {
    CHECK(same_bits(a->distance, other->distance));
    CHECK(same_bits(a->posture, other->posture));
    CHECK(same_bits(a->similarity, other->similarity));
    for (int k = 0; k < kStyleComponentCount; ++k) CHECK(same_bits(a->style[k], other->style[k]));
    CHECK(a->candidates.size() == other->candidates.size());
  }

  CancelFlag cancel;
  cancel.request();
  in.cancel = &cancel;
  Result<PairHeatmap> stopped = compute_pair_heatmap(in);
  REQUIRE(stopped.ok());
  CHECK(stopped->cancelled);
  CHECK(stopped->posture.empty());
  CHECK(stopped->candidates.empty());
}
