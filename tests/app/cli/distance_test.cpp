// kinesphere-cli distance: usage and input errors, and the CSV on the CMU files checked against
// the double-precision reference and against the alignment convention itself.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/analysis/posture_distance.h"
#include "core/motion/clip_loader.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::temp_path;
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) out.push_back(line);
  return out;
}

std::vector<double> numbers(const std::string& line) {
  std::vector<double> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(std::stod(cell));
  return out;
}

CanonicalMotion load_canonical(const std::string& path) {
  auto loaded = load_clip(path);
  REQUIRE(loaded.ok());
  return canonical_motion(loaded->clip, loaded->map);
}

}  // namespace

TEST_CASE("distance: usage errors exit 2, unreadable or short inputs exit 1 naming the file") {
  CHECK(test::run_cli({"distance"}).exit_code == 2);
  CHECK(test::run_cli({"distance", "a.bvh", "b.bvh"}).exit_code == 2);        // no -o
  CHECK(test::run_cli({"distance", "a.bvh", "-o", "x.csv"}).exit_code == 2);  // one input
  CHECK(test::run_cli({"distance", "a.bvh", "b.bvh", "-o"}).exit_code == 2);
  CHECK(test::run_cli({"distance", "a.bvh", "b.bvh", "--bogus", "-o", "x.csv"}).exit_code == 2);

  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(cmu);
  const std::string missing = temp_path("missing.bvh");
  const std::string out = temp_path("out.csv");
  test::CommandResult r = test::run_cli({"distance", cmu, missing, "-o", out});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(missing) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(test::exists(out));

  // 100 frames at 120 fps are 25 frames at 30 fps: no full 35-frame window.
  std::string text = test::read_text(cmu);
  const size_t motion = text.find("MOTION");
  REQUIRE(motion != std::string::npos);
  std::stringstream in(text.substr(motion));
  std::string short_text = text.substr(0, motion) + "MOTION\nFrames: 100\n";
  std::string line;
  std::getline(in, line);  // MOTION
  std::getline(in, line);  // Frames:
  std::getline(in, line);  // Frame Time:
  short_text += line + "\n";
  for (int f = 0; f < 100 && std::getline(in, line); ++f) short_text += line + "\n";
  const std::string short_path = temp_path("short.bvh");
  std::ofstream(short_path, std::ios::binary) << short_text;
  r = test::run_cli({"distance", short_path, cmu, "-o", out});
  CHECK(r.exit_code == 1);
  CHECK(r.err.rfind(short_path, 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(test::exists(out));
  std::filesystem::remove(short_path);
}

TEST_CASE(
    "distance: every window pair of two CMU clips, matching the reference and the convention") {
  const std::string a_path = test::cmu_bvh("01_01.bvh");
  const std::string b_path = test::cmu_bvh("01_03.bvh");
  KS_REQUIRE_DATA(a_path);
  KS_REQUIRE_DATA(b_path);
  const std::string out = temp_path("cmu.csv");
  const test::CommandResult r = test::run_cli({"distance", a_path, b_path, "-o", out});
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> lines = lines_of(test::read_text(out));
  std::filesystem::remove(out);

  const CanonicalMotion a = load_canonical(a_path);
  const CanonicalMotion b = load_canonical(b_path);
  // 2752 and 4511 frames at 120 fps are 688 and 1128 frames at 30 fps.
  CHECK(a.frame_count == 688);
  CHECK(b.frame_count == 1128);
  const int rows = anchor_count(a.frame_count), cols = anchor_count(b.frame_count);
  REQUIRE(lines.size() == static_cast<size_t>(rows) * cols + 1);
  CHECK(lines[0] == "i,j,d,theta,x0,z0");
  const std::vector<double> first = numbers(lines[1]);
  const std::vector<double> last = numbers(lines.back());
  CHECK(first[0] == 17);
  CHECK(first[1] == 17);
  CHECK(last[0] == a.frame_count - 18);
  CHECK(last[1] == b.frame_count - 18);

  for (auto [i, j] :
       {std::pair{17, 17}, std::pair{300, 900}, std::pair{669, 17}, std::pair{123, 1109}}) {
    CAPTURE(i);
    CAPTURE(j);
    const std::vector<double> row =
        numbers(lines[1 + static_cast<size_t>(i - 17) * cols + (j - 17)]);
    REQUIRE(row.size() == 6);
    CHECK(row[0] == i);
    CHECK(row[1] == j);
    const auto w = window_distance(a, i, b, j);
    REQUIRE(w.ok());
    CHECK(row[2] == doctest::Approx(w->distance).epsilon(1e-12));
    CHECK(row[3] == doctest::Approx(w->theta).epsilon(1e-12));
    // R_y(theta)·p_B + (x0, 0, z0) ≈ p_A, with the residual equal to d.
    WindowAlignment t;
    t.theta = row[3];
    t.x0 = row[4];
    t.z0 = row[5];
    double residual = 0.0;
    const auto pa = window_points(a, i);
    const auto pb = window_points(b, j);
    for (size_t k = 0; k < pa.size(); ++k)
      residual += (pa[k] - apply_alignment(t, pb[k])).squaredNorm();
    CHECK(residual == doctest::Approx(row[2]).epsilon(1e-9));
    CHECK(row[2] > 0.0);
  }
}

TEST_CASE("distance: a matrix too large to hold is refused up front with the pair count") {
  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_CMU();
  // 01_01 declared at 10 fps instead of 120: its 2752 frames become 3 · 2751 + 1 = 8254 at
  // 30 fps, so 8254 − 34 = 8220 anchors and 8220² = 67,568,400 pairs, above the 20 M written.
  std::string text = test::read_text(cmu);
  const size_t at = text.find("Frame Time:");
  REQUIRE(at != std::string::npos);
  text.replace(at, text.find('\n', at) - at, "Frame Time: 0.1");
  const std::string slow = temp_path("slow.bvh"), out = temp_path("big.csv");
  std::ofstream(slow) << text;
  const test::CommandResult r = test::run_cli({"distance", slow, slow, "-o", out});
  CHECK(r.exit_code == 1);
  INFO(r.err);
  CHECK(r.err.find("67568400 window pairs") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(slow);
}
