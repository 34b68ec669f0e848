// The composing logic of the desktop program on two real CMU clips (same skeleton): the clips
// are matched to the analysis by path, both graphs are rebuilt from the sliders, a dance is
// generated and baked, and regenerating, taking an alternative, undo and redo behave.

#include "app/desktop/dance_composer.h"
#include "core/workflow/library_view.h"

#include <doctest/doctest.h>

#include <future>
#include <memory>
#include <string>
#include <vector>

#include "tests/app/desktop/analysed_files.h"

namespace {

using ks::desktop::DanceComposer;

struct ComposerFixture {
  std::shared_ptr<const ks::CachedAnalysis> analysis;
  std::vector<ks::LoadedClip> loaded;
  std::vector<std::string> paths;
  std::vector<ks::CanonicalMotion> canonical;  // in analysis order

  ComposerFixture() {
    // Loaded in the other order from the analysis, so matching by path is exercised.
    const std::vector<std::string> files{std::string(KS_CMU_BVH) + "/01_01.bvh",
                                         std::string(KS_CMU_BVH) + "/01_03.bvh"};
    ks::test::AnalysedFiles result = ks::test::analyse_files(files);
    canonical = result.canonical;
    analysis = result.analysis;
    for (auto it = files.rbegin(); it != files.rend(); ++it) {
      auto clip = ks::load_clip(*it);
      REQUIRE(clip.ok());
      loaded.push_back(std::move(*clip));
      paths.push_back(*it);
    }
  }

  std::unique_ptr<DanceComposer> ready() const {
    auto clips = ks::desktop::clips_in_analysis_order(*analysis, loaded, paths);
    REQUIRE_MESSAGE(clips.ok(), (clips.ok() ? "" : clips.error().message));
    auto c = std::make_unique<DanceComposer>();
    REQUIRE(c->set_library(analysis, std::move(*clips)).ok());
    ks::GraphParams p;  // the defaults: LMA MG
    p.t_mg = 0.7;
    p.t_lma = 0.5;
    REQUIRE(c->rebuild(p).ok());
    return c;
  }
};

const ComposerFixture& composer_fixture() {
  static const ComposerFixture f;
  return f;
}

}  // namespace

TEST_CASE("clips are matched to the analysis by path, a missing one is named") {
  const ComposerFixture& f = composer_fixture();
  auto clips = ks::desktop::clips_in_analysis_order(*f.analysis, f.loaded, f.paths);
  REQUIRE(clips.ok());
  REQUIRE(clips->size() == 2);
  CHECK((*clips)[0].frame_count == f.analysis->clips[0].frames);
  CHECK((*clips)[0].name == f.analysis->clips[0].name);
  CHECK((*clips)[1].name == f.analysis->clips[1].name);

  const std::vector<ks::LoadedClip> one(f.loaded.begin(), f.loaded.begin() + 1);
  const std::vector<std::string> one_path(f.paths.begin(), f.paths.begin() + 1);
  auto missing = ks::desktop::clips_in_analysis_order(*f.analysis, one, one_path);
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().message.find("01_01.bvh") != std::string::npos);

  DanceComposer c;
  CHECK_FALSE(c.set_library(nullptr, {}).ok());
  CHECK_FALSE(c.set_library(f.analysis, {}).ok());  // one clip per analysed clip
  CHECK_FALSE(c.has_library());
  CHECK_FALSE(c.rebuild({}).ok());
  CHECK_FALSE(c.generate({}, 3).ok());
}

TEST_CASE("a rebuild builds the Motion Graph and the LMA graph and times it") {
  const std::unique_ptr<DanceComposer> composer = composer_fixture().ready();
  DanceComposer& c = *composer;
  CHECK(c.has_graphs());
  CHECK(c.mg().params.method == ks::GraphMethod::mg);
  CHECK(c.lma().params.method == ks::GraphMethod::lmamg);
  CHECK(c.rebuild_ms() >= 0.0);
  CHECK(c.mg().stats.passing >= c.lma().stats.passing);  // the LMA graph only removes edges
  CHECK(&c.walked() == &c.lma());

  ks::GraphParams p;
  p.method = ks::GraphMethod::lmamg27;
  const int version = c.graph_version();
  REQUIRE(c.rebuild(p).ok());
  CHECK(c.graph_version() == version + 1);
  CHECK(c.lma().params.method == ks::GraphMethod::lmamg27);
  p.method = ks::GraphMethod::mg;
  REQUIRE(c.rebuild(p).ok());
  CHECK(&c.walked() == &c.mg());
  CHECK(c.lma().params.method == ks::GraphMethod::lmamg);
  CHECK(c.has_lma());
  p.method = ks::GraphMethod::lmamg;
  p.weights.w = {0.0, 0.0, 0.0, 0.0};  // the LMA graph needs some weight
  CHECK_FALSE(c.rebuild(p).ok());
  CHECK_FALSE(c.has_graphs());
}

TEST_CASE("the posture-only method ignores the style weights: all at 0, it still generates") {
  // Issue 14, point 2: with the weights at 0 and Graph set to "Motion Graph (posture)", the red
  // message stayed and Generate stayed disabled.
  const std::unique_ptr<DanceComposer> composer = composer_fixture().ready();
  DanceComposer& c = *composer;
  ks::GraphParams p;
  p.method = ks::GraphMethod::mg;
  p.weights.w = {0.0, 0.0, 0.0, 0.0};
  REQUIRE(c.rebuild(p).ok());
  CHECK(c.has_graphs());
  CHECK(&c.walked() == &c.mg());
  CHECK_FALSE(c.has_lma());  // only the compared LMA column goes
  CHECK(c.lma_error().find("all zero") != std::string::npos);
  CHECK(c.generate_problem().empty());
  REQUIRE(c.generate({}, 3).ok());
  CHECK(c.composition().transitions.size() == 3);

  // Back to the LMA method with the weights still at 0: that one cannot be built.
  p.method = ks::GraphMethod::lmamg;
  CHECK_FALSE(c.rebuild(p).ok());
  CHECK_FALSE(c.has_graphs());
  CHECK_FALSE(c.generate_problem().empty());
}

TEST_CASE("settings that leave the walked graph no cut are flagged before Generate") {
  // Issue 14, point 9: Style 1.0 left LMA MG with 0 cuts, yet Generate stayed enabled until it
  // failed.
  const std::unique_ptr<DanceComposer> composer = composer_fixture().ready();
  DanceComposer& c = *composer;
  CHECK(c.generate_problem().empty());
  ks::GraphParams p;
  p.t_lma = 1.0;  // S >= 1 holds for no candidate between different moments
  REQUIRE(c.rebuild(p).ok());
  REQUIRE(c.lma().stats.transitions_kept == 0);
  const std::string problem = c.generate_problem();
  CHECK(problem.find("keeps no cut") != std::string::npos);
  CHECK(problem.find("Style") != std::string::npos);
  const ks::Status made = c.generate({}, 3);
  REQUIRE_FALSE(made.ok());
  CHECK(made.error().message == problem);  // Generate says the same, had it been pressed
  p.t_lma = 0.0;
  REQUIRE(c.rebuild(p).ok());
  CHECK(c.generate_problem().empty());
}

TEST_CASE("generate, regenerate from the playhead, take an alternative, undo and redo") {
  const std::unique_ptr<DanceComposer> composer = composer_fixture().ready();
  DanceComposer& c = *composer;
  ks::PolicyOptions o;
  REQUIRE(c.generate(o, 6).ok());
  const ks::Composition first = c.composition();
  REQUIRE(first.transitions.size() == 6);
  REQUIRE(c.dance() != nullptr);
  CHECK(c.dance()->frame_count == first.frame_count());
  CHECK(c.segment_starts().size() == first.segments.size() + 1);
  CHECK(c.segment_starts().back() == first.frame_count());

  // Regenerating from the middle of segment 3 keeps everything before the playhead.
  const int64_t playhead = c.segment_starts()[3] + 5;
  o.kind = ks::PolicyKind::random;
  o.seed = 7;
  const int version = c.dance_version();
  REQUIRE(c.regenerate_from(playhead, o, 6).ok());
  CHECK(c.dance_version() > version);
  const ks::Composition& again = c.composition();
  REQUIRE(again.segments.size() >= 4);
  for (size_t k = 0; k < 3; ++k) {
    CHECK(again.segments[k].clip == first.segments[k].clip);
    CHECK(again.segments[k].first == first.segments[k].first);
    CHECK(again.segments[k].last == first.segments[k].last);
  }
  CHECK(again.segments[3].first == first.segments[3].first);
  CHECK(again.segments[3].last >= first.segments[3].first + 5);  // the new cut is after it
  CHECK(c.dance() != nullptr);

  // At cut 1, take the best alternative that is not the current transition.
  const auto alternatives = c.alternatives(1);
  REQUIRE_FALSE(alternatives.empty());
  CHECK(c.alternatives(99).empty());
  const ks::ui::TransitionAlternative* other = nullptr;
  for (const auto& a : alternatives) {
    if (!a.current) {
      other = &a;
      break;
    }
  }
  REQUIRE(other != nullptr);
  const size_t cuts = c.composition().transitions.size();
  REQUIRE(c.take_alternative(1, *other, o).ok());
  CHECK(c.composition().transitions.size() == cuts);
  CHECK(c.composition().transitions[1].candidate_row == other->row);
  CHECK(c.composition().segments[1].last == other->src_frame);
  CHECK_FALSE(c.take_alternative(99, *other, o).ok());

  // Undo goes back through the three edits to the first dance, redo comes forward again.
  REQUIRE(c.can_undo());
  CHECK(c.undo());
  CHECK(c.undo());
  CHECK(c.composition().segments.size() == first.segments.size());
  CHECK(c.composition().transitions[2].candidate_row == first.transitions[2].candidate_row);
  CHECK(c.can_redo());
  CHECK(c.redo());
  CHECK(c.composition().segments[3].first == first.segments[3].first);
  CHECK(c.dance() != nullptr);
}

TEST_CASE("clips of another skeleton: no cut joins them, so every dance can be baked") {
  // Boxing_Toes has 21 joints, 01_01 has 31: the analysis finds cuts between them anyway.
  const std::vector<std::string> files{std::string(KS_CMU_BVH) + "/01_01.bvh",
                                       std::string(KS_CMU_BVH) + "/Boxing_Toes.bvh"};
  auto result = ks::analyze_library(files);
  REQUIRE(result.ok());
  int64_t across = 0;
  for (size_t k = 0; k < result->candidates.size(); ++k) {
    across += result->candidates.src_clip[k] != result->candidates.dst_clip[k];
  }
  REQUIRE(across > 0);
  auto cached = std::make_shared<ks::CachedAnalysis>();
  cached->clips = result->clips;
  cached->candidates = result->candidates;
  std::vector<ks::LoadedClip> loaded;
  for (const std::string& file : files) loaded.push_back(std::move(*ks::load_clip(file)));
  auto clips = ks::desktop::clips_in_analysis_order(*cached, loaded, files);
  REQUIRE(clips.ok());
  DanceComposer c;
  REQUIRE(c.set_library(cached, std::move(*clips)).ok());
  CHECK(c.mixed_skeleton_rows() == across);
  CHECK(c.table().size() == cached->candidates.size());  // row numbers stay the analysis's
  ks::GraphParams p;
  p.method = ks::GraphMethod::mg;
  p.t_mg = 0.6;
  REQUIRE(c.rebuild(p).ok());
  CHECK(c.walked().stats.left_out == across);
  REQUIRE(c.generate({}, 4).ok());
  const ks::Composition& dance = c.composition();
  for (const auto& s : dance.segments) CHECK(s.clip == dance.segments.front().clip);
  CHECK(c.dance() != nullptr);
  CHECK(c.bake_error().empty());
}

TEST_CASE("preparing a composer off the UI thread: graphs and a first dance, or what failed") {
  const ComposerFixture& f = composer_fixture();
  ks::GraphParams p;
  p.t_mg = 0.7;
  p.t_lma = 0.5;
  ks::desktop::PreparedComposer ready =
      ks::desktop::prepare_composer(f.analysis, f.loaded, f.paths, p, {}, 5);
  REQUIRE(ready.composer != nullptr);
  CHECK(ready.error.empty());
  CHECK(ready.composer->has_graphs());
  CHECK(ready.composer->composition().transitions.size() == 5);
  CHECK(ready.composer->dance() != nullptr);
  CHECK(ready.built_with.t_mg == 0.7);

  ready = ks::desktop::prepare_composer(f.analysis, {}, {}, p, {}, 5);
  CHECK_FALSE(ready.composer->has_library());
  CHECK(ready.error.find("is not loaded") != std::string::npos);
  ready = ks::desktop::prepare_composer(nullptr, f.loaded, f.paths, p, {}, 5);
  CHECK_FALSE(ready.error.empty());
  p.t_mg = 2.0;  // invalid: the graphs cannot be built
  ready = ks::desktop::prepare_composer(f.analysis, f.loaded, f.paths, p, {}, 5);
  CHECK(ready.composer->has_library());
  CHECK_FALSE(ready.composer->has_graphs());
  CHECK_FALSE(ready.error.empty());
}

TEST_CASE("the current cut's alternative says why the composer chose it, until it is not its") {
  const std::unique_ptr<DanceComposer> composer = composer_fixture().ready();
  DanceComposer& c = *composer;
  // The composer reads the library's style guide (the desktop's desk will make it).
  const ks::LibraryView view{"fixture", composer_fixture().analysis.get(),
                             composer_fixture().canonical};
  ks::Result<ks::StyleGuide> guide = ks::make_library_guide(view);
  REQUIRE(guide.ok());
  ks::PolicyOptions o;
  o.kind = ks::PolicyKind::compose;
  o.guide = &*guide;
  REQUIRE(c.generate(o, 4).ok());
  // The terms of cut k are the ones the composer's run reported for it.
  const auto current = [&](int cut) {
    for (const auto& a : c.alternatives(cut)) {
      if (a.current) return a;
    }
    FAIL("no current transition listed at cut " << cut);
    return ks::ui::TransitionAlternative{};
  };
  for (int cut = 0; cut < 4; ++cut) REQUIRE(current(cut).terms.has_value());
  // Picking another transition at cut 1: the user chose it, the composer chose the rest.
  const ks::ui::TransitionAlternative* other = nullptr;
  const auto alternatives = c.alternatives(1);
  for (const auto& a : alternatives) {
    if (!a.current) other = &a;
  }
  REQUIRE(other != nullptr);
  REQUIRE(c.take_alternative(1, *other, o).ok());
  CHECK(current(0).terms.has_value());
  CHECK_FALSE(current(1).terms.has_value());
  CHECK(current(2).terms.has_value());
  // A paper policy's dance has none, and neither has one brought back by undo.
  REQUIRE(c.undo());
  CHECK_FALSE(current(0).terms.has_value());
  o.kind = ks::PolicyKind::highest;
  REQUIRE(c.generate(o, 4).ok());
  CHECK_FALSE(current(0).terms.has_value());
}

TEST_CASE("a cut's terms in one line") {
  ks::ComposeCutTerms t;
  t.style = 0.125;
  t.cut = 0.31;
  t.total = 0.28;
  CHECK(ks::ui::describe_terms(t) ==
        "style 0.12, replay 0.00, reuse 0.00, cut 0.31, velocity 0.00, length 0.00: cost 0.28");
  t.long_replay = true;
  t.must = 2;
  CHECK(ks::ui::describe_terms(t) ==
        "style 0.12, replay 0.00, reuse 0.00, cut 0.31, velocity "
        "0.00, length 0.00, long replay, 2 cuts to a must: cost 0.28");
}

TEST_CASE("a dance recomposed on another thread is the one regenerating gives, in one undo step") {
  const std::unique_ptr<DanceComposer> here = composer_fixture().ready();
  const std::unique_ptr<DanceComposer> there = composer_fixture().ready();
  ks::PolicyOptions o;
  REQUIRE(here->generate(o, 6).ok());
  REQUIRE(there->generate(o, 6).ok());
  const ks::Composition first = there->composition();
  REQUIRE(here->composition() == first);
  const int64_t playhead = there->segment_starts()[2] + 4;
  o.kind = ks::PolicyKind::random;
  o.seed = 11;
  REQUIRE(here->regenerate_from(playhead, o, 6).ok());

  auto request = there->recompose_request(playhead, o, 6);
  REQUIRE(request.ok());
  ks::CancelFlag cancel;
  auto worker =
      std::async(std::launch::async, [&] { return ks::desktop::recompose(*request, cancel); });
  auto made = worker.get();
  REQUIRE_MESSAGE(made.ok(), (made.ok() ? "" : made.error().message));
  CHECK_FALSE(made->anew);
  REQUIRE(there->adopt(std::move(*made)).ok());
  const ks::Composition& now = there->composition();
  CHECK(now == here->composition());
  // What was danced before the playhead's segment stays; the first new cut is after the playhead.
  REQUIRE(now.segments.size() >= 4);
  for (size_t k = 0; k < 2; ++k) CHECK(now.segments[k] == first.segments[k]);
  CHECK(now.segments[2].first == first.segments[2].first);
  CHECK(now.segments[2].last >= first.segments[2].first + 4);
  CHECK(now.transitions.size() == 6);
  REQUIRE(there->dance() != nullptr);
  CHECK(there->dance()->frame_count == now.frame_count());
  CHECK(there->segment_starts() == here->segment_starts());
  CHECK(there->undo());  // one step back is the dance before
  CHECK(there->composition() == first);

  // A result for a dance that changed meanwhile is refused and changes nothing.
  auto stale = there->recompose_request(playhead, o, 6);
  REQUIRE(stale.ok());
  REQUIRE(there->redo());
  auto late = ks::desktop::recompose(*stale, cancel);
  REQUIRE(late.ok());
  const ks::Composition before = there->composition();
  CHECK_FALSE(there->adopt(std::move(*late)).ok());
  CHECK(there->composition() == before);

  // In place of the current dance (a slider drag's later runs): the step before stays.
  o.seed = 12;
  auto again = there->recompose_request(playhead, o, 6);
  REQUIRE(again.ok());
  auto replaced = ks::desktop::recompose(*again, cancel);
  REQUIRE(replaced.ok());
  REQUIRE(there->adopt(std::move(*replaced), true).ok());
  CHECK(there->undo());
  CHECK(there->composition() == first);

  // Cancelled before baking: nothing is made.
  cancel.request();
  auto stopped = ks::desktop::recompose(*again, cancel);
  REQUIRE_FALSE(stopped.ok());
  CHECK(stopped.error().message == "cancelled");
}
