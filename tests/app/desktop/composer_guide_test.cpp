// The style-reading rules in the desktop program, on two real CMU clips: the composer builds the
// library's style guide from the clips it was given, so `compose`, `global` and `example` (with a
// library clip as its example) compose exactly the dances the core gives with the same guide; a
// rule that cannot run says why; the dance is baked with the blend asked for; and the project's
// policy options and blend reach the dances the controller makes.

#include "app/desktop/composer_guide.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "app/desktop/dance_composer.h"
#include "core/synthesis/transition_blend.h"
#include "core/workflow/dance_duration.h"
#include "core/workflow/library_view.h"
#include "tests/app/desktop/analysed_files.h"
#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

namespace {

using ks::desktop::DanceComposer;

struct GuideFixture {
  std::shared_ptr<const ks::CachedAnalysis> analysis;
  std::vector<ks::LoadedClip> loaded;
  std::vector<std::string> paths;
  std::vector<ks::CanonicalMotion> canonical;  // the analysis's own, in its order

  GuideFixture() {
    paths = {ks::test::cmu_bvh("01_01.bvh"), ks::test::cmu_bvh("01_03.bvh")};
    ks::test::AnalysedFiles result = ks::test::analyse_files(paths);
    canonical = result.canonical;
    analysis = result.analysis;
    for (const std::string& path : paths) {
      auto clip = ks::load_clip(path);
      REQUIRE(clip.ok());
      loaded.push_back(std::move(*clip));
    }
  }

  // A composer with its graphs (Posture 0.7, Style 0.5: cuts between the two clips) and, when
  // `motions`, the clips' joints for the style guide.
  std::unique_ptr<DanceComposer> ready(bool motions) const {
    auto clips = ks::desktop::clips_in_analysis_order(*analysis, loaded, paths);
    REQUIRE(clips.ok());
    auto c = std::make_unique<DanceComposer>();
    REQUIRE(c->set_library(analysis, std::move(*clips)).ok());
    if (motions) {
      auto joints = ks::desktop::canonical_in_analysis_order(*analysis, loaded, paths);
      REQUIRE(joints.ok());
      c->set_motions(std::move(*joints));
    }
    ks::GraphParams p;
    p.t_mg = 0.7;
    p.t_lma = 0.5;
    REQUIRE(c->rebuild(p).ok());
    return c;
  }

  // The core's dance of `options` on the composer's walked graph with `guide`.
  ks::Composition core_dance(const DanceComposer& c, ks::PolicyOptions options,
                             const ks::StyleGuide& guide, int transitions) const {
    options.guide = &guide;
    ks::DanceDurationOptions d;
    d.policy = options;
    d.transitions = transitions;
    auto made = ks::compose_for_duration(c.walked(), c.table(), d);
    REQUIRE_MESSAGE(made.ok(), (made.ok() ? "" : made.error().message));
    return made->composition;
  }
};

const GuideFixture& guide_fixture() {
  static const GuideFixture f;
  return f;
}

std::vector<int32_t> guide_test_segments(const ks::Composition& c) {
  std::vector<int32_t> out;
  for (const ks::CompositionSegment& s : c.segments)
    out.insert(out.end(), {s.clip, s.first, s.last});
  return out;
}

// Whether two baked clips hold the same local rotations, exactly.
bool same_rotations(const ks::Clip& a, const ks::Clip& b) {
  if (a.rotations.size() != b.rotations.size()) return false;
  for (size_t k = 0; k < a.rotations.size(); ++k) {
    if (a.rotations[k].coeffs() != b.rotations[k].coeffs()) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("the joints matched to the analysis are those the analysis computed") {
  KS_REQUIRE_CMU();
  const GuideFixture& f = guide_fixture();
  auto joints = ks::desktop::canonical_in_analysis_order(*f.analysis, f.loaded, f.paths);
  REQUIRE(joints.ok());
  REQUIRE(joints->size() == f.canonical.size());
  for (size_t k = 0; k < f.canonical.size(); ++k) {
    REQUIRE((*joints)[k].frame_count == f.canonical[k].frame_count);
    CHECK((*joints)[k].positions == f.canonical[k].positions);
  }
  const std::vector<ks::LoadedClip> one(f.loaded.begin(), f.loaded.begin() + 1);
  const std::vector<std::string> one_path(f.paths.begin(), f.paths.begin() + 1);
  auto missing = ks::desktop::canonical_in_analysis_order(*f.analysis, one, one_path);
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().message.find("01_03.bvh") != std::string::npos);
}

TEST_CASE("compose, global and example say why they cannot run until the guide and example exist") {
  KS_REQUIRE_CMU();
  const std::unique_ptr<DanceComposer> bare = guide_fixture().ready(false);
  for (ks::PolicyKind k :
       {ks::PolicyKind::compose, ks::PolicyKind::global, ks::PolicyKind::example}) {
    CHECK_FALSE(bare->guide().problem(k).empty());
  }
  CHECK(bare->guide().problem(ks::PolicyKind::highest).empty());
  CHECK(bare->guide().problem(ks::PolicyKind::random).empty());
  ks::PolicyOptions o;
  o.kind = ks::PolicyKind::compose;
  CHECK_FALSE(bare->generate(o, 3).ok());
  o.kind = ks::PolicyKind::highest;
  CHECK(bare->generate(o, 3).ok());

  const std::unique_ptr<DanceComposer> c = guide_fixture().ready(true);
  CHECK(c->guide().problem(ks::PolicyKind::compose).empty());
  CHECK(c->guide().problem(ks::PolicyKind::global).empty());
  CHECK(c->guide().problem(ks::PolicyKind::example) == "pick the clip it follows first");
  REQUIRE(c->set_example(1).ok());
  CHECK(c->guide().problem(ks::PolicyKind::example).empty());
  CHECK_FALSE(c->set_example(2).ok());  // two clips: 0 and 1
  CHECK(c->guide().example() == 1);
  REQUIRE(c->set_example(-1).ok());
  CHECK(c->guide().example() == -1);
}

TEST_CASE("the desktop composes with compose, global and example as the core does") {
  KS_REQUIRE_CMU();
  const GuideFixture& f = guide_fixture();
  const std::unique_ptr<DanceComposer> c = f.ready(true);
  const ks::LibraryView view{"library", f.analysis.get(), f.canonical};
  auto library_guide = ks::make_library_guide(view);
  REQUIRE(library_guide.ok());
  ks::PolicyOptions o;
  o.seed = 3;
  o.kind = ks::PolicyKind::compose;
  REQUIRE(c->generate(o, 4).ok());
  CHECK(guide_test_segments(c->composition()) ==
        guide_test_segments(f.core_dance(*c, o, *library_guide, 4)));
  o.kind = ks::PolicyKind::global;
  REQUIRE(c->generate(o, 4).ok());
  CHECK(guide_test_segments(c->composition()) ==
        guide_test_segments(f.core_dance(*c, o, *library_guide, 4)));

  // example follows library clip 1 (01_03): the core's dance with that clip as its example.
  auto example_guide = ks::make_library_guide(view, &f.canonical[1], "01_03");
  REQUIRE(example_guide.ok());
  REQUIRE(c->set_example(1).ok());
  o.kind = ks::PolicyKind::example;
  REQUIRE(c->generate(o, 4).ok());
  CHECK(guide_test_segments(c->composition()) ==
        guide_test_segments(f.core_dance(*c, o, *example_guide, 4)));
  // Regenerating from the playhead reads the same guide (it fails without it).
  CHECK(c->regenerate_from(100, o, 4).ok());
}

TEST_CASE("the dance is baked with the blend asked for, and a blend out of range is refused") {
  KS_REQUIRE_CMU();
  const std::unique_ptr<DanceComposer> c = guide_fixture().ready(true);
  ks::PolicyOptions o;
  o.kind = ks::PolicyKind::highest;
  REQUIRE(c->generate(o, 3).ok());
  const int before = c->dance_version();
  ks::BlendOptions wide;
  wide.window = 25;
  wide.cuts = {{1, 4}};
  REQUIRE(c->set_blend(wide).ok());
  CHECK(c->dance_version() > before);  // baked again: the viewport shows the new blend
  auto expected = ks::bake_composition(c->composition(), c->clips(), wide, "dance");
  REQUIRE(expected.ok());
  REQUIRE(c->dance() != nullptr);
  CHECK(same_rotations(*c->dance(), *expected));
  auto plain = ks::bake_composition(c->composition(), c->clips(), {}, "dance");
  REQUIRE(plain.ok());
  CHECK_FALSE(same_rotations(*c->dance(), *plain));
  ks::BlendOptions bad;
  bad.window = 0;
  CHECK_FALSE(c->set_blend(bad).ok());
  CHECK(c->blend().window == 25);
}

TEST_CASE("the project's policy options and blend reach the dances the program makes") {
  KS_REQUIRE_CMU();
  ks::test::Controllers c;
  CHECK(c.dance.settings().policy == ks::PolicyKind::compose);  // the default rule
  ks::PolicyOptions project;
  project.min_segment = 90;               // three seconds, where the default is one
  project.kind = ks::PolicyKind::random;  // the panel's rule wins over the file's kind
  ks::BlendOptions blend;
  blend.window = 20;
  c.dance.set_dance_options(project, blend);
  c.dance.settings().transitions = 4;
  REQUIRE(c.adopt_cmu_pair());
  REQUIRE_MESSAGE(c.dance.showing_dance(), c.dance.dance_message());
  CHECK(c.dance.policy_options().kind == ks::PolicyKind::compose);
  CHECK(c.dance.policy_options().min_segment == 90);
  const ks::Composition& dance = c.dance.composer().composition();
  REQUIRE(dance.transitions.size() == 4);
  for (const ks::CompositionSegment& s : dance.segments) CHECK(s.last - s.first + 1 >= 90);
  auto expected = ks::bake_composition(dance, c.dance.composer().clips(), blend, "dance");
  REQUIRE(expected.ok());
  REQUIRE(c.dance.composer().dance() != nullptr);
  CHECK(same_rotations(*c.dance.composer().dance(), *expected));

  // The graph panel offers every rule; example follows the clip picked in it.
  ks::ui::GraphView view = c.dance.graph_view();
  REQUIRE(view.policy_problems.size() == ks::ui::kPolicyCount);
  CHECK(view.policy_problems[static_cast<size_t>(ks::PolicyKind::global)].empty());
  CHECK_FALSE(view.policy_problems[static_cast<size_t>(ks::PolicyKind::example)].empty());
  c.dance.settings().policy = ks::PolicyKind::example;
  CHECK_FALSE(c.dance.graph_view().cannot_generate.empty());
  c.dance.settings().example_clip = 1;
  ks::ui::GraphRequest generate;
  generate.generate = true;
  c.dance.after_graph_panel(generate);
  REQUIRE(c.dance.wait_for_recompose(120.0));  // Generate composes in the background
  CHECK(c.dance.composer().guide().example() == 1);
  CHECK(c.dance.graph_view().cannot_generate.empty());
  CHECK_MESSAGE(c.dance.dance_message().empty(), c.dance.dance_message());
  for (const ks::CompositionSegment& s : c.dance.composer().composition().segments) {
    CHECK(s.last - s.first + 1 >= 90);
  }
}
