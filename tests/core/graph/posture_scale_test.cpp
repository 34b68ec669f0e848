// Tests of core/graph/posture_scale: the robust normalisation of P, its threshold in the paper's
// P, the histogram, and graphs built with either normalisation, all on values worked out by hand.

#include "core/graph/posture_scale.h"

#include <doctest/doctest.h>

#include <vector>

#include "core/graph/motion_graph.h"
#include "tests/candidate_fixtures.h"

namespace {

// 21 candidates' paper P: the 0.05-quantile of 21 sorted values is the second (position
// 0.05 × 20 = 1), so P_ref = 0.8 and P_robust = 1 − (1 − P)/0.2.
std::vector<float> hand_posture() {
  std::vector<float> p = {0.6f, 0.8f, 0.9f, 0.95f, 0.95f, 0.95f, 1.0f};
  p.insert(p.end(), 14, 0.99f);
  return p;
}

}  // namespace

TEST_CASE("posture normalisation names parse back and unknown names are refused") {
  using ks::PostureNormalisation;
  for (PostureNormalisation n : {PostureNormalisation::paper, PostureNormalisation::robust}) {
    auto back = ks::parse_posture_normalisation(ks::posture_normalisation_name(n));
    REQUIRE(back.ok());
    CHECK(*back == n);
  }
  auto bad = ks::parse_posture_normalisation("max");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message == "unknown posture normalisation 'max' (expected paper or robust)");
  ks::GraphParams p;
  p.posture_norm = static_cast<PostureNormalisation>(7);
  CHECK_FALSE(ks::validate_graph_ranges(p).ok());
}

TEST_CASE("the robust normalisation divides by the 95th percentile of D over the candidates") {
  using ks::PostureNormalisation;
  const std::vector<float> p = hand_posture();
  const double ref = ks::robust_posture_reference(p);
  CHECK(ref == doctest::Approx(0.8));
  // P_robust = 1 − (1 − P)/0.2, clamped.
  CHECK(ks::normalised_posture(0.99, PostureNormalisation::robust, ref) == doctest::Approx(0.95));
  CHECK(ks::normalised_posture(0.95, PostureNormalisation::robust, ref) == doctest::Approx(0.75));
  CHECK(ks::normalised_posture(1.0, PostureNormalisation::robust, ref) == 1.0);
  CHECK(ks::normalised_posture(0.6, PostureNormalisation::robust, ref) == 0.0);
  CHECK(ks::normalised_posture(0.6, PostureNormalisation::paper, ref) == 0.6);
  // A robust threshold t is the paper threshold 1 − (1 − t) × 0.2.
  CHECK(ks::paper_posture_threshold(0.9, PostureNormalisation::robust, ref) ==
        doctest::Approx(0.98));
  CHECK(ks::paper_posture_threshold(0.5, PostureNormalisation::robust, ref) ==
        doctest::Approx(0.9));
  CHECK(ks::paper_posture_threshold(0.5, PostureNormalisation::paper, ref) == 0.5);
  // No candidate: the reference is 1, and only a perfect match is 1.
  CHECK(ks::robust_posture_reference({}) == 1.0);
  CHECK(ks::normalised_posture(0.99, PostureNormalisation::robust, 1.0) == 0.0);
  CHECK(ks::paper_posture_threshold(0.3, PostureNormalisation::robust, 1.0) == 1.0);
}

TEST_CASE("the posture histogram counts the candidates' normalised P in equal bins") {
  using ks::PostureNormalisation;
  const std::vector<float> p = hand_posture();
  const double ref = ks::robust_posture_reference(p);
  // Robust values 0, 0, 0.5, 0.75 ×3, 0.95 ×14, 1 in bins of 0.2 over [0, 1].
  CHECK(ks::posture_histogram(p, PostureNormalisation::robust, ref, 0.0, 5) ==
        std::vector<int64_t>{2, 0, 1, 3, 15});
  // Paper values in bins of 0.125 over [0.5, 1]: 0.6 | - | 0.8 | 0.9, 0.95 ×3, 0.99 ×14, 1.
  CHECK(ks::posture_histogram(p, PostureNormalisation::paper, ref, 0.5, 4) ==
        std::vector<int64_t>{1, 0, 1, 19});
  // Values below lo are left out.
  CHECK(ks::posture_histogram(p, PostureNormalisation::paper, ref, 0.85, 1) ==
        std::vector<int64_t>{19});
  CHECK(ks::posture_histogram(p, PostureNormalisation::paper, ref, 0.5, 0).empty());
  CHECK(ks::posture_histogram(p, PostureNormalisation::paper, ref, 1.0, 4).empty());
}

TEST_CASE("a Motion Graph with the robust normalisation keeps the candidates above its threshold") {
  // The 21 rows from clip 0 frame 20 + k to clip 1 frame 20 + k (two clips of 100 frames).
  const std::vector<float> p = hand_posture();
  const std::vector<int32_t> frames = {100, 100};
  ks::CandidateTable t;
  for (int k = 0; k < static_cast<int>(p.size()); ++k) {
    t.push_back(ks::test::row(0, 20 + k, 1, 20 + k, p[static_cast<size_t>(k)]));
  }
  auto passing = [&](ks::PostureNormalisation n, double t_mg) {
    ks::GraphParams params;
    params.method = ks::GraphMethod::mg;
    params.posture_norm = n;
    params.t_mg = t_mg;
    auto g = ks::build_motion_graph(t, frames, params);
    REQUIRE(g.ok());
    CHECK(g->library->robust_posture_ref == doctest::Approx(0.8));
    return g->stats.passing;
  };
  using ks::PostureNormalisation;
  CHECK(passing(PostureNormalisation::paper, 0.5) == 21);
  CHECK(passing(PostureNormalisation::paper, 0.9) == 19);
  // Robust 0.3 → paper 0.86: the same 19; robust 0.6 → 0.92: 0.95 ×3, 0.99 ×14 and 1; robust
  // 0.9 → 0.98: 0.99 ×14 and 1.
  CHECK(passing(PostureNormalisation::robust, 0.3) == 19);
  CHECK(passing(PostureNormalisation::robust, 0.6) == 18);
  CHECK(passing(PostureNormalisation::robust, 0.9) == 15);
}
