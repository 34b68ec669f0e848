// The desktop program's project session: a real CMU library's dance with its undo/redo history
// goes into a project file and comes back the same (state → Project → file → Project → state →
// composer); the recent-projects list (missing and corrupt files, the limit, duplicates); where
// autosaves go and when they count as newer; change tracking and the window title.

#include "app/desktop/project_session.h"

#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "app/desktop/dance_composer.h"
#include "app/desktop/recent_projects.h"
#include "core/io/project_file.h"
#include "tests/test_support.h"

namespace {

namespace fs = std::filesystem;
using namespace ks::desktop;

bool same(const ks::Composition& a, const ks::Composition& b) {
  if (a.segments.size() != b.segments.size() || a.transitions.size() != b.transitions.size()) {
    return false;
  }
  for (size_t k = 0; k < a.segments.size(); ++k) {
    const ks::CompositionSegment &s = a.segments[k], &t = b.segments[k];
    if (s.clip != t.clip || s.first != t.first || s.last != t.last) return false;
  }
  for (size_t k = 0; k < a.transitions.size(); ++k) {
    const ks::CompositionTransition &s = a.transitions[k], &t = b.transitions[k];
    if (s.candidate_row != t.candidate_row || s.src_clip != t.src_clip ||
        s.src_frame != t.src_frame || s.dst_clip != t.dst_clip || s.dst_frame != t.dst_frame ||
        s.theta != t.theta || s.x0 != t.x0 || s.z0 != t.z0 || s.score != t.score) {
      return false;
    }
  }
  return true;
}

bool same(const std::vector<ks::Composition>& a, const std::vector<ks::Composition>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    if (!same(a[k], b[k])) return false;
  }
  return true;
}

// A composer over two real CMU clips with its graphs built (as the program has it).
std::unique_ptr<DanceComposer> cmu_composer(const std::vector<std::string>& files) {
  auto result = ks::analyze_library(files);
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? "" : result.error().message));
  auto cached = std::make_shared<ks::CachedAnalysis>();
  cached->clips = result->clips;
  cached->candidates = result->candidates;
  cached->recipe = ks::make_recipe(files, {});
  std::vector<ks::LoadedClip> loaded;
  for (const std::string& f : files) {
    auto clip = ks::load_clip(f);
    REQUIRE(clip.ok());
    loaded.push_back(std::move(*clip));
  }
  auto clips = clips_in_analysis_order(*cached, loaded, files);
  REQUIRE(clips.ok());
  auto c = std::make_unique<DanceComposer>();
  REQUIRE(c->set_library(cached, std::move(*clips)).ok());
  ks::GraphParams p;
  p.t_mg = 0.7;
  p.t_lma = 0.5;
  REQUIRE(c->rebuild(p).ok());
  return c;
}

}  // namespace

TEST_CASE("a CMU dance with its undo and redo history survives state -> project -> state") {
  KS_REQUIRE_CMU();
  const std::vector<std::string> files{ks::test::cmu_bvh("01_01.bvh"),
                                       ks::test::cmu_bvh("01_03.bvh")};
  const std::unique_ptr<DanceComposer> composer = cmu_composer(files);
  ks::PolicyOptions o;
  REQUIRE(composer->generate(o, 5).ok());
  o.kind = ks::PolicyKind::random;
  o.seed = 9;
  REQUIRE(composer->regenerate_from(composer->segment_starts()[2] + 3, o, 5).ok());
  REQUIRE(composer->generate(o, 4).ok());
  REQUIRE(composer->undo());  // one redo step, two undo steps past the empty start
  const ks::CompositionEditor* editor = composer->editor();
  REQUIRE(editor != nullptr);
  REQUIRE(editor->undo_history().size() == 2);
  REQUIRE(editor->redo_history().size() == 1);

  SessionState state;
  state.library = files;
  state.graph.params.t_mg = 0.7;
  state.graph.params.t_lma = 0.5;
  state.graph.params.weights[ks::StyleComponent::effort] = 2.0;
  state.graph.policy = ks::PolicyKind::random;
  state.graph.seed = 9;
  state.blend.window = 12;
  state.evaluation.label_rule = "regex:(\\d+)_";
  state.graph.transitions = 7;
  state.dance = ks::ProjectComposition{"duet", editor->composition(), editor->undo_history(),
                                       editor->redo_history()};

  // Fields the program does not edit are kept from the project it was opened from.
  ks::Project base;
  base.label_rule = "regex:old";
  base.policy.min_interval = 70;
  base.compositions.push_back({"other", {}, {}, {}});
  const ks::Project project = project_from_session(state, base);
  CHECK(project.label_rule == "regex:(\\d+)_");  // the session's rule, not the base's
  CHECK(project.analysis.empty());               // neither the session nor the base has one
  CHECK(project.policy.min_interval == 70);
  CHECK(project.policy.kind == ks::PolicyKind::random);
  REQUIRE(project.compositions.size() == 2);

  const std::string path = ks::test::temp_path("session_round_trip.json");
  REQUIRE(ks::save_project(project, path).ok());
  auto loaded = ks::load_project(path);
  REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? "" : loaded.error().message));
  CHECK(session_from_project(*loaded).dance->name == "other");  // no "dance": the first
  const SessionState back = session_from_project(*loaded, "duet");
  fs::remove(path);

  CHECK(back.library == files);
  CHECK(back.graph.params.t_mg == 0.7);
  CHECK(back.graph.params.weights[ks::StyleComponent::effort] == 2.0);
  CHECK(back.graph.policy == ks::PolicyKind::random);
  CHECK(back.graph.seed == 9);
  CHECK(back.graph.transitions == 7);  // the Cuts slider, not the dance's 4 cuts
  CHECK(back.blend.window == 12);
  REQUIRE(back.dance.has_value());
  CHECK(back.dance->name == "duet");
  CHECK(same(back.dance->composition, editor->composition()));
  CHECK(same(back.dance->history, editor->undo_history()));
  CHECK(same(back.dance->redo, editor->redo_history()));

  // ...and into a new composer of the same library, where undo and redo carry on.
  const std::unique_ptr<DanceComposer> reopened = cmu_composer(files);
  REQUIRE(reopened->restore(back.dance->composition, back.dance->history, back.dance->redo).ok());
  CHECK(same(reopened->composition(), composer->composition()));
  REQUIRE(reopened->dance() != nullptr);
  CHECK(reopened->dance()->frame_count == composer->composition().frame_count());
  REQUIRE(reopened->redo());
  REQUIRE(composer->redo());
  CHECK(same(reopened->composition(), composer->composition()));

  // A dance that does not fit the library is refused, and the composer keeps its dance.
  ks::Composition bad;
  bad.segments = {{7, 0, 10}};
  CHECK_FALSE(reopened->restore(bad, {}, {}).ok());
  CHECK(same(reopened->composition(), composer->composition()));
}

TEST_CASE(
    "a project keeps its own analysis file while its library and mirror option are the same") {
  SessionState state;
  state.library = {"/data/a.bvh"};
  state.analysis = "/cache/kinesphere/0123.ksa";
  ks::Project base;
  base.library = {"/data/a.bvh"};
  base.analysis = "/work/a.ksa";
  CHECK(project_from_session(state, base).analysis == "/work/a.ksa");
  state.library.push_back("/data/b.bvh");  // clips added: only the program's analysis fits
  CHECK(project_from_session(state, base).analysis == "/cache/kinesphere/0123.ksa");
  CHECK(project_from_session(state, {}).analysis == "/cache/kinesphere/0123.ksa");
  // Mirrored copies change the clips as well: the project's own analysis no longer fits.
  state.library.pop_back();
  state.mirror = true;
  const ks::Project mirrored = project_from_session(state, base);
  CHECK(mirrored.mirror);
  CHECK(mirrored.analysis == "/cache/kinesphere/0123.ksa");
  CHECK(session_from_project(mirrored).mirror);
  CHECK_FALSE(session_from_project(base).mirror);
}

TEST_CASE("a project without compositions gives a session without a dance") {
  ks::Project p;
  p.library = {"/data/a.bvh"};
  const SessionState s = session_from_project(p);
  CHECK_FALSE(s.dance.has_value());
  CHECK(s.graph.transitions == ks::ui::GraphSettings{}.transitions);
  // The composition named "dance" is the one edited, else the first.
  p.compositions = {{"first", {}, {}, {}}, {kDefaultDanceName, {}, {}, {}}};
  CHECK(session_from_project(p).dance->name == kDefaultDanceName);
  p.compositions.pop_back();
  CHECK(session_from_project(p).dance->name == "first");
}

TEST_CASE(
    "recent projects: missing or corrupt file is an empty list, newest first, no "
    "duplicates, at most ten") {
  const std::string file = ks::test::temp_path("recent/kinesphere/recent.json");
  fs::remove_all(fs::path(file).parent_path().parent_path());
  CHECK(load_recent_projects(file).empty());
  CHECK(load_recent_projects("").empty());
  fs::create_directories(fs::path(file).parent_path());
  for (const char* corrupt : {"", "{", "[1,2]", "{\"projects\": 5}", "\x01\x02garbage"}) {
    std::ofstream(file, std::ios::binary) << corrupt;
    CAPTURE(corrupt);
    CHECK(load_recent_projects(file).empty());
  }
  // Entries that are not paths are skipped, the rest kept.
  std::ofstream(file, std::ios::binary)
      << R"({"projects": ["/a.json", 3, "", "/b.json", "/a.json"]})";
  CHECK(load_recent_projects(file) == std::vector<std::string>{"/a.json", "/b.json"});

  std::vector<std::string> list;
  for (int k = 0; k < 12; ++k) list = add_recent_project(list, "/p/" + std::to_string(k) + ".json");
  REQUIRE(list.size() == kRecentProjectsLimit);
  CHECK(list.front() == "/p/11.json");
  CHECK(list.back() == "/p/2.json");
  list = add_recent_project(list, "/p/./5.json");  // the same file, spelled otherwise
  CHECK(list.front() == "/p/5.json");
  CHECK(std::count(list.begin(), list.end(), "/p/5.json") == 1);
  CHECK(list.size() == kRecentProjectsLimit);
  CHECK(add_recent_project({}, "rel.json").front() == (fs::current_path() / "rel.json").string());

  fs::remove_all(fs::path(file).parent_path());  // the folder is created by the save
  REQUIRE(save_recent_projects(file, list).ok());
  CHECK(load_recent_projects(file) == list);
  CHECK_FALSE(save_recent_projects("", list).ok());
  fs::remove_all(fs::path(file).parent_path().parent_path());

  const ks::test::ScopedEnv xdg("XDG_CONFIG_HOME", "/tmp/xdg-config");
  CHECK(recent_projects_file() == "/tmp/xdg-config/kinesphere/recent.json");
}

TEST_CASE("autosaves go beside the project, or to the cache folder while unsaved") {
  CHECK(autosave_path("/work/duet.json") == "/work/duet.autosave.json");
  CHECK(autosave_path("/work/duet.v2.json") == "/work/duet.v2.autosave.json");
  CHECK(autosave_path("/work/duet") == "/work/duet.autosave.json");
  {
    const ks::test::ScopedEnv cache("XDG_CACHE_HOME", "/tmp/xdg-cache");
    CHECK(autosave_path("") == "/tmp/xdg-cache/kinesphere/autosave.json");
  }
  {
    const ks::test::ScopedEnv cache("XDG_CACHE_HOME", "");
    const ks::test::ScopedEnv home("HOME", "/home/someone");
    CHECK(autosave_path("") == "/home/someone/.cache/kinesphere/autosave.json");
  }

  const std::string project = ks::test::temp_path("autosave_duet.json");
  const std::string autosave = autosave_path(project);
  fs::remove(autosave);
  std::ofstream(project) << "{}";
  CHECK_FALSE(autosave_is_newer(project));  // no autosave
  std::ofstream(autosave) << "{}";
  fs::last_write_time(autosave, fs::last_write_time(project) + std::chrono::seconds(5));
  CHECK(autosave_is_newer(project));
  fs::last_write_time(autosave, fs::last_write_time(project) - std::chrono::seconds(5));
  CHECK_FALSE(autosave_is_newer(project));  // saved after the autosave
  CHECK_FALSE(autosave_is_newer(""));
  fs::remove(project);
  fs::remove(autosave);
}

TEST_CASE("changes since the save: the title's star, and an autosave every so often") {
  ChangeTracker t;
  ks::ui::GraphSettings g;
  int composer = 0;
  t.observe(&composer, 1, g, false);
  CHECK_FALSE(t.dirty());
  CHECK_FALSE(t.autosave_due(1000.0));
  t.observe(&composer, 2, g, false);  // an edit
  CHECK(t.dirty());
  CHECK(t.autosave_due(kAutosaveSeconds));
  CHECK_FALSE(t.autosave_due(kAutosaveSeconds - 1.0));
  t.mark_autosaved(40.0);
  CHECK(t.dirty());  // an autosave is no save
  CHECK_FALSE(t.autosave_due(1000.0));
  g.params.t_mg = g.params.t_mg + 0.05;  // a slider
  t.observe(&composer, 2, g, false);
  CHECK_FALSE(t.autosave_due(40.0 + kAutosaveSeconds - 1.0));
  CHECK(t.autosave_due(40.0 + kAutosaveSeconds));
  t.mark_saved();
  CHECK_FALSE(t.dirty());
  CHECK_FALSE(t.autosave_due(1000.0));
  int other = 0;
  t.observe(&other, 2, g, false);  // a new library
  CHECK(t.dirty());
  t.mark_saved();
  t.observe(&other, 2, g, true);  // the mirrored copies turned on
  CHECK(t.dirty());
  t.mark_saved();
  t.mark_changed();  // clips added
  CHECK(t.dirty());

  CHECK(window_title("", true) == "Kinesphere - untitled *");
  CHECK(window_title("/work/duet.json", false) == "Kinesphere - duet");
  CHECK(window_title("/work/duet.json", true) == "Kinesphere - duet *");
}

TEST_CASE("a project without the Cuts of the next dance (version 2) takes them from its dance") {
  ks::Project older;
  ks::Composition c;
  c.segments = {{0, 0, 40}, {1, 10, 50}, {0, 60, 90}};
  c.transitions.resize(2);
  older.compositions.push_back({ks::desktop::kDefaultDanceName, c, {}, {}});
  CHECK(session_from_project(older).graph.transitions == 2);
  older.dance_cuts = 9;
  CHECK(session_from_project(older).graph.transitions == 9);
}

TEST_CASE("the session's music goes into the project file and comes back on reopening") {
  SessionState state;
  ks::ProjectMusic music;
  music.track = ks::test::temp_path("songs") + "/gr1.ogg";
  music.section_start = 4.0;
  music.section_end = 30.0;
  music.cut_on_bars = true;
  music.bpm = 140.0;
  music.warp = 0.2;
  state.music = music;
  const std::string path = ks::test::temp_path("music_project.json");
  REQUIRE(ks::save_project(project_from_session(state, ks::Project{}), path));
  const ks::Result<ks::Project> reopened = ks::load_project(path);
  REQUIRE(reopened.ok());
  const SessionState back = session_from_project(*reopened);
  REQUIRE(back.music.has_value());
  CHECK(*back.music == music);
  std::filesystem::remove(path);
}
