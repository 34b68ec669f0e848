// Two dancers compared on two real CMU clips: both start from one frame, each walks its own
// graph reproducibly, the figures of the part played are counted as worked out by hand, the
// --compare argument is read or refused, and the A/B study writes its answers and goes on
// where it stopped.

#include "app/desktop/compare_session.h"
#include "app/desktop/ab_study_controller.h"
#include "core/workflow/library_view.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tests/app/desktop/analysed_files.h"
#include "tests/test_support.h"

namespace {

using ks::desktop::CompareSession;

// The composer of the two CMU clips with both graphs built.
struct CompareFixture {
  std::unique_ptr<ks::desktop::DanceComposer> composer;

  CompareFixture() {
    const std::vector<std::string> files{std::string(KS_CMU_BVH) + "/01_01.bvh",
                                         std::string(KS_CMU_BVH) + "/01_03.bvh"};
    const ks::test::AnalysedFiles result = ks::test::analyse_files(files);
    std::vector<ks::Clip> clips;
    for (const std::string& file : files) {
      auto clip = ks::load_clip(file);
      REQUIRE(clip.ok());
      clips.push_back(std::move(clip->clip));
    }
    composer = std::make_unique<ks::desktop::DanceComposer>();
    REQUIRE(composer->set_library(result.analysis, std::move(clips)).ok());
    composer->set_motions(result.canonical);
    ks::GraphParams p;
    p.t_mg = 0.7;
    p.t_lma = 0.5;
    REQUIRE(composer->rebuild(p).ok());
  }
};

const CompareFixture& compare_fixture() {
  static const CompareFixture f;
  return f;
}

ks::desktop::CompareRequest mg_and_lma(uint64_t seed) {
  ks::desktop::CompareRequest r;
  r.sides[0].method = ks::GraphMethod::mg;
  r.sides[1].method = ks::GraphMethod::lmamg;
  r.sides[0].seed = r.sides[1].seed = seed;
  r.policy.kind = ks::PolicyKind::highest;
  r.transitions = 6;
  return r;
}

ks::Composition two_segments(ks::CompositionSegment a, ks::CompositionSegment b) {
  ks::Composition c;
  c.segments = {a, b};
  ks::CompositionTransition t;
  t.src_clip = a.clip;
  t.src_frame = a.last;
  t.dst_clip = b.clip;
  t.dst_frame = b.first - 1;
  c.transitions = {t};
  return c;
}

}  // namespace

TEST_CASE("compared dancers start from the same frame and each walks its own graph") {
  const CompareFixture& f = compare_fixture();
  CompareSession session;
  const ks::Status s = session.compose(*f.composer, mg_and_lma(3));
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
  REQUIRE(session.ready());
  const auto& d = session.dancers();
  CHECK(d[0].spec.method == ks::GraphMethod::mg);
  CHECK(d[1].spec.method == ks::GraphMethod::lmamg);
  REQUIRE_FALSE(d[0].composition.empty());
  REQUIRE_FALSE(d[1].composition.empty());
  CHECK(d[0].composition.segments[0].clip == d[1].composition.segments[0].clip);
  CHECK(d[0].composition.segments[0].first == d[1].composition.segments[0].first);
  REQUIRE(d[0].clip.has_value());
  REQUIRE(d[1].clip.has_value());
  CHECK(session.frame_count() == std::min<int64_t>(d[0].clip->frame_count, d[1].clip->frame_count));
  CHECK(session.graph_version() == f.composer->graph_version());
  // Every cut of a side is a transition its graph kept.
  for (size_t k = 0; k < 2; ++k) {
    const ks::MotionGraph& g = k == 0 ? f.composer->mg() : f.composer->lma();
    for (const ks::CompositionTransition& t : d[k].composition.transitions) {
      CHECK(g.kept(t.dst_clip, t.dst_frame + 1));
    }
  }
  // The same request composes the same two dances again.
  CompareSession again;
  REQUIRE(again.compose(*f.composer, mg_and_lma(3)).ok());
  CHECK(again.dancers()[0].composition == d[0].composition);
  CHECK(again.dancers()[1].composition == d[1].composition);
}

TEST_CASE("compared dancers of a given length both last that long") {
  const CompareFixture& f = compare_fixture();
  CompareSession session;
  ks::desktop::CompareRequest r = mg_and_lma(5);
  r.seconds = 20.0;
  REQUIRE(session.compose(*f.composer, r).ok());
  CHECK(session.dancers()[0].composition.frame_count() == 600);
  CHECK(session.dancers()[1].composition.frame_count() == 600);
}

TEST_CASE("compare figures count the part played, by hand") {
  // Clip 0 frames 100…133 (dance 0…33), then 100…133 again (dance 34…67). At frame 50 the
  // second segment is played up to clip frame 100 + 16 = 116: 51 frames, of which dance frames
  // 34…50 (17) replay clip frames played before: 17 / 51 = 1/3. One cut, within clip 0 (label
  // "a"): labelled, same style.
  const ks::Composition c = two_segments({0, 100, 133}, {0, 100, 133});
  const std::vector<int64_t> starts = ks::segment_start_frames(c);
  const std::vector<std::string> one_label{"a"};
  const ks::StyleWeights w;
  ks::desktop::CompareFigures f = ks::desktop::figures_until(c, starts, 50, one_label, nullptr, w);
  CHECK(f.cuts == 1);
  CHECK(f.labelled == 1);
  CHECK(f.same_style_share == doctest::Approx(1.0));
  CHECK(f.repeat_share == doctest::Approx(1.0 / 3.0));
  CHECK_FALSE(f.has_drift);
  // Before the cut (frame 20): no cut yet, 21 new frames.
  f = ks::desktop::figures_until(c, starts, 20, one_label, nullptr, w);
  CHECK(f.cuts == 0);
  CHECK(f.labelled == 0);
  CHECK(f.repeat_share == 0.0);
  // Clip 0 ("a") into clip 1 ("b"): the cut is labelled, not the same style; without labels
  // nothing is labelled.
  const ks::Composition ab = two_segments({0, 0, 39}, {1, 10, 49});
  const std::vector<std::string> two_labels{"a", "b"};
  f = ks::desktop::figures_until(ab, ks::segment_start_frames(ab), 79, two_labels, nullptr, w);
  CHECK(f.labelled == 1);
  CHECK(f.same_style_share == 0.0);
  f = ks::desktop::figures_until(ab, ks::segment_start_frames(ab), 79, {}, nullptr, w);
  CHECK(f.labelled == 0);
}

TEST_CASE("compare figures of real dancers carry a drift from the library's style") {
  const CompareFixture& f = compare_fixture();
  CompareSession session;
  REQUIRE(session.compose(*f.composer, mg_and_lma(2)).ok());
  // A frame past both ends: each side counts its whole dance.
  session.update_figures(1000000, *f.composer, {}, ks::StyleWeights{});
  for (const auto& d : session.dancers()) {
    CHECK(d.figures.cuts == static_cast<int>(d.composition.transitions.size()));
    CHECK(d.figures.has_drift);
    CHECK(d.figures.drift >= 0.0);
  }
}

TEST_CASE("the compare argument takes two methods or two plan files, else says why") {
  auto sides = ks::desktop::parse_compare_sides("mg,lmamg");
  REQUIRE(sides.ok());
  CHECK((*sides)[0].method == ks::GraphMethod::mg);
  CHECK((*sides)[1].method == ks::GraphMethod::lmamg);
  CHECK_FALSE((*sides)[0].plan.has_value());
  auto one = ks::desktop::parse_compare_sides("mg");
  REQUIRE_FALSE(one.ok());
  CHECK(ks::test::contains(one.error().message, "two methods"));
  auto unknown = ks::desktop::parse_compare_sides("mg,dance");
  REQUIRE_FALSE(unknown.ok());
  CHECK(ks::test::contains(unknown.error().message, "'dance'"));
  const std::string missing = ks::test::temp_path("no_such_plan.json");
  auto plan = ks::desktop::parse_compare_sides("mg," + missing);
  REQUIRE_FALSE(plan.ok());
  CHECK(ks::test::contains(plan.error().message, "no_such_plan.json"));
}

TEST_CASE("the ab study writes each answer and goes on after the last answered pair") {
  const std::string path = ks::test::temp_path("ab_controller.csv");
  std::filesystem::remove(path);
  ks::desktop::AbStudyController study;
  REQUIRE(study.open(path, 4).ok());
  CHECK(study.pair().pair == 1);
  CHECK(study.pair().seed == 4);
  const ks::desktop::CompareRequest r = study.request({});
  const bool lma_left = ks::ab_pair(4, 1).lma_left;
  CHECK(r.sides[0].method == (lma_left ? ks::GraphMethod::lmamg : ks::GraphMethod::mg));
  CHECK(r.sides[1].method == (lma_left ? ks::GraphMethod::mg : ks::GraphMethod::lmamg));
  CHECK(r.sides[0].seed == 4);
  CHECK(r.seconds == doctest::Approx(ks::desktop::kAbDanceSeconds));
  REQUIRE(study.answer(ks::AbChoice::left, 7.5).ok());
  CHECK(study.pair().pair == 2);
  CHECK(study.answers().size() == 1);

  ks::desktop::AbStudyController reopened;
  REQUIRE(reopened.open(path, 99).ok());  // the file's seed, 4, goes on
  CHECK(reopened.pair().pair == 2);
  CHECK(reopened.pair().seed == 5);
  REQUIRE(reopened.answers().size() == 1);
  CHECK(std::string(ks::preferred_method(reopened.answers()[0])) == (lma_left ? "lmamg" : "mg"));
  CHECK(reopened.answers()[0].seconds == doctest::Approx(7.5));
  std::filesystem::remove(path);
}

TEST_CASE("compare figures leave out labels that do not cover the dance's clips") {
  // Clip 1 has no entry among one label (a library opened meanwhile): no share, no crash.
  const ks::Composition ab = two_segments({0, 0, 39}, {1, 10, 49});
  const std::vector<std::string> one_label{"a"};
  const ks::desktop::CompareFigures f = ks::desktop::figures_until(
      ab, ks::segment_start_frames(ab), 79, one_label, nullptr, ks::StyleWeights{});
  CHECK(f.cuts == 1);
  CHECK(f.labelled == 0);
}
