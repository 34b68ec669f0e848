// kinesphere-cli analyze and candidates, end to end on the CMU files.

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/test_support.h"

using namespace ks;

TEST_CASE("usage errors exit 2, unreadable libraries exit 1") {
  CHECK(test::run_cli({"analyze", KS_CMU_BVH}).exit_code == 2);  // no -o
  CHECK(test::run_cli({"analyze", KS_CMU_BVH, "-o", "x.ksa", "--threads", "0"}).exit_code == 2);
  CHECK(test::run_cli({"analyze", KS_CMU_BVH, "-o", "x.ksa", "--min-posture", "2"}).exit_code == 2);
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
  for (const char* k : {"load", "posture", "lma", "total"}) CHECK(j["seconds"][k].is_number());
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
