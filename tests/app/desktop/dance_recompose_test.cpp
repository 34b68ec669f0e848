// Live sliders in the desktop program: a slider move composes the rest of the dance again in
// the background, keeping what was danced; a drag's runs supersede each other and give the dance
// of its final settings in one undo step, which takes the sliders back too; "keep dance" leaves
// the dance; Generate runs in the background; one cut's blend length is set on the timeline.

#include <doctest/doctest.h>

#include "app/desktop/dance_controller.h"
#include "core/synthesis/transition_blend.h"
#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

using ks::test::Controllers;

namespace {

// A session on the CMU pair with a six-cut dance, the playhead inside its third segment.
bool six_cuts_at_third_segment(Controllers& c) {
  c.dance.settings().transitions = 6;
  if (!c.adopt_cmu_pair()) return false;
  c.dance.sync_dance();
  const std::vector<int64_t>& starts = c.dance.composer().segment_starts();
  if (starts.size() < 4) return false;
  c.viewport.playhead = starts[2] + 3;
  return true;
}

// One undo (or redo) asked on the timeline, as Ctrl+Z asks it.
void undo_on_timeline(Controllers& c, bool redo = false) {
  ks::ui::TimelineRequest asked;
  (redo ? asked.redo : asked.undo) = true;
  c.dance.after_timeline(asked, c.dance.timeline());
}

}  // namespace

TEST_CASE("a slider move recomposes the dance after the playhead, and one undo takes both back") {
  KS_REQUIRE_CMU();
  Controllers c;
  REQUIRE(six_cuts_at_third_segment(c));
  const ks::Composition first = c.dance.composer().composition();
  const int version = c.dance.composer().dance_version();
  c.dance.settings().params.t_lma = 0.45;
  c.dance.sliders_moved();
  CHECK(c.dance.composer().lma().params.t_lma == 0.45);  // the graphs follow at once
  REQUIRE(c.dance.wait_for_recompose(120.0));
  CHECK_MESSAGE(c.dance.dance_message().empty(), c.dance.dance_message());
  CHECK(c.dance.composer().dance_version() > version);
  const ks::Composition moved = c.dance.composer().composition();
  REQUIRE(moved.segments.size() >= 3);
  CHECK(moved.segments[0] == first.segments[0]);
  CHECK(moved.segments[1] == first.segments[1]);
  CHECK(moved.segments[2].first == first.segments[2].first);
  CHECK(moved.segments[2].last >= first.segments[2].first + 3);
  CHECK_FALSE(c.viewport.from_starts.back());  // played on from the playhead

  undo_on_timeline(c);
  CHECK(c.dance.composer().composition() == first);
  CHECK(c.dance.settings().params.t_lma == 0.5);
  CHECK(c.dance.composer().lma().params.t_lma == 0.5);
  undo_on_timeline(c, true);
  CHECK(c.dance.composer().composition() == moved);
  CHECK(c.dance.settings().params.t_lma == 0.45);
  c.library.stop_analysis();
}

TEST_CASE("a drag's moves supersede each other: the dance of its last settings, one undo step") {
  KS_REQUIRE_CMU();
  Controllers dragged, once;
  REQUIRE(six_cuts_at_third_segment(dragged));
  REQUIRE(six_cuts_at_third_segment(once));
  const ks::Composition first = dragged.dance.composer().composition();
  REQUIRE(once.dance.composer().composition() == first);

  dragged.dance.set_dragging(true);
  dragged.dance.settings().params.t_lma = 0.46;
  dragged.dance.sliders_moved();
  REQUIRE(dragged.dance.wait_for_recompose(120.0));  // taken mid-drag: the drag's step opens
  for (const double t : {0.47, 0.48, 0.49}) {
    dragged.dance.settings().params.t_lma = t;
    dragged.dance.sliders_moved();  // each supersedes the run before
  }
  dragged.dance.set_dragging(false);
  REQUIRE(dragged.dance.wait_for_recompose(120.0));

  once.dance.settings().params.t_lma = 0.49;
  once.dance.sliders_moved();
  REQUIRE(once.dance.wait_for_recompose(120.0));
  CHECK(dragged.dance.composer().composition() == once.dance.composer().composition());

  undo_on_timeline(dragged);
  CHECK(dragged.dance.composer().composition() == first);
  CHECK(dragged.dance.settings().params.t_lma == 0.5);
  dragged.library.stop_analysis();
  once.library.stop_analysis();
}

TEST_CASE("keep dance leaves the dance as it is, and Generate composes in the background") {
  KS_REQUIRE_CMU();
  Controllers c;
  REQUIRE(six_cuts_at_third_segment(c));
  const ks::Composition first = c.dance.composer().composition();
  c.dance.keep_dance() = true;
  c.dance.settings().params.t_lma = 0.45;
  c.dance.sliders_moved();
  CHECK_FALSE(c.dance.recomposing());
  CHECK(c.dance.composer().lma().params.t_lma == 0.45);
  CHECK(c.dance.composer().composition() == first);

  c.dance.settings().transitions = 4;
  ks::ui::GraphRequest generate;
  generate.generate = true;
  c.dance.after_graph_panel(generate);
  REQUIRE(c.dance.wait_for_recompose(120.0));
  CHECK_MESSAGE(c.dance.dance_message().empty(), c.dance.dance_message());
  CHECK(c.dance.composer().composition().transitions.size() == 4);
  CHECK(c.viewport.from_starts.back());  // a new dance starts from its beginning
  c.library.stop_analysis();
}

TEST_CASE("one cut's blend length is set on the timeline: that cut alone blends anew") {
  KS_REQUIRE_CMU();
  Controllers c;
  REQUIRE(six_cuts_at_third_segment(c));
  const ks::Composition dance = c.dance.composer().composition();
  ks::ui::TimelineRequest asked;
  asked.cut_blend = 30;
  const ks::desktop::TimelineFrame shown = c.dance.timeline();
  REQUIRE(shown.cut >= 0);
  CHECK(shown.view.cut_blend == 10);  // the default window
  c.dance.after_timeline(asked, shown);
  CHECK(c.dance.blend().window == 10);
  CHECK(c.dance.blend().window_of(shown.cut) == 30);
  CHECK(c.dance.blend().window_of(shown.cut + 1) == 10);
  CHECK(c.dance.composer().composition() == dance);  // the cuts stay

  ks::BlendOptions expected_blend;
  expected_blend.cuts = {{shown.cut, 30}};
  auto expected = ks::bake_composition(dance, c.dance.composer().clips(), expected_blend, "dance");
  REQUIRE(expected.ok());
  const ks::Clip* baked = c.dance.composer().dance();
  REQUIRE(baked != nullptr);
  REQUIRE(baked->rotations.size() == expected->rotations.size());
  bool same = true;
  for (size_t k = 0; k < baked->rotations.size(); ++k) {
    same = same && baked->rotations[k].coeffs() == expected->rotations[k].coeffs();
  }
  CHECK(same);
  asked.cut_blend = 10;  // back to the dance's window: no entry of its own left
  c.dance.after_timeline(asked, c.dance.timeline());
  CHECK(c.dance.blend().cuts.empty());
  c.library.stop_analysis();
}
