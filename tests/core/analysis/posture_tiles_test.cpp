// Tests of core/analysis/posture_tiles: the tiled float/double library analysis against the
// double brute force of posture_distance (D and alignment of every pair, D range, local minima,
// the posture floor), thread-count independence and cancellation.

#include "core/analysis/posture_tiles.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <future>
#include <map>
#include <numbers>
#include <set>
#include <thread>
#include <tuple>

#include "core/analysis/posture_distance.h"
#include "core/motion/clip_loader.h"
#include "tests/core/analysis/posture_test_motions.h"
#include "tests/test_support.h"

namespace {

using ks::CanonicalMotion;
using Key = std::tuple<int, int, int, int>;  // src clip, src frame, dst clip, dst frame

// The double brute force over every ordered clip pair of a library.
struct Reference {
  std::vector<std::vector<ks::WindowDistanceMatrix>> pair;  // pair[A][B]
  double d_min = INFINITY, d_max = -INFINITY, median = 0.0;
  int64_t cells = 0;

  double at(int a, int i, int b, int j) const {
    const auto& m = pair[a][b];
    const int r = i - ks::first_anchor(), c = j - ks::first_anchor();
    if (r < 0 || c < 0 || r >= m.rows || c >= m.cols) return NAN;
    return m.distance[m.index(r, c)];
  }
};

Reference brute_force(const std::vector<CanonicalMotion>& clips) {
  Reference ref;
  std::vector<double> all;
  const int n = static_cast<int>(clips.size());
  ref.pair.resize(n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      auto m = ks::brute_force_window_distances(clips[a], clips[b], a == b);
      REQUIRE(m.ok());
      for (double d : m->distance)
        if (!std::isnan(d)) all.push_back(d);
      ref.pair[a].push_back(std::move(*m));
    }
  ref.cells = static_cast<int64_t>(all.size());
  std::sort(all.begin(), all.end());
  ref.d_min = all.front();
  ref.d_max = all.back();
  ref.median = all[all.size() / 2];
  return ref;
}

// Local minima of D by LMA_SPEC C-39 (stated for minima): below every computed 8-neighbour
// earlier in raster order, not above the later ones.
std::set<Key> brute_force_minima(const Reference& ref) {
  std::set<Key> out;
  const int n = static_cast<int>(ref.pair.size());
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const auto& m = ref.pair[a][b];
      for (int r = 0; r < m.rows; ++r)
        for (int c = 0; c < m.cols; ++c) {
          const double d = m.distance[m.index(r, c)];
          if (std::isnan(d)) continue;
          bool wins = true;
          for (int dr = -1; dr <= 1 && wins; ++dr)
            for (int dc = -1; dc <= 1 && wins; ++dc) {
              if (dr == 0 && dc == 0) continue;
              const int rr = r + dr, cc = c + dc;
              if (rr < 0 || cc < 0 || rr >= m.rows || cc >= m.cols) continue;
              const double e = m.distance[m.index(rr, cc)];
              if (std::isnan(e)) continue;
              const bool earlier = dr < 0 || (dr == 0 && dc < 0);
              wins = earlier ? d < e : d <= e;
            }
          if (wins) out.insert({a, r + ks::first_anchor(), b, c + ks::first_anchor()});
        }
    }
  return out;
}

// True when a computed neighbour of the cell lies within `tolerance` of its D: a near-tie whose
// order float rounding may flip.
bool near_tie(const Reference& ref, const Key& k, double tolerance) {
  const auto [a, i, b, j] = k;
  const double d = ref.at(a, i, b, j);
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj) {
      if (di == 0 && dj == 0) continue;
      const double e = ref.at(a, i + di, b, j + dj);
      if (!std::isnan(e) && std::abs(e - d) <= tolerance) return true;
    }
  return false;
}

std::set<Key> keys(const ks::CandidateTable& t) {
  std::set<Key> out;
  for (size_t k = 0; k < t.size(); ++k)
    out.insert({t.src_clip[k], t.src_frame[k], t.dst_clip[k], t.dst_frame[k]});
  return out;
}

using ks::test::angle_difference;

ks::PostureAnalysis run(const std::vector<CanonicalMotion>& clips, ks::PostureOptions options) {
  auto r = ks::analyze_posture(clips, options);
  REQUIRE(r.ok());
  REQUIRE_FALSE(r->cancelled);
  return std::move(*r);
}

// Every pair of the tiled run equals the brute force: D within 1e-4 of the median D, and the
// alignment; and the two cover the same cells.
void check_every_pair(const ks::PostureAnalysis& tiled, const Reference& ref) {
  const ks::CandidateTable& t = tiled.every_pair;
  CHECK(static_cast<int64_t>(t.size()) == ref.cells);
  CHECK(tiled.window_pairs == ref.cells);
  double worst_d = 0.0, worst_theta = 0.0, worst_shift = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const auto& m = ref.pair[t.src_clip[k]][t.dst_clip[k]];
    const size_t cell =
        m.index(t.src_frame[k] - ks::first_anchor(), t.dst_frame[k] - ks::first_anchor());
    REQUIRE_FALSE(std::isnan(m.distance[cell]));
    worst_d = std::max(worst_d, std::abs(t.distance[k] - m.distance[cell]));
    worst_theta = std::max(worst_theta, angle_difference(t.theta[k], m.theta[cell]));
    worst_shift = std::max(
        worst_shift, std::max(std::abs(t.x0[k] - m.x0[cell]), std::abs(t.z0[k] - m.z0[cell])));
  }
  MESSAGE("max |ΔD| / median D = " << worst_d / ref.median << ", max |Δθ| = " << worst_theta
                                   << " rad, max |Δx0|,|Δz0| = " << worst_shift << " m");
  CHECK(worst_d <= 1e-4 * ref.median);
  CHECK(worst_theta <= 1e-4);
  CHECK(worst_shift <= 1e-3);
  CHECK(std::abs(tiled.distance_min - ref.d_min) <= 1e-4 * ref.median);
  CHECK(std::abs(tiled.distance_max - ref.d_max) <= 1e-4 * ref.median);
  for (size_t k = 1; k < t.size(); ++k) {
    const Key prev{t.src_clip[k - 1], t.src_frame[k - 1], t.dst_clip[k - 1], t.dst_frame[k - 1]};
    const Key here{t.src_clip[k], t.src_frame[k], t.dst_clip[k], t.dst_frame[k]};
    REQUIRE(prev < here);
  }
}

// The tiled minima equal the brute-force minima except at near-ties. Tie tolerance: two cells
// whose D differ by less than twice the accuracy bound (2 · 1e-4 · median D) may swap order in
// float; any disagreement must be such a near-tie, and they must stay rare.
void check_minima(const ks::PostureAnalysis& tiled, const Reference& ref) {
  const std::set<Key> expected = brute_force_minima(ref);
  const std::set<Key> got = keys(tiled.candidates);
  CHECK(tiled.local_minima == static_cast<int64_t>(got.size()));
  std::vector<Key> differ;
  std::set_symmetric_difference(expected.begin(), expected.end(), got.begin(), got.end(),
                                std::back_inserter(differ));
  const double tolerance = 2e-4 * ref.median;
  int not_ties = 0;
  for (const Key& k : differ) not_ties += !near_tie(ref, k, tolerance);
  MESSAGE(expected.size() << " brute-force minima, " << got.size() << " tiled, " << differ.size()
                          << " differ (all must be near-ties)");
  CHECK(not_ties == 0);
  CHECK(differ.size() <= 1 + expected.size() / 200);
}

std::vector<CanonicalMotion> random_library() {
  std::vector<CanonicalMotion> clips;
  clips.push_back(ks::test::synthetic_motion(1, 90, 0.01));
  clips.push_back(ks::test::synthetic_motion(2, 61));
  clips.push_back(ks::test::synthetic_motion(3, 140, 0.02));
  clips.push_back(ks::test::synthetic_motion(4, 35));  // a single window
  // No rigid copy here: a copy makes whole diagonals of exact ties (see the copy test below).
  return clips;
}

bool same_bytes(const ks::CandidateTable& x, const ks::CandidateTable& y) {
  auto eq = [](const auto& a, const auto& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
  };
  return eq(x.src_clip, y.src_clip) && eq(x.src_frame, y.src_frame) && eq(x.dst_clip, y.dst_clip) &&
         eq(x.dst_frame, y.dst_frame) && eq(x.distance, y.distance) && eq(x.theta, y.theta) &&
         eq(x.x0, y.x0) && eq(x.z0, y.z0) && eq(x.posture, y.posture) && eq(x.s_body, y.s_body) &&
         eq(x.s_effort, y.s_effort) && eq(x.s_shape, y.s_shape) && eq(x.s_space, y.s_space);
}

}  // namespace

TEST_CASE("posture analysis rejects an empty library, short clips and bad options") {
  const std::vector<CanonicalMotion> empty;
  CHECK_FALSE(ks::analyze_posture(empty).ok());
  std::vector<CanonicalMotion> clips{ks::test::synthetic_motion(1, 80),
                                     ks::test::synthetic_motion(2, 34)};
  const auto short_clip = ks::analyze_posture(clips);
  REQUIRE_FALSE(short_clip.ok());
  CHECK(short_clip.error().message.find("clip 1") != std::string::npos);
  clips.pop_back();
  CHECK(ks::analyze_posture(clips).ok());
  for (double floor : {-0.1, 1.5, static_cast<double>(NAN)}) {
    ks::PostureOptions o;
    o.min_posture = floor;
    CHECK_FALSE(ks::analyze_posture(clips, o).ok());
  }
  for (int tile : {0, 15, 5000}) {
    ks::PostureOptions o;
    o.tile_anchors = tile;
    CHECK_FALSE(ks::analyze_posture(clips, o).ok());
  }
  std::vector<CanonicalMotion> fps{ks::test::synthetic_motion(1, 80)};
  fps[0].fps = 60.0;
  CHECK_FALSE(ks::analyze_posture(fps).ok());
}

TEST_CASE("a clip too short for any pair outside the band gives no pair and no candidate") {
  const std::vector<CanonicalMotion> clips{ks::test::synthetic_motion(5, 60)};  // 26 anchors
  const auto r = ks::analyze_posture(clips);
  REQUIRE(r.ok());
  CHECK(r->window_pairs == 0);
  CHECK(r->candidates.empty());
  CHECK(std::isnan(r->distance_min));
}

TEST_CASE("tiled distances and minima equal the double brute force on random clips") {
  const std::vector<CanonicalMotion> clips = random_library();
  const Reference ref = brute_force(clips);
  ks::ThreadPool pool(2);
  for (int tile : {16, 37, 512}) {
    CAPTURE(tile);
    ks::PostureOptions o;
    o.tile_anchors = tile;
    o.min_posture = 0.0;
    o.keep_every_pair = true;
    o.pool = &pool;
    const ks::PostureAnalysis r = run(clips, o);
    check_every_pair(r, ref);
    check_minima(r, ref);
    for (float s : r.candidates.s_body) REQUIRE(std::isnan(s));
  }
}

TEST_CASE("a rigidly moved copy of a clip is found at zero distance with the known alignment") {
  // Clip 1 = R_y(θ0)·clip 0 + (tx, 0, tz): window i of 1 aligned onto window i of 0 must give
  // θ = −θ0 and (x0, z0) = −R_y(−θ0)(tx, tz); the opposite direction gives θ0 and (tx, tz).
  const double theta0 = -2.9, tx = 40.0, tz = 25.0;
  std::vector<CanonicalMotion> clips{ks::test::synthetic_motion(8, 100, 0.01)};
  clips.push_back(ks::test::transformed(clips[0], theta0, tx, tz));
  ks::PostureOptions o;
  o.keep_every_pair = true;
  o.tile_anchors = 32;
  const ks::PostureAnalysis r = run(clips, o);
  const double c = std::cos(-theta0), s = std::sin(-theta0);
  const double x0 = -(tx * c + tz * s), z0 = -(-tx * s + tz * c);
  int checked = 0;
  for (size_t k = 0; k < r.every_pair.size(); ++k) {
    if (r.every_pair.src_frame[k] != r.every_pair.dst_frame[k] ||
        r.every_pair.src_clip[k] == r.every_pair.dst_clip[k])
      continue;
    ++checked;
    CHECK(r.every_pair.distance[k] < 1e-3);
    if (r.every_pair.src_clip[k] == 0) {
      CHECK(angle_difference(r.every_pair.theta[k], -theta0) < 1e-5);
      CHECK(r.every_pair.x0[k] == doctest::Approx(x0).epsilon(1e-5));
      CHECK(r.every_pair.z0[k] == doctest::Approx(z0).epsilon(1e-5));
    } else {
      CHECK(angle_difference(r.every_pair.theta[k], theta0) < 1e-5);
      CHECK(r.every_pair.x0[k] == doctest::Approx(tx).epsilon(1e-5));
      CHECK(r.every_pair.z0[k] == doctest::Approx(tz).epsilon(1e-5));
    }
  }
  CHECK(checked == 2 * ks::anchor_count(100));
}

TEST_CASE("the posture floor keeps exactly the minima with P at or above it") {
  const std::vector<CanonicalMotion> clips = random_library();
  const Reference ref = brute_force(clips);
  ks::PostureOptions all;
  all.min_posture = 0.0;
  all.tile_anchors = 40;
  const ks::PostureAnalysis every = run(clips, all);
  ks::PostureOptions floored = all;
  floored.min_posture = 0.8;
  const ks::PostureAnalysis kept = run(clips, floored);
  CHECK(kept.local_minima == every.local_minima);
  const std::set<Key> got = keys(kept.candidates);
  int64_t expected = 0, near_threshold = 0;
  const double range = ref.d_max - ref.d_min;
  for (size_t k = 0; k < every.candidates.size(); ++k) {
    const double p = 1.0 - (ref.at(every.candidates.src_clip[k], every.candidates.src_frame[k],
                                   every.candidates.dst_clip[k], every.candidates.dst_frame[k]) -
                            ref.d_min) /
                               range;
    const bool in = got.count({every.candidates.src_clip[k], every.candidates.src_frame[k],
                               every.candidates.dst_clip[k], every.candidates.dst_frame[k]}) > 0;
    if (std::abs(p - 0.8) < 1e-4) {
      ++near_threshold;
      continue;
    }
    CHECK(in == (p >= 0.8));
    expected += p >= 0.8;
  }
  CHECK(expected > 0);
  CHECK(near_threshold <= 2);
  for (float p : kept.candidates.posture) CHECK(p >= 0.8f);
  // P is 1 at D_min and falls linearly to 0 at D_max.
  for (size_t k = 0; k < kept.candidates.size(); ++k) {
    const double p = 1.0 - (kept.candidates.distance[k] - kept.distance_min) /
                               (kept.distance_max - kept.distance_min);
    CHECK(kept.candidates.posture[k] == doctest::Approx(p).epsilon(1e-6));
  }
}

TEST_CASE("results are identical for 1, 2 and 3 threads") {
  std::vector<CanonicalMotion> clips = random_library();
  clips.push_back(ks::test::synthetic_motion(9, 400, 0.01));
  ks::PostureAnalysis first;
  for (int threads : {1, 2, 3}) {
    ks::ThreadPool pool(threads);
    ks::PostureOptions o;
    o.pool = &pool;
    o.tile_anchors = 48;
    o.min_posture = 0.3;
    ks::PostureAnalysis r = run(clips, o);
    if (threads == 1) {
      first = std::move(r);
      CHECK(first.candidates.size() > 100);
      continue;
    }
    CHECK(same_bytes(first.candidates, r.candidates));
    CHECK(r.distance_min == first.distance_min);
    CHECK(r.distance_max == first.distance_max);
    CHECK(r.local_minima == first.local_minima);
    CHECK(r.window_pairs == first.window_pairs);
  }
}

TEST_CASE("a cancelled analysis stops between tiles and returns nothing") {
  std::vector<CanonicalMotion> clips;
  for (unsigned k = 0; k < 4; ++k) clips.push_back(ks::test::synthetic_motion(30 + k, 1500));
  SUBCASE("cancelled before it starts") {
    ks::CancelFlag cancel;
    cancel.request();
    ks::PostureOptions o;
    o.cancel = &cancel;
    const auto r = ks::analyze_posture(clips, o);
    REQUIRE(r.ok());
    CHECK(r->cancelled);
    CHECK(r->candidates.empty());
    CHECK(std::isnan(r->distance_min));
  }
  SUBCASE("cancelled while running") {
    ks::CancelFlag cancel;
    ks::StageProgress progress;
    ks::ThreadPool pool(2);
    ks::PostureOptions o;
    o.cancel = &cancel;
    o.progress = &progress;
    o.pool = &pool;
    o.tile_anchors = 32;  // 188 blocks, 17,766 tiles: far more than run before the cancel
    auto job = std::async(std::launch::async, [&] { return ks::analyze_posture(clips, o); });
    while (progress.done.load() < 10) std::this_thread::yield();
    cancel.request();
    const auto r = job.get();
    REQUIRE(r.ok());
    CHECK(r->cancelled);
    CHECK(r->candidates.empty());
    CHECK(progress.total.load() == 188 * 189 / 2);
    CHECK(progress.done.load() < progress.total.load());
  }
}

TEST_CASE("tiled results equal the brute force on real clips") {
  const std::string bandai = ks::test::shared_mocap("bandai1/data/");
  const std::vector<std::string> files{bandai + "dataset-1_bow_active_001.bvh",
                                       bandai + "dataset-1_bye_angry_001.bvh",
                                       bandai + "dataset-1_bye_musical_001.bvh"};
  std::vector<CanonicalMotion> clips;
  for (const std::string& f : files) {
    KS_REQUIRE_DATA(f);
    auto loaded = ks::load_clip(f);
    REQUIRE(loaded.ok());
    clips.push_back(ks::canonical_motion(loaded->clip, loaded->map));
  }
  const std::string cmu = ks::test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(cmu);
  auto loaded = ks::load_clip(cmu);
  REQUIRE(loaded.ok());
  CanonicalMotion walk = ks::canonical_motion(loaded->clip, loaded->map);
  REQUIRE(walk.frame_count >= 300);
  walk.frame_count = 300;  // the first 10 s keep the brute force quick
  walk.positions.resize(300 * ks::kRoleCount);
  clips.push_back(walk);

  const Reference ref = brute_force(clips);
  ks::PostureOptions o;
  o.min_posture = 0.0;
  o.keep_every_pair = true;
  o.tile_anchors = 128;
  const ks::PostureAnalysis r = run(clips, o);
  check_every_pair(r, ref);
  check_minima(r, ref);
}

TEST_CASE("every instruction set's tile kernels equal the brute force and the baseline path") {
  // The baseline path is run explicitly, so a baseline kernel replaced by another level's copy
  // at link time would show here on a CPU without that level (and in check_isa_symbols).
  std::vector<CanonicalMotion> clips = random_library();
  clips.push_back(ks::test::synthetic_motion(7, 260, 0.015));
  const Reference ref = brute_force(clips);
  ks::ThreadPool pool(2);
  std::set<Key> baseline;
  for (ks::Isa isa : ks::kAllIsas) {
    CAPTURE(ks::isa_name(isa));
    ks::PostureOptions o;
    o.tile_anchors = 37;
    o.min_posture = 0.0;
    o.keep_every_pair = true;
    o.pool = &pool;
    o.isa = isa;
    if (!ks::cpu_supports(isa)) {
      MESSAGE("this CPU cannot run " << ks::isa_name(isa) << ": that path is not tested here");
      CHECK_FALSE(ks::analyze_posture(clips, o).ok());
      continue;
    }
    const ks::PostureAnalysis r = run(clips, o);
    CHECK(r.stats.isa == isa);
    check_every_pair(r, ref);
    check_minima(r, ref);
    const std::set<Key> got = keys(r.candidates);
    if (isa == ks::Isa::baseline) {
      baseline = got;
      continue;
    }
    std::vector<Key> differ;
    std::set_symmetric_difference(baseline.begin(), baseline.end(), got.begin(), got.end(),
                                  std::back_inserter(differ));
    int not_ties = 0;
    for (const Key& k : differ) not_ties += !near_tie(ref, k, 2e-4 * ref.median);
    MESSAGE(differ.size() << " of " << baseline.size() << " minima differ from the baseline path");
    CHECK(not_ties == 0);
  }
}
