// Tests of core/workflow/plan_setup: the library-free settings of a plan; a good plan resolved on
// the CMU files analysed here (clip indices, target frames and allowed flags worked out by hand,
// target styles equal to the style guide's means); and each resolution error, naming the plan
// and the field's JSON pointer.

#include "core/workflow/plan_setup.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/analysis/library_analysis.h"
#include "core/workflow/example_motion.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// The CMU files, analysed once per test process: 01_01 (688 frames at 30 fps), 01_03 and
// Boxing_Toes.
struct PlanLibrary {
  CachedAnalysis analysis;
  std::vector<CanonicalMotion> canonical;
  LibraryView view() const { return {"cmu.ksa", &analysis, canonical}; }
};

const PlanLibrary& plan_library() {
  static const PlanLibrary lib = [] {
    const std::vector<std::string> files{test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"),
                                         test::cmu_bvh("Boxing_Toes.bvh")};
    Result<LibraryAnalysis> analysed = analyze_library(files);
    REQUIRE_MESSAGE(analysed.ok(), (analysed.ok() ? "" : analysed.error().message));
    PlanLibrary out;
    out.analysis.clips = analysed->clips;
    out.analysis.style_stats = analysed->style_stats;
    out.analysis.distance_min = analysed->distance_min;
    out.analysis.distance_max = analysed->distance_max;
    out.canonical = analysed->canonical;
    return out;
  }();
  return lib;
}

// The plan in `text`, as a file beside the CMU files (so examples are read from their folder).
PlanSpec cmu_plan(const std::string& text) {
  Result<PlanSpec> p = parse_plan(text, test::cmu_bvh("plan.json"));
  REQUIRE_MESSAGE(p.ok(), (p.ok() ? "" : p.error().message));
  return std::move(*p);
}

// The plan in `text` resolved on the CMU library.
ResolvedPlan cmu_resolved(const std::string& text) {
  Result<ResolvedPlan> r = resolve_plan(cmu_plan(text), plan_library().view());
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  return std::move(*r);
}

// The error of resolving `text` on the CMU library, after the plan's name.
std::string resolve_error(const std::string& text) {
  Result<ResolvedPlan> r = resolve_plan(cmu_plan(text), plan_library().view());
  REQUIRE_MESSAGE(!r.ok(), "resolved: " << text);
  const std::string prefix = test::cmu_bvh("plan.json") + ": ";
  REQUIRE(r.error().message.rfind(prefix, 0) == 0);
  return r.error().message.substr(prefix.size());
}

// Largest difference between two one-row styles (infinite when their shapes differ).
double style_difference(const StyleVectors& a, const StyleVectors& b) {
  double worst = 0.0;
  for (int c = 0; c < kStyleComponentCount; ++c) {
    if (a.unit[c].rows() != b.unit[c].rows() || a.unit[c].cols() != b.unit[c].cols()) return 1e300;
    worst = std::max(worst, (a.unit[c] - b.unit[c]).cwiseAbs().maxCoeff());
  }
  return worst;
}

// A copy of 01_01.bvh with only its first `frames` frames, in the temporary folder.
std::string short_example(int frames) {
  std::ifstream in(test::cmu_bvh("01_01.bvh"));
  std::stringstream out;
  int motion = -1;
  for (std::string line; std::getline(in, line) && motion < frames;) {
    if (line.rfind("Frames:", 0) == 0) {
      out << "Frames: " << frames << "\n";
    } else {
      out << line << "\n";
    }
    if (motion >= 0 || line.rfind("Frame Time:", 0) == 0) ++motion;
  }
  const std::string path = test::temp_path("plan_short.bvh");
  std::ofstream(path) << out.str();
  return path;
}

}  // namespace

TEST_CASE("plan_settings: defaults, values and limits, without a library") {
  Result<PlanSettings> none = plan_settings(PlanSpec{});
  REQUIRE(none.ok());
  CHECK(none->dance.policy.kind == PolicyOptions{}.kind);
  CHECK(none->dance.policy.start_clip == -1);
  CHECK(none->dance.transitions == DanceDurationOptions{}.transitions);
  CHECK_FALSE(none->dance.seconds.has_value());
  CHECK(none->blend.window == BlendOptions{}.window);
  CHECK(none->blend.cuts.empty());

  PlanSpec p;
  p.path = "p.json";
  p.policy = PolicyKind::random;
  p.seed = 42;
  p.transitions = 5;
  p.blend = 4;
  p.cut_blends = {{5, 30}, {1, 1}};
  Result<PlanSettings> s = plan_settings(p);
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
  CHECK(s->dance.policy.kind == PolicyKind::random);
  CHECK(s->dance.policy.seed == 42);
  CHECK(s->dance.transitions == 5);
  CHECK(s->blend.window == 4);
  // Cut 1 of the file is the composition's transition 0.
  CHECK(s->blend.cuts == std::vector<CutBlend>{{4, 30}, {0, 1}});

  p.cut_blends = {{6, 30}};
  CHECK(plan_settings(p).error().message ==
        "p.json: /cut_blends/0/cut: the dance has 5 cuts, so no cut 6");
  p.cut_blends.clear();
  p.transitions = kMaxDanceTransitions + 1;
  CHECK(plan_settings(p).error().message ==
        "p.json: /transitions: a dance has at most 1000000 transitions, got 1000001");
  p.transitions.reset();
  p.seconds = 90000;
  CHECK(plan_settings(p).error().message ==
        "p.json: /seconds: a dance lasts at most a day (86400 s), got 90000");
  p.seconds = 12.5;
  CHECK(plan_settings(p)->dance.seconds == 12.5);
  p.cut_blends = {{900, 30}};  // with seconds the cuts are not known before composing: unused
  CHECK(plan_settings(p).ok());
  p.transitions = 3;
  CHECK(plan_settings(p).error().message ==
        "p.json: /transitions: give seconds or transitions, not both");
  // A plan made in memory is checked as a file would be.
  p.transitions.reset();
  p.seconds = -1;
  CHECK(plan_settings(p).error().message == "p.json: /seconds: expected a number > 0, got -1.0");
  CHECK(resolve_plan(p, LibraryView{}).error().message ==
        "p.json: /seconds: expected a number > 0, got -1.0");
}

TEST_CASE("resolve_plan: errors that need no motion") {
  CachedAnalysis a;
  for (const char* path : {"/x/a.bvh", "/y/a.bvh", "/x/b.bvh"}) {
    LibraryClip c;
    c.path = path;
    c.name = std::filesystem::path(path).stem().string();
    c.frames = 100;
    a.clips.push_back(c);
  }
  const LibraryView view{"lib.ksa", &a, {}};
  PlanSpec p;
  p.path = "p.json";
  p.start = PlanStartSpec{"a", std::nullopt};
  CHECK(resolve_plan(p, view).error().message ==
        "p.json: /start/clip: 2 clips are named \"a\" (/x/a.bvh, /y/a.bvh); rename one");
  p.start->clip = "b";
  p.start->frame = 100;
  CHECK(resolve_plan(p, view).error().message ==
        "p.json: /start/frame: frame 100 is outside clip \"b\" (100 frames, 0 to 99)");
  p.start->frame = 99;
  Result<ResolvedPlan> fine = resolve_plan(p, view);
  REQUIRE(fine.ok());
  CHECK(fine->settings.dance.policy.start_clip == 2);
  CHECK(fine->settings.dance.policy.start_frame == 99);
  CHECK(fine->plan.allowed.empty());  // no globs: every clip may be played

  p.schedule = {{PlanTargetKind::clip, "b", 2}};
  CHECK(resolve_plan(p, view).error().message ==
        "p.json: /schedule/0/clip: lib.ksa has no style statistics (analysed with --no-style); a "
        "style target needs them");
  a.style_stats.window_count = 10;
  CHECK(resolve_plan(p, view).error().message ==
        "p.json: /schedule/0/clip: lib.ksa was opened without its motions");
  p.schedule = {{PlanTargetKind::own, "", 2}};
  CHECK(resolve_plan(p, view).ok());  // "own" needs no style
  CHECK(resolve_plan(p, LibraryView{"lib.ksa", nullptr, {}}).error().message ==
        "p.json: there is no library");
}

TEST_CASE("resolve_plan: a good plan on the CMU files") {
  KS_REQUIRE_CMU();
  const PlanLibrary& lib = plan_library();
  REQUIRE(lib.analysis.clips.size() == 3);
  CHECK(lib.analysis.clips[0].name == "01_01");
  CHECK(lib.analysis.clips[1].name == "01_03");
  CHECK(lib.analysis.clips[2].name == "Boxing_Toes");
  const PlanSpec plan = cmu_plan(R"({
    "seconds": 40, "seed": 9, "policy": "random", "start": {"clip": "01_03", "frame": 50},
    "schedule": [{"clip": "01_01", "seconds": 10}, {"example": "Boxing_Toes.bvh", "seconds": 20},
                 {"own": true, "seconds": 15}],
    "include": ["01_*", "Boxing*"], "exclude": ["*_01"],
    "must": [{"clip": "01_03"}, {"clip": "Boxing_Toes", "from": 10, "to": 40}],
    "blend": 6, "cut_blends": [{"cut": 2, "frames": 20}]})");
  Result<ResolvedPlan> r = resolve_plan(plan, lib.view());
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  const ComposePlan& c = r->plan;
  // 01_01 is excluded by "*_01"; 01_03 is included by "01_*", Boxing_Toes by "Boxing*".
  CHECK(c.allowed == std::vector<bool>{false, true, true});
  REQUIRE(c.schedule.size() == 3);
  // 10 s = 300 frames and 20 s = 600; the own target would hold 450 frames, but the 40 s
  // (1200-frame) dance ends 300 frames after it starts at frame 900.
  CHECK(c.schedule[0].name == "clip 01_01");
  CHECK(c.schedule[0].clip == 0);  // a target clip may be excluded: its style is followed
  CHECK_FALSE(c.schedule[0].own);
  CHECK(c.schedule[0].frames == 300);
  CHECK(c.schedule[1].name == "example Boxing_Toes.bvh");
  CHECK(c.schedule[1].clip == -1);
  CHECK(c.schedule[1].frames == 600);
  CHECK(c.schedule[2].name == "own style");
  CHECK(c.schedule[2].own);
  CHECK(c.schedule[2].style.rows() == 0);
  CHECK(c.schedule[2].frames == 300);
  REQUIRE(c.must.size() == 2);
  CHECK(c.must[0] == must_clip(1));
  CHECK(c.must[0].name == "/must/0 (01_03)");
  CHECK(c.must[1] == must_passage(2, 10, 40));
  CHECK(c.must[1].name == "/must/1 (Boxing_Toes, frames 10 to 40)");
  const PlanSettings& s = r->settings;
  CHECK(s.dance.policy.kind == PolicyKind::random);
  CHECK(s.dance.policy.seed == 9);
  CHECK(s.dance.seconds == 40.0);
  CHECK(s.dance.policy.start_clip == 1);
  CHECK(s.dance.policy.start_frame == 50);
  CHECK(s.blend.window == 6);
  CHECK(s.blend.cuts == std::vector<CutBlend>{{1, 20}});

  // The targets' styles are the means of the style guide's windows, of the library clip and of
  // the example read as the analysis read the library.
  Result<CanonicalMotion> example =
      load_example(lib.analysis.recipe, ExampleOptions{test::cmu_bvh("Boxing_Toes.bvh")});
  REQUIRE(example.ok());
  Result<StyleGuide> guide = make_library_guide(lib.view(), &*example, "Boxing_Toes.bvh");
  REQUIRE_MESSAGE(guide.ok(), (guide.ok() ? "" : guide.error().message));
  CHECK(style_difference(c.schedule[0].style, *mean_style(guide->library[0])) < 1e-12);
  CHECK(style_difference(c.schedule[1].style, *mean_style(*guide->example)) < 1e-12);
  // ... and they are not all one style, so the comparison above can fail.
  CHECK(style_difference(c.schedule[0].style, c.schedule[1].style) > 0.01);
}

TEST_CASE("resolve_plan: clip names, frames and examples on the CMU files") {
  KS_REQUIRE_CMU();
  CHECK(resolve_error(R"({"schedule": [{"clip": "x", "seconds": 3}]})") ==
        "/schedule/0/clip: no clip named \"x\" in the library");
  CHECK(resolve_error(R"({"start": {"clip": "01_1"}})") ==
        "/start/clip: no clip named \"01_1\" in the library");
  CHECK(resolve_error(R"({"start": {"clip": "01_01", "frame": 688}})") ==
        "/start/frame: frame 688 is outside clip \"01_01\" (688 frames, 0 to 687)");
  CHECK(resolve_error(R"({"must": [{"clip": "01_01", "from": 0, "to": 5000}]})") ==
        "/must/0/to: frame 5000 is outside clip \"01_01\" (688 frames, 0 to 687)");
  CHECK(resolve_error(
            R"({"must": [{"clip": "01_01"}, {"clip": "01_01", "from": 700, "to": 800}]})") ==
        "/must/1/from: frame 700 is outside clip \"01_01\" (688 frames, 0 to 687)");
  CHECK(resolve_error(R"({"must": [{"clip": "nope"}]})") ==
        "/must/0/clip: no clip named \"nope\" in the library");

  const std::string missing = resolve_error(
      R"({"schedule": [{"own": true, "seconds": 3}, {"example": "takes/none.bvh", "seconds": 3}]})");
  CHECK(missing.rfind("/schedule/1/example: ", 0) == 0);
  CHECK(test::contains(missing, test::cmu_bvh("takes/none.bvh")));
  // An example shorter than one 35-frame window (40 frames at 120 fps are 10 at 30).
  const std::string short_path = short_example(40);
  const std::string too_short =
      resolve_error(R"({"schedule": [{"example": ")" + short_path + R"(", "seconds": 3}]})");
  CHECK(too_short.rfind("/schedule/0/example: " + short_path + ": ", 0) == 0);
  std::filesystem::remove(short_path);
}

TEST_CASE("resolve_plan: globs and what they exclude on the CMU files") {
  KS_REQUIRE_CMU();
  CHECK(resolve_error(R"({"include": ["01_*", "walk*"]})") ==
        "/include/1: \"walk*\" matches no clip of the library");
  CHECK(resolve_error(R"({"exclude": ["[Bb]ox*", "*.bvh"]})") ==
        "/exclude/1: \"*.bvh\" matches no clip of the library");
  CHECK(resolve_error(R"({"include": ["01_*"], "exclude": ["01_0?"]})") ==
        "/exclude: no clip of the library is left to play");
  CHECK(resolve_error(R"({"start": {"clip": "01_01"}, "exclude": ["Box*", "01_01"]})") ==
        "/start/clip: the start clip \"01_01\" is excluded by /exclude/1");
  CHECK(resolve_error(R"({"start": {"clip": "Boxing_Toes"}, "include": ["01_*"]})") ==
        "/start/clip: the start clip \"Boxing_Toes\" is matched by no /include glob");
  CHECK(resolve_error(R"({"must": [{"clip": "01_03", "from": 0, "to": 9}], "exclude": ["*3"]})") ==
        "/must/0/clip: the must clip \"01_03\" is excluded by /exclude/0");

  CHECK(cmu_resolved(R"({"include": ["0?_0[3-9]", "B*"]})").plan.allowed ==
        std::vector<bool>{false, true, true});
}

TEST_CASE("resolve_plan: schedules longer or shorter than the dance on the CMU files") {
  KS_REQUIRE_CMU();
  CHECK(resolve_error(R"({"schedule": [{"own": true, "seconds": 0.01}]})") ==
        "/schedule/0/seconds: 0.01 s is shorter than one frame (1/30 s)");
  CHECK(resolve_error(R"({"seconds": 30, "schedule": [{"clip": "01_01", "seconds": 20},
                         {"own": true, "seconds": 10}, {"own": true, "seconds": 5}]})") ==
        "/schedule/2: starts at 30 s, when the 30 s dance is over (the schedule is longer than "
        "the dance)");
  // The target the dance ends in is shortened; 0.5 s is 15 frames, 1/60 s rounds to one frame.
  const ResolvedPlan cut = cmu_resolved(R"({"seconds": 30, "schedule": [
      {"own": true, "seconds": 20}, {"own": true, "seconds": 15}]})");
  CHECK(cut.plan.schedule[0].frames == 600);
  CHECK(cut.plan.schedule[1].frames == 300);
  const ResolvedPlan shorter = cmu_resolved(R"({"seconds": 30, "schedule": [
      {"own": true, "seconds": 0.5}, {"own": true, "seconds": 0.0167}]})");
  CHECK(shorter.plan.schedule[0].frames == 15);
  CHECK(shorter.plan.schedule[1].frames == 1);  // the last target then holds to the end
  // With transitions the dance's length is not known: targets keep their frames.
  const ResolvedPlan cuts =
      cmu_resolved(R"({"transitions": 2, "schedule": [{"own": true, "seconds": 5000}]})");
  CHECK(cuts.plan.schedule[0].frames == 150000);
}
