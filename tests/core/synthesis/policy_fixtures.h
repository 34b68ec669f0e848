#pragma once
// Shared by the policy tests: hand-made candidate rows, small graphs whose transitions are known,
// and style vectors and motions whose similarities are known in closed form.

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/analysis/posture_distance.h"
#include "core/analysis/style.h"
#include "core/graph/motion_graph.h"
#include "core/motion/canonical_motion.h"
#include "tests/candidate_fixtures.h"

namespace ks::test {

/// Clips of 400 frames (valid 17..382). Every fifth frame i = 20..380 of clip a has a transition
/// to every clip b with allowed(a, b), landing on frame i up to 200 and on i − 180 after it, with
/// P = S = score(a, b). With every clip reachable, frames 26..380 are kept and every segment
/// started by a transition has transitions at every fifth frame until frame 380.
struct PairLibrary {
  /// Frames of each clip.
  std::vector<int32_t> frames;
  /// The candidate table.
  CandidateTable table;
  /// The graph built from it.
  MotionGraph graph;

  PairLibrary(int clips, const std::function<bool(int, int)>& allowed,
              const std::function<float(int, int)>& score, GraphMethod method) {
    frames.assign(clips, 400);
    for (int a = 0; a < clips; ++a) {
      for (int i = 20; i <= 380; i += 5) {
        for (int b = 0; b < clips; ++b) {
          if (b == a || !allowed(a, b)) continue;
          const float s = score(a, b);
          table.push_back(row(a, i, b, i <= 200 ? i : i - 180, s, s));
        }
      }
    }
    GraphParams p;
    p.method = method;
    auto g = build_motion_graph(table, frames, p);
    REQUIRE_MESSAGE(g.ok(), (g.ok() ? "" : g.error().message));
    graph = std::move(*g);
  }
};

/// Style vectors of a clip of `frame_count` frames whose window at anchor f has, in every
/// component, the unit vector cos(α) p + sin(α) q with α = angle(f) and p, q centred and
/// orthonormal. Two windows at angles α and β thus have r = cos(α − β) in every component, and
/// with the default (r + 1)/2 mapping S = (1 + cos(α − β)) / 2 (exactly, with no smoothing or
/// with an angle constant around both windows).
inline StyleVectors angle_vectors(int frame_count, const std::function<double(int)>& angle) {
  StyleVectors v;
  const ComponentLayout layout;
  const int rows = anchor_count(frame_count);
  for (int r = 0; r < rows; ++r) v.anchors.push_back(first_anchor() + r);
  for (int c = 0; c < kStyleComponentCount; ++c) {
    const int n = layout.begin[c + 1] - layout.begin[c];
    v.unit[c].setZero(rows, n);
    for (int r = 0; r < rows; ++r) {
      const double a = angle(first_anchor() + r);
      // p = (1, −1, 0, …)/√2 and q = (1, 1, −2, 0, …)/√6: centred, orthogonal, unit.
      const double p[3] = {1.0 / std::sqrt(2.0), -1.0 / std::sqrt(2.0), 0.0};
      const double q[3] = {1.0 / std::sqrt(6.0), 1.0 / std::sqrt(6.0), -2.0 / std::sqrt(6.0)};
      for (int k = 0; k < 3; ++k) v.unit[c](r, k) = std::cos(a) * p[k] + std::sin(a) * q[k];
    }
  }
  return v;
}

/// S of two windows at style angles a and b (see angle_vectors).
inline double angle_similarity(double a, double b) {
  return 0.5 * (1.0 + std::cos(a - b));
}

/// The k-th (1 … 6) Helmert direction of the first 7 values of a row of `n` (≥ 7): centred, unit
/// and orthogonal to the others.
inline Eigen::RowVectorXd helmert_direction(int k, int n) {
  Eigen::RowVectorXd v = Eigen::RowVectorXd::Zero(n);
  for (int i = 0; i < k; ++i) v[i] = 1.0;
  v[k] = -k;
  return v / std::sqrt(static_cast<double>(k * (k + 1)));
}

/// Style vectors of a clip of `frame_count` frames that dances movement `movement` (0 or 1,
/// Helmert directions 1 and 2) in quality `quality` (0 … 3, directions 3 … 6): every window and
/// component (movement + ½ quality) / √1.25. Raw r between two such clips is 1 for the same
/// pair, 0.8 for the same movement, 0.2 for the same quality in the other movement, 0 otherwise.
inline StyleVectors quality_vectors(int frame_count, int movement, int quality) {
  StyleVectors v;
  const ComponentLayout layout;
  const int rows = anchor_count(frame_count);
  for (int r = 0; r < rows; ++r) v.anchors.push_back(first_anchor() + r);
  for (int c = 0; c < kStyleComponentCount; ++c) {
    const int n = layout.begin[c + 1] - layout.begin[c];
    const Eigen::RowVectorXd row =
        (helmert_direction(1 + movement, n) + 0.5 * helmert_direction(3 + quality, n)) /
        std::sqrt(1.25);
    v.unit[c] = row.replicate(rows, 1);
  }
  return v;
}

/// A motion of `frame_count` frames at 30 fps whose 16 joints stand still in a fixed spread on
/// the floor plane, lifted by height(f) at frame f. Aligning two such windows leaves x and z
/// untouched, so D = 16 Σ over the 35 frame pairs of (Δ height)².
inline CanonicalMotion lifted_motion(int frame_count, const std::function<double(int)>& height) {
  CanonicalMotion m;
  m.frame_count = frame_count;
  m.fps = 30.0;
  for (int f = 0; f < frame_count; ++f) {
    for (int j = 0; j < kRoleCount; ++j) {
      m.positions.push_back(Vec3(0.1 * (j % 4) - 0.15, 0.1 * j + height(f), 0.07 * (j / 4)));
    }
  }
  m.head_rotations.assign(frame_count, Quat::Identity());
  m.pelvis_rotations.assign(frame_count, Quat::Identity());
  return m;
}

}  // namespace ks::test
