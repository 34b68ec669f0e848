#include "core/analysis/lma_features.h"

#include <doctest/doctest.h>

#include <cmath>

#include "tests/core/analysis/lma_test_motions.h"

using namespace ks;
using ks::test::make_motion;
using ks::test::rest_pose;
using ks::test::rigidly_moved;
using ks::test::translated_rest;
using ks::test::yaw;

namespace {

// phi with the spec's 1-based numbering.
double phi(const LmaFeatures& f, int row, int number) {
  return f.at(row, number - 1);
}

CanonicalMotion static_rest(int frames) {
  return translated_rest(frames, 30.0, [](int) { return Vec3::Zero(); });
}

constexpr int kL = static_cast<int>(Role::l_hand);
constexpr int kR = static_cast<int>(Role::r_hand);

// A motion where everything moves: the body turns, the pelvis wanders, a hand and a foot swing.
// Defined in seconds so it can be sampled at any rate.
CanonicalMotion lively_motion(int frames, double fps) {
  CanonicalMotion m = make_motion(frames, fps, [&](int t) {
    const double s = t / fps;
    const Quat turn = yaw(0.3 * std::sin(0.9 * s));
    auto p = rest_pose();
    p[kL] += Vec3(0.05 * std::sin(1.2 * s), 0.05 * std::cos(1.0 * s), 0.08 * std::sin(0.8 * s));
    p[static_cast<int>(Role::r_foot)] +=
        Vec3(0.0, 0.04 * (1 + std::sin(1.1 * s)), 0.05 * std::sin(0.9 * s));
    const Vec3 pelvis = p[0];
    const Vec3 offset(0.4 * std::sin(0.7 * s), 0.03 * std::sin(1.1 * s), 0.2 * s);
    for (Vec3& v : p) v = turn * (v - pelvis) + pelvis + offset;
    return p;
  });
  for (int t = 0; t < frames; ++t) {
    const double s = t / fps;
    m.head_rotations[t] = yaw(0.3 * std::sin(0.9 * s) + 0.2 * std::sin(0.6 * s));
    m.pelvis_rotations[t] = yaw(0.3 * std::sin(0.9 * s));
  }
  return m;
}

}  // namespace

TEST_CASE("invalid motions and options are rejected") {
  CHECK_FALSE(compute_lma_features(CanonicalMotion{}).ok());
  CHECK_FALSE(compute_lma_features(static_rest(34)).ok());  // one frame short of a window
  auto one = compute_lma_features(static_rest(35));
  REQUIRE(one.ok());
  CHECK(one->rows() == 1);
  CHECK(one->anchors[0] == 17);
  CanonicalMotion m = static_rest(40);
  CanonicalMotion wrong = m;
  wrong.positions.resize(wrong.positions.size() - 16);
  CHECK_FALSE(compute_lma_features(wrong).ok());
  wrong = m;
  wrong.head_rotations.resize(3);
  CHECK_FALSE(compute_lma_features(wrong).ok());
  wrong = m;
  wrong.positions[100].x() = INFINITY;
  CHECK_FALSE(compute_lma_features(wrong).ok());
  LmaOptions bad;
  bad.half_window = -1;
  CHECK_FALSE(compute_lma_features(m, bad).ok());
  bad = {};
  bad.body_height = -1.7;
  CHECK_FALSE(compute_lma_features(m, bad).ok());
  bad = {};
  bad.floor_height = NAN;
  CHECK_FALSE(compute_lma_features(m, bad).ok());
  bad = {};
  bad.half_window = 30;  // a 61-frame window on 40 frames
  CHECK_FALSE(compute_lma_features(m, bad).ok());
  // Kinematics of another motion.
  auto k = compute_kinematics(static_rest(50));
  REQUIRE(k.ok());
  CHECK_FALSE(compute_lma_features(m, *k, LmaOptions{}).ok());
}

TEST_CASE("feature names and descriptions follow the phi table") {
  CHECK(lma_feature_name(0) == "phi1");
  CHECK(lma_feature_name(113) == "phi114");
  CHECK(lma_feature_description(0) == "f1 foot-hip distance L max");
  CHECK(lma_feature_description(52) == "f11 deceleration peaks count");
  CHECK(lma_feature_description(53) == "f12 pelvis speed max");
  CHECK(lma_feature_description(54) == "f12 pelvis speed std");
  CHECK(lma_feature_description(79) == "f18 pelvis jerk std");
  CHECK(lma_feature_description(105) == "f25 hands level middle fraction");
  CHECK(lma_feature_description(109) == "f28 total volume total");
  CHECK(lma_feature_description(113) == "f29 cumulative distribution mean");
  CHECK(lma_feature_description(114) == "unknown");
  // 13 stds in f1-f10, 11 in f12-f18, 6 in f19-f24 and one in f29.
  int stds = 0;
  for (int k = 0; k < kLmaFeatureCount; ++k) {
    CHECK(lma_feature_description(k) != "unknown");
    stds += lma_feature_description(k).ends_with(" std");
  }
  CHECK(stds == 31);
}

TEST_CASE("static pose (LMA_SPEC 11.1) and hand-computed rest-pose values") {
  auto f = compute_lma_features(static_rest(40));
  REQUIRE(f.ok());
  REQUIRE(f->rows() == 6);
  for (int r = 0; r < f->rows(); ++r) {
    for (int k = 53; k <= 80; ++k) CHECK(phi(*f, r, k) == 0.0);  // f11 .. f18
    CHECK(phi(*f, r, 108) == 0.0);
    CHECK(phi(*f, r, 109) == 0.0);
    for (int k = 111; k <= 114; ++k) CHECK(phi(*f, r, k) == 0.0);
    CHECK(phi(*f, r, 105) == 0.0);
    CHECK(phi(*f, r, 106) == 1.0);
    CHECK(phi(*f, r, 107) == 0.0);
    // Every std of f1-f10 and f19-f24.
    for (int k : {3, 7, 11, 15, 19, 23, 27, 31, 35, 39, 43, 47, 51, 83, 87, 91, 95, 99, 103}) {
      CHECK(phi(*f, r, k) == 0.0);
    }
  }
  // Rest-pose values from the coordinates in lma_test_motions.h.
  const double f1 = std::sqrt(0.87 * 0.87 + 0.05 * 0.05);
  CHECK(phi(*f, 0, 1) == doctest::Approx(f1));
  CHECK(phi(*f, 0, 6) == doctest::Approx(f1));
  CHECK(phi(*f, 0, 9) == doctest::Approx(std::sqrt(0.26)));
  CHECK(phi(*f, 0, 16) == doctest::Approx(std::sqrt(0.26)));
  CHECK(phi(*f, 0, 17) == doctest::Approx(1.4));
  CHECK(phi(*f, 0, 21) == doctest::Approx(std::sqrt(0.5225)));
  CHECK(phi(*f, 0, 29) == doctest::Approx(1.0));
  CHECK(phi(*f, 0, 33) == doctest::Approx(1.0 - f1));
  CHECK(phi(*f, 0, 37) == doctest::Approx(17.16 / 16));
  CHECK(phi(*f, 0, 41) == doctest::Approx(std::hypot(0.0725, 0.00875)));
  CHECK(phi(*f, 0, 45) == doctest::Approx(0.2));
  CHECK(phi(*f, 0, 49) == doctest::Approx(0.0));
  CHECK(phi(*f, 0, 81) == doctest::Approx(1.4 * 1.52 * 0.15));
  CHECK(phi(*f, 0, 85) == doctest::Approx(1.4 * 0.6 * 0.1));
  CHECK(phi(*f, 0, 89) == doctest::Approx(0.2 * 0.92 * 0.07));
  CHECK(phi(*f, 0, 93) == doctest::Approx(0.7 * 1.52 * 0.15));
  CHECK(phi(*f, 0, 97) == doctest::Approx(0.7 * 1.52 * 0.15));
  CHECK(phi(*f, 0, 101) == doctest::Approx(0.6));
  CHECK(phi(*f, 0, 110) == doctest::Approx(1.4 * 1.52 * 0.15));
}

TEST_CASE("constant-velocity translation (LMA_SPEC 11.2)") {
  auto f =
      compute_lma_features(translated_rest(70, 30.0, [](int t) { return Vec3(t / 30.0, 0, 0); }));
  REQUIRE(f.ok());
  for (int r = 0; r < f->rows(); ++r) {
    CHECK(phi(*f, r, 54) == doctest::Approx(1.0));  // pelvis speed max
    CHECK(phi(*f, r, 56) == doctest::Approx(1.0));  // mean
    CHECK(std::abs(phi(*f, r, 55)) < 1e-9);         // std
    CHECK(phi(*f, r, 57) == doctest::Approx(1.0));  // left hand speed
    CHECK(std::abs(phi(*f, r, 69)) < 1e-9);         // |a_pelvis| max
    CHECK(std::abs(phi(*f, r, 79)) < 1e-6);         // jerk max (fps^3 amplifies rounding)
    CHECK(phi(*f, r, 53) == 0.0);
    CHECK(phi(*f, r, 108) == doctest::Approx(34.0 / 30.0).epsilon(1e-12));
    CHECK(phi(*f, r, 109) == 0.0);
    CHECK(phi(*f, r, 111) == doctest::Approx(17.0 / 30.0).epsilon(1e-12));
    CHECK(std::abs(phi(*f, r, 112)) < 1e-12);
    CHECK(phi(*f, r, 113) == doctest::Approx(0.168531).epsilon(1e-5));
    CHECK(phi(*f, r, 114) == doctest::Approx(0.291429).epsilon(1e-5));
    // Facing +z, travelling +x.
    CHECK(phi(*f, r, 49) == doctest::Approx(M_PI / 2));
    CHECK(phi(*f, r, 50) == doctest::Approx(M_PI / 2));
  }
}

TEST_CASE("circular root path (LMA_SPEC 11.3)") {
  const double radius = 1.0, omega = 1.0;
  auto f = compute_lma_features(translated_rest(80, 30.0, [&](int t) {
    const double a = omega * t / 30.0;
    return Vec3(radius * std::cos(a), 0, radius * std::sin(a));
  }));
  REQUIRE(f.ok());
  const double area =
      0.5 * radius * radius * (34 * std::sin(omega / 30) - std::sin(34 * omega / 30));
  CHECK(area == doctest::Approx(0.113647).epsilon(1e-5));
  for (int r = 0; r < f->rows(); ++r) CHECK(phi(*f, r, 109) == doctest::Approx(area).epsilon(1e-9));
  // Away from the clip ends: |v| ~ R omega and |a| ~ R omega^2 to O(1/fps^2).
  const int mid = f->row_of_frame(40);
  CHECK(phi(*f, mid, 54) == doctest::Approx(radius * omega).epsilon(1e-3));
  CHECK(phi(*f, mid, 69) == doctest::Approx(radius * omega * omega).epsilon(1e-3));
}

TEST_CASE("yaw and floor translation leave all 114 measurements unchanged (LMA_SPEC 11.4)") {
  const CanonicalMotion m = lively_motion(90, 30.0);
  auto base = compute_lma_features(m);
  REQUIRE(base.ok());
  for (double angle : {0.4, 1.9, -2.7, M_PI}) {
    auto moved = compute_lma_features(rigidly_moved(m, angle, Vec3(3.0, 0.0, -7.5)));
    REQUIRE(moved.ok());
    REQUIRE(moved->rows() == base->rows());
    for (int r = 0; r < base->rows(); ++r) {
      for (int k = 0; k < kLmaFeatureCount; ++k) {
        INFO("angle " << angle << " row " << r << " " << lma_feature_name(k));
        CHECK(std::abs(moved->at(r, k) - base->at(r, k)) <=
              1e-9 * (1.0 + std::abs(base->at(r, k))));
      }
    }
  }
  // The world-axes box of C-22's `world_aabb` is not yaw-invariant, by design.
  LmaOptions world;
  world.volume_frame = VolumeFrame::world;
  auto w0 = compute_lma_features(m, world);
  auto w1 = compute_lma_features(rigidly_moved(m, 0.7, Vec3::Zero()), world);
  REQUIRE(w0.ok());
  REQUIRE(w1.ok());
  CHECK(std::abs(phi(*w0, 0, 81) - phi(*w1, 0, 81)) > 1e-3);
}

namespace {

// Pelvis speed profile of LMA_SPEC 11.5: cruise at 1 m/s, then two stops, each a raised-cosine
// drop to 0 over 5 frames, 3 frames at rest and a raised-cosine return to 1 m/s over 5 frames.
double two_stop_speed(int t) {
  auto stop = [](int u) {
    if (u < 0 || u > 13) return 1.0;
    if (u <= 5) return 0.5 * (1 + std::cos(M_PI * u / 5.0));
    if (u <= 8) return 0.0;
    return 0.5 * (1 - std::cos(M_PI * (u - 8) / 5.0));
  };
  return std::min(stop(t - 25), stop(t - 42));
}

CanonicalMotion from_speed(int frames, double (*speed)(int)) {
  std::vector<double> x(frames, 0.0);
  for (int t = 1; t < frames; ++t) x[t] = x[t - 1] + speed(t - 1) / 30.0;
  return translated_rest(frames, 30.0, [&](int t) { return Vec3(x[t], 0, 0); });
}

}  // namespace

TEST_CASE("deceleration peaks (LMA_SPEC 11.5)") {
  auto f = compute_lma_features(from_speed(100, two_stop_speed));
  REQUIRE(f.ok());
  // The window anchored at 42 spans frames 25..59 and holds both stops.
  CHECK(phi(*f, f->row_of_frame(42), 53) == 2.0);
  // Far after the stops nothing decelerates.
  CHECK(phi(*f, f->row_of_frame(82), 53) == 0.0);
  LmaOptions rate;
  rate.peaks_per_second = true;
  auto per_second = compute_lma_features(from_speed(100, two_stop_speed), rate);
  REQUIRE(per_second.ok());
  CHECK(phi(*per_second, per_second->row_of_frame(42), 53) == doctest::Approx(2.0 / (35.0 / 30.0)));
  // Speeding up smoothly from rest, or cruising, has no peak anywhere.
  auto speeding = compute_lma_features(from_speed(100, [](int t) {
    return t < 20 ? 0.0 : t > 50 ? 2.0 : 1.0 - std::cos(M_PI * (t - 20) / 30.0);
  }));
  REQUIRE(speeding.ok());
  auto cruising = compute_lma_features(from_speed(100, [](int) { return 1.0; }));
  REQUIRE(cruising.ok());
  for (int r = 0; r < speeding->rows(); ++r) {
    CHECK(phi(*speeding, r, 53) == 0.0);
    CHECK(phi(*cruising, r, 53) == 0.0);
  }
}

TEST_CASE("limb distances, speeds and accelerations of a swinging hand") {
  // Left hand y(t) = 1.45 + A sin(2 pi t / 28): central differences give
  // |v| = A fps sin(2 pi / 28) |cos(2 pi t / 28)| and |a| = A fps^2 sin^2(2 pi / 28) |sin(2 pi t /
  // 28)| in the interior; the window anchored at 50 (frames 33..67) holds t = 35 (sin = 1) and t =
  // 42 (cos = -1, sin = 0).
  const double amp = 0.1, step = 2 * M_PI / 28;
  auto f = compute_lma_features(make_motion(100, 30.0, [&](int t) {
    auto p = rest_pose();
    p[kL].y() += amp * std::sin(step * t);
    return p;
  }));
  REQUIRE(f.ok());
  const int r = f->row_of_frame(50);
  CHECK(phi(*f, r, 57) == doctest::Approx(amp * 30 * std::sin(step)));
  CHECK(phi(*f, r, 71) == doctest::Approx(amp * 900 * std::sin(step) * std::sin(step)));
  CHECK(phi(*f, r, 60) == 0.0);                                           // right hand still
  CHECK(phi(*f, r, 9) == doctest::Approx(std::sqrt(0.26 + amp * amp)));   // hand-shoulder max
  CHECK(phi(*f, r, 10) == doctest::Approx(std::sqrt(0.26)));              // min at sin = 0
  CHECK(phi(*f, r, 17) == doctest::Approx(std::sqrt(1.96 + amp * amp)));  // hands distance max
  CHECK(phi(*f, r, 18) == doctest::Approx(1.4));
}

TEST_CASE("hand-level fractions over both hands and of the higher hand") {
  // Frames 0..34 (one window): left hand above the head on frames 10..19, right hand below the
  // chest on frames 0..4, otherwise both in the middle level.
  const CanonicalMotion m = make_motion(35, 30.0, [](int t) {
    auto p = rest_pose();
    if (t >= 10 && t <= 19) p[kL].y() = 1.8;
    if (t <= 4) p[kR].y() = 1.0;
    return p;
  });
  auto both = compute_lma_features(m);
  REQUIRE(both.ok());
  CHECK(phi(*both, 0, 105) == doctest::Approx(10.0 / 70));
  CHECK(phi(*both, 0, 106) == doctest::Approx(55.0 / 70));
  CHECK(phi(*both, 0, 107) == doctest::Approx(5.0 / 70));
  LmaOptions higher;
  higher.hand_levels = HandLevelMode::higher_hand;
  auto h = compute_lma_features(m, higher);
  REQUIRE(h.ok());
  CHECK(phi(*h, 0, 105) == doctest::Approx(10.0 / 35));
  CHECK(phi(*h, 0, 106) == doctest::Approx(25.0 / 35));
  CHECK(phi(*h, 0, 107) == 0.0);
}

TEST_CASE("path length, hull area and roaming of a square walk") {
  // 35 frames at 0.05 m per frame: +x to (0.5, 0), +z to (0.5, 0.5), -x to (0, 0.5), then 4
  // frames of -z to (0, 0.3). Length 34 x 0.05; hull = the 0.5 m square; the closed path
  // polygon is that square too.
  const CanonicalMotion m = translated_rest(35, 30.0, [](int t) {
    if (t <= 10) return Vec3(0.05 * t, 0, 0);
    if (t <= 20) return Vec3(0.5, 0, 0.05 * (t - 10));
    if (t <= 30) return Vec3(0.5 - 0.05 * (t - 20), 0, 0.5);
    return Vec3(0, 0, 0.5 - 0.05 * (t - 30));
  });
  auto f = compute_lma_features(m);
  REQUIRE(f.ok());
  CHECK(phi(*f, 0, 108) == doctest::Approx(1.7));
  CHECK(phi(*f, 0, 109) == doctest::Approx(0.25));
  LmaOptions polygon;
  polygon.area = AreaMode::path_polygon;
  auto p = compute_lma_features(m, polygon);
  REQUIRE(p.ok());
  CHECK(phi(*p, 0, 109) == doctest::Approx(0.25));
  // f29 of a pelvis that stands at x = 0 for 17 frames and at x = 0.35 for 18: the mean is at
  // x = 18 x 0.35 / 35 = 0.18, so d is 0.18 (17 times) and 0.17 (18 times); mean 6.12 / 35,
  // population variance (17/35)(18/35)(0.01)^2.
  auto jump = compute_lma_features(
      translated_rest(35, 30.0, [](int t) { return Vec3(t < 17 ? 0.0 : 0.35, 0, 0); }));
  REQUIRE(jump.ok());
  CHECK(phi(*jump, 0, 111) == doctest::Approx(0.18));
  CHECK(phi(*jump, 0, 112) == doctest::Approx(0.17));
  CHECK(phi(*jump, 0, 113) == doctest::Approx(std::sqrt(17.0 * 18.0 / (35.0 * 35.0)) * 0.01));
  CHECK(phi(*jump, 0, 114) == doctest::Approx(6.12 / 35));
}

TEST_CASE("options: floor, hip height, gait, torso, body size, sample std") {
  const CanonicalMotion m = static_rest(35);
  LmaOptions o;
  o.floor_height = 0.5;
  CHECK(phi(*compute_lma_features(m, o), 0, 29) == doctest::Approx(0.5));
  o = {};
  o.auto_floor = true;  // ankles at 0.08 m, rest height 0.08 m above the sole: floor at 0
  o.ankle_height = 0.08;
  CHECK(phi(*compute_lma_features(m, o), 0, 29) == doctest::Approx(1.0));
  o.ankle_height = 0.0;
  CHECK(phi(*compute_lma_features(m, o), 0, 29) == doctest::Approx(0.92));
  o = {};
  o.hip_height_from_hip_joints = true;
  CHECK(phi(*compute_lma_features(m, o), 0, 29) == doctest::Approx(0.95));
  o = {};
  o.vertical_torso_height = true;
  CHECK(phi(*compute_lma_features(m, o), 0, 101) == doctest::Approx(0.6));
  o = {};
  o.body_height = 2.0;
  auto scaled = compute_lma_features(m, o);
  REQUIRE(scaled.ok());
  CHECK(phi(*scaled, 0, 17) == doctest::Approx(0.7));
  CHECK(phi(*scaled, 0, 110) == doctest::Approx(1.4 * 1.52 * 0.15 / 8));
  // Gait: feet 0.2 m apart sideways and 0.3 m apart in height -> 3D sqrt(0.13), horizontal 0.2.
  const CanonicalMotion lifted = make_motion(35, 30.0, [](int) {
    auto p = rest_pose();
    p[static_cast<int>(Role::l_foot)].y() += 0.3;
    return p;
  });
  CHECK(phi(*compute_lma_features(lifted), 0, 45) == doctest::Approx(std::sqrt(0.13)));
  o = {};
  o.horizontal_gait = true;
  CHECK(phi(*compute_lma_features(lifted, o), 0, 45) == doctest::Approx(0.2));
  // Sample std of the constant-velocity f29 distances |k|/30: population std * sqrt(35/34).
  const CanonicalMotion walk =
      translated_rest(35, 30.0, [](int t) { return Vec3(t / 30.0, 0, 0); });
  o = {};
  o.estimator = StdEstimator::sample;
  CHECK(phi(*compute_lma_features(walk, o), 0, 113) ==
        doctest::Approx(0.168531 * std::sqrt(35.0 / 34)).epsilon(1e-5));
}

TEST_CASE("the total volume uses the anchor's heading frame") {
  for (double angle : {0.0, 0.6, 2.2}) {
    auto f = compute_lma_features(rigidly_moved(static_rest(35), angle, Vec3(1, 0, 2)));
    REQUIRE(f.ok());
    CHECK(phi(*f, 0, 110) == doctest::Approx(1.4 * 1.52 * 0.15));
  }
}

TEST_CASE("60 fps agrees with 30 fps (LMA_SPEC 11.9)") {
  const CanonicalMotion native = lively_motion(120, 30.0);
  const CanonicalMotion fine = lively_motion(240, 60.0);
  auto f30 = compute_lma_features(native);
  REQUIRE(f30.ok());

  // Resampled to 30 fps by linear interpolation at t_k = k / 30 s (source frame 2k exactly).
  CanonicalMotion resampled = native;
  for (int k = 0; k < native.frame_count; ++k) {
    const double src = k * 60.0 / 30.0;
    const int i = static_cast<int>(src);
    const double w = src - i;
    for (int r = 0; r < kRoleCount; ++r) {
      const Vec3& a = fine.positions[static_cast<size_t>(i) * kRoleCount + r];
      const Vec3& b =
          fine.positions[static_cast<size_t>(std::min(i + 1, fine.frame_count - 1)) * kRoleCount +
                         r];
      resampled.positions[static_cast<size_t>(k) * kRoleCount + r] = (1 - w) * a + w * b;
    }
    resampled.head_rotations[k] = fine.head_rotations[i];
    resampled.pelvis_rotations[k] = fine.pelvis_rotations[i];
  }
  auto fr = compute_lma_features(resampled);
  REQUIRE(fr.ok());
  for (size_t k = 0; k < fr->values.size(); ++k) {
    CHECK(std::abs(fr->values[k] - f30->values[k]) <= 1e-9 * (1 + std::abs(f30->values[k])));
  }

  // Without resampling (C-04's alternative): a 69-frame window at 60 fps. This mode is not
  // bit-comparable, and the differences are first order in the sample spacing, not 1e-3:
  // - the population variance of n evenly spaced samples of a ramp of length L is
  //   L^2 (n + 1) / (12 (n - 1)), so every std of 35 samples is sqrt(36/34 * 68/70) = 1.0142
  //   times the std of 69 samples of the same curve (1.4 %);
  // - f29 is |x - mean|, kinked at the mean: a grid meets its minimum only within half a frame
  //   (phi112 is left out) and its mean moves like a std (0.2914 vs 0.2874 for a ramp);
  // - means and extremes of smooth curves, totals and areas stay within about 1e-3, angles
  //   within 1e-2.
  // Windows keep 3 frames away from the clip ends (one-sided end differences are first order);
  // jerk and peaks are left out as in LMA_SPEC 11.9.
  auto f60 = compute_lma_features(fine);
  REQUIRE(f60.ok());
  CHECK(f60->half_window == 34);
  for (int k = 0; k < kLmaFeatureCount; ++k) {
    if (k == 52 || k == 78 || k == 79 || k == 111) continue;
    const bool loose = lma_feature_description(k).ends_with(" std") || k == 113;
    double scale = 1e-7;
    for (int i = 20; i <= 99; ++i)
      scale = std::max(scale, std::abs(f30->at(f30->row_of_frame(i), k)));
    for (int i = 20; i <= 99; ++i) {
      const double a = f30->at(f30->row_of_frame(i), k), b = f60->at(f60->row_of_frame(2 * i), k);
      INFO(lma_feature_name(k) << " at frame " << i << ": " << a << " vs " << b);
      CHECK(std::abs(a - b) <= (loose ? 2.5e-2 : 1e-2) * scale);
    }
  }
}
