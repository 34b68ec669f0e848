// What the graph panel says of the dance and of Generate: which settings made each dance
// (issue 14, point 7: after an undo back to an older dance, the panel says what that dance was
// made with where it differs from the sliders, which stay where the user left them), and
// settings that leave no cut turning Generate off before it is pressed (point 9).

#include "app/desktop/dance_recipes.h"

#include <doctest/doctest.h>

#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

using ks::desktop::DanceRecipes;
using ks::desktop::made_with_text;

namespace {

// A dance of `cuts` cuts between clips 0 and 1 (only its shape matters here).
ks::Composition dance_of(int cuts, int32_t first = 0) {
  ks::Composition c;
  for (int k = 0; k <= cuts; ++k) c.segments.push_back({k % 2, first + 10 * k, first + 10 * k + 5});
  for (int k = 0; k < cuts; ++k) {
    c.transitions.push_back({-1, k % 2, first + 10 * k + 5, (k + 1) % 2, first + 10 * k + 9});
  }
  return c;
}

}  // namespace

TEST_CASE("made-with text names only the settings that differ from the panel's") {
  ks::ui::GraphSettings made;
  made.transitions = 60;
  made.seed = 4;
  ks::ui::GraphSettings now = made;
  const ks::Composition sixty = dance_of(60);
  CHECK(made_with_text(sixty, &made, now).empty());  // nothing differs
  CHECK(made_with_text({}, &made, now).empty());     // no dance

  now.transitions = 12;
  now.seed = 9;
  CHECK(made_with_text(sixty, &made, now) ==
        "The dance on the timeline was made with 60 cuts and seed 4. Generate uses the settings "
        "above.");
  now.params.t_mg = 0.95;
  now.policy = ks::PolicyKind::random;
  CHECK(made_with_text(sixty, &made, now) ==
        "The dance on the timeline was made with 60 cuts, Posture 0.900, rule compose and seed 4. "
        "Generate uses the settings above.");
  // A dance opened from a project: only what the dance itself shows, its cuts.
  CHECK(made_with_text(sixty, nullptr, now) ==
        "The dance on the timeline has 60 cuts. Generate uses the settings above.");
  CHECK(made_with_text(dance_of(1), nullptr, now) ==
        "The dance on the timeline has 1 cut. Generate uses the settings above.");
}

TEST_CASE("recipes are found by the dance, newest first, and the oldest go past the limit") {
  DanceRecipes recipes(2);
  ks::ui::GraphSettings a, b, c;
  a.seed = 1;
  b.seed = 2;
  c.seed = 3;
  recipes.remember(dance_of(3), a);
  recipes.remember(dance_of(4), b);
  recipes.remember({}, c);  // no dance: nothing to remember
  REQUIRE(recipes.find(dance_of(3)) != nullptr);
  CHECK(recipes.find(dance_of(3))->seed == 1);
  recipes.remember(dance_of(3), c);  // the same dance made again: the newest record counts
  CHECK(recipes.find(dance_of(3))->seed == 3);
  REQUIRE(recipes.find(dance_of(4)) != nullptr);
  recipes.remember(dance_of(5), a);
  CHECK(recipes.find(dance_of(4)) == nullptr);  // the oldest of three, past the limit of 2
  CHECK(recipes.find(dance_of(5))->seed == 1);
  CHECK(recipes.find(dance_of(3, 1)) == nullptr);
  recipes.clear();
  CHECK(recipes.find(dance_of(3)) == nullptr);
}

TEST_CASE("undo-back-to-60-cuts: the graph panel says the dance was made with 60 cuts and seed 4") {
  // Issue 14, point 7: after undoing back to a 60-cut dance the panel still said 12 cuts and
  // seed 4, the settings of the dance undone.
  KS_REQUIRE_CMU();
  ks::test::Controllers c;
  REQUIRE(c.adopt_cmu_pair());
  ks::ui::GraphSettings& s = c.dance.settings();
  s.transitions = 60;
  s.seed = 4;
  c.dance.generate_dance();
  REQUIRE(c.dance.composer().composition().transitions.size() == 60);
  CHECK(c.dance.graph_view().made_with.empty());  // made with the panel's settings

  s.transitions = 12;
  s.seed = 9;
  s.policy = ks::PolicyKind::random;
  c.dance.generate_dance();
  REQUIRE(c.dance.composer().composition().transitions.size() == 12);
  CHECK(c.dance.graph_view().made_with.empty());

  ks::ui::TimelineRequest undo;
  undo.undo = true;
  c.dance.apply(undo, -1);
  REQUIRE(c.dance.composer().composition().transitions.size() == 60);
  const std::string said = c.dance.graph_view().made_with;
  CHECK(ks::test::contains(said, "60 cuts"));
  CHECK(ks::test::contains(said, "seed 4"));
  CHECK(ks::test::contains(said, "rule compose"));   // the default rule
  CHECK_FALSE(ks::test::contains(said, "Posture"));  // the thresholds did not change
  // The sliders are the user's: an undo leaves them alone.
  CHECK(s.transitions == 12);
  CHECK(s.seed == 9);

  ks::ui::TimelineRequest redo;
  redo.redo = true;
  c.dance.apply(redo, -1);
  CHECK(c.dance.graph_view().made_with.empty());
  c.library.stop_analysis();
}

TEST_CASE("impossible settings turn Generate off in the graph panel, with the reason") {
  // Issue 14, point 9, as the panel sees it.
  KS_REQUIRE_CMU();
  ks::test::Controllers c;
  c.dance.add_clips({ks::test::cmu_bvh("01_01.bvh"), ks::test::cmu_bvh("01_03.bvh")});
  REQUIRE(c.adopt());
  CHECK(c.dance.graph_view().cannot_generate.empty());
  c.dance.settings().params.t_lma = 1.0;
  c.dance.rebuild_graphs();
  const ks::ui::GraphView view = c.dance.graph_view();
  CHECK(view.ready);
  CHECK(ks::test::contains(view.cannot_generate, "keeps no cut"));
  const size_t cuts = c.dance.composer().composition().transitions.size();
  ks::ui::GraphRequest pressed;
  pressed.generate = true;
  c.dance.after_graph_panel(pressed);  // a press that slipped through does nothing
  CHECK(c.dance.composer().composition().transitions.size() == cuts);
  CHECK(c.dance.dance_message().empty());

  // The posture-only method with every weight at 0 (point 2): no red message, Generate on.
  c.dance.settings().params.t_lma = 0.5;
  c.dance.settings().params.method = ks::GraphMethod::mg;
  c.dance.settings().params.weights.w = {0.0, 0.0, 0.0, 0.0};
  c.dance.rebuild_graphs();
  const ks::ui::GraphView mg = c.dance.graph_view();
  CHECK(mg.ready);
  CHECK(mg.message->empty());
  CHECK(mg.cannot_generate.empty());
  CHECK(mg.lma == nullptr);
  CHECK(ks::test::contains(mg.lma_note, "all zero"));
  c.library.stop_analysis();
}
