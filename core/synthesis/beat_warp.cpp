#include "core/synthesis/beat_warp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace ks {
namespace {

// Mean-of-secants tangents (one-sided at the ends).
std::vector<double> knot_slopes(const std::vector<double>& s, const std::vector<double>& p) {
  const size_t n = s.size();
  std::vector<double> delta(n - 1), m(n);
  for (size_t i = 0; i + 1 < n; ++i) delta[i] = (p[i + 1] - p[i]) / (s[i + 1] - s[i]);
  m[0] = delta[0];
  m[n - 1] = delta[n - 2];
  for (size_t i = 1; i + 1 < n; ++i) m[i] = 0.5 * (delta[i - 1] + delta[i]);
  return m;
}

// The Bernstein coefficients of the slope on interval i: m0, 3δ − m0 − m1, m1.
std::array<double, 3> slope_coefficients(const TimeWarp& w, size_t i) {
  const double delta = (w.played[i + 1] - w.played[i]) / (w.source[i + 1] - w.source[i]);
  return {w.slope[i], 3.0 * delta - w.slope[i] - w.slope[i + 1], w.slope[i + 1]};
}

// Whether every interval's slope coefficients lie within [lo, hi] (the slope then does).
bool within(const TimeWarp& w, double lo, double hi) {
  constexpr double kEps = 1e-12;
  for (size_t i = 0; i + 1 < w.source.size(); ++i) {
    for (const double c : slope_coefficients(w, i)) {
      if (!(c >= lo - kEps && c <= hi + kEps)) return false;
    }
  }
  return true;
}

TimeWarp make_warp(std::vector<double> source, std::vector<double> played) {
  TimeWarp w;
  w.slope = knot_slopes(source, played);
  w.source = std::move(source);
  w.played = std::move(played);
  return w;
}

// The music beat nearest `t` (the earlier of two equally near); `music` is not empty.
double nearest_beat(std::span<const double> music, double t) {
  const auto next = std::lower_bound(music.begin(), music.end(), t);
  if (next == music.end()) return music.back();
  if (next != music.begin() && t - *(next - 1) <= *next - t) return *(next - 1);
  return *next;
}

double distance_to_beat(std::span<const double> music, double t) {
  return std::abs(nearest_beat(music, t) - t);
}

// Whether `t` is finite and above `before`.
bool increasing(double before, double t) {
  return std::isfinite(t) && t > before;
}

}  // namespace

double TimeWarp::at(double u) const {
  if (source.size() < 2) return source.empty() ? u : played[0] + (u - source[0]);
  if (u <= source.front()) return played.front() + (u - source.front());
  if (u >= source.back()) return played.back() + (u - source.back());
  const size_t i =
      static_cast<size_t>(std::upper_bound(source.begin(), source.end(), u) - source.begin()) - 1;
  const double h = source[i + 1] - source[i], x = (u - source[i]) / h;
  const double x2 = x * x, x3 = x2 * x;
  return (2 * x3 - 3 * x2 + 1) * played[i] + (x3 - 2 * x2 + x) * h * slope[i] +
         (-2 * x3 + 3 * x2) * played[i + 1] + (x3 - x2) * h * slope[i + 1];
}

double TimeWarp::source_at(double t) const {
  if (source.size() < 2) return source.empty() ? t : source[0] + (t - played[0]);
  if (t <= played.front()) return source.front() + (t - played.front());
  if (t >= played.back()) return source.back() + (t - played.back());
  const size_t i =
      static_cast<size_t>(std::upper_bound(played.begin(), played.end(), t) - played.begin()) - 1;
  double lo = source[i], hi = source[i + 1];
  for (int k = 0; k < 60; ++k) {  // the map is strictly increasing: bisection converges
    const double mid = 0.5 * (lo + hi);
    (at(mid) < t ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::pair<double, double> TimeWarp::slope_range() const {
  double lo = 1.0, hi = 1.0;
  bool any = false;
  for (size_t i = 0; i + 1 < source.size(); ++i) {
    const auto [c0, c1, c2] = slope_coefficients(*this, i);
    // q(x) = c0 (1 − x)² + 2 c1 x (1 − x) + c2 x²: its extremes are at the ends or the vertex.
    std::vector<double> values = {c0, c2};
    const double denom = c0 - 2 * c1 + c2;
    if (denom != 0.0) {
      const double x = (c0 - c1) / denom;
      if (x > 0.0 && x < 1.0) {
        values.push_back(c0 * (1 - x) * (1 - x) + 2 * c1 * x * (1 - x) + c2 * x * x);
      }
    }
    for (const double v : values) {
      lo = any ? std::min(lo, v) : v;
      hi = any ? std::max(hi, v) : v;
      any = true;
    }
  }
  return {lo, hi};
}

Result<TimeWarp> beat_warp(std::span<const TimePair> fixed, std::span<const double> kinematic,
                           std::span<const double> music, double warp,
                           std::vector<TimePair>* matched) {
  if (!(warp >= 0.0 && warp <= 0.5)) return Error{"beat warp: the warp must be in [0, 0.5]"};
  if (fixed.size() < 2) return Error{"beat warp: needs at least two fixed times"};
  std::vector<double> source, played;
  for (const TimePair& p : fixed) {
    if (!source.empty() &&
        !(increasing(source.back(), p.source) && increasing(played.back(), p.played))) {
      return Error{"beat warp: fixed times must be finite and increasing"};
    }
    if (!std::isfinite(p.source) || !std::isfinite(p.played)) {
      return Error{"beat warp: fixed times must be finite and increasing"};
    }
    source.push_back(p.source);
    played.push_back(p.played);
  }
  for (size_t i = 0; i < music.size(); ++i) {
    if (!std::isfinite(music[i]) || (i > 0 && !(music[i] > music[i - 1]))) {
      return Error{"beat warp: music beats must be finite and increasing"};
    }
  }
  TimeWarp w = make_warp(std::move(source), std::move(played));
  if (!within(w, 1.0 - warp, 1.0 + warp)) {
    return Error{"beat warp: the fixed times need a slope beyond 1 ± " + std::to_string(warp)};
  }
  if (matched) matched->clear();
  if (music.empty() || warp == 0.0) return w;
  constexpr double kHalfFrame = 0.5 / 30.0;
  const double lo = 1.0 - warp, hi = 1.0 + warp;
  // The beats nearest a music beat under the fixed map are tried first (ties: the earlier), so a
  // beat that needs a large move does not block two that need small ones.
  std::vector<std::pair<double, double>> order;  // (distance, beat)
  for (const double k : kinematic) {
    if (!std::isfinite(k) || k <= w.source.front() || k >= w.source.back()) continue;
    order.push_back({distance_to_beat(music, w.at(k)), k});
  }
  std::sort(order.begin(), order.end());
  for (const auto& [distance, k] : order) {
    const size_t i = static_cast<size_t>(std::lower_bound(w.source.begin(), w.source.end(), k) -
                                         w.source.begin());
    // A beat within half a frame of a knot plays where the knot does.
    if (k - w.source[i - 1] < kHalfFrame || w.source[i] - k < kHalfFrame) continue;
    const double b = nearest_beat(music, w.at(k));
    if (!(b > w.played[i - 1] && b < w.played[i])) continue;
    // The neighbours keep their tangents; the new knot's must keep both halves within bound.
    const double d1 = (b - w.played[i - 1]) / (k - w.source[i - 1]);
    const double d2 = (w.played[i] - b) / (w.source[i] - k);
    const double m_left = w.slope[i - 1], m_right = w.slope[i];
    const double from = std::max({lo, 3 * d1 - m_left - hi, 3 * d2 - m_right - hi});
    const double to = std::min({hi, 3 * d1 - m_left - lo, 3 * d2 - m_right - lo});
    if (!(from <= to + 1e-12)) continue;
    const double m = from >= to ? from : std::clamp(0.5 * (d1 + d2), from, to);
    const auto at_i = static_cast<std::ptrdiff_t>(i);
    w.source.insert(w.source.begin() + at_i, k);
    w.played.insert(w.played.begin() + at_i, b);
    w.slope.insert(w.slope.begin() + at_i, m);
    if (matched) matched->push_back({k, b});
  }
  return w;
}

Clip warp_clip(const Clip& clip, const TimeWarp& warp) {
  Clip out = clip;
  if (clip.frame_count < 1 || !(clip.fps > 0.0)) return out;
  const double fps = clip.fps;
  const int64_t frames = std::max<int64_t>(1, std::llround(warp.at(clip.frame_count / fps) * fps));
  const int joints = clip.joint_count();
  out.frame_count = static_cast<int>(frames);
  out.translations.assign(static_cast<size_t>(frames) * joints, Vec3::Zero());
  out.rotations.assign(static_cast<size_t>(frames) * joints, Quat::Identity());
  for (int64_t n = 0; n < frames; ++n) {
    const double u = std::clamp(warp.source_at(static_cast<double>(n) / fps) * fps, 0.0,
                                static_cast<double>(clip.frame_count - 1));
    const int i0 = static_cast<int>(std::floor(u));
    const int i1 = std::min(i0 + 1, clip.frame_count - 1);
    const double a = u - i0;
    for (int j = 0; j < joints; ++j) {
      const size_t o = static_cast<size_t>(n) * joints + j;
      out.translations[o] = (1 - a) * clip.translation(i0, j) + a * clip.translation(i1, j);
      out.rotations[o] = clip.rotation(i0, j).slerp(a, clip.rotation(i1, j)).normalized();
    }
  }
  return out;
}

}  // namespace ks
