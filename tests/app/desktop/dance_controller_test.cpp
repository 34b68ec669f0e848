// The dance and the timeline in the desktop program: a picked clip plays from its start as one
// segment, a finished analysis gives the first dance, a regenerate can be undone to the dance
// before it, and the ghost shows only shortly before a cut.

#include "app/desktop/dance_controller.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

using ks::test::Controllers;

namespace {

// Segments as (clip, first, last) triples, for comparing two dances.
std::vector<int32_t> segments_of(const ks::Composition& c) {
  std::vector<int32_t> out;
  for (const ks::CompositionSegment& s : c.segments)
    out.insert(out.end(), {s.clip, s.first, s.last});
  return out;
}

}  // namespace

TEST_CASE("a picked clip plays from its start as one segment") {
  KS_REQUIRE_CMU();
  Controllers c;
  c.dance.add_clips({ks::test::cmu_bvh("01_01.bvh")});
  REQUIRE(c.viewport.shown.size() == 1);
  CHECK(c.viewport.from_starts[0]);
  CHECK(c.dance.current() == 0);
  CHECK_FALSE(c.dance.showing_dance());
  const ks::Clip* shown = c.dance.shown_clip();
  REQUIRE(shown != nullptr);
  const ks::desktop::TimelineFrame t = c.dance.timeline();
  CHECK_FALSE(t.dance);
  CHECK(t.cut == -1);
  REQUIRE(t.view.segments.size() == 1);
  CHECK(t.view.segments[0].first == 0);
  CHECK(t.view.segments[0].last == shown->frame_count - 1);
  REQUIRE(t.view.segment_starts.size() == 2);
  CHECK(t.view.segment_starts[1] == shown->frame_count);
  CHECK(t.view.title == shown->name);
  CHECK(c.dance.ghost_frame() == -1);  // no dance, no ghost
  c.library.stop_analysis();
}

TEST_CASE("the first dance comes from the analysis, and undo after a regenerate restores it") {
  KS_REQUIRE_CMU();
  Controllers c;
  c.dance.settings().params.t_mg = 0.7;
  c.dance.settings().params.t_lma = 0.5;
  c.dance.settings().transitions = 5;
  c.dance.add_clips({ks::test::cmu_bvh("01_01.bvh"), ks::test::cmu_bvh("01_03.bvh")});
  REQUIRE(c.adopt());
  REQUIRE_MESSAGE(c.dance.showing_dance(), c.dance.dance_message());
  REQUIRE(c.dance.composer().dance() != nullptr);
  c.dance.sync_dance();
  CHECK(c.viewport.from_starts.back());  // a new dance starts from its beginning
  CHECK(c.dance.clip_names().size() == 2);
  const ks::Composition first = c.dance.composer().composition();
  CHECK(first.transitions.size() == 5);

  // Regenerate after the second cut: the dance up to the playhead stays.
  const ks::desktop::TimelineFrame t = c.dance.timeline();
  REQUIRE(t.dance);
  REQUIRE(t.view.segment_starts.size() >= 3);
  c.viewport.playhead = t.view.segment_starts[2] + 3;
  ks::ui::TimelineRequest regenerate;
  regenerate.regenerate = true;
  c.dance.after_timeline(regenerate, c.dance.timeline());
  REQUIRE(c.dance.wait_for_recompose(120.0));  // composed in the background
  CHECK(c.dance.dance_message().empty());
  const ks::Composition& now = c.dance.composer().composition();
  CHECK(now.segments[0].clip == first.segments[0].clip);
  CHECK(now.segments[0].first == first.segments[0].first);
  CHECK_FALSE(c.viewport.from_starts.back());  // an edit keeps the playhead and the camera
  CHECK(c.dance.composer().can_undo());

  ks::ui::TimelineRequest undo;
  undo.undo = true;
  c.dance.after_timeline(undo, c.dance.timeline());
  CHECK(segments_of(c.dance.composer().composition()) == segments_of(first));
  CHECK(c.dance.composer().can_redo());

  // The ghost shows only within kGhostLead frames before a cut.
  const std::vector<int64_t> starts = c.dance.composer().segment_starts();
  c.viewport.playhead = starts[1] - ks::desktop::kGhostLead - 1;
  CHECK(c.dance.ghost_frame() == -1);
  c.viewport.playhead = starts[1] - 5;
  int cut_frame = -1;
  CHECK(c.dance.ghost_frame(&cut_frame) > starts[1]);
  CHECK(cut_frame == starts[1]);
}
