// kinesphere-cli export: a project's composition baked and written as .glb or .bvh, end to end
// from synth --project (the same bytes as synth's own export), with the analysis taken from
// --library or the project; and every way the project, the analysis or the flags can be wrong.

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/analysed_library.h"
#include "core/io/project_file.h"
#include "core/motion/bvh.h"
#include "core/synthesis/transition_blend.h"
#include "tests/app/cli/synth_fixtures.h"
#include "tests/gltf/gltf_tools.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

// A project holding one 10-transition dance "solo" made by synth, with its .glb and .bvh.
struct Made {
  std::string ksa, project, glb, bvh;
};

Made make_project(const std::string& tag) {
  Made m;
  m.ksa = test::cmu_library();
  m.project = test::temp_path(tag + "_project.json");
  m.glb = test::temp_path(tag + "_synth.glb");
  m.bvh = test::temp_path(tag + "_synth.bvh");
  fs::remove(m.project);
  for (const std::string& out : {m.glb, m.bvh}) {
    const test::CommandResult r =
        test::run_cli({"synth", m.ksa, "--transitions", "10", "--seed", "21", "--blend", "8",
                       "--name", "solo", "-o", out, "--project", m.project});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
  }
  return m;
}

void check_fails(const std::vector<std::string>& args, int code, const std::string& needle) {
  std::vector<std::string> all = {"export"};
  all.insert(all.end(), args.begin(), args.end());
  const test::CommandResult r = test::run_cli(all);
  INFO(r.err);
  CHECK(r.exit_code == code);
  CHECK(r.err.find(needle) != std::string::npos);
}

}  // namespace

TEST_CASE("export: usage errors exit 2") {
  const std::string out = test::temp_path("export_usage.glb");
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {},
           {"p.json"},                                         // no -o
           {"p.json", "q.json", "-o", out},                    // two projects
           {"p.json", "-o", "x.json"},                         // not an export format
           {"p.json", "-o", out, "--bogus"},                   // option
           {"p.json", "-o", out, "--fps", "0"},                // rate
           {"p.json", "-o", out, "--fps", "fast"},             //
           {"p.json", "-o", "x.bvh", "--no-mesh"},             // mesh is for .glb
           {"p.json", "-o", out, "--units-per-metre", "100"},  // units are for .bvh
           {"p.json", "-o", out, "--composition"},             // no value
       }) {
    std::vector<std::string> all = {"export"};
    all.insert(all.end(), args.begin(), args.end());
    const test::CommandResult r = test::run_cli(all);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("kinesphere-cli export") == 0);
  }
  CHECK(!test::exists(out));
}

TEST_CASE("synth --project, then export: the same .glb and .bvh as synth wrote") {
  KS_REQUIRE_CMU();
  const Made m = make_project("export_same");
  Result<Project> p = load_project(m.project);
  REQUIRE(p.ok());
  CHECK(p->analysis == fs::absolute(m.ksa).lexically_normal().string());
  CHECK(p->blend.window == 8);
  CHECK(p->policy.seed == 21);
  REQUIRE(p->find("solo"));
  CHECK(p->find("solo")->composition.transitions.size() == 10);
  CHECK(p->find("solo")->history.size() == 1);  // the second synth replaced the first's dance

  const std::string glb = test::temp_path("export_same.glb");
  test::CommandResult r = test::run_cli({"export", m.project, "--composition", "solo", "-o", glb});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("solo") != std::string::npos);
  CHECK(test::read_text(glb) == test::read_text(m.glb));
  const std::string bvh = test::temp_path("export_same.bvh");
  r = test::run_cli({"export", m.project, "-o", bvh});  // the only composition
  REQUIRE(r.exit_code == 0);
  CHECK(test::read_text(bvh) == test::read_text(m.bvh));

  // --fps resamples what is written; --no-mesh leaves the mesh out.
  r = test::run_cli({"export", m.project, "-o", bvh, "--fps", "60"});
  REQUIRE(r.exit_code == 0);
  Result<BvhData> back = read_bvh(bvh);
  REQUIRE(back.ok());
  const Clip at60 = clip_from_bvh(*back, bvh);
  CHECK(at60.fps == 60);
  CHECK(at60.frame_count == 2 * p->find("solo")->composition.frame_count() - 1);
  r = test::run_cli({"export", m.project, "-o", glb, "--no-mesh"});
  REQUIRE(r.exit_code == 0);
  CHECK(test::read_text(glb).size() < test::read_text(m.glb).size());
  if (test::node_tools_missing().empty()) {
    const nlohmann::json report = test::validate_gltf(glb);
    CHECK(report["errors"] == 0);
    CHECK(report["warnings"] == 0);
  }
  for (const std::string& f : {m.project, m.glb, m.bvh, glb, bvh}) fs::remove(f);
}

TEST_CASE("export takes the analysis from --library, else from the project") {
  KS_REQUIRE_CMU();
  const Made m = make_project("export_library");
  Result<Project> p = load_project(m.project);
  REQUIRE(p.ok());
  p->analysis.clear();
  REQUIRE(save_project(*p, m.project).ok());
  const std::string glb = test::temp_path("export_library.glb");
  check_fails({m.project, "-o", glb}, 1, "the project names no analysis: give --library");
  CHECK(!test::exists(glb));
  const test::CommandResult r = test::run_cli({"export", m.project, "-o", glb, "--library", m.ksa});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(test::read_text(glb) == test::read_text(m.glb));
  for (const std::string& f : {m.project, m.glb, m.bvh, glb}) fs::remove(f);
}

TEST_CASE("export: bad projects, compositions and analyses exit 1 naming the file") {
  KS_REQUIRE_CMU();
  const Made m = make_project("export_bad");
  const std::string glb = test::temp_path("export_bad.glb");
  const std::string missing = test::temp_path("export_missing.json");
  check_fails({missing, "-o", glb}, 1, missing);

  const std::string text = test::read_text(m.project);
  const std::string broken = test::temp_path("export_broken.json");
  std::ofstream(broken) << text.substr(0, text.size() / 2);
  check_fails({broken, "-o", glb}, 1, broken + ": not valid JSON");
  nlohmann::json j = nlohmann::json::parse(text);
  j["compositions"][0]["composition"]["segments"][0]["first"] = "zero";
  std::ofstream(broken, std::ios::trunc) << j.dump();
  check_fails({broken, "-o", glb}, 1, broken + ": /compositions/0/composition/segments/0/first");
  j = nlohmann::json::parse(text);
  j["version"] = 99;
  std::ofstream(broken, std::ios::trunc) << j.dump();
  check_fails({broken, "-o", glb}, 1, "newer");

  check_fails({m.project, "--composition", "duet", "-o", glb}, 1,
              "no composition named \"duet\" (compositions: solo)");
  // Two compositions: the name is needed.
  const test::CommandResult second =
      test::run_cli({"synth", m.ksa, "--seed", "2", "--name", "duet", "--project", m.project});
  REQUIRE(second.exit_code == 0);
  check_fails({m.project, "-o", glb}, 1, "give --composition NAME (compositions: solo, duet)");
  REQUIRE(test::run_cli({"export", m.project, "--composition", "duet", "-o", glb}).exit_code == 0);

  // A dance that does not fit the analysis (frames past the clip's end).
  j = nlohmann::json::parse(test::read_text(m.project));
  j["analysis"] = m.ksa;
  j["compositions"][0]["composition"]["segments"].back()["last"] = 999999;
  std::ofstream(broken, std::ios::trunc) << j.dump();
  check_fails({broken, "--composition", "solo", "-o", glb}, 1, "does not fit");

  // An analysis that is missing or not a cache.
  check_fails({m.project, "--composition", "solo", "-o", glb, "--library", missing}, 1, missing);
  const std::string bvh = test::test_data("good/two_joints.bvh");
  check_fails({m.project, "--composition", "solo", "-o", glb, "--library", bvh}, 1, bvh);
  for (const std::string& f : {m.project, m.glb, m.bvh, glb, broken}) fs::remove(f);
}
