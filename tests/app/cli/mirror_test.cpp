// kinesphere-cli analyze --mirror end to end on two CMU files: four clips, the copies after the
// clips, and synth and export on that cache, which rebuild the copies from their files.

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/motion/bvh.h"
#include "core/synthesis/composition.h"
#include "tests/app/cli/synth_fixtures.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

TEST_CASE(
    "analyze --mirror gives four clips of two CMU files, and synth and export use the copies") {
  KS_REQUIRE_CMU();
  const std::vector<std::string> files = {test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh")};
  const std::string ksa = test::temp_path("mirror_cmu.ksa");
  test::CommandResult r =
      test::run_cli({"analyze", files[0], files[1], "-o", ksa, "--mirror", "--json"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["clips"] == 4);
  CHECK(j["mirrored"] == 2);
  // 2752 and 4511 frames at 120 fps, read at 30, twice.
  CHECK(j["frames"] == 2 * ((2751 / 4 + 1) + (4510 / 4 + 1)));
  r = test::run_cli({"analyze", files[0], files[1], "-o", ksa, "--mirror"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("4 clips (2 mirrored), ") == 0);

  // The candidates join the clips and their copies both ways.
  const std::string csv = test::temp_path("mirror_cmu.csv");
  REQUIRE(test::run_cli({"candidates", ksa, "-o", csv}).exit_code == 0);
  const std::string table = test::read_text(csv);
  CHECK(test::contains(table, "\n" + files[0] + " (mirror),"));
  CHECK(test::contains(table, "," + files[1] + " (mirror),"));

  // A random walk soon takes a copy; its segments say so, and export bakes the project.
  const std::string json = test::temp_path("mirror_dance.json");
  const std::string project = test::temp_path("mirror_project.json");
  bool took_copy = false;
  for (int seed = 1; seed <= 5 && !took_copy; ++seed) {
    fs::remove(project);
    r = test::run_cli({"synth", ksa, "--policy", "random", "--transitions", "12", "--seed",
                       std::to_string(seed), "-o", json, "--project", project});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const nlohmann::json dance = nlohmann::json::parse(test::read_text(json));
    for (const nlohmann::json& s : dance["segments"]) {
      const int clip = s["clip"];
      const bool copy = clip >= 2;
      CHECK(s.value("mirror", false) == copy);
      CHECK(s["path"] == files[clip % 2]);
      if (copy) CHECK(s["name"] == fs::path(files[clip % 2]).stem().string() + " (mirror)");
      took_copy |= copy;
    }
  }
  CHECK(took_copy);
  const std::string bvh = test::temp_path("mirror_dance.bvh");
  r = test::run_cli({"export", project, "-o", bvh});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK_FALSE(test::contains(r.err, "warning"));  // the project keeps the mirror option
  Result<BvhData> baked = read_bvh(bvh);
  REQUIRE(baked.ok());
  const Composition c = test::composition_from_json(nlohmann::json::parse(test::read_text(json)));
  CHECK(baked->frame_count == c.frame_count());
  for (const std::string& f : {ksa, csv, json, project, bvh}) fs::remove(f);
}

TEST_CASE("analyze without --mirror prints what it printed before") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::temp_path("plain_cmu.ksa");
  const test::CommandResult r =
      test::run_cli({"analyze", test::cmu_bvh("01_01.bvh"), "-o", ksa, "--json"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["clips"] == 1);
  CHECK_FALSE(j.contains("mirrored"));
  fs::remove(ksa);
}
