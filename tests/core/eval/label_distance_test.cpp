// Tests of core/eval/label_distance: the CSV matrix reader with every kind of bad table, the
// default 0/1 table, lookups by clip labels, and the shipped Table 3 (LMA_SPEC §10.1).

#include "core/eval/label_distance.h"

#include <doctest/doctest.h>

#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::contains;

std::string error_of(const std::string& text) {
  Result<LabelDistances> r = parse_label_distances(text, "d.csv");
  return r.ok() ? std::string("(accepted)") : r.error().message;
}

}  // namespace

TEST_CASE("malformed distance tables are errors naming file and line") {
  CHECK(contains(error_of(""), "d.csv: empty"));
  CHECK(contains(error_of("x\n"), "d.csv:1: the header row has no label"));
  CHECK(contains(error_of(",a,a\na,0,1\na,1,0\n"), "d.csv:1: label 'a' appears twice"));
  // Not square: two labels, one row.
  CHECK(contains(error_of(",a,b\na,0,1\n"), "not square: 2 labels in the header but 1 rows"));
  // Wrong column count on line 3.
  CHECK(contains(error_of(",a,b\na,0,1\nb,1\n"), "d.csv:3: expected 3 columns, found 2"));
  CHECK(contains(error_of(",a,b\na,0,x\nb,1,0\n"), "d.csv:2: 'x' is not a number"));
  CHECK(contains(error_of(",a,b\na,0,nan\nb,1,0\n"), "d.csv:2: 'nan' is not a number"));
  CHECK(contains(error_of(",a,b\na,0,-1\nb,-1,0\n"), "d.csv:2: negative distance"));
  CHECK(contains(error_of(",a,b\nb,0,1\na,1,0\n"), "d.csv:2: row label 'b' does not match"));
  CHECK(contains(error_of(",a,b\na,0.5,1\nb,1,0\n"), "d.csv:2: distance of 'a' to itself"));
  // Asymmetric, as the printed Table 3 is (Angry→Happy 0.07, Happy→Angry 0.51).
  CHECK(contains(error_of(",Angry,Happy\nAngry,0,0.07\n\nHappy,0.51,0\n"),
                 "d.csv:2: not symmetric: Angry-Happy is 0.07 but Happy-Angry is 0.51 (line 4)"));
  Result<LabelDistances> missing = read_label_distances("/no/such/d.csv");
  REQUIRE_FALSE(missing.ok());
  CHECK(contains(missing.error().message, "/no/such/d.csv"));
}

TEST_CASE("a good table: blank lines, CRLF, +numbers, case-insensitive lookups") {
  Result<LabelDistances> t =
      parse_label_distances("emotion,Sad,Happy\r\n\r\nSad,0,+0.67\r\nhappy,0.67,0\r\n", "d.csv");
  REQUIRE(t.ok());
  CHECK(t->labels == std::vector<std::string>{"Sad", "Happy"});
  CHECK(t->find("HAPPY") == 1);
  CHECK(t->find("angry") == -1);
  CHECK(t->at(0, 1) == doctest::Approx(0.67));
  // Clip labels in their own (sorted) order: happy, sad.
  Result<std::vector<double>> m = label_distance_matrix(*t, {"happy", "sad"});
  REQUIRE(m.ok());
  CHECK(*m == std::vector<double>{0.0, 0.67, 0.67, 0.0});
  Result<std::vector<double>> bad = label_distance_matrix(*t, {"happy", "angry"});
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message == "d.csv: no row for label 'angry'");
  CHECK(unused_table_labels(*t, {"sad"}) == std::vector<std::string>{"Happy"});
}

TEST_CASE("the default table is 0 for the same label and 1 otherwise") {
  const LabelDistances t = unit_label_distances({"a", "b", "c"});
  CHECK(t.distances == std::vector<double>{0, 1, 1, 1, 0, 1, 1, 1, 0});
  CHECK(t.source.empty());
}

TEST_CASE("the shipped emotion table is LMA_SPEC §10.1 (Table 3, corrected)") {
  Result<LabelDistances> t =
      read_label_distances(std::string(KS_SOURCE_DIR) + "/assets/emotion_distances.csv");
  REQUIRE_MESSAGE(t.ok(), t.error().message);
  const std::vector<std::string> order = {"Afraid", "Angry", "Excited", "Happy", "Relaxed", "Sad"};
  CHECK(t->labels == order);
  const double spec[6][6] = {
      {0.00, 0.08, 0.36, 0.44, 0.68, 0.45}, {0.08, 0.00, 0.43, 0.51, 0.69, 0.39},
      {0.36, 0.43, 0.00, 0.13, 0.58, 0.67}, {0.44, 0.51, 0.13, 0.00, 0.48, 0.67},
      {0.68, 0.69, 0.58, 0.48, 0.00, 0.54}, {0.45, 0.39, 0.67, 0.67, 0.54, 0.00}};
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < 6; ++b) {
      CHECK(t->at(a, b) == spec[a][b]);
      CHECK(t->at(a, b) == t->at(b, a));
    }
  }
  CHECK(t->at(t->find("angry"), t->find("happy")) == 0.51);  // C-40, not the printed 0.07
  CHECK(t->at(t->find("happy"), t->find("angry")) == 0.51);
}
