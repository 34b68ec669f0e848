// BVH reading: accepted variants, the bad-input corpus (tests/data/bad) and real files.

#include <doctest/doctest.h>

#include <filesystem>

#include "core/motion/bvh.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

const char* kTwoJoints =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Chest\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 5 0\n    }\n  }\n}\n"
    "MOTION\nFrames: 2\nFrame Time: 0.0333333\n"
    "0 90 0 0 0 0 0 0 0\n1 90 0 10 0 0 0 0 30\n";

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

// True when the message reads "<path>:<digits>: ...".
bool has_line_number(const std::string& m, const std::string& path) {
  size_t i = path.size();
  if (m.compare(0, i, path) != 0 || i >= m.size() || m[i] != ':') return false;
  size_t digits = 0;
  while (++i < m.size() && std::isdigit(static_cast<unsigned char>(m[i]))) ++digits;
  return digits > 0 && m.compare(i, 2, ": ") == 0;
}

}  // namespace

TEST_CASE("rejects every file of the bad-input corpus with file and line") {
  int checked = 0;
  for (const std::string& path : test::bad_bvh_files()) {
    CAPTURE(path);
    Result<BvhData> r = read_bvh(path);
    REQUIRE_FALSE(r.ok());
    const std::string& m = r.error().message;
    CHECK(m.rfind(path, 0) == 0);              // starts with the file name
    CHECK(m.find('\n') == std::string::npos);  // one line
    const std::string name = std::filesystem::path(path).filename().string();
    const bool empty =
        name.find("empty") != std::string::npos || name.find("whitespace") != std::string::npos;
    if (!empty) CHECK(has_line_number(m, path));
    ++checked;
  }
  CHECK(checked >= 20);
}

TEST_CASE("parses a small file exactly") {
  Result<BvhData> r = parse_bvh(kTwoJoints, "two.bvh");
  REQUIRE(r.ok());
  const BvhData& d = *r;
  REQUIRE(d.skeleton.joints.size() == 2);
  CHECK(d.skeleton.joints[0].name == "Hips");
  CHECK(d.skeleton.joints[1].parent == 0);
  CHECK(d.skeleton.joints[1].offset == Vec3(0, 10, 0));
  REQUIRE(d.skeleton.joints[1].end_site);
  CHECK(*d.skeleton.joints[1].end_site == Vec3(0, 5, 0));
  CHECK(d.skeleton.channel_count() == 9);
  CHECK(d.frame_count == 2);
  CHECK(d.fps() == 30.0);
  REQUIRE(d.values.size() == 18);
  CHECK(d.values[9] == 1.0);
  CHECK(d.values[17] == 30.0);
  CHECK(d.warnings.empty());
}

TEST_CASE("accepts CRLF, tabs, repeated spaces, a byte order mark and case variants") {
  std::string text = replace_all(kTwoJoints, "\n", "\r\n");
  text = replace_all(text, "  ", "\t \t");
  text = "\xEF\xBB\xBF" + replace_all(text, "End Site", "End  site");
  text = replace_all(text, "Xrotation", "XROTATION");
  Result<BvhData> r = parse_bvh(text, "crlf.bvh");
  REQUIRE(r.ok());
  CHECK(r->frame_count == 2);
  CHECK(r->values[17] == 30.0);
  CHECK(r->skeleton.joints[1].end_site.has_value());
}

TEST_CASE("accepts position-only and partial channel sets on any joint") {
  std::string text = replace_all(kTwoJoints, "CHANNELS 3 Zrotation Xrotation Yrotation",
                                 "CHANNELS 2 Yposition Xrotation");
  text = replace_all(text, "0 90 0 0 0 0 0 0 0\n1 90 0 10 0 0 0 0 30\n",
                     "0 90 0 0 0 0 7 1\n1 90 0 10 0 0 8 2\n");
  Result<BvhData> r = parse_bvh(text, "partial.bvh");
  REQUIRE(r.ok());
  CHECK(r->skeleton.channel_count() == 8);
  CHECK(r->values[14] == 8.0);
}

TEST_CASE("uses the data when the header frame count disagrees, with a warning") {
  std::string more = replace_all(kTwoJoints, "Frames: 2", "Frames: 5");
  Result<BvhData> r = parse_bvh(more, "more.bvh");
  REQUIRE(r.ok());
  CHECK(r->frame_count == 2);
  CHECK(r->declared_frames == 5);
  REQUIRE(r->warnings.size() == 1);
  CHECK(r->warnings[0].find("more.bvh") == 0);

  std::string fewer = replace_all(kTwoJoints, "Frames: 2", "Frames: 1");
  Result<BvhData> f = parse_bvh(fewer + "\n\n", "fewer.bvh");
  REQUIRE(f.ok());
  CHECK(f->frame_count == 2);
  CHECK(f->warnings.size() == 1);
}

TEST_CASE("a value-count error names the data line") {
  std::string text = replace_all(kTwoJoints, "1 90 0 10 0 0 0 0 30", "1 90 0 10");
  Result<BvhData> r = parse_bvh(text, "short.bvh");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message == "short.bvh:20: expected 9 values, found 4");
}

TEST_CASE("joint and frame limits are enforced") {
  BvhLimits tight;
  tight.max_joints = 1;
  CHECK_FALSE(parse_bvh(kTwoJoints, "x.bvh", tight).ok());
  tight = BvhLimits{};
  tight.max_frames = 1;
  CHECK_FALSE(parse_bvh(kTwoJoints, "x.bvh", tight).ok());
  tight = BvhLimits{};
  tight.max_depth = 1;
  CHECK_FALSE(parse_bvh(kTwoJoints, "x.bvh", tight).ok());
  tight = BvhLimits{};
  tight.max_file_bytes = 100;
  const std::string good = test::test_data("good/two_joints.bvh");
  CHECK(read_bvh(good).ok());
  Result<BvhData> big = read_bvh(good, tight);
  REQUIRE_FALSE(big.ok());
  CHECK(big.error().message.find("larger than the limit") != std::string::npos);
  Result<BvhData> folder = read_bvh(test::test_data("good"));
  REQUIRE_FALSE(folder.ok());
  CHECK(folder.error().message.find("folder") != std::string::npos);
}

TEST_CASE("reads the real files: Bandai (6 channels everywhere, ZXY) and CMU") {
  const std::string bandai = test::shared_mocap("bandai1/data/dataset-1_walk_normal_001.bvh");
  if (test::exists(bandai)) {
    Result<BvhData> r = read_bvh(bandai);
    REQUIRE(r.ok());
    CHECK(r->skeleton.joints.size() == 22);
    CHECK(r->skeleton.channel_count() == 132);
    for (const Joint& j : r->skeleton.joints) CHECK(j.channels.size() == 6);
    CHECK(r->fps() == 30.0);
  } else {
    MESSAGE("skipped Bandai part: " << bandai << " is absent");
  }
  const std::string boxing = test::cmu_bvh("Boxing_Toes.bvh");
  KS_REQUIRE_DATA(boxing);
  Result<BvhData> b = read_bvh(boxing);
  REQUIRE(b.ok());
  CHECK(b->declared_frames == 3069);
  CHECK(b->frame_count == 3070);
  CHECK(b->warnings.size() == 1);
  CHECK(b->fps() == 100.0);
  Result<BvhData> c = read_bvh(test::cmu_bvh("01_01.bvh"));
  REQUIRE(c.ok());
  CHECK(c->skeleton.joints.size() == 31);
  CHECK(c->fps() == 120.0);
}
