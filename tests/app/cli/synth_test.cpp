// kinesphere-cli synth: usage and input errors; reproducible dances (same seed, same JSON);
// JSON that describes a valid composition of the library's candidates; --seconds; and baked
// exports — .glb files of 10-transition dances that pass the Khronos glTF-Validator with no
// errors or warnings and pose in three.js like Kinesphere's baked clip (within 1 mm), and .bvh
// files that read back to the baked clip's world positions (within 0.1 mm) and that assimp reads.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/io/analysed_library.h"
#include "core/io/project_file.h"
#include "core/motion/bvh.h"
#include "core/motion/clip.h"
#include "core/synthesis/transition_blend.h"
#include "tests/app/cli/cli_text.h"
#include "tests/app/cli/synth_fixtures.h"
#include "tests/gltf/gltf_tools.h"
#include "tests/gltf/pose_checks.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::assimp_count;

nlohmann::json synth_json(const std::vector<std::string>& args) {
  return test::synth_output(args);
}

// Checks a synth JSON against the library it indexes: a valid composition whose cuts are the
// candidate rows they name, scored by the method's score.
void check_consistent(const nlohmann::json& j, const AnalysedLibrary& lib, int transitions) {
  const Composition c = test::composition_from_json(j);
  const Status valid = validate_composition(c, lib.frame_counts);
  INFO((valid ? "" : valid.error().message));
  CHECK(valid.ok());
  CHECK(static_cast<int>(c.transitions.size()) == transitions);
  CHECK(j["frames"] == c.frame_count());
  CHECK(j["stats"]["transitions"] == transitions);
  const std::string method = j["method"];
  const CandidateTable& t = lib.analysis.candidates;
  for (size_t k = 0; k < c.segments.size(); ++k) {
    const LibraryClip& clip = lib.analysis.clips[c.segments[k].clip];
    CHECK(j["segments"][k]["name"] == clip.name);
    CHECK(j["segments"][k]["path"] == clip.path);
  }
  for (const CompositionTransition& x : c.transitions) {
    REQUIRE(x.candidate_row >= 0);
    REQUIRE(x.candidate_row < static_cast<int64_t>(t.size()));
    const size_t row = static_cast<size_t>(x.candidate_row);
    CHECK(t.src_clip[row] == x.src_clip);
    CHECK(t.src_frame[row] == x.src_frame);
    CHECK(t.dst_clip[row] == x.dst_clip);
    CHECK(t.dst_frame[row] == x.dst_frame);
    CHECK(x.theta == doctest::Approx(t.theta[row]));
    CHECK(x.x0 == doctest::Approx(t.x0[row]));
    CHECK(x.z0 == doctest::Approx(t.z0[row]));
    if (method == "mg") {
      CHECK(x.score == doctest::Approx(t.posture[row]));
      CHECK(x.score >= j["params"]["tmg"].get<double>() - 1e-6);
    } else {
      CHECK(x.score >= j["params"]["tlma"].get<double>() - 1e-6);
    }
  }
}

// The analysis of the library at `ksa` without its motions (what the JSON checks read).
AnalysedLibrary cmu_analysis(const std::string& ksa) {
  OpenLibraryOptions light;
  light.load_motions = false;
  Result<AnalysedLibrary> lib = open_analysed_library(ksa, light);
  REQUIRE(lib.ok());
  return std::move(*lib);
}

// The baked clip of the composition stored in a project, on the library's motions.
Clip baked_from_project(const std::string& project, const std::string& name) {
  Result<Project> p = load_project(project);
  REQUIRE_MESSAGE(p.ok(), (p.ok() ? "" : p.error().message));
  const ProjectComposition* c = p->find(name);
  REQUIRE(c);
  Result<AnalysedLibrary> lib = open_analysed_library(p->analysis);
  REQUIRE(lib.ok());
  Result<Clip> baked = bake_composition(c->composition, lib->motions, p->blend, name);
  REQUIRE_MESSAGE(baked.ok(), (baked.ok() ? "" : baked.error().message));
  return std::move(*baked);
}

// synth -o OUT.glb of a 10-transition dance: clean in the validator, posed like the baked clip.
void check_glb_dance(const std::string& ksa, const std::string& tag) {
  const std::string glb = test::temp_path(tag + ".glb"), project = test::temp_path(tag + ".json");
  std::filesystem::remove(project);
  const test::CommandResult r =
      test::run_cli({"synth", ksa, "--transitions", "10", "--seed", "7", "--blend", "12", "-o", glb,
                     "--project", project, "--name", tag});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Clip baked = baked_from_project(project, tag);
  Result<Project> p = load_project(project);
  REQUIRE(p.ok());
  CHECK(p->find(tag)->composition.transitions.size() == 10);
  test::check_valid_gltf(glb);
  const nlohmann::json sampled = test::sample_with_three(glb, test::sample_times(baked));
  CHECK(sampled["duration"].get<double>() ==
        doctest::Approx(static_cast<float>((baked.frame_count - 1) / baked.fps)));
  const double worst = test::check_three_against_fk(baked, sampled);
  MESSAGE(tag << ": " << baked.frame_count << " frames; three.js within " << worst * 1000
              << " mm of the baked clip");
  std::filesystem::remove(glb);
  std::filesystem::remove(project);
}

}  // namespace

TEST_CASE("synth: usage errors exit 2 with one line") {
  const std::string out = test::temp_path("synth_usage.json");
  const std::vector<std::vector<std::string>> bad = {
      {},
      {"a.ksa"},                                   // no -o or --project
      {"a.ksa", "b.ksa", "-o", out},               // two libraries
      {"a.ksa", "-o", "x.fbx"},                    // format
      {"a.ksa", "-o", out, "--bogus"},             // option
      {"a.ksa", "-o", out, "--method", "kovar"},   // method
      {"a.ksa", "-o", out, "--policy", "greedy"},  // policy
      {"a.ksa", "-o", out, "--transitions", "-1"},
      {"a.ksa", "-o", out, "--transitions", "ten"},
      {"a.ksa", "-o", out, "--transitions", "5", "--seconds", "3"},
      {"a.ksa", "-o", out, "--seconds", "0"},
      {"a.ksa", "-o", out, "--seconds", "-2"},
      {"a.ksa", "-o", out, "--seconds", "soon"},
      {"a.ksa", "-o", out, "--seed", "-3"},
      {"a.ksa", "-o", out, "--seed", "1.5"},
      {"a.ksa", "-o", out, "--seed", "99999999999999999999999"},
      {"a.ksa", "-o", out, "--blend", "0"},
      {"a.ksa", "-o", out, "--blend", "61"},
      {"a.ksa", "-o", out, "--tmg", "1.5"},
      {"a.ksa", "-o", out, "--weights", "1,1,1"},
      {"a.ksa", "-o", out, "--method", "lmamg27", "--weights", "0,0,0,1"},
      {"a.ksa", "-o", out, "--no-mesh"},                 // not a .glb
      {"a.ksa", "-o", out, "--units-per-metre", "100"},  // not a .bvh
      {"a.ksa", "-o", out, "--example", "x.bvh"},        // highest follows no example
      {"a.ksa", "-o", out, "--policy", "example"},       // example needs one
      {"a.ksa", "-o", out, "--policy", "global", "--beam", "0"},
      {"a.ksa", "-o", out, "--name", ""},
      {"a.ksa", "-o", out, "--min-segment", "0"},
      {"a.ksa", "-o", out, "--min-segment", "0.01"},  // rounds to 0 frames
      {"a.ksa", "-o", out, "--min-segment", "long"},
  };
  for (const std::vector<std::string>& args : bad) {
    std::vector<std::string> all = {"synth"};
    all.insert(all.end(), args.begin(), args.end());
    const test::CommandResult r = test::run_cli(all);
    std::string joined;
    for (const std::string& a : args) joined += a + " ";
    CAPTURE(joined);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("kinesphere-cli synth") == 0);
    CHECK(!test::exists(out));
  }
}

TEST_CASE("synth: missing, foreign and stale caches and impossible thresholds exit 1") {
  const std::string out = test::temp_path("synth_bad.json");
  const std::string missing = test::temp_path("synth_missing.ksa");
  test::CommandResult r = test::run_cli({"synth", missing, "-o", out});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(missing) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  const std::string bvh = test::test_data("good/two_joints.bvh");
  r = test::run_cli({"synth", bvh, "-o", out});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(bvh) != std::string::npos);
  CHECK(!test::exists(out));

  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  r = test::run_cli({"synth", ksa, "-o", out, "--tmg", "1", "--tlma", "1"});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("no frame survives") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(!test::exists(out));
  // An example that cannot be read.
  r = test::run_cli({"synth", ksa, "-o", out, "--policy", "example", "--example", missing});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(missing) != std::string::npos);
  // An output folder that does not exist.
  const std::string unwritable = test::temp_path("no_such_folder") + "/x.glb";
  r = test::run_cli({"synth", ksa, "-o", unwritable});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(unwritable) != std::string::npos);
  // A --project that is not a project is not overwritten.
  const std::string not_project = test::temp_path("synth_not_project.json");
  std::ofstream(not_project) << "{\"hello\": ";
  r = test::run_cli({"synth", ksa, "--project", not_project});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(not_project) == 0);
  CHECK(test::read_text(not_project) == "{\"hello\": ");
  std::filesystem::remove(not_project);
}

TEST_CASE("synth: the same seed gives the same JSON, another seed another dance") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  for (const char* method : {"mg", "lmamg", "lmamg27"}) {
    for (const char* policy : {"highest", "random"}) {
      CAPTURE(method);
      CAPTURE(policy);
      const std::vector<std::string> args = {ksa,    "--method", method, "--policy",
                                             policy, "--seed",   "11"};
      const nlohmann::json a = synth_json(args), b = synth_json(args);
      CHECK(a.dump() == b.dump());
      std::vector<std::string> other = args;
      other[6] = "12";
      const nlohmann::json c = synth_json(other);
      CHECK(c["seed"] == 12);
      CHECK(a["segments"].dump() != c["segments"].dump());
    }
  }
}

TEST_CASE("synth JSON is a valid composition of the library's candidate transitions") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  const AnalysedLibrary lib = cmu_analysis(ksa);
  for (const char* method : {"mg", "lmamg"}) {
    CAPTURE(method);
    const nlohmann::json j =
        synth_json({ksa, "--method", method, "--transitions", "10", "--seed", "3"});
    CHECK(j["method"] == method);
    CHECK(j["policy"] == "compose");  // the default policy
    CHECK(j["seed"] == 3);
    CHECK(j["fps"] == 30);
    CHECK(j["params"]["tmg"] == 0.9);
    CHECK(j["params"]["blend"] == 10);
    CHECK(j["stats"]["graph_scc_frames"].get<int>() > 0);
    check_consistent(j, lib, 10);
  }
  const nlohmann::json loose = synth_json({ksa, "--tmg", "0.8", "--tlma", "0.6", "--weights",
                                           "2,1,1,0", "--transitions", "4", "--policy", "random"});
  CHECK(loose["params"]["weights"][0] == 2.0);
  check_consistent(loose, lib, 4);
  const nlohmann::json none = synth_json({ksa, "--transitions", "0"});
  check_consistent(none, lib, 0);
}

TEST_CASE("synth --seconds cuts the dance to that many seconds at 30 fps") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  const AnalysedLibrary lib = cmu_analysis(ksa);
  for (double seconds : {0.5, 20.0, 61.3}) {
    CAPTURE(seconds);
    const nlohmann::json j = synth_json({ksa, "--seconds", std::to_string(seconds)});
    CHECK(j["frames"] == std::llround(seconds * 30));
    const Composition c = test::composition_from_json(j);
    CHECK(validate_composition(c, lib.frame_counts).ok());
    CHECK(c.frame_count() == std::llround(seconds * 30));
    CHECK(j["stats"]["transitions"] == c.transitions.size());
  }
}

TEST_CASE("synth prints a dance's length as frames / 30, the rule the desktop program shows") {
  // Issue 14, point 10: the timeline, the export dialog and the CLI differed by a frame.
  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  const std::string out = test::temp_path("synth_length.json");
  const test::CommandResult r = test::run_cli({"synth", ksa, "--seconds", "25.93", "-o", out});
  REQUIRE(r.exit_code == 0);
  CHECK(test::contains(r.out, "778 frames (25.93 s)"));
  char shown[32];
  std::snprintf(shown, sizeof shown, "(%.2f s)", play_seconds(778, 30.0));
  CHECK(test::contains(r.out, shown));
  std::filesystem::remove(out);
}

TEST_CASE("synth: no segment is shorter than --min-segment, one second by default") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  const AnalysedLibrary lib = cmu_analysis(ksa);
  // 30 frames by default; 2.5 s = 75 frames; 1/30 s = 1 frame (no minimum).
  for (auto [given, frames] : {std::pair{"", 30}, std::pair{"2.5", 75}, std::pair{"0.0333", 1}}) {
    CAPTURE(given);
    for (const char* policy : {"highest", "random", "global"}) {
      CAPTURE(policy);
      std::vector<std::string> args = {ksa,  "--policy", policy, "--transitions",
                                       "12", "--seed",   "4"};
      if (*given) args.insert(args.end(), {"--min-segment", given});
      const nlohmann::json j = synth_json(args);
      CHECK(j["params"]["min_segment"] == frames);
      check_consistent(j, lib, 12);
      for (const nlohmann::json& s : j["segments"]) {
        CHECK(s["last"].get<int>() - s["first"].get<int>() + 1 >= frames);
      }
    }
  }
  // A minimum no run of the library can hold is an error that says so.
  const test::CommandResult r = test::run_cli(
      {"synth", ksa, "--min-segment", "600", "-o", test::temp_path("synth_long.json")});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("min_segment") != std::string::npos);
}

TEST_CASE("synth with the guided policies (example, global) is reproducible and valid") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  const AnalysedLibrary lib = cmu_analysis(ksa);
  const std::string example = test::cmu_bvh("01_03.bvh");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{ksa, "--policy", "example", "--example", example},
        std::vector<std::string>{ksa, "--policy", "global", "--beam", "4"},
        std::vector<std::string>{ksa, "--policy", "global", "--example", example, "--method",
                                 "mg"}}) {
    CAPTURE(args[2]);
    const nlohmann::json a = synth_json(args), b = synth_json(args);
    CHECK(a.dump() == b.dump());
    check_consistent(a, lib, 10);
    CHECK(a["stats"]["guide_scores"].size() == 10);
  }
}

TEST_CASE("synth -o .glb of a 10-transition CMU dance: clean glTF, three.js poses the baked clip") {
  KS_REQUIRE_CMU();
  KS_REQUIRE_NODE_TOOLS();
  check_glb_dance(test::cmu_library(), "synth_cmu_dance");
}

TEST_CASE(
    "synth -o .glb of a 10-transition Bandai dance: clean glTF, three.js poses the baked "
    "clip") {
  for (const std::string& clip : test::bandai_clips()) KS_REQUIRE_DATA(clip);
  KS_REQUIRE_NODE_TOOLS();
  check_glb_dance(test::bandai_library(), "synth_bandai_dance");
}

TEST_CASE("synth -o .bvh reads back to the baked clip's world positions, assimp reads it") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  const std::string bvh = test::temp_path("synth_dance.bvh");
  const std::string project = test::temp_path("synth_dance_project.json");
  std::filesystem::remove(project);
  Clip baked;
  for (const std::string units : {"1", "100"}) {
    CAPTURE(units);
    const test::CommandResult r =
        test::run_cli({"synth", ksa, "--transitions", "10", "--seed", "5", "-o", bvh,
                       "--units-per-metre", units, "--project", project});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    baked = baked_from_project(project, "dance");
    Result<BvhData> data = read_bvh(bvh);
    REQUIRE(data.ok());
    Clip back = clip_from_bvh(*data, bvh);
    scale_clip(back, 1.0 / std::stod(units));
    CHECK(back.fps == 30);
    const double worst = test::max_position_error(baked, back);
    MESSAGE("units per metre " << units << ": " << baked.frame_count << " frames read back within "
                               << worst * 1000 << " mm");
    CHECK(worst <= 1e-4);
    // The second run replaced the dance; the first is its undo step.
    Result<Project> p = load_project(project);
    REQUIRE(p.ok());
    CHECK(p->find("dance")->history.size() == (units == "1" ? 0u : 1u));
  }
  REQUIRE_MESSAGE(test::run_program({"assimp", "version"}).exit_code == 0,
                  "assimp (assimp-utils) is missing: run scripts/setup.sh");
  const test::CommandResult info = test::run_program({"assimp", "info", bvh});
  INFO(info.out << info.err);
  CHECK(info.exit_code == 0);
  // assimp makes a node of every joint and of every End Site, and animates every joint.
  int end_sites = 0;
  for (const Joint& j : baked.skeleton.joints) end_sites += j.end_site ? 1 : 0;
  CHECK(assimp_count(info.out, "Nodes") == baked.joint_count() + end_sites);
  CHECK(assimp_count(info.out, "Animation Channels") == baked.joint_count());
  CHECK(assimp_count(info.out, "Animations") == 1);
  std::filesystem::remove(bvh);
  std::filesystem::remove(project);
}

TEST_CASE("synth on a library of two skeletons never cuts between them, so every dance bakes") {
  KS_REQUIRE_CMU();
  // Boxing_Toes has 21 joints, 01_01 and 01_03 have 31: candidates join them (the posture
  // stage compares canonical joints), but no dance may use one.
  const std::string ksa = test::analysed(
      "synth_mixed.ksa",
      {test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"), test::cmu_bvh("Boxing_Toes.bvh")});
  const std::string json = test::temp_path("mixed.json"), bvh = test::temp_path("mixed.bvh");
  for (const char* seed : {"1", "2", "3", "4"}) {
    test::CommandResult r = test::run_cli(
        {"synth", ksa, "--method", "mg", "--transitions", "12", "--seed", seed, "-o", json});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const nlohmann::json j = nlohmann::json::parse(test::read_text(json));
    for (const auto& t : j["transitions"]) {
      const bool from_boxing = t["src_clip"] == 2, to_boxing = t["dst_clip"] == 2;
      CHECK(from_boxing == to_boxing);
    }
    r = test::run_cli(
        {"synth", ksa, "--method", "mg", "--transitions", "12", "--seed", seed, "-o", bvh});
    CHECK_MESSAGE(r.exit_code == 0, r.err);
  }
  std::filesystem::remove(json);
  std::filesystem::remove(bvh);
}
