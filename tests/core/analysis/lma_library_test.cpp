// The LMA measurements on the Bandai library (read in place; skipped when absent): finite
// everywhere, and the sliding-window statistics equal a naive per-window recomputation.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/analysis/lma_features.h"
#include "core/analysis/lma_geometry.h"
#include "core/analysis/style.h"
#include "core/motion/clip_loader.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

const std::string kBandai = "bandai1/data";

CanonicalMotion load(const std::string& path) {
  Result<LoadedClip> c = load_clip(path);
  REQUIRE_MESSAGE(c.ok(), (c.ok() ? "" : c.error().message));
  return canonical_motion(c->clip, c->map);
}

// Max, min, population std and mean of x over frames [a, a + w), written out directly.
std::array<double, 4> naive_stats(const std::vector<double>& x, int a, int w) {
  double mx = -1e300, mn = 1e300, sum = 0.0;
  for (int t = a; t < a + w; ++t) mx = std::max(mx, x[t]), mn = std::min(mn, x[t]), sum += x[t];
  const double mean = sum / w;
  double ss = 0.0;
  for (int t = a; t < a + w; ++t) ss += (x[t] - mean) * (x[t] - mean);
  return {mx, mn, std::sqrt(ss / w), mean};
}

void check_close(double fast, double slow, const char* what, int frame) {
  INFO(what << " at anchor " << frame << ": " << fast << " vs " << slow);
  CHECK(std::abs(fast - slow) <= 1e-9 * (1.0 + std::abs(slow)));
}

}  // namespace

TEST_CASE("every valid window of every Bandai clip has finite measurements") {
  const std::string folder = test::shared_mocap(kBandai);
  KS_REQUIRE_DATA(folder);
  std::vector<std::string> errors;
  const std::vector<std::string> files = find_bvh_files({folder}, errors);
  REQUIRE(errors.empty());
  REQUIRE(!files.empty());
  std::vector<LmaFeatures> all;
  int too_short = 0;
  for (const std::string& path : files) {
    CAPTURE(path);
    const CanonicalMotion m = load(path);
    Result<LmaFeatures> f = compute_lma_features(m);
    if (m.frame_count < 35) {
      CHECK_FALSE(f.ok());  // too short for one window: an error, not a crash
      ++too_short;
      continue;
    }
    REQUIRE(f.ok());
    CHECK(f->rows() == m.frame_count - 34);
    for (size_t k = 0; k < f->values.size(); ++k) {
      if (!std::isfinite(f->values[k])) {
        FAIL_CHECK(lma_feature_name(static_cast<int>(k % kLmaFeatureCount)) << " is not finite");
        break;
      }
    }
    all.push_back(std::move(*f));
  }
  MESSAGE(all.size() << " clips analysed, " << too_short << " shorter than one window");
  // The pooled z-score statistics exist and only never-varying measurements have sigma = 0.
  std::vector<const LmaFeatures*> lib;
  for (const LmaFeatures& f : all) lib.push_back(&f);
  Result<ZScoreStats> st = fit_zscore(lib);
  REQUIRE(st.ok());
  for (int k = 0; k < kLmaFeatureCount; ++k) {
    CAPTURE(lma_feature_name(k));
    CHECK(std::isfinite(st->mean[k]));
    CHECK(st->stddev[k] > 0.0);
  }
}

TEST_CASE("sliding-window measurements equal a naive recomputation on real clips") {
  const std::string folder = test::shared_mocap(kBandai);
  KS_REQUIRE_DATA(folder);
  for (const char* name : {"dataset-1_walk_normal_001.bvh", "dataset-1_dance-short_normal_001.bvh",
                           "dataset-1_bow_active_001.bvh", "dataset-1_run_angry_001.bvh",
                           "dataset-1_slash_normal_002.bvh"}) {
    const std::string path = folder + "/" + name;
    if (!test::exists(path)) {
      MESSAGE("skipped: " << path << " is absent");
      continue;
    }
    CAPTURE(path);
    const CanonicalMotion m = load(path);
    Result<LmaKinematics> k = compute_kinematics(m);
    REQUIRE(k.ok());
    Result<LmaFeatures> f = compute_lma_features(m);
    REQUIRE(f.ok());
    const int n = m.frame_count, w = 35;
    std::vector<double> foot_hip(n), pelvis_height(n), pelvis_speed(n), extremities(n), hand_up(n);
    std::vector<double> step(n, 0.0);
    for (int t = 0; t < n; ++t) {
      foot_hip[t] = (m.position(t, Role::l_foot) - m.position(t, Role::l_hip)).norm();
      pelvis_height[t] = m.position(t, Role::pelvis).y();
      pelvis_speed[t] = k->velocity[static_cast<size_t>(t) * kRoleCount].norm();
      HeadingBox box(k->heading[t]);
      for (Role r : {Role::head, Role::l_hand, Role::r_hand, Role::l_foot, Role::r_foot})
        box.add(m.position(t, r));
      extremities[t] = box.volume();
      if (t + 1 < n) {
        const Vec3 d = m.position(t + 1, Role::pelvis) - m.position(t, Role::pelvis);
        step[t] = std::hypot(d.x(), d.z());
      }
    }
    for (int r = 0; r < f->rows(); ++r) {
      const int a = r;  // first frame of the window
      const int anchor = f->anchors[r];
      const auto s1 = naive_stats(foot_hip, a, w), s5 = naive_stats(pelvis_height, a, w);
      const auto s10 = naive_stats(k->head_angle, a, w), s12 = naive_stats(pelvis_speed, a, w);
      const auto s18 = naive_stats(k->jerk, a, w), s19 = naive_stats(extremities, a, w);
      for (int i = 0; i < 4; ++i) {
        check_close(f->at(r, 0 + i), s1[i], "f1 L", anchor);
        check_close(f->at(r, 28 + i), s5[i], "f5", anchor);
        check_close(f->at(r, 48 + i), s10[i], "f10", anchor);
        check_close(f->at(r, 80 + i), s19[i], "f19", anchor);
      }
      check_close(f->at(r, 53), s12[0], "f12 max", anchor);
      check_close(f->at(r, 54), s12[2], "f12 std", anchor);
      check_close(f->at(r, 55), s12[3], "f12 mean", anchor);
      check_close(f->at(r, 78), s18[0], "f18 max", anchor);
      check_close(f->at(r, 79), s18[2], "f18 std", anchor);
      double peaks = 0.0, upper = 0.0, length = 0.0;
      for (int t = a; t < a + w; ++t) {
        peaks += k->peak[t];
        upper += (k->left_level[t] == HandLevel::upper) + (k->right_level[t] == HandLevel::upper);
        if (t + 1 < a + w) length += step[t];
      }
      check_close(f->at(r, 52), peaks, "f11", anchor);
      check_close(f->at(r, 104), upper / (2 * w), "f25 upper", anchor);
      check_close(f->at(r, 107), length, "f26", anchor);
    }
  }
}
