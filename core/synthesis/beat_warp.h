#pragma once
// Beat-synchronous timing: a smooth, monotone time map from the composed dance's own time (the
// unwarped dance, 30 fps) to the time it is played at, so that its cuts land on the music's beats
// and as many of its kinematic beats as the bound allows land on music beats too.
//
// The map is a C¹ piecewise cubic Hermite through matched pairs (source time → played time):
// the fixed pairs (the dance's start, every cut, its end) and, added greedily in time order, each
// kinematic beat paired with the music beat nearest to where the map so far plays it. At the
// fixed pairs the tangent is the mean of the neighbouring secants (one-sided at the ends), the
// monotone choice of Fritsch and Carlson for positive secants; an added pair leaves its
// neighbours' tangents as they are and takes the value nearest the mean of its two new secants
// that keeps both halves within the bound, or is not added when none does. On an interval of
// secant δ with end tangents m0, m1 the map's slope is a quadratic whose Bernstein coefficients
// are m0, 3δ − m0 − m1 and m1, and it lies within their range; every interval's three
// coefficients lie within [1 − w, 1 + w], so the slope bound holds everywhere, not only at the
// knots. Fixed pairs whose secants lie within ±w/3 (what the composer's beat windows give,
// music_cuts.h) always meet it.
//
// Warping resamples the baked (already blended) dance: played frame n shows the dance at source
// time map⁻¹(n / 30), rotations slerped and translations lerped between the two nearest frames,
// so blending and root continuity carry over.

#include <span>
#include <utility>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace ks {

/// A monotone time map, source (unwarped dance) seconds → played seconds.
struct TimeWarp {
  /// Knot source times, seconds, increasing.
  std::vector<double> source;
  /// Knot played times, seconds, increasing.
  std::vector<double> played;
  /// Slope of the map at each knot.
  std::vector<double> slope;
  /// The played time of source time `u` (slope 1 outside the knots).
  double at(double u) const;
  /// The source time played at `t` (the inverse of at()).
  double source_at(double t) const;
  /// The smallest and largest slope anywhere on the map (1, 1 without two knots).
  std::pair<double, double> slope_range() const;
};

/// One source time and the time it must be played at.
struct TimePair {
  /// Source (unwarped dance) time, seconds.
  double source = 0.0;
  /// Played time, seconds.
  double played = 0.0;
};

/// The map through `fixed` (source times increasing, at least two) and the kinematic beats
/// (source seconds) that can be moved onto a music beat (played seconds, increasing) while the
/// slope stays within [1 − warp, 1 + warp]. `matched`, when given, receives the kinematic beats'
/// pairs that were kept. Fails for a warp outside [0, 0.5], fewer than two fixed pairs, times
/// that are not finite and increasing, or fixed pairs that break the bound themselves.
Result<TimeWarp> beat_warp(std::span<const TimePair> fixed, std::span<const double> kinematic,
                           std::span<const double> music, double warp,
                           std::vector<TimePair>* matched = nullptr);

/// The clip played through `warp`: frames at n / fps for played times from 0 up to
/// warp.at(frame_count / fps), each sampled at source time warp.source_at(n / fps).
Clip warp_clip(const Clip& clip, const TimeWarp& warp);

}  // namespace ks
