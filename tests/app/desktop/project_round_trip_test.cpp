// Everything the user set survives a save and a reopen (issue 14, point 6: the evaluation's
// label rule was saved as "" and the Labels column was gone after reopening; the joints picked
// in the joint editor and the view were not saved at all).
//
// The user's state, as the program's controllers hold it, and where each piece is checked:
//   library (LibraryController)      the inputs, in order; the mirrored-copies box
//   analysis                         the saved analysis file of the library
//   graph panel (DanceController)    Posture, its scale (the paper's or the robust
//                                    normalisation), Style, Body, Effort, Shape, Space, the
//                                    graph method, the rule, the seed, Cuts (the next dance's)
//   plan panel                       the plan the dance follows, and the blend it sets
//   timeline                         the dance, its name, its undo and its redo history
//   evaluation panel                 the label rule (and so the Labels column), the distances
//                                    file, the runs, the cuts per run
//   joint editor (JointFixController) the joints picked for a file that did not map, and so
//                                    that file in the library again
//   view                             the camera (yaw, pitch, distance, its point relative to
//                                    the dancer) and the timeline's zoom and scroll
//   export dialog                    the BVH units, the glTF mesh, the frame rate
//   music panel                      the track (in the project's folder: relative), the
//                                    section, cuts on bars, the meter, the downbeat, the fixed
//                                    tempo, the warp
//   kept from the opened file        the policy's intervals, the joint map for every clip,
//                                    other compositions (the program does not edit them)
// Kept in files of their own, not in the project: the panels' places (ImGui's imgui.ini, read
// back at start: desktop_layout_input_test) and the recent list (recent_projects). Not kept at
// all: the playhead, speed and loop (its A-B marks too), the ghost box, the similarity map's
// clips and mode, what the search fields hold, the Keep dance toggle, and comparing (a session
// of its own, started by --compare or the Compare menu; the A/B study's answers are in its CSV).

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

namespace fs = std::filesystem;

namespace {

// 01_03.bvh with its left hand renamed beyond recognition, in `folder`: it does not map until
// the user picks its hand in the joint editor.
std::string renamed_hand_file(const fs::path& folder) {
  std::string text = ks::test::read_text(ks::test::cmu_bvh("01_03.bvh"));
  const size_t at = text.find("JOINT LeftHand");
  REQUIRE(at != std::string::npos);
  text.replace(at, std::string("JOINT LeftHand").size(), "JOINT Bone7");
  const fs::path path = folder / "renamed_hand.bvh";
  std::ofstream(path) << text;
  return path.string();
}

// The saved project every piece of state starts from: two CMU clips and one that does not map,
// a plan that sets the blend, and the fields the program keeps without editing them.
ks::Project starting_project(const std::string& renamed) {
  ks::Project p;
  p.library = {ks::test::cmu_bvh("01_01.bvh"), ks::test::cmu_bvh("01_03.bvh"), renamed};
  p.blend.window = 9;
  ks::PlanSpec plan;
  plan.blend = 12;
  p.plan = plan;
  p.policy.min_interval = 70;
  p.joint_map.joints[ks::Role::head] = "Head";
  p.compositions.push_back({"other", {}, {}, {}});
  p.compositions.push_back({ks::desktop::kDefaultDanceName, {}, {}, {}});  // the one edited
  return p;
}

// A view and export choices away from the defaults.
ks::ProjectView moved_view() {
  ks::ProjectView v;
  v.has_camera = true;
  v.yaw = 1.25f;
  v.pitch = 0.5f;
  v.distance = 2.75f;
  v.target = {0.2f, 1.1f, -0.4f};
  v.timeline_zoom = 4.0f;
  v.timeline_scroll = 150.0f;
  return v;
}

// Export choices away from the defaults: metres, no mesh, 60 fps.
ks::ProjectExport moved_export() {
  return {false, false, 60};
}

// Music settings away from the defaults, its track in the project's `folder`.
ks::ProjectMusic moved_music(const fs::path& folder) {
  ks::ProjectMusic m;
  m.track = (folder / "song.ogg").string();
  m.section_start = 4.0;
  m.section_end = 30.0;
  m.cut_on_bars = true;
  m.beats_per_bar = 3;
  m.downbeat = 1.5;
  m.bpm = 128.0;
  m.warp = 0.05;
  return m;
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

// Opens `first` in `a`, picks the renamed file's hand, sets everything, makes a dance with
// history behind and ahead of it, and saves the session as `second`.
void make_and_save(ks::test::Controllers& a, const fs::path& first, const fs::path& second,
                   const fs::path& distances, const std::string& renamed) {
  a.project.open_project(first.string());
  REQUIRE(a.library.library().failed().size() == 1);  // the renamed hand does not map
  ks::JointMapOverrides picks;
  picks.joints[ks::Role::l_hand] = "Bone7";
  REQUIRE(a.joints.apply(renamed, picks, a.library.library()).added >= 0);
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
  a.project.set_view(moved_view(), moved_export());
  a.project.set_music(moved_music(first.parent_path()));
  const ks::CompositionEditor& made = *a.dance.composer().editor();
  REQUIRE(made.composition().transitions.size() == 5);
  REQUIRE_FALSE(made.undo_history().empty());
  REQUIRE(made.redo_history().size() == 1);
  a.project.end_frame(1.0);
  a.project.write_project(second.string());
  REQUIRE_FALSE(a.project.status_failed());
  CHECK(ks::test::contains(ks::test::read_text(second.string()), "\"label_rule\": \"regex:01_"));
}

// The plan, the view and the export choices of the reopened session `b`, and what it kept of
// the file it opened (saved as `second`).
void check_plan_view_and_kept(ks::test::Controllers& b, const fs::path& second) {
  // The plan, and the blend it set.
  REQUIRE(b.dance.plan().has_value());
  CHECK(b.dance.plan()->blend == 12);
  CHECK(b.dance.blend().window == 12);
  // What the program keeps from the file it opened.
  const ks::Result<ks::Project> saved = ks::load_project(second.string());
  REQUIRE(saved.ok());
  CHECK(saved->blend.window == 12);
  CHECK(saved->policy.min_interval == 70);
  CHECK(saved->joint_map.joints.at(ks::Role::head) == "Head");
  CHECK(b.joints.every_clip().joints.at(ks::Role::head) == "Head");
  CHECK(saved->find("other") != nullptr);
  // Reopened, nothing is unsaved; once the dance is back, the view it was left with is handed
  // to the window (the camera and the timeline), and the export choices to the dialog.
  b.project.end_frame(2.0);
  CHECK_FALSE(b.project.dirty());
  const std::optional<ks::ProjectView> view = b.project.take_opened_view();
  REQUIRE(view.has_value());
  CHECK(*view == moved_view());
  CHECK_FALSE(b.project.take_opened_view().has_value());  // once
  const std::optional<ks::ProjectExport> choices = b.project.take_opened_export();
  REQUIRE(choices.has_value());
  CHECK(*choices == moved_export());
  CHECK(b.project.session_state().view == moved_view());
  // The music panel's settings, the track stored relative to the project.
  REQUIRE(b.project.music().has_value());
  CHECK(*b.project.music() == moved_music(second.parent_path()));
  CHECK(ks::test::contains(ks::test::read_text(second.string()), "\"track\": \"song.ogg\""));
}

}  // namespace

TEST_CASE("save-and-reopen-keeps-every-piece-of-user-state, the label rule and its column too") {
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::fresh_cache_folder("round_trip_user_state");
  const fs::path first = folder / "first.json", second = folder / "second.json";
  const fs::path distances = folder / "distances.csv";
  const std::string renamed = renamed_hand_file(folder);
  REQUIRE(ks::save_project(starting_project(renamed), first.string()).ok());

  ks::test::Controllers a;
  make_and_save(a, first, second, distances, renamed);
  const ks::CompositionEditor& made = *a.dance.composer().editor();

  ks::test::Controllers b;
  b.project.open_project(second.string());
  // The joints picked: the renamed file is in the library again, and the editor has its picks.
  CHECK(b.library.library().failed().empty());
  CHECK(b.library.library().clips().size() == 3);
  CHECK(b.joints.fixes().size() == 1);
  REQUIRE(b.joints.fixes().count(renamed) == 1);
  CHECK(b.joints.fixes().at(renamed).joints.at(ks::Role::l_hand) == "Bone7");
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
  check_plan_view_and_kept(b, second);
  a.library.stop_analysis();
  b.library.stop_analysis();
  fs::remove_all(folder);
}
