// Tests of core/analysis/posture_distance: the Kovar closed form (LMA_SPEC §9.2, §11.6) and the
// brute-force reference over all window pairs of two clips.

#include "core/analysis/posture_distance.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tests/core/analysis/posture_test_motions.h"
#include "tests/test_support.h"

namespace {

using ks::Vec3;
constexpr double kPi = std::numbers::pi;

// Σ‖a − T b‖² for a given alignment, summed directly.
double residual(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                const ks::WindowAlignment& t) {
  double s = 0.0;
  for (size_t k = 0; k < a.size(); ++k) s += (a[k] - ks::apply_alignment(t, b[k])).squaredNorm();
  return s;
}

// Smallest residual over θ on a grid, with the best translation for each θ (difference of the
// means after rotating), summed directly.
double grid_minimum(const std::vector<Vec3>& a, const std::vector<Vec3>& b, int steps) {
  double best = INFINITY;
  for (int s = 0; s < steps; ++s) {
    ks::WindowAlignment t;
    t.theta = -kPi + 2.0 * kPi * s / steps;
    Vec3 mean_a = Vec3::Zero(), mean_rb = Vec3::Zero();
    for (size_t k = 0; k < a.size(); ++k) {
      mean_a += a[k];
      mean_rb += ks::apply_alignment(t, b[k]);
    }
    t.x0 = (mean_a.x() - mean_rb.x()) / a.size();
    t.z0 = (mean_a.z() - mean_rb.z()) / a.size();
    best = std::min(best, residual(a, b, t));
  }
  return best;
}

using ks::test::angle_difference;

}  // namespace

TEST_CASE("posture distance rejects invalid clouds, clips and anchors") {
  std::mt19937 rng(1);
  const std::vector<Vec3> a = ks::test::random_cloud(rng, 10);
  const std::vector<Vec3> b = ks::test::random_cloud(rng, 9);
  CHECK_FALSE(ks::align_point_clouds({}, {}).ok());
  CHECK_FALSE(ks::align_point_clouds(a, b).ok());
  std::vector<Vec3> bad = a;
  bad[3].y() = NAN;
  CHECK_FALSE(ks::align_point_clouds(a, bad).ok());
  CHECK(ks::align_point_clouds(a, a).ok());

  const ks::CanonicalMotion good = ks::test::synthetic_motion(1, 40);
  CHECK(ks::validate_posture_motion(good, "good").ok());
  const ks::CanonicalMotion short_clip = ks::test::synthetic_motion(2, 34);
  const auto short_status = ks::validate_posture_motion(short_clip, "short.bvh");
  REQUIRE_FALSE(short_status.ok());
  CHECK(short_status.error().message.find("short.bvh") != std::string::npos);
  ks::CanonicalMotion wrong_fps = good;
  wrong_fps.fps = 120.0;
  CHECK_FALSE(ks::validate_posture_motion(wrong_fps, "fps").ok());
  ks::CanonicalMotion missing = good;
  missing.positions.pop_back();
  CHECK_FALSE(ks::validate_posture_motion(missing, "missing").ok());
  ks::CanonicalMotion nan_clip = good;
  nan_clip.positions[100].x() = NAN;
  CHECK_FALSE(ks::validate_posture_motion(nan_clip, "nan").ok());

  CHECK(ks::anchor_count(34) == 0);
  CHECK(ks::anchor_count(35) == 1);
  CHECK(ks::anchor_count(40) == 6);
  CHECK(ks::window_distance(good, 17, good, 22).ok());
  CHECK_FALSE(ks::window_distance(good, 16, good, 20).ok());  // no full window before 17
  CHECK_FALSE(ks::window_distance(good, 17, good, 23).ok());  // 23 > N − 18 = 22
  CHECK_FALSE(ks::window_distance(short_clip, 17, good, 17).ok());
  CHECK_FALSE(ks::brute_force_window_distances(short_clip, good, false).ok());
  CHECK_FALSE(ks::brute_force_window_distances(good, ks::test::synthetic_motion(3, 41), true).ok());
}

TEST_CASE("closed form recovers a known rotation and translation in every quadrant and near pi") {
  // LMA_SPEC §11.6: B = R_y(θ0)·A + (tx, 0, tz) aligned onto A gives D = 0, θ = −θ0 (mod 2π)
  // and (x0, z0) = −R_y(−θ0)·(tx, tz).
  std::mt19937 rng(7);
  const std::vector<Vec3> a = ks::test::random_cloud(rng, 560);
  const double angles[] = {0.0,         0.4, 1.9,       -2.3,       -0.8, kPi - 1e-7,
                           -kPi + 1e-7, kPi, kPi / 2.0, -kPi / 2.0, 3.0,  -3.1};
  for (double theta0 : angles) {
    for (auto [tx, tz] : {std::pair{0.0, 0.0}, std::pair{2.5, -1.25}, std::pair{-30.0, 12.0}}) {
      CAPTURE(theta0);
      CAPTURE(tx);
      std::vector<Vec3> b;
      for (const Vec3& p : a) b.push_back(ks::test::rigid(p, theta0, tx, tz));
      const auto r = ks::align_point_clouds(a, b);
      REQUIRE(r.ok());
      CHECK(r->distance < 1e-8);
      CHECK(angle_difference(r->theta, -theta0) < 1e-9);
      CHECK(r->theta > -kPi);
      CHECK(r->theta <= kPi);
      // −R_y(−θ0)(tx, tz) with R_y(φ)(x, z) = (x cos φ + z sin φ, −x sin φ + z cos φ).
      const double c = std::cos(-theta0), s = std::sin(-theta0);
      CHECK(r->x0 == doctest::Approx(-(tx * c + tz * s)).epsilon(1e-9).scale(1.0));
      CHECK(r->z0 == doctest::Approx(-(-tx * s + tz * c)).epsilon(1e-9).scale(1.0));
    }
  }
}

TEST_CASE("closed form is never worse than a fine grid over theta on noisy clouds") {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.15);
  std::uniform_real_distribution<double> angle(-kPi, kPi), shift(-3.0, 3.0);
  for (int trial = 0; trial < 40; ++trial) {
    const std::vector<Vec3> a = ks::test::random_cloud(rng, 60);
    std::vector<Vec3> b;
    const double theta0 = angle(rng), tx = shift(rng), tz = shift(rng);
    for (const Vec3& p : a)
      b.push_back(ks::test::rigid(p + Vec3(noise(rng), noise(rng), noise(rng)), theta0, tx, tz));
    const auto r = ks::align_point_clouds(a, b);
    REQUIRE(r.ok());
    // The reported D is the residual of the reported alignment...
    CHECK(r->distance == doctest::Approx(residual(a, b, *r)).epsilon(1e-10));
    // ...and no θ on a 0.1° grid (best translation each) does better.
    CHECK(r->distance <= grid_minimum(a, b, 3600) + 1e-12);
  }
}

TEST_CASE("brute-force window distances match the closed form per pair and leave the band empty") {
  const ks::CanonicalMotion a = ks::test::synthetic_motion(21, 80);
  const ks::CanonicalMotion b = ks::test::synthetic_motion(22, 60);
  const auto m = ks::brute_force_window_distances(a, b, false);
  REQUIRE(m.ok());
  CHECK(m->rows == 46);
  CHECK(m->cols == 26);
  for (auto [r, c] : {std::pair{0, 0}, std::pair{45, 25}, std::pair{20, 3}}) {
    const auto w = ks::window_distance(a, 17 + r, b, 17 + c);
    REQUIRE(w.ok());
    CHECK(m->distance[m->index(r, c)] == w->distance);
    CHECK(m->theta[m->index(r, c)] == w->theta);
    CHECK(m->x0[m->index(r, c)] == w->x0);
    CHECK(m->z0[m->index(r, c)] == w->z0);
  }
  const auto self = ks::brute_force_window_distances(a, a, true);
  REQUIRE(self.ok());
  int empty = 0;
  for (int r = 0; r < self->rows; ++r)
    for (int c = 0; c < self->cols; ++c) {
      const bool in_band = std::abs(r - c) < ks::kSameClipBand;
      empty += in_band;
      CHECK(std::isnan(self->distance[self->index(r, c)]) == in_band);
    }
  CHECK(empty > 0);
  // D is symmetric: window i against j equals j against i.
  CHECK(self->distance[self->index(0, 40)] == doctest::Approx(self->distance[self->index(40, 0)]));
}
