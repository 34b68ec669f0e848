// Tests of core/io/project_file: every field round-trips; paths inside the project's folder are
// stored relative to it and resolved on load; corrupt, truncated and invalid files are errors
// naming the file and the JSON pointer; newer versions are refused; and a process killed with
// SIGKILL while saving a project leaves the old or the new project, never a torn one.

#include "core/io/project_file.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "core/base/atomic_file.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

// A dance of `cuts` + 1 segments alternating between clips 0 and 1, consistent with its cuts.
Composition dance(int cuts, int offset = 0) {
  Composition c;
  int32_t first = 20 + offset;
  for (int k = 0; k <= cuts; ++k) {
    CompositionSegment s{k % 2, first, first + 80 + k};
    c.segments.push_back(s);
    if (k < cuts) {
      CompositionTransition t;
      t.candidate_row = 100 + k;
      t.src_clip = s.clip;
      t.src_frame = s.last;
      t.dst_clip = (k + 1) % 2;
      t.dst_frame = 30 + k;
      t.theta = 0.25 * k - 1.0;
      t.x0 = 0.1 * k;
      t.z0 = -0.2 * k;
      t.score = k == 1 ? std::nan("") : 0.9 + 0.001 * k;
      c.transitions.push_back(t);
      first = t.dst_frame + 1;
    }
  }
  return c;
}

Project sample_project(const fs::path& dir) {
  Project p;
  p.library = {(dir / "data" / "a.bvh").string(), (dir / "data" / "more").string(),
               "/elsewhere/b.bvh"};
  p.analysis = (dir / "lib.ksa").string();
  p.joint_map.joints[Role::l_hand] = "LeftWrist";
  p.joint_map.joints[Role::head] = "Head_end";
  p.mirror = true;
  p.label_rule = "regex:^(?:.*_)?([a-z]+)_\\d+$";
  p.graph.t_mg = 0.85;
  p.graph.t_lma = 0.7;
  p.graph.weights.w = {0.1, 0.2, 0.3, 0.4};
  p.graph.method = GraphMethod::lmamg27;
  p.graph.posture_norm = ks::PostureNormalisation::robust;
  p.policy.kind = PolicyKind::random;
  p.policy.seed = 18446744073709551557ull;  // needs all 64 bits
  p.policy.min_interval = 60;
  p.policy.max_interval = 70;
  p.policy.avoid_recent = 2;
  p.policy.lookahead = 12;
  p.policy.start_clip = 1;
  p.policy.start_frame = 40;
  p.policy.min_segment = 45;
  p.example = (dir / "examples" / "walk.bvh").string();
  p.blend.window = 7;
  p.blend.cuts = {{2, 1}, {0, 30}};
  p.evaluation.distances = (dir / "emotions.csv").string();
  p.evaluation.runs = 5;
  p.evaluation.transitions = 250;
  p.dance_cuts = 17;
  ProjectComposition a{"first dance", dance(3), {Composition{}, dance(1)}, {dance(2, 5)}};
  ProjectComposition b{"second", dance(0), {}, {}};
  p.compositions = {a, b};
  return p;
}

void check_same(const Composition& x, const Composition& y) {
  REQUIRE(x.segments.size() == y.segments.size());
  REQUIRE(x.transitions.size() == y.transitions.size());
  for (size_t k = 0; k < x.segments.size(); ++k) {
    CHECK(x.segments[k].clip == y.segments[k].clip);
    CHECK(x.segments[k].first == y.segments[k].first);
    CHECK(x.segments[k].last == y.segments[k].last);
  }
  for (size_t k = 0; k < x.transitions.size(); ++k) {
    const CompositionTransition &a = x.transitions[k], &b = y.transitions[k];
    CHECK(a.candidate_row == b.candidate_row);
    CHECK(a.src_clip == b.src_clip);
    CHECK(a.src_frame == b.src_frame);
    CHECK(a.dst_clip == b.dst_clip);
    CHECK(a.dst_frame == b.dst_frame);
    CHECK(a.theta == b.theta);  // exact: JSON numbers round-trip doubles
    CHECK(a.x0 == b.x0);
    CHECK(a.z0 == b.z0);
    CHECK((a.score == b.score || (std::isnan(a.score) && std::isnan(b.score))));
  }
}

// The error of parsing `text` as project `path`.
std::string error_of(const std::string& text, const std::string& path = "/p/proj.json") {
  Result<Project> r = parse_project(text, path);
  REQUIRE_MESSAGE(!r, "parsed: " << text);
  return r.error().message;
}

// A valid project file's JSON with the field at `pointer` set to `value` (or removed, `erase`).
std::string with(const std::string& pointer, const nlohmann::json& value, bool erase = false) {
  nlohmann::json j = nlohmann::json::parse(*encode_project(sample_project("/p"), "/p/proj.json"));
  const nlohmann::json::json_pointer ptr(pointer);
  if (erase)
    j[ptr.parent_pointer()].erase(ptr.back());
  else
    j[ptr] = value;
  return j.dump();
}

}  // namespace

TEST_CASE("every field of a project survives a save and a load") {
  const fs::path dir = test::fresh_folder("project_round");
  const std::string path = (dir / "proj.json").string();
  const Project p = sample_project(dir);
  REQUIRE(save_project(p, path).ok());
  Result<Project> r = load_project(path);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  const Project& q = *r;
  CHECK(q.library == p.library);
  CHECK(q.analysis == p.analysis);
  CHECK(q.joint_map.joints == p.joint_map.joints);
  CHECK(q.mirror);
  CHECK(q.label_rule == p.label_rule);
  CHECK(q.graph.t_mg == p.graph.t_mg);
  CHECK(q.graph.t_lma == p.graph.t_lma);
  CHECK(q.graph.weights.w == std::array<double, 4>{0.1, 0.2, 0.3, 0.4});
  CHECK(q.graph.method == p.graph.method);
  CHECK(q.graph.posture_norm == ks::PostureNormalisation::robust);
  CHECK(q.policy.kind == p.policy.kind);
  CHECK(q.policy.seed == p.policy.seed);
  CHECK(q.policy.min_interval == p.policy.min_interval);
  CHECK(q.policy.max_interval == p.policy.max_interval);
  CHECK(q.policy.avoid_recent == p.policy.avoid_recent);
  CHECK(q.policy.lookahead == p.policy.lookahead);
  CHECK(q.policy.beam_width == p.policy.beam_width);
  CHECK(q.policy.start_clip == p.policy.start_clip);
  CHECK(q.policy.start_frame == p.policy.start_frame);
  CHECK(q.policy.min_segment == 45);
  CHECK(q.example == p.example);
  CHECK(q.blend.window == p.blend.window);
  CHECK(q.blend.cuts == p.blend.cuts);
  CHECK(q.evaluation == p.evaluation);
  CHECK(q.dance_cuts == 17);
  REQUIRE(q.compositions.size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    const ProjectComposition &a = p.compositions[i], &b = q.compositions[i];
    CHECK(a.name == b.name);
    check_same(a.composition, b.composition);
    REQUIRE(a.history.size() == b.history.size());
    for (size_t k = 0; k < a.history.size(); ++k) check_same(a.history[k], b.history[k]);
    REQUIRE(a.redo.size() == b.redo.size());
    for (size_t k = 0; k < a.redo.size(); ++k) check_same(a.redo[k], b.redo[k]);
  }
  REQUIRE(q.find("second"));
  CHECK(q.find("second")->composition.segments.size() == 1);
  CHECK(!q.find("third"));
  // Saving what was loaded writes the same bytes.
  CHECK(*encode_project(q, path) == test::read_text(path));
  fs::remove_all(dir);
}

TEST_CASE("paths inside the project folder are stored relative and follow a moved folder") {
  const fs::path dir = test::fresh_folder("project_relative");
  const std::string path = (dir / "proj.json").string();
  Project p = sample_project(dir);
  p.label_rule = "csv:" + (dir / "labels.csv").string();
  REQUIRE(save_project(p, path).ok());
  const nlohmann::json j = nlohmann::json::parse(test::read_text(path));
  CHECK(j["library"][0] == "data/a.bvh");
  CHECK(j["library"][1] == "data/more");
  CHECK(j["library"][2] == "/elsewhere/b.bvh");  // outside the folder: absolute
  CHECK(j["analysis"] == "lib.ksa");
  CHECK(j["policy"]["example"] == "examples/walk.bvh");
  CHECK(j["label_rule"] == "csv:labels.csv");
  CHECK(j["version"] == kProjectFormatVersion);

  // The same file in another folder resolves against that folder.
  const fs::path moved = test::fresh_folder("project_relative_moved");
  const std::string moved_path = (moved / "sub" / "proj.json").string();
  fs::create_directories(moved / "sub");
  fs::copy_file(path, moved_path);
  Result<Project> r = load_project(moved_path);
  REQUIRE(r.ok());
  CHECK(r->library[0] == (moved / "sub" / "data" / "a.bvh").string());
  CHECK(r->library[2] == "/elsewhere/b.bvh");
  CHECK(r->analysis == (moved / "sub" / "lib.ksa").string());
  CHECK(r->label_rule == "csv:" + (moved / "sub" / "labels.csv").string());

  // A project given by a relative path resolves against its own folder, not the working one.
  const fs::path cwd = fs::current_path();
  fs::current_path(moved);
  r = load_project("sub/proj.json");
  fs::current_path(cwd);
  REQUIRE(r.ok());
  CHECK(r->analysis == (moved / "sub" / "lib.ksa").string());
  fs::remove_all(dir);
  fs::remove_all(moved);
}

TEST_CASE("truncated, corrupt and non-JSON files are errors naming the file") {
  const fs::path dir = test::fresh_folder("project_corrupt");
  const std::string path = (dir / "proj.json").string();
  REQUIRE(save_project(sample_project(dir), path).ok());
  const std::string good = test::read_text(path);
  for (size_t cut : {size_t{0}, size_t{1}, good.size() / 3, good.size() - 3}) {
    CAPTURE(cut);
    REQUIRE(write_file_atomically(path, good.substr(0, cut)).ok());
    Result<Project> r = load_project(path);
    REQUIRE(!r);
    CHECK(r.error().message.find(path + ": not valid JSON") == 0);
  }
  REQUIRE(write_file_atomically(path, "BVH\nHIERARCHY\n").ok());
  Result<Project> r = load_project(path);
  REQUIRE(!r);
  CHECK(r.error().message.find(path + ": not valid JSON (truncated or corrupt?) at line 1") == 0);
  std::string flipped = good;
  flipped[good.size() / 2] = '\x01';
  REQUIRE(write_file_atomically(path, flipped).ok());
  r = load_project(path);
  REQUIRE(!r);
  CHECK(r.error().message.find(path) == 0);
  r = load_project((dir / "absent.json").string());
  REQUIRE(!r);
  CHECK(r.error().message.find((dir / "absent.json").string()) != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("invalid fields are errors naming the file and the JSON pointer") {
  const std::string f = "/p/proj.json: ";
  CHECK(error_of("[]") == f + "/: expected an object, got array");
  CHECK(error_of("{}") == f + "/version: missing (not a project file?)");
  const int newer = kProjectFormatVersion + 1;
  CHECK(error_of(with("/version", newer))
            .find(f + "/version: format version " + std::to_string(newer) + " is newer") == 0);
  CHECK(error_of(with("/version", "1")).find(f + "/version: expected a positive integer") == 0);
  CHECK(error_of(with("/format", "other")).find(f + "/format:") == 0);
  CHECK(error_of(with("/colour", "red")) == f + "/colour: unknown field");
  CHECK(error_of(with("/library/1", 3)) == f + "/library/1: expected a string, got number");
  CHECK(error_of(with("/library/0", "")).find(f + "/library/0: expected a path") == 0);
  CHECK(error_of(with("/analysis", true)).find(f + "/analysis: expected a string") == 0);
  CHECK(error_of(with("/joint_map/l_wing", "X")) == f + "/joint_map/l_wing: unknown joint role");
  CHECK(error_of(with("/analysis_options/mirror", 1)) ==
        f + "/analysis_options/mirror: expected true or false, got number");
  CHECK(error_of(with("/analysis_options/style", true)) ==
        f + "/analysis_options/style: unknown field");
  CHECK(error_of(with("/analysis_options", "mirror")) ==
        f + "/analysis_options: expected an object, got string");
  CHECK(error_of(with("/graph/t_mg", 2)).find(f + "/graph/t_mg: expected a number in [0, 1]") == 0);
  CHECK(error_of(with("/graph/t_lma", "high")).find(f + "/graph/t_lma: expected a number") == 0);
  CHECK(error_of(with("/graph/weights/space", -1)).find(f + "/graph/weights/space:") == 0);
  CHECK(error_of(with("/graph/method", "kovar")).find(f + "/graph/method: unknown graph method") ==
        0);
  CHECK(error_of(with("/graph/posture_norm", "max")) ==
        f + "/graph/posture_norm: unknown posture normalisation 'max' (expected paper or robust)");
  CHECK(error_of(with("/evaluation/runs", 0)).find(f + "/evaluation/runs:") == 0);
  CHECK(error_of(with("/evaluation/transitions", 1.5)).find(f + "/evaluation/transitions:") == 0);
  CHECK(error_of(with("/evaluation/colour", 1)) == f + "/evaluation/colour: unknown field");
  CHECK(error_of(with("/evaluation/distances", "")).find(f + "/evaluation/distances:") == 0);
  CHECK(error_of(with("/dance_cuts", 201)).find(f + "/dance_cuts:") == 0);
  CHECK(error_of(with("/policy/kind", "greedy")).find(f + "/policy/kind:") == 0);
  CHECK(error_of(with("/policy/seed", -4)).find(f + "/policy/seed:") == 0);
  CHECK(error_of(with("/policy/min_interval", 1.5)).find(f + "/policy/min_interval:") == 0);
  CHECK(error_of(with("/policy/max_interval", 10)).find(f + "/policy: policy: intervals") == 0);
  CHECK(error_of(with("/policy/min_segment", 0)).find(f + "/policy/min_segment:") == 0);
  // A project saved before the minimum segment length: the default, 30 frames.
  Result<Project> older = parse_project(with("/policy/min_segment", 0, true), "/p/proj.json");
  REQUIRE(older.ok());
  CHECK(older->policy.min_segment == 30);
  CHECK(error_of(with("/blend/window", 61))
            .find(f + "/blend/window: expected an integer in "
                      "[1, 60]") == 0);
  CHECK(error_of(with("/blend/cuts/1/window", 0)) ==
        f + "/blend/cuts/1/window: expected an integer in [1, 60], got 0");
  CHECK(error_of(with("/blend/cuts/0/cut", -1)) ==
        f + "/blend/cuts/0/cut: expected an integer in [0, 2147483647], got -1");
  CHECK(error_of(with("/blend/cuts/1/cut", 2)) == f + "/blend: blend: cut 2 is given twice");
  CHECK(error_of(with("/blend/cuts/0/window", 0, true)) == f + "/blend/cuts/0/window: missing");
  CHECK(error_of(with("/compositions/1/name", "first dance")) ==
        f + "/compositions/1/name: duplicate name \"first dance\"");
  CHECK(error_of(with("/compositions/0/name", "")) == f + "/compositions/0/name: empty name");
  CHECK(error_of(with("/compositions/0/name", 0, true)) == f + "/compositions/0/name: missing");
  CHECK(error_of(with("/compositions/0/composition/segments/1/last", 10))
            .find(f + "/compositions/0/composition/segments/1/last: is before") == 0);
  CHECK(error_of(with("/compositions/0/composition/segments/2/clip", -1))
            .find(f + "/compositions/0/composition/segments/2/clip: expected an integer") == 0);
  // A cut that does not leave the segment before it at its last frame.
  CHECK(error_of(with("/compositions/0/composition/transitions/0/src_frame", 5))
            .find(f + "/compositions/0/composition: composition: transition 0") == 0);
  CHECK(error_of(with("/compositions/0/history/1/transitions/0/theta", "x"))
            .find(f + "/compositions/0/history/1/transitions/0/theta: expected a number") == 0);
  CHECK(error_of(with("/compositions/0/redo/0/segments", nlohmann::json::object()))
            .find(f + "/compositions/0/redo/0/segments: expected an array") == 0);
  // Keys with '/' and '~' are escaped in pointers (RFC 6901).
  CHECK(error_of(with("/graph/a~1b", 1)) == f + "/graph/a~1b: unknown field");
  // An older minimal file: only the version, everything else the defaults.
  Result<Project> minimal = parse_project("{\"version\": 1}", "/p/proj.json");
  REQUIRE(minimal.ok());
  CHECK(minimal->compositions.empty());
  CHECK(minimal->graph.t_mg == GraphParams{}.t_mg);
  CHECK_FALSE(minimal->mirror);  // version 1 files had no analysis options
}

TEST_CASE("project-number-overflow: a number beyond a double's range is an error, not a crash") {
  // nlohmann throws out_of_range (not parse_error) for 1e400, which used to escape parse_project.
  const std::string f = "/p/proj.json: ";
  CHECK(error_of(R"({"version": 1, "graph": {"t_mg": 1e400}})") ==
        f + "/graph/t_mg: a number too large to read");
  CHECK(error_of("{\"version\": 1, \"policy\": {\"seed\": " + std::string(400, '7') + "}}") ==
        f + "/policy/seed: a number too large to read");
  // Deep nesting is refused before nlohmann's recursive parser sees it.
  CHECK(error_of("{\"library\": " + std::string(100000, '[')) ==
        f + "nested deeper than 64 levels at line 1:76");
}

// Whether `dir` holds a file besides the project at `path`: a save's temporary file.
static bool has_other_file(const fs::path& dir, const std::string& path) {
  return !test::files_besides(dir, {fs::path(path).filename().string()}).empty();
}

TEST_CASE("kill -9 while saving a project, in a loop, leaves the old or the new project") {
  const fs::path dir = test::fresh_folder("project_kill");
  const std::string path = (dir / "proj.json").string();
  // Projects of about a megabyte (long undo histories), so kills land inside saves.
  auto version = [&](int v) {
    Project p = sample_project(dir);
    p.policy.seed = static_cast<uint64_t>(v);
    for (int k = 0; k < 100; ++k) p.compositions[0].history.push_back(dance(40, k + v));
    return p;
  };
  REQUIRE(save_project(version(0), path).ok());
  const auto start = std::chrono::steady_clock::now();
  REQUIRE(save_project(version(1), path).ok());
  const double save_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> delay(0.0, 2 * save_us + 2000);

  int torn = 0, mid_save = 0, replaced = 0;
  uint64_t before = 1;
  for (int i = 0; i < 30; ++i) {
    const Project a = version(2 * i + 2), b = version(2 * i + 3);
    // The last kill's temporary file goes, so a file seen below is this child's own.
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path() != path) fs::remove(e.path());
    }
    const pid_t child = test::start_child([&] {
      for (unsigned k = 0;; ++k)  // until killed; a failed save exits, which the parent sees
        if (!save_project(k % 2 == 0 ? a : b, path)) return 3;
    });
    // Every other kill waits for a save's temporary file, so some kills surely land mid-write;
    // every fourth waits for that file to be renamed, so some surely land after a whole save
    // however loaded the machine; the rest come at random moments.
    auto temporary_file = [&] { return has_other_file(dir, path); };
    if (i % 2 == 1) {
      test::wait_until(temporary_file, 10);
    } else if (i % 4 == 0) {
      test::wait_until(temporary_file, 10);
      test::wait_until([&] { return !temporary_file(); }, 10);
    } else {
      ::usleep(static_cast<useconds_t>(delay(rng)));
    }
    CHECK(test::kill_child(child));

    Result<Project> now = load_project(path);
    if (!now) {
      ++torn;
      MESSAGE(now.error().message);
      continue;
    }
    const uint64_t seed = now->policy.seed;
    if (seed != before && seed != 2u * i + 2 && seed != 2u * i + 3) ++torn;
    if (seed != before) ++replaced;
    before = seed;
    if (has_other_file(dir, path)) ++mid_save;
  }
  MESSAGE("30 kills: " << mid_save << " mid-save, " << replaced
                       << " after a complete save; one project save takes " << save_us / 1000
                       << " ms");
  CHECK(torn == 0);
  CHECK(mid_save > 0);
  CHECK(replaced > 0);
  fs::remove_all(dir);
}

TEST_CASE("a-project-with-all-style-weights-0 saves and loads: the graph checks them when built") {
  // Issue 14, point 1: saving refused "the style weights the method uses are all zero".
  const fs::path dir = test::fresh_folder("zero_weights");
  const std::string path = (dir / "zero.json").string();
  Project p;
  p.graph.weights.w = {0.0, 0.0, 0.0, 0.0};
  p.graph.method = GraphMethod::lmamg;
  REQUIRE(save_project(p, path).ok());
  Result<Project> r = load_project(path);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  CHECK(r->graph.weights.w == std::array<double, 4>{0.0, 0.0, 0.0, 0.0});
  CHECK_FALSE(ks::validate_graph_params(r->graph).ok());  // building from them still fails
  fs::remove_all(dir);
}

TEST_CASE("a version 2 project reads with the evaluation's defaults and Cuts from its dance") {
  Project p;
  const std::string text = *encode_project(p, "/p/proj.json");
  nlohmann::json j = nlohmann::json::parse(text);
  j["version"] = 2;
  j.erase("evaluation");
  j.erase("dance_cuts");
  Result<Project> older = parse_project(j.dump(), "/p/proj.json");
  REQUIRE_MESSAGE(older.ok(), (older.ok() ? "" : older.error().message));
  CHECK(older->evaluation == ks::ProjectEvaluation{});
  CHECK(older->dance_cuts == 0);
}
