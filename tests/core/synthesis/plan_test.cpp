// Tests of core/synthesis/plan: validate_compose_plan refuses each malformed plan with a message
// naming the field, and accepts the default plan and a full one; mean_style renormalises the
// mean of a clip's windows per component (values worked out by hand), gives zeros where the mean
// vanishes, and fails for a clip without windows.

#include "core/synthesis/plan.h"

#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "tests/test_support.h"

using namespace ks;

namespace {

// A one-row style (what a clip or example target carries); the values do not matter here.
StyleVectors one_row() {
  StyleVectors v;
  v.anchors = {0};
  for (int c = 0; c < kStyleComponentCount; ++c) v.unit[c].setConstant(1, 2, 0.5);
  return v;
}

// A target of `frames` frames made from library clip `clip`.
StyleTarget clip_target(int32_t clip, int64_t frames) {
  StyleTarget t;
  t.name = "clip " + std::to_string(clip);
  t.style = one_row();
  t.clip = clip;
  t.frames = frames;
  return t;
}

// The error message of validating `plan` against clips of 100, 200 and 50 frames.
std::string error_of(const ComposePlan& plan) {
  const std::vector<int32_t> frames = {100, 200, 50};
  const Status s = validate_compose_plan(plan, frames);
  REQUIRE_FALSE(s.ok());
  return s.error().message;
}

// Clip rows of one component: each row a list of values.
using Rows = std::initializer_list<std::initializer_list<double>>;

// Style vectors whose component c has the rows `rows[c]`.
StyleVectors clip_with(const std::vector<Rows>& rows) {
  StyleVectors v;
  for (int c = 0; c < kStyleComponentCount; ++c) {
    const Rows& r = rows[static_cast<size_t>(c)];
    v.unit[c].resize(static_cast<int>(r.size()), static_cast<int>(r.begin()->size()));
    int i = 0;
    for (const auto& row : r) {
      int j = 0;
      for (double x : row) v.unit[c](i, j++) = x;
      ++i;
    }
  }
  for (int i = 0; i < v.unit[0].rows(); ++i) v.anchors.push_back(17 + i);
  return v;
}

}  // namespace

TEST_CASE("validate_compose_plan: the default plan and a full plan are valid") {
  const std::vector<int32_t> frames = {100, 200, 50};
  CHECK(validate_compose_plan(ComposePlan{}, frames).ok());
  ComposePlan p;
  p.schedule.push_back(clip_target(2, 600));
  StyleTarget own;
  own.name = "own style";
  own.own = true;
  own.frames = 1;
  p.schedule.push_back(own);  // no style row: the composer takes the start's
  StyleTarget example = clip_target(-1, 30);
  example.name = "example take.bvh";
  p.schedule.push_back(example);  // an example outside the library has no clip
  p.allowed = {true, true, false};
  p.must = {must_clip(0), must_clip(1), must_passage(1, 0, 199), must_passage(0, 40, 40)};
  CHECK(validate_compose_plan(p, frames).ok());
  CHECK(p.allows(0));
  CHECK_FALSE(p.allows(2));
  CHECK_FALSE(p.allows(3));
  CHECK_FALSE(p.allows(-1));
  CHECK(ComposePlan{}.allows(7));  // no flags: every clip may be played
}

TEST_CASE("validate_compose_plan: allowed flags") {
  ComposePlan p;
  p.allowed = {true, true};
  CHECK(error_of(p) == "include: 2 flags for 3 clips");
  p.allowed = {false, false, false};
  CHECK(error_of(p) == "include: every clip of the library is excluded");
}

TEST_CASE("validate_compose_plan: schedule targets") {
  ComposePlan p;
  p.schedule = {clip_target(0, 10), clip_target(1, 0)};
  CHECK(error_of(p) == "schedule/1: a target must last at least one frame");
  p.schedule = {clip_target(0, -5)};
  CHECK(error_of(p) == "schedule/0: a target must last at least one frame");
  StyleTarget rows = clip_target(0, 10);
  rows.style.anchors = {17, 18};
  for (int c = 0; c < kStyleComponentCount; ++c) rows.style.unit[c].setZero(2, 2);
  p.schedule = {rows};
  CHECK(error_of(p) == "schedule/0: a target needs one style row, got 2");
  StyleTarget empty = clip_target(0, 10);
  empty.style = StyleVectors{};  // not `own`, so it needs its row
  p.schedule = {clip_target(0, 10), empty};
  CHECK(error_of(p) == "schedule/1: a target needs one style row, got 0");
  p.schedule = {clip_target(3, 10)};
  CHECK(error_of(p) == "schedule/0: clip 3 is not in the library (3 clips)");
  p.schedule = {clip_target(-2, 10)};
  CHECK(error_of(p) == "schedule/0: clip -2 is not in the library (3 clips)");
}

TEST_CASE("validate_compose_plan: clips and passages that must appear") {
  ComposePlan p;
  p.must = {must_clip(0), must_clip(3)};
  CHECK(error_of(p) == "must/1: clip 3 is not in the library (3 clips)");
  p.must = {must_clip(2)};
  p.allowed = {true, true, false};
  CHECK(error_of(p) == "must/0: the clip is excluded");
  p.must = {must_passage(0, 0, 10), must_passage(-1, 0, 10)};
  CHECK(error_of(p) == "must/1: clip -1 is not in the library (3 clips)");
  p.must = {must_passage(2, 0, 10)};
  CHECK(error_of(p) == "must/0: the clip is excluded");
  p.allowed.clear();
  p.must = {must_passage(2, -1, 10)};
  CHECK(error_of(p) == "must/0: frames -1 to 10 are not inside the clip (50 frames)");
  p.must = {must_passage(2, 11, 10)};
  CHECK(error_of(p) == "must/0: frames 11 to 10 are not inside the clip (50 frames)");
  p.must = {must_passage(2, 0, 50)};
  CHECK(error_of(p) == "must/0: frames 0 to 50 are not inside the clip (50 frames)");
  p.must = {must_passage(2, 0, 49)};  // the whole clip
  CHECK(validate_compose_plan(p, std::vector<int32_t>{100, 200, 50}).ok());
}

TEST_CASE("mean_style: the renormalised mean per component, worked out by hand") {
  // BODY: rows (1, 0) and (0, 1): mean (1/2, 1/2), norm 1/√2, so (1/√2, 1/√2).
  // EFFORT: rows (0.6, 0.8, 0) and (0.8, 0.6, 0): mean (0.7, 0.7, 0), norm 0.7√2, so
  // (1/√2, 1/√2, 0).
  // SHAPE: rows (3, 0) and (1, 0): mean (2, 0), unit (1, 0).
  // SPACE: rows (1, -2) and (-1, 2): the mean vanishes, so zeros.
  const StyleVectors clip = clip_with(
      {{{1, 0}, {0, 1}}, {{0.6, 0.8, 0}, {0.8, 0.6, 0}}, {{3, 0}, {1, 0}}, {{1, -2}, {-1, 2}}});
  Result<StyleVectors> m = mean_style(clip);
  REQUIRE(m.ok());
  CHECK(m->anchors == std::vector<int>{0});
  CHECK(m->rows() == 1);
  const double h = 1.0 / std::sqrt(2.0);
  const auto& body = m->unit[0];
  REQUIRE(body.rows() == 1);
  REQUIRE(body.cols() == 2);
  CHECK(body(0, 0) == doctest::Approx(h));
  CHECK(body(0, 1) == doctest::Approx(h));
  const auto& effort = m->unit[1];
  REQUIRE(effort.cols() == 3);
  CHECK(effort(0, 0) == doctest::Approx(h));
  CHECK(effort(0, 1) == doctest::Approx(h));
  CHECK(effort(0, 2) == 0.0);
  CHECK(m->unit[2](0, 0) == doctest::Approx(1.0));
  CHECK(m->unit[2](0, 1) == 0.0);
  CHECK(m->unit[3](0, 0) == 0.0);
  CHECK(m->unit[3](0, 1) == 0.0);
}

TEST_CASE("mean_style: one window is its own mean, and no windows is an error") {
  const StyleVectors one = clip_with({{{0, 2}}, {{3, 4}}, {{0, 0}}, {{-1, 0}}});
  Result<StyleVectors> m = mean_style(one);
  REQUIRE(m.ok());
  CHECK(m->unit[0](0, 1) == doctest::Approx(1.0));
  CHECK(m->unit[1](0, 0) == doctest::Approx(0.6));  // (3, 4) / 5
  CHECK(m->unit[1](0, 1) == doctest::Approx(0.8));
  CHECK(m->unit[2](0, 0) == 0.0);  // a constant (zero) window stays zeros
  CHECK(m->unit[3](0, 0) == doctest::Approx(-1.0));

  Result<StyleVectors> none = mean_style(StyleVectors{});
  REQUIRE_FALSE(none.ok());
  CHECK(none.error().message == "the clip has no window to take a mean style from");
}
