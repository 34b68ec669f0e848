// kinesphere-cli analyze and candidates, end to end on the CMU files.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/cpu_isa.h"
#include "tests/test_support.h"

using namespace ks;

TEST_CASE("usage errors exit 2, unreadable libraries exit 1") {
  CHECK(test::run_cli({"analyze", KS_CMU_BVH}).exit_code == 2);  // no -o
  CHECK(test::run_cli({"analyze", KS_CMU_BVH, "-o", "x.ksa", "--threads", "0"}).exit_code == 2);
  CHECK(test::run_cli({"analyze", KS_CMU_BVH, "-o", "x.ksa", "--min-posture", "2"}).exit_code == 2);
  for (const char* k : {"-1", "4097", "2.5"}) {
    CAPTURE(k);
    CHECK(test::run_cli({"analyze", KS_CMU_BVH, "-o", "x.ksa", "--candidates-per-frame", k})
              .exit_code == 2);
  }
  const std::string out = test::temp_path("bad.ksa");
  test::CommandResult r = test::run_cli({"analyze", test::test_data("bad"), "-o", out});
  CHECK(r.exit_code == 1);
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK(test::run_cli({"candidates", "/no/such.ksa", "-o", out}).exit_code == 1);
  CHECK(
      test::run_cli({"candidates", test::test_data("good/two_joints.bvh"), "-o", out}).exit_code ==
      1);
}

TEST_CASE("analyze --json, then candidates: the table with posture and style columns") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::temp_path("cmu.ksa");
  const std::string csv = test::temp_path("cmu.csv");
  test::CommandResult r =
      test::run_cli({"analyze", KS_CMU_BVH, "-o", ksa, "--json", "--threads", "2"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["clips"] == 3);
  // 2752 and 4511 frames at 120 fps, 3070 at 100 fps, at 30 fps.
  CHECK(j["frames"] == (2751 / 4 + 1) + (4510 / 4 + 1) + (3069 * 3 / 10 + 1));
  for (const char* k : {"load", "posture", "lma", "total", "key", "save", "process"})
    CHECK(j["seconds"][k].is_number());
  // The process clock has 10 ms steps; everything measured inside it fits in it.
  const auto& sec = j["seconds"];
  CHECK(sec["process"].get<double>() + 0.02 >=
        sec["key"].get<double>() + sec["total"].get<double>() + sec["save"].get<double>());
  CHECK(j["peak_rss_mb"].get<double>() > 0);
  const int candidates = j["candidates"];
  CHECK(candidates > 0);

  REQUIRE(test::run_cli({"candidates", ksa, "-o", csv}).exit_code == 0);
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  CHECK(line == "src_clip,src_frame,dst_clip,dst_frame,posture,s_body,s_effort,s_shape,s_space");
  int rows = 0;
  while (std::getline(in, line)) {
    if (rows++ > 0) continue;
    // The first row: a CMU path, frames, and nine filled cells.
    CHECK(line.find(KS_CMU_BVH) == 0);
    CHECK(std::count(line.begin(), line.end(), ',') == 8);
    CHECK(line.find(",,") == std::string::npos);
  }
  CHECK(rows == candidates);
  std::filesystem::remove(ksa);
  std::filesystem::remove(csv);
}

TEST_CASE("analyze reads the library with --up and --joint-map, the candidates follow the map") {
  KS_REQUIRE_CMU();
  const std::string cmu = test::cmu_bvh("01_01.bvh");
  const std::string ksa = test::temp_path("map.ksa"), map = test::temp_path("map.json");
  CHECK(test::run_cli({"analyze", cmu, "-o", ksa, "--up", "x"}).exit_code == 2);
  test::CommandResult r = test::run_cli({"analyze", cmu, "-o", ksa, "--joint-map", map});
  CHECK(r.exit_code == 1);  // the map file does not exist yet
  CHECK(r.err.find(map) != std::string::npos);

  // The rules would take LeftHand as l_hand; the map moves it to the finger base, a joint
  // further along the arm, which changes the LMA measurements of the left hand.
  std::ofstream(map) << R"({"l_hand": "LeftFingerBase"})";
  r = test::run_cli({"analyze", cmu, "-o", ksa, "--json"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json plain = nlohmann::json::parse(r.out);
  const std::string plain_csv = test::temp_path("plain.csv"), mapped_csv = test::temp_path("m.csv");
  REQUIRE(test::run_cli({"candidates", ksa, "-o", plain_csv}).exit_code == 0);
  r = test::run_cli({"analyze", cmu, "-o", ksa, "--json", "--joint-map", map});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  REQUIRE(test::run_cli({"candidates", ksa, "-o", mapped_csv}).exit_code == 0);
  CHECK(test::read_text(mapped_csv) != test::read_text(plain_csv));

  // A map naming a joint the files do not have leaves no clip to analyse.
  std::ofstream(map) << R"({"l_hand": "NoSuchJoint"})";
  r = test::run_cli({"analyze", cmu, "-o", ksa, "--joint-map", map});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("NoSuchJoint") != std::string::npos);
  for (const std::string& f : {ksa, map, plain_csv, mapped_csv}) std::filesystem::remove(f);
}

TEST_CASE("analyze --json names the posture kernels that ran, and KS_ISA chooses or is refused") {
  KS_REQUIRE_CMU();
  const std::string clip = test::cmu_bvh("01_01.bvh");
  const std::string ksa = test::temp_path("isa.ksa");
  std::vector<std::string> best = {KS_CLI, "analyze", clip, "-o", ksa, "--json", "--no-style"};
  test::CommandResult r = test::run_program(best);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(nlohmann::json::parse(r.out)["kernels"]["posture"] == isa_name(best_supported_isa()));
  std::vector<std::string> forced = best;
  forced.insert(forced.begin(), {"env", "KS_ISA=baseline"});
  r = test::run_program(forced);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(nlohmann::json::parse(r.out)["kernels"]["posture"] == "baseline");
  forced[1] = "KS_ISA=sse9";
  r = test::run_program(forced);
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "kinesphere-cli: KS_ISA=sse9: unknown instruction set (baseline, avx2 or avx512)\n");
  std::filesystem::remove(ksa);
}

TEST_CASE("analyze --candidates-per-frame K keeps at most K candidates per source frame") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::temp_path("cmu_k2.ksa");
  const std::string csv = test::temp_path("cmu_k2.csv");
  test::CommandResult r = test::run_cli(
      {"analyze", KS_CMU_BVH, "-o", ksa, "--json", "--no-style", "--candidates-per-frame", "2"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["candidates_per_frame"] == 2);
  REQUIRE(test::run_cli({"candidates", ksa, "-o", csv}).exit_code == 0);
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::map<std::string, int> per_source;  // "clip,frame" -> rows
  int rows = 0, most = 0;
  while (std::getline(in, line)) {
    ++rows;
    const size_t second_comma = line.find(',', line.find(',') + 1);
    most = std::max(most, ++per_source[line.substr(0, second_comma)]);
  }
  CHECK(rows == j["candidates"]);
  CHECK(rows > 0);
  CHECK(most == 2);
  std::filesystem::remove(ksa);
  std::filesystem::remove(csv);
}
