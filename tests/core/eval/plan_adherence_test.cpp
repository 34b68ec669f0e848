// Tests of core/eval/plan_adherence: a hand-made three-clip dance scored against two-target
// schedules, every figure worked out by hand in the comment beside it.

#include "core/eval/plan_adherence.h"

#include <doctest/doctest.h>

#include <vector>

using namespace ks;

namespace {

// Clip 0 is labelled happy (0), clip 1 sad (1), clip 2 has no label.
const std::vector<int32_t> kLabels = {0, 1, -1};

// Clip 0 frames 10 … 69 (dance frames 0 … 59), clip 2 frames 20 … 49 (60 … 89), clip 1 frames
// 100 … 189 (90 … 179), clip 0 frames 50 … 79 (180 … 209): 210 frames.
Composition three_clip_dance() {
  Composition c;
  c.segments = {{0, 10, 69}, {2, 20, 49}, {1, 100, 189}, {0, 50, 79}};
  for (size_t k = 0; k + 1 < c.segments.size(); ++k) {
    CompositionTransition t;
    t.src_clip = c.segments[k].clip;
    t.src_frame = c.segments[k].last;
    t.dst_clip = c.segments[k + 1].clip;
    t.dst_frame = c.segments[k + 1].first - 1;
    c.transitions.push_back(t);
  }
  return c;
}

StyleTarget clip_target(int32_t clip, int64_t frames) {
  StyleTarget t;
  t.name = "clip";
  t.clip = clip;
  t.frames = frames;
  return t;
}

StyleTarget own_target(int64_t frames) {
  StyleTarget t = clip_target(-1, frames);
  t.own = true;
  return t;
}

}  // namespace

TEST_CASE("plan adherence: a happy clip for 100 frames, then a sad one") {
  // Happy over dance frames 0 … 99: clip 0 plays 0 … 59 (60 on label), clip 2 (no label) 60 … 89
  // and clip 1 (sad) 90 … 99 do not carry it. Sad from frame 100 on, to the end (it is the last
  // target, 60 frames long but holding on): clip 1 plays 100 … 179 (80 on label), clip 0 plays
  // 180 … 209 (not). Scored 210, on label 140: 2/3.
  const std::vector<StyleTarget> schedule = {clip_target(0, 100), clip_target(1, 60)};
  const PlanAdherence a = score_plan_adherence(three_clip_dance(), schedule, kLabels);
  CHECK(a.frames == 210);
  CHECK(a.scored == 210);
  CHECK(a.on_label == 140);
  CHECK(a.share() == doctest::Approx(2.0 / 3.0));
}

TEST_CASE("plan adherence: an example target is left out, own is the start clip's label") {
  // An example (clip −1) over dance frames 0 … 99: not scored. Own from 100 on: the start clip is
  // clip 0, happy; clip 1 plays 100 … 179 (sad, not on label), clip 0 180 … 209 (30 on label).
  // Scored 110, on label 30.
  const std::vector<StyleTarget> schedule = {clip_target(-1, 100), own_target(60)};
  const PlanAdherence a = score_plan_adherence(three_clip_dance(), schedule, kLabels);
  CHECK(a.frames == 210);
  CHECK(a.scored == 110);
  CHECK(a.on_label == 30);
  CHECK(a.share() == doctest::Approx(30.0 / 110.0));
  // A target clip without a label (clip 2) is left out too: sad over 0 … 49 scores 50 frames,
  // none sad (clip 0 plays them), then clip 2's stretch holds to the end unscored.
  const std::vector<StyleTarget> unlabelled = {clip_target(1, 50), clip_target(2, 60)};
  const PlanAdherence u = score_plan_adherence(three_clip_dance(), unlabelled, kLabels);
  CHECK(u.scored == 50);
  CHECK(u.on_label == 0);
  CHECK(u.share() == 0.0);
}

TEST_CASE("plan adherence: an empty schedule is the start's own style throughout") {
  // Happy (clip 0's label) over all 210 frames: clip 0 plays 60 + 30 of them, 3/7.
  const PlanAdherence a = score_plan_adherence(three_clip_dance(), {}, kLabels);
  CHECK(a.scored == 210);
  CHECK(a.on_label == 90);
  CHECK(a.share() == doctest::Approx(3.0 / 7.0));
  // No labels at all (every clip beyond the label vector): nothing scored.
  const PlanAdherence none = score_plan_adherence(three_clip_dance(), {}, {});
  CHECK(none.frames == 210);
  CHECK(none.scored == 0);
  CHECK(score_plan_adherence(Composition{}, {}, kLabels).frames == 0);
}

TEST_CASE("plan adherence over runs: runs that scored nothing are left out of the mean") {
  const std::vector<PlanAdherence> runs = {{210, 210, 140}, {210, 0, 0}, {100, 50, 10}};
  // (2/3 + 1/5) / 2 = 13/30.
  REQUIRE(mean_plan_adherence(runs).has_value());
  CHECK(*mean_plan_adherence(runs) == doctest::Approx(13.0 / 30.0));
  const std::vector<PlanAdherence> unscored = {{210, 0, 0}};
  CHECK_FALSE(mean_plan_adherence(unscored).has_value());
  CHECK_FALSE(mean_plan_adherence({}).has_value());
}

TEST_CASE("targets on time: the share of the runs' targets reached within their first quarter") {
  // Run 0: reached 25 frames into a 100-frame target (≤ 100 / 4: on time), then 26 frames into
  // the next (late). Run 1: never reached, then reached at once. 2 of 4.
  std::vector<PolicyStats> runs(2);
  runs[0].targets = {{"a", 0, 100, 25}, {"b", 100, 100, 126}};
  runs[1].targets = {{"a", 0, 100, -1}, {"b", 100, 100, 100}};
  REQUIRE(targets_on_time(runs).has_value());
  CHECK(*targets_on_time(runs) == doctest::Approx(0.5));
  const std::vector<PolicyStats> none(3);
  CHECK_FALSE(targets_on_time(none).has_value());
}
