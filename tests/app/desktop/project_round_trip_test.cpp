// Everything the user set survives a save and a reopen (issue 14, point 6: the evaluation's
// label rule was saved as "" and the Labels column was gone after reopening).
//
// The user's state, as the program's controllers hold it, and where each piece is checked:
//   library (LibraryController)      the inputs, in order; the mirrored-copies box
//   analysis                         the saved analysis file of the library
//   graph panel (DanceController)    Posture, Style, Body, Effort, Shape, Space, the graph
//                                    method, the rule, the seed, Cuts (the next dance's)
//   timeline                         the dance, its name, its undo and its redo history
//   evaluation panel                 the label rule (and so the Labels column), the distances
//                                    file, the runs, the cuts per run
//   kept from the opened file        blend windows, the policy's intervals, the joint map,
//                                    other compositions (the program does not edit them)
// Not project state, and so not in the file: the camera, the playhead, speed and loop, the
// ghost box, the similarity map's clips and mode, the panels' places (ImGui's own file) and
// the recent list (its own file).

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

namespace fs = std::filesystem;

namespace {

// The saved project every piece of state starts from: two CMU clips, and the fields the
// program keeps without editing them.
ks::Project starting_project() {
  ks::Project p;
  p.library = {ks::test::cmu_bvh("01_01.bvh"), ks::test::cmu_bvh("01_03.bvh")};
  p.blend.window = 9;
  p.policy.min_interval = 70;
  p.joint_map.joints[ks::Role::head] = "Head";
  p.compositions.push_back({"other", {}, {}, {}});
  p.compositions.push_back({ks::desktop::kDefaultDanceName, {}, {}, {}});  // the one edited
  return p;
}

// Moves every control of the session away from its default (the dance is left to the caller).
void set_everything(ks::test::Controllers& c, const fs::path& distances) {
  ks::ui::GraphSettings& g = c.dance.settings();
  g.params.t_mg = 0.8;
  g.params.t_lma = 0.6;
  g.params.weights.w = {0.1, 0.2, 0.3, 0.4};
  g.params.method = ks::GraphMethod::lmamg27;
  g.params.posture_norm = ks::PostureNormalisation::robust;
  g.policy = ks::PolicyKind::random;
  g.seed = 42;
  c.library.set_mirror(true);
  ks::ui::EvaluationSettings& e = c.evaluation.settings();
  e.label_rule = "regex:01_(\\d+)";
  e.distances_path = distances.string();
  e.runs = 7;
  e.transitions = 321;
}

}  // namespace

TEST_CASE("save-and-reopen-keeps-every-piece-of-user-state, the label rule and its column too") {
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::fresh_cache_folder("round_trip_user_state");
  const fs::path first = folder / "first.json", second = folder / "second.json";
  const fs::path distances = folder / "distances.csv";
  REQUIRE(ks::save_project(starting_project(), first.string()).ok());

  ks::test::Controllers a;
  a.project.open_project(first.string());
  set_everything(a, distances);
  a.library.start_analysis(true);  // the mirrored copies: analysed again
  REQUIRE(a.adopt());
  a.dance.rebuild_graphs();
  a.dance.settings().transitions = 5;
  a.dance.generate_dance();
  a.dance.settings().transitions = 3;
  a.dance.generate_dance();
  ks::ui::TimelineRequest undo;
  undo.undo = true;
  a.dance.apply(undo, -1);  // the 5-cut dance, with history behind it and the 3-cut one ahead
  a.dance.settings().transitions = 9;  // Cuts moved after the last Generate
  a.evaluation.refresh(a.library.library());
  const ks::CompositionEditor& made = *a.dance.composer().editor();
  REQUIRE(made.composition().transitions.size() == 5);
  REQUIRE_FALSE(made.undo_history().empty());
  REQUIRE(made.redo_history().size() == 1);
  a.project.end_frame(1.0);
  a.project.write_project(second.string());
  REQUIRE_FALSE(a.project.status_failed());
  CHECK(ks::test::contains(ks::test::read_text(second.string()), "\"label_rule\": \"regex:01_"));

  ks::test::Controllers b;
  b.project.open_project(second.string());
  REQUIRE(b.adopt());
  b.evaluation.refresh(b.library.library());
  // The library.
  CHECK(b.library.inputs() == a.library.inputs());
  CHECK(b.library.mirror());
  CHECK(b.project.session_state().analysis == a.project.session_state().analysis);
  // The graph panel, Cuts included.
  CHECK(b.dance.settings() == a.dance.settings());
  CHECK(b.dance.settings().transitions == 9);
  CHECK(b.dance.settings().params.posture_norm == ks::PostureNormalisation::robust);
  // The timeline: the dance with its name and its whole history.
  const ks::CompositionEditor& back = *b.dance.composer().editor();
  CHECK(back.composition() == made.composition());
  CHECK(back.undo_history() == made.undo_history());
  CHECK(back.redo_history() == made.redo_history());
  REQUIRE(b.project.session_state().dance.has_value());
  CHECK(b.project.session_state().dance->name == ks::desktop::kDefaultDanceName);
  // The evaluation panel, and the Labels column it gives the library.
  const ks::ui::EvaluationSettings& e = b.evaluation.settings();
  CHECK(e.label_rule == "regex:01_(\\d+)");
  CHECK(e.distances_path == distances.string());
  CHECK(e.runs == 7);
  CHECK(e.transitions == 321);
  CHECK_FALSE(b.evaluation.clip_labels().empty());
  CHECK(b.evaluation.clip_labels().size() == a.evaluation.clip_labels().size());
  // What the program keeps from the file it opened.
  const ks::Result<ks::Project> saved = ks::load_project(second.string());
  REQUIRE(saved.ok());
  CHECK(saved->blend.window == 9);
  CHECK(saved->policy.min_interval == 70);
  CHECK(saved->joint_map.joints.at(ks::Role::head) == "Head");
  CHECK(saved->find("other") != nullptr);
  // Reopened, nothing is unsaved.
  b.project.end_frame(2.0);
  CHECK_FALSE(b.project.dirty());
  a.library.stop_analysis();
  b.library.stop_analysis();
  fs::remove_all(folder);
}
