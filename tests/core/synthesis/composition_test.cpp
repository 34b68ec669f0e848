// Tests of core/synthesis/composition: validation, frame lookup, editing and undo/redo.

#include "core/synthesis/composition.h"

#include <doctest/doctest.h>

#include <vector>

#include "tests/test_support.h"

namespace {

ks::CompositionTransition cut(int a, int i, int b, int j, int64_t row = -1) {
  ks::CompositionTransition t;
  t.candidate_row = row;
  t.src_clip = a;
  t.src_frame = i;
  t.dst_clip = b;
  t.dst_frame = j;
  return t;
}

const std::vector<int32_t> kFrames = {200, 150, 300};

}  // namespace

TEST_CASE("invalid compositions and edits are rejected with an error") {
  ks::Composition c;
  CHECK(ks::validate_composition(c, kFrames).ok());  // empty is valid
  c.segments = {{0, 20, 80}, {1, 41, 100}};
  c.transitions = {cut(0, 80, 1, 40)};
  CHECK(ks::validate_composition(c, kFrames).ok());

  ks::Composition bad = c;
  bad.transitions.clear();  // one cut needs one transition
  CHECK_FALSE(ks::validate_composition(bad, kFrames).ok());
  bad = c;
  bad.segments[1].clip = 3;  // unknown clip
  CHECK_FALSE(ks::validate_composition(bad, kFrames).ok());
  bad = c;
  bad.segments[1].last = 150;  // clip 1 has frames 0..149
  CHECK_FALSE(ks::validate_composition(bad, kFrames).ok());
  bad = c;
  bad.segments[0].last = 19;  // ends before it starts
  CHECK_FALSE(ks::validate_composition(bad, kFrames).ok());
  bad = c;
  bad.transitions[0].dst_frame = 41;  // the next segment would start at 42
  CHECK_FALSE(ks::validate_composition(bad, kFrames).ok());
  bad = c;
  bad.transitions[0].src_frame = 79;  // the segment before ends at 80
  CHECK_FALSE(ks::validate_composition(bad, kFrames).ok());
  ks::Composition orphan;
  orphan.transitions.push_back(cut(0, 1, 0, 2));
  CHECK_FALSE(ks::validate_composition(orphan, kFrames).ok());

  ks::CompositionEditor editor(kFrames);
  CHECK_FALSE(editor.append(cut(0, 80, 1, 40), 100).ok());  // nothing to append to
  CHECK_FALSE(editor.start({0, 20, 200}).ok());             // past the clip's end
  CHECK(editor.start({0, 20, 80}).ok());
  CHECK_FALSE(editor.append(cut(1, 80, 1, 40), 100).ok());  // does not leave clip 0
  CHECK_FALSE(editor.append(cut(0, 10, 1, 40), 100).ok());  // leaves before the segment starts
  CHECK_FALSE(editor.append(cut(0, 80, 1, 40), 30).ok());   // new segment ends before it starts
  CHECK_FALSE(editor.truncate(0).ok());
  CHECK_FALSE(editor.truncate(2).ok());
  CHECK_FALSE(editor.replace_transition(0, cut(0, 80, 1, 40), 100).ok());  // no cut yet
  CHECK_FALSE(editor.edit([](ks::Composition&) { return ks::Status(ks::Error{"no"}); }).ok());
  CHECK_FALSE(editor
                  .edit([](ks::Composition& x) {
                    x.segments[0].clip = 9;
                    return ks::Status(ks::Ok{});
                  })
                  .ok());
  // Failed edits changed nothing and left no undo step behind the start.
  REQUIRE(editor.composition().segments.size() == 1);
  CHECK(editor.composition().segments[0].last == 80);
  CHECK(editor.undo());
  CHECK(editor.composition().empty());
  CHECK_FALSE(editor.undo());
}

TEST_CASE("frames of the dance map back to clip frames") {
  ks::Composition c;
  c.segments = {{0, 20, 29}, {1, 41, 45}, {2, 100, 100}};
  c.transitions = {cut(0, 29, 1, 40), cut(1, 45, 2, 99)};
  REQUIRE(ks::validate_composition(c, kFrames).ok());
  CHECK(c.frame_count() == 10 + 5 + 1);
  const std::vector<int64_t> starts = ks::segment_start_frames(c);
  CHECK(starts == std::vector<int64_t>{0, 10, 15, 16});
  auto at = [&](int64_t f) { return ks::locate_frame(c, starts, f); };
  CHECK(at(0).segment == 0);
  CHECK(at(0).frame == 20);
  CHECK(at(9).frame == 29);
  CHECK(at(10).segment == 1);
  CHECK(at(10).clip == 1);
  CHECK(at(10).frame == 41);
  CHECK(at(15).clip == 2);
  CHECK(at(15).frame == 100);
  CHECK(at(16).segment == -1);
  CHECK(at(-1).segment == -1);
}

TEST_CASE("append, replace, truncate and edit are undone and redone in order") {
  ks::CompositionEditor editor(kFrames, 10);
  REQUIRE(editor.start({0, 20, 20}).ok());
  REQUIRE(editor.append(cut(0, 80, 1, 40, 7), 100).ok());
  REQUIRE(editor.append(cut(1, 120, 2, 60, 8), 150).ok());
  const ks::Composition three = editor.composition();
  REQUIRE(three.segments.size() == 3);
  CHECK(three.segments[0].last == 80);
  CHECK(three.segments[1].first == 41);
  CHECK(three.segments[1].last == 120);
  CHECK(three.segments[2].first == 61);
  CHECK(three.segments[2].last == 150);

  // Replace cut 0 by a transition leaving clip 0 at frame 60 to clip 2: the rest is dropped.
  REQUIRE(editor.replace_transition(0, cut(0, 60, 2, 200, 9), 250).ok());
  const ks::Composition replaced = editor.composition();
  REQUIRE(replaced.segments.size() == 2);
  CHECK(replaced.segments[0].last == 60);
  CHECK(replaced.segments[1].clip == 2);
  CHECK(replaced.segments[1].first == 201);
  CHECK(replaced.transitions[0].candidate_row == 9);

  // An edit that replaces and continues counts as one step.
  REQUIRE(editor
              .edit([](ks::Composition& c) {
                c.segments.back().last = 230;
                c.transitions.push_back(cut(2, 230, 1, 20));
                c.segments.push_back({1, 21, 90});
                return ks::Status(ks::Ok{});
              })
              .ok());
  CHECK(editor.composition().segments.size() == 3);
  REQUIRE(editor.truncate(1).ok());
  CHECK(editor.composition().segments.size() == 1);
  CHECK(editor.composition().transitions.empty());

  REQUIRE(editor.undo());  // before truncate
  CHECK(editor.composition().segments.size() == 3);
  REQUIRE(editor.undo());  // before the edit
  CHECK(editor.composition().segments.size() == 2);
  CHECK(editor.composition().segments[1].last == 250);
  REQUIRE(editor.undo());  // before the replacement
  CHECK(editor.composition().segments.size() == 3);
  CHECK(editor.composition().transitions[1].candidate_row == 8);
  CHECK(editor.can_redo());
  REQUIRE(editor.redo());  // the replacement again
  CHECK(editor.composition().transitions[0].candidate_row == 9);
  // A new edit clears what could be redone.
  REQUIRE(editor.truncate(1).ok());
  CHECK_FALSE(editor.can_redo());
  CHECK_FALSE(editor.redo());
}

TEST_CASE("the history keeps at most its limit of undo steps") {
  ks::CompositionEditor editor(kFrames, 3);
  REQUIRE(editor.start({0, 20, 30}).ok());
  for (int k = 0; k < 5; ++k) {
    REQUIRE(editor
                .edit([k](ks::Composition& c) {
                  c.segments[0].last = 40 + k;
                  return ks::Status(ks::Ok{});
                })
                .ok());
  }
  int undone = 0;
  while (editor.undo()) ++undone;
  CHECK(undone == 3);
  CHECK(editor.composition().segments[0].last == 41);  // the oldest states were dropped
}

TEST_CASE("the history can be read and restored, as a saved project does") {
  ks::CompositionEditor editor(kFrames, 3);
  REQUIRE(editor.start({0, 20, 30}).ok());
  REQUIRE(editor.append(cut(0, 25, 1, 40), 60).ok());
  REQUIRE(editor.append(cut(1, 50, 2, 10), 90).ok());
  REQUIRE(editor.undo());
  CHECK(editor.undo_history().size() == 2);  // the empty start, then one segment
  CHECK(editor.undo_history().front().empty());
  REQUIRE(editor.redo_history().size() == 1);
  CHECK(editor.redo_history().back().segments.size() == 3);

  ks::CompositionEditor copy(kFrames, 3);
  REQUIRE(copy.restore(editor.composition(), editor.undo_history(), editor.redo_history()).ok());
  CHECK(copy.composition().segments.size() == 2);
  REQUIRE(copy.redo());
  CHECK(copy.composition().segments.size() == 3);
  REQUIRE(copy.undo());
  REQUIRE(copy.undo());
  CHECK(copy.composition().segments.size() == 1);

  // A bad state anywhere in the history refuses the whole restore and changes nothing.
  ks::Composition bad;
  bad.segments = {{5, 0, 10}};
  const ks::Status refused = copy.restore(editor.composition(), {bad}, {});
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().message.find("undo step 1") != std::string::npos);
  CHECK_FALSE(copy.restore(bad, {}, {}).ok());
  CHECK_FALSE(copy.restore(editor.composition(), {}, {bad}).ok());
  CHECK(copy.composition().segments.size() == 1);
  CHECK(copy.can_redo());

  // An undo history longer than the limit keeps its newest steps.
  std::vector<ks::Composition> long_history(5);
  for (int k = 0; k < 5; ++k) long_history[static_cast<size_t>(k)].segments = {{0, 0, 10 + k}};
  REQUIRE(copy.restore(editor.composition(), long_history, {}).ok());
  REQUIRE(copy.undo_history().size() == 3);
  CHECK(copy.undo_history().front().segments[0].last == 12);
  CHECK_FALSE(copy.can_redo());
}
