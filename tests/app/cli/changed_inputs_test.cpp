// kinesphere-cli on a project whose inputs changed after the analysis — a BVH edited, deleted,
// or its library folder renamed — and on hostile projects: a path whose ".." leads out of the
// project's folder (read, with a warning), absurd numbers, a dance naming clips the analysis does
// not hold, a plan or option asking for 10⁹ transitions. Each refusal is one line naming the
// file and the field or input.

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/cli/synth_fixtures.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

// A project folder: data/a.bvh and data/b.bvh (copies of two CMU clips), their analysis lib.ksa
// (absolute inputs) and p.json holding the dance "solo", made by synth.
struct ProjectFolder {
  fs::path dir;
  std::string clip, ksa, project, glb;
};

ProjectFolder project_folder(const std::string& name) {
  ProjectFolder f;
  f.dir = test::fresh_folder(name);
  fs::create_directories(f.dir / "data");
  f.clip = (f.dir / "data" / "a.bvh").string();
  fs::copy_file(test::cmu_bvh("01_01.bvh"), f.clip);
  fs::copy_file(test::cmu_bvh("01_03.bvh"), f.dir / "data" / "b.bvh");
  f.ksa = (f.dir / "lib.ksa").string();
  f.project = (f.dir / "p.json").string();
  f.glb = (f.dir / "d.glb").string();
  REQUIRE(test::run_cli({"analyze", f.clip, (f.dir / "data" / "b.bvh").string(), "-o", f.ksa})
              .exit_code == 0);
  const test::CommandResult r = test::run_cli({"synth", f.ksa, "--transitions", "6", "--seed", "3",
                                               "--name", "solo", "--project", f.project});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return f;
}

// Checks that `args` exit 1 with the one line `message` on stderr.
void check_refused_with(const std::vector<std::string>& args, const std::string& message) {
  const test::CommandResult r = test::run_cli(args);
  CHECK(r.exit_code == 1);
  CHECK(r.err == message + "\n");
}

// The project's JSON with `edit` applied, written back.
template <class Edit>
void edit_project(const std::string& path, Edit&& edit) {
  nlohmann::json j = nlohmann::json::parse(test::read_text(path));
  edit(j);
  std::ofstream(path, std::ios::trunc) << j.dump(2);
}

}  // namespace

TEST_CASE("changed-inputs: an edited, deleted or renamed input makes export and synth say stale") {
  KS_REQUIRE_CMU();
  const ProjectFolder f = project_folder("changed_inputs");
  const std::vector<std::string> exporting = {"export", f.project, "-o", f.glb};
  REQUIRE(test::run_cli(exporting).exit_code == 0);
  const std::string stale = f.ksa +
                            ": stale analysis: its BVH files or folders changed since it was "
                            "made (run analyze again)";
  const std::string original = test::read_text(f.clip);
  std::ofstream(f.clip, std::ios::app) << "\n";  // still a valid BVH, other bytes
  check_refused_with(exporting, stale);
  check_refused_with({"synth", f.ksa, "-o", (f.dir / "d.json").string()}, stale);
  std::ofstream(f.clip, std::ios::trunc) << original;  // the same bytes: fresh again
  REQUIRE(test::run_cli(exporting).exit_code == 0);

  const std::string gone =
      stale + "; its input " + f.clip + " is gone (moved, renamed or deleted?)";
  fs::rename(f.clip, f.dir / "a.bvh");
  check_refused_with(exporting, gone);
  fs::rename(f.dir / "a.bvh", f.clip);
  // The library folder renamed: the project's paths (relative, data/...) and the analysis's
  // (absolute) both miss it.
  fs::rename(f.dir / "data", f.dir / "takes");
  check_refused_with(exporting, gone);
  CHECK(test::files_besides(f.dir, {"takes", "lib.ksa", "p.json", "d.glb"}).empty());
  fs::remove_all(f.dir);
}

TEST_CASE("hostile-project: a path leading out of the project's folder is read, with a warning") {
  KS_REQUIRE_CMU();
  const ProjectFolder f = project_folder("hostile_outside");
  fs::create_directories(f.dir / "inner");
  const std::string inner = (f.dir / "inner" / "p.json").string();
  fs::copy_file(f.project, inner);
  edit_project(inner, [](nlohmann::json& j) {
    j["library"] = {"../data/a.bvh", "../data/b.bvh"};
    j["analysis"] = "../lib.ksa";
  });
  const test::CommandResult r = test::run_cli({"export", inner, "-o", f.glb});
  CHECK(r.exit_code == 0);
  const std::string out_of = " leads out of the project's folder, to ";
  CHECK(r.err == "warning: " + inner + ": /library/0: ../data/a.bvh" + out_of + f.clip + "\n" +
                     "warning: " + inner + ": /library/1: ../data/b.bvh" + out_of +
                     (f.dir / "data" / "b.bvh").string() + "\n" + "warning: " + inner +
                     ": /analysis: ../lib.ksa" + out_of + f.ksa + "\n");
  CHECK(test::exists(f.glb));
  fs::remove_all(f.dir);
}

TEST_CASE("hostile-project: absurd numbers and clips the analysis lacks are refused by name") {
  KS_REQUIRE_CMU();
  const ProjectFolder f = project_folder("hostile_numbers");
  const std::string original = test::read_text(f.project);
  const std::vector<std::string> exporting = {"export", f.project, "-o", f.glb};
  edit_project(f.project, [](nlohmann::json& j) { j["graph"]["t_mg"] = 1e300; });
  check_refused_with(exporting,
                     f.project + ": /graph/t_mg: expected a number in [0, 1], got 1e+300");
  std::ofstream(f.project, std::ios::trunc) << original;
  edit_project(f.project, [](nlohmann::json& j) { j["blend"]["window"] = -8; });
  check_refused_with(exporting,
                     f.project + ": /blend/window: expected an integer in [1, 60], got -8");

  // A dance starting in clip 7 of an analysis of two clips.
  std::ofstream(f.project, std::ios::trunc) << original;
  edit_project(f.project, [](nlohmann::json& j) {
    nlohmann::json& c = j["compositions"][0]["composition"];
    c["segments"][0]["clip"] = 7;
    c["transitions"][0]["src_clip"] = 7;
  });
  check_refused_with(exporting, f.project + ": composition \"solo\" does not fit " + f.ksa +
                                    ": composition: segment 0 names clip 7, but there are 2 clips");
  CHECK(!test::exists(f.glb));

  // 10⁹ transitions, from a plan or the command line.
  const std::string plan = (f.dir / "plan.json").string();
  std::ofstream(plan) << R"({"transitions": 1000000000})";
  const std::string out = (f.dir / "d.json").string();
  check_refused_with({"synth", f.ksa, "--plan", plan, "-o", out},
                     plan +
                         ": /transitions: a dance has at most 1000000 transitions, got "
                         "1000000000");
  const test::CommandResult r =
      test::run_cli({"synth", f.ksa, "--transitions", "1000000000", "-o", out});
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "kinesphere-cli synth: --transitions expects an integer 0 to 1000000, got "
        "'1000000000'\n");
  CHECK(!test::exists(out));
  fs::remove_all(f.dir);
}
