// kinesphere-cli features: usage, errors naming the file, and the CSV of a generated walk whose
// numbers are known from LMA_SPEC 11.2.

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/app/cli/cli_text.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::split;

std::vector<std::string> lines(const std::string& text) {
  return split(text, '\n');
}

// A humanoid in centimetres whose root walks along +x at 1 m/s for `frames` frames at 30 fps.
std::string walking_bvh(int frames) {
  std::string h =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
      "Xrotation Yrotation\n";
  auto joint = [](const std::string& name, double x, double y, double z) {
    std::ostringstream s;
    s << "JOINT " << name << "\n{\n OFFSET " << x << " " << y << " " << z
      << "\n CHANNELS 3 Zrotation Xrotation Yrotation\n";
    return s.str();
  };
  auto end = [](double x, double y, double z) {
    std::ostringstream s;
    s << "End Site\n{\n OFFSET " << x << " " << y << " " << z << "\n}\n";
    return s.str();
  };
  h += joint("Spine", 0, 10, 0) + joint("Chest", 0, 20, 0);
  h += joint("Neck", 0, 20, 0) + joint("Head", 0, 10, 0) + end(0, 10, 0) + "}\n}\n";
  for (const char* side : {"Left", "Right"}) {
    const double s = std::string(side) == "Left" ? 1.0 : -1.0;
    h += joint(std::string(side) + "Shoulder", 5 * s, 15, 0) +
         joint(std::string(side) + "Arm", 10 * s, 0, 0) +
         joint(std::string(side) + "ForeArm", 25 * s, 0, 0) +
         joint(std::string(side) + "Hand", 25 * s, 0, 0) + end(5 * s, 0, 0) + "}\n}\n}\n}\n";
  }
  h += "}\n}\n";  // Chest, Spine
  for (const char* side : {"Left", "Right"}) {
    const double s = std::string(side) == "Left" ? 1.0 : -1.0;
    h += joint(std::string(side) + "UpLeg", 10 * s, -5, 0) +
         joint(std::string(side) + "Leg", 0, -45, 0) +
         joint(std::string(side) + "Foot", 0, -42, 0) + end(0, -5, 10) + "}\n}\n}\n";
  }
  h += "}\nMOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.0333333333333\n";
  for (int t = 0; t < frames; ++t) {
    std::ostringstream row;
    row.precision(12);
    row << 100.0 * t / 30.0 << " 97 0";
    for (int c = 3; c < 60; ++c) row << " 0";
    h += row.str() + "\n";
  }
  return h;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("ks_features_" + std::to_string(::getpid()) + "_" + name))
                               .string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("features: usage errors exit 2") {
  CHECK(test::run_cli({"features"}).exit_code == 2);
  CHECK(test::run_cli({"features", "a.bvh"}).exit_code == 2);
  CHECK(test::run_cli({"features", "a.bvh", "b.bvh", "-o", "x.csv"}).exit_code == 2);
  CHECK(test::run_cli({"features", "--bogus", "a.bvh", "-o", "x.csv"}).exit_code == 2);
  CHECK(test::run_cli({"features", "a.bvh", "-o"}).exit_code == 2);
}

TEST_CASE("bad files: exit 1 and one line on stderr naming the file") {
  const std::string out = write_temp("unused.csv", "");
  std::vector<std::string> files = {"/nonexistent/clip.bvh",
                                    write_temp("short.bvh", walking_bvh(20))};
  if (test::exists(test::test_data("bad/nan_value.bvh")))
    files.push_back(test::test_data("bad/nan_value.bvh"));
  for (const std::string& path : files) {
    CAPTURE(path);
    test::CommandResult r = test::run_cli({"features", path, "-o", out});
    CHECK(r.exit_code == 1);
    CHECK(r.err.find(path) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  std::filesystem::remove(files[1]);
  std::filesystem::remove(out);
}

TEST_CASE("a 1 m/s walk: header, one row per valid anchor, LMA_SPEC 11.2 numbers") {
  const std::string bvh = write_temp("walk.bvh", walking_bvh(40));
  const std::string csv = write_temp("walk.csv", "");
  test::CommandResult r = test::run_cli({"features", bvh, "-o", csv});
  REQUIRE(r.exit_code == 0);
  const auto rows = lines(test::read_text(csv));
  REQUIRE(rows.size() == 1 + 6);  // 40 - 34 valid anchors
  const auto header = split(rows[0], ',');
  REQUIRE(header.size() == 115);
  CHECK(header[0] == "frame");
  CHECK(header[1] == "phi1");
  CHECK(header[114] == "phi114");
  for (int r = 0; r < 6; ++r) {
    const auto cells = split(rows[1 + r], ',');
    REQUIRE(cells.size() == 115);
    CHECK(std::stoi(cells[0]) == 17 + r);
    CHECK(std::stod(cells[54]) == doctest::Approx(1.0));           // pelvis speed max
    CHECK(std::stod(cells[108]) == doctest::Approx(34.0 / 30.0));  // total distance
    CHECK(std::stod(cells[111]) == doctest::Approx(17.0 / 30.0));  // f29 max
    CHECK(std::stod(cells[114]) == doctest::Approx(0.291429).epsilon(1e-5));
    CHECK(std::stod(cells[53]) == 0.0);                        // no deceleration peak
    CHECK(std::stod(cells[49]) == doctest::Approx(M_PI / 2));  // facing +z, walking +x
  }
  std::filesystem::remove(bvh);
  std::filesystem::remove(csv);
}

TEST_CASE("a Bandai clip: every row finite, rows = frames - 34") {
  const std::string path = test::shared_mocap("bandai1/data/dataset-1_walk_normal_001.bvh");
  KS_REQUIRE_DATA(path);
  const std::string csv = write_temp("bandai.csv", "");
  test::CommandResult r = test::run_cli({"features", path, "-o", csv});
  REQUIRE(r.exit_code == 0);
  const auto rows = lines(test::read_text(csv));
  test::CommandResult info = test::run_cli({"info", "--json", path});
  REQUIRE(info.exit_code == 0);
  // Bandai clips are 30 fps already, so the file's frames are the analysed frames.
  const int frames = nlohmann::json::parse(info.out)["files"][0]["frames"];
  CHECK(frames == 195);
  CHECK(rows.size() == 1 + static_cast<size_t>(frames - 34));
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto cells = split(rows[i], ',');
    REQUIRE(cells.size() == 115);
    for (const std::string& c : cells) CHECK(std::isfinite(std::stod(c)));
  }
  std::filesystem::remove(csv);
}
