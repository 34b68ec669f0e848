// Tests of core/eval/style_labels: label rules from file names and from CSV tables, and every
// kind of bad input (bad or group-less regular expressions, missing files, malformed rows).

#include "core/eval/style_labels.h"

#include <doctest/doctest.h>

#include <fstream>

#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::contains;

}  // namespace

TEST_CASE("bad label specs are errors that say what is wrong") {
  ks::Result<ks::LabelRule> r = ks::parse_label_spec("regex:([a-z");
  REQUIRE_FALSE(r.ok());
  CHECK(contains(r.error().message, "bad regular expression"));
  r = ks::parse_label_spec("regex:dataset-1_[a-z]+_");
  REQUIRE_FALSE(r.ok());
  CHECK(contains(r.error().message, "no capture group"));
  CHECK_FALSE(ks::parse_label_spec("regex:").ok());
  CHECK_FALSE(ks::parse_label_spec("").ok());
  r = ks::parse_label_spec("/no/such/labels.csv");
  REQUIRE_FALSE(r.ok());
  CHECK(contains(r.error().message, "/no/such/labels.csv"));
}

TEST_CASE("malformed label CSVs name the file and line") {
  ks::Result<ks::LabelRule> r = ks::parse_label_csv("file,label\na.bvh,x\nb.bvh,y,z\n", "l.csv");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message == "l.csv:3: expected 2 columns (file,label), found 3");
  r = ks::parse_label_csv("a.bvh\n", "l.csv");
  REQUIRE_FALSE(r.ok());
  CHECK(contains(r.error().message, "l.csv:1: expected 2 columns"));
  r = ks::parse_label_csv("a.bvh,x\n\"b.bvh,y\n", "l.csv");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message == "l.csv:2: unterminated quote");
  r = ks::parse_label_csv("a.bvh,\n", "l.csv");
  REQUIRE_FALSE(r.ok());
  CHECK(contains(r.error().message, "l.csv:1: empty"));
  r = ks::parse_label_csv("file,label\n\n", "l.csv");
  REQUIRE_FALSE(r.ok());
  CHECK(contains(r.error().message, "no label rows"));
}

TEST_CASE("regex labels: the first capture group of the file name") {
  const std::vector<std::string> paths = {"/m/dataset-1_walk_happy_001.bvh",
                                          "/m/dataset-1_run_sad_002.bvh",
                                          "/m/dataset-1_walk_happy_003.bvh", "/m/other.bvh"};
  ks::Result<ks::LabelRule> rule = ks::parse_label_spec("regex:dataset-1_[^_]+_([^_]+)_");
  REQUIRE(rule.ok());
  ks::Result<ks::ClipLabels> l = ks::label_clips(*rule, paths);
  REQUIRE(l.ok());
  CHECK(l->names == std::vector<std::string>{"happy", "sad"});
  CHECK(l->clip_label == std::vector<int32_t>{0, 1, 0, -1});
  CHECK(l->label_clip_count == std::vector<int32_t>{2, 1});
  CHECK(l->unlabelled == std::vector<std::string>{"other.bvh"});
  CHECK(l->unmatched_entries.empty());
  // The folder is not searched: a group that would only match the path gives no label.
  rule = ks::parse_label_spec("regex:/(m)/");
  REQUIRE(rule.ok());
  l = ks::label_clips(*rule, paths);
  REQUIRE(l.ok());
  CHECK(l->names.empty());
  CHECK(l->unlabelled.size() == 4);
}

TEST_CASE("CSV labels match a clip by path, file name or file name without extension") {
  const std::string csv = test::temp_path("labels.csv");
  {
    std::ofstream out(csv);
    out << "file,label\r\n01_01.bvh,walk\r\n/cmu/01_03.bvh,walk\r\n\"Boxing_Toes\",box\r\n"
           "missing.bvh,walk\r\n";
  }
  ks::Result<ks::LabelRule> rule = ks::parse_label_spec(csv);
  REQUIRE(rule.ok());
  CHECK(rule->kind == ks::LabelRule::Kind::table);
  const std::vector<std::string> paths = {"/cmu/01_01.bvh", "/cmu/01_03.bvh",
                                          "/cmu/Boxing_Toes.bvh", "/cmu/extra.bvh"};
  ks::Result<ks::ClipLabels> l = ks::label_clips(*rule, paths);
  REQUIRE(l.ok());
  CHECK(l->names == std::vector<std::string>{"box", "walk"});
  CHECK(l->clip_label == std::vector<int32_t>{1, 1, 0, -1});
  CHECK(l->unmatched_entries == std::vector<std::string>{"missing.bvh"});
  CHECK(l->unlabelled == std::vector<std::string>{"extra.bvh"});
  std::filesystem::remove(csv);

  // Two rows giving one clip different labels are an error; agreeing rows are not.
  ks::Result<ks::LabelRule> twice = ks::parse_label_csv("01_01.bvh,walk\n01_01,run\n", "t.csv");
  REQUIRE(twice.ok());
  ks::Result<ks::ClipLabels> bad = ks::label_clips(*twice, paths);
  REQUIRE_FALSE(bad.ok());
  CHECK(contains(bad.error().message, "two labels"));
  ks::Result<ks::LabelRule> agree = ks::parse_label_csv("01_01.bvh,walk\n01_01,walk\n", "t.csv");
  REQUIRE(agree.ok());
  CHECK(ks::label_clips(*agree, paths).ok());
}

TEST_CASE("CSV lines split with RFC 4180 quotes") {
  ks::Result<std::vector<std::string>> c = ks::split_csv_line("\"a,b\",\"say \"\"hi\"\"\", c \r");
  REQUIRE(c.ok());
  CHECK(*c == std::vector<std::string>{"a,b", "say \"hi\"", "c"});
}
