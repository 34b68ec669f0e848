// Tests of core/eval/ab_study: the pairs' seeded order, the results file's rows read back and
// refused when wrong, and the Wilson score interval against values worked out by hand.

#include "core/eval/ab_study.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/read_file.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

std::string file_text(const std::string& path) {
  Result<std::string> text = read_file(path, 1 << 20);
  REQUIRE_MESSAGE(text.ok(), (text.ok() ? "" : text.error().message));
  return *text;
}

AbAnswer answer(int32_t pair, uint64_t seed, bool lma_left, AbChoice choice, double seconds) {
  AbAnswer a;
  a.pair.pair = pair;
  a.pair.seed = seed;
  a.pair.lma_left = lma_left;
  a.choice = choice;
  a.seconds = seconds;
  return a;
}

}  // namespace

TEST_CASE("ab pairs: the same study seed gives the same order, and each pair its own seed") {
  std::string first, again, other;
  for (int32_t k = 1; k <= 64; ++k) {
    const AbPair p = ab_pair(7, k);
    CHECK(p.pair == k);
    CHECK(p.seed == 7u + static_cast<uint64_t>(k) - 1u);
    first += p.lma_left ? 'L' : 'R';
    again += ab_pair(7, k).lma_left ? 'L' : 'R';
    other += ab_pair(8, k).lma_left ? 'L' : 'R';
  }
  CHECK(first == again);
  CHECK(first != other);
  // Pair 40 shows the same order whether or not the pairs before it were shown.
  CHECK(ab_pair(7, 40).lma_left == (first[39] == 'L'));
}

TEST_CASE("ab pairs: the LMA dance goes left in about half of many pairs") {
  // A fair coin over 2000 pairs: 1000 ± 3σ (σ = √(2000 / 4) ≈ 22.4) is 933 … 1067.
  int left = 0;
  for (int32_t k = 1; k <= 2000; ++k) left += ab_pair(1, k).lma_left;
  CHECK(left > 933);
  CHECK(left < 1067);
}

TEST_CASE("ab answers: the preferred method follows the side the chosen dance was on") {
  CHECK(std::string(preferred_method(answer(1, 1, true, AbChoice::left, 0))) == "lmamg");
  CHECK(std::string(preferred_method(answer(1, 1, true, AbChoice::right, 0))) == "mg");
  CHECK(std::string(preferred_method(answer(1, 1, false, AbChoice::left, 0))) == "mg");
  CHECK(std::string(preferred_method(answer(1, 1, false, AbChoice::right, 0))) == "lmamg");
  CHECK(std::string(preferred_method(answer(1, 1, false, AbChoice::cannot_tell, 0))) == "none");
}

TEST_CASE("ab csv: a row is written as the header says and read back") {
  CHECK(ab_csv_line(answer(3, 9, true, AbChoice::right, 12.4)) == "3,9,lmamg,mg,right,mg,12.40\n");
  const std::string text = std::string(ab_csv_header()) + "\r\n" +
                           ab_csv_line(answer(1, 5, false, AbChoice::right, 3.25)) + "\n" +
                           ab_csv_line(answer(2, 6, true, AbChoice::cannot_tell, 0.5));
  const Result<std::vector<AbAnswer>> rows = parse_ab_csv(text, "r.csv");
  REQUIRE_MESSAGE(rows.ok(), (rows.ok() ? "" : rows.error().message));
  REQUIRE(rows->size() == 2);
  const AbAnswer& a = (*rows)[0];
  CHECK(a.pair.pair == 1);
  CHECK(a.pair.seed == 5);
  CHECK_FALSE(a.pair.lma_left);
  CHECK(a.choice == AbChoice::right);
  CHECK(a.seconds == doctest::Approx(3.25));
  CHECK((*rows)[1].choice == AbChoice::cannot_tell);
  CHECK((*rows)[1].pair.lma_left);
}

TEST_CASE("ab csv: a wrong file or row is refused naming the file and line") {
  const std::string h = std::string(ab_csv_header()) + "\n";
  const struct {
    std::string text;
    std::string message;
  } cases[] = {
      {"pair,seed\n1,2\n", "r.csv:1: not an A/B results file"},
      {h + "1,2,lmamg,mg,left,lmamg\n", "r.csv:2: expected 7 fields"},
      {h + "0,2,lmamg,mg,left,lmamg,1\n", "r.csv:2: pair:"},
      {h + "1,x,lmamg,mg,left,lmamg,1\n", "r.csv:2: seed:"},
      {h + "1,2,mg,mg,left,mg,1\n", "r.csv:2: left,right:"},
      {h + "1,2,mg,lmamg,up,mg,1\n", "r.csv:2: choice:"},
      {h + "\n1,2,mg,lmamg,left,lmamg,1\n", "r.csv:3: preferred:"},
      {h + "1,2,mg,lmamg,left,mg,-1\n", "r.csv:2: seconds:"},
  };
  for (const auto& c : cases) {
    const Result<std::vector<AbAnswer>> rows = parse_ab_csv(c.text, "r.csv");
    REQUIRE_FALSE(rows.ok());
    CHECK_MESSAGE(rows.error().message.rfind(c.message, 0) == 0, rows.error().message);
  }
  CHECK(parse_ab_csv("", "r.csv")->empty());
}

TEST_CASE("ab csv: answers are appended to a new file and to one with rows") {
  const std::string path = test::temp_path("ab_append.csv");
  std::filesystem::remove(path);
  REQUIRE(append_ab_answer(path, answer(1, 4, true, AbChoice::left, 2.0)).ok());
  REQUIRE(append_ab_answer(path, answer(2, 5, false, AbChoice::left, 4.0)).ok());
  CHECK(file_text(path) ==
        "pair,seed,left,right,choice,preferred,seconds\n"
        "1,4,lmamg,mg,left,lmamg,2.00\n"
        "2,5,mg,lmamg,left,mg,4.00\n");
  // A file that is not a results file is left as it was.
  { std::ofstream(path) << "name,notes\n"; }
  const Status s = append_ab_answer(path, answer(3, 6, true, AbChoice::left, 1.0));
  REQUIRE_FALSE(s.ok());
  CHECK(test::contains(s.error().message, "not an A/B results file"));
  CHECK(file_text(path) == "name,notes\n");
  std::filesystem::remove(path);
}

TEST_CASE("wilson interval: 27 of 40, the paper's 67.5 %, by hand") {
  // n = 40, p = 0.675, z = 1.959964, z² = 3.841459: denominator 1 + z²/n = 1.0960365,
  // centre (0.675 + 0.0480182) / 1.0960365 = 0.659666, half-width
  // 1.959964 × √(0.675 × 0.325 / 40 + 3.841459 / 6400) / 1.0960365
  // = 1.959964 × √0.0060846 / 1.0960365 = 0.139489: [0.520177, 0.799155].
  const WilsonShare w = wilson_share(27, 40);
  CHECK(w.share == doctest::Approx(0.675));
  CHECK(w.low == doctest::Approx(0.520177).epsilon(1e-5));
  CHECK(w.high == doctest::Approx(0.799155).epsilon(1e-5));
}

TEST_CASE("wilson interval: none and all of 10 keep inside 0 and 1") {
  // count 0: low 0, high z² / (n + z²) = 3.841459 / 13.841459 = 0.277533; count n mirrors it.
  const WilsonShare none = wilson_share(0, 10);
  CHECK(none.low == doctest::Approx(0.0));
  CHECK(none.high == doctest::Approx(0.277533).epsilon(1e-5));
  const WilsonShare all = wilson_share(10, 10);
  CHECK(all.low == doctest::Approx(1.0 - 0.277533).epsilon(1e-5));
  CHECK(all.high == doctest::Approx(1.0));
  const WilsonShare empty = wilson_share(0, 0);
  CHECK(empty.low == 0.0);
  CHECK(empty.high == 1.0);
}

TEST_CASE("ab summary: shares of all answers, left picks and mean time") {
  // 3 answers: LMA MG (left), MG (left), can't tell; times 2, 4, 6 s: mean 4 s.
  const AbSummary s = summarize_ab({answer(1, 1, true, AbChoice::left, 2.0),
                                    answer(2, 2, false, AbChoice::left, 4.0),
                                    answer(3, 3, false, AbChoice::cannot_tell, 6.0)});
  CHECK(s.lmamg.count == 1);
  CHECK(s.mg.count == 1);
  CHECK(s.cannot_tell.count == 1);
  CHECK(s.lmamg.total == 3);
  CHECK(s.lmamg.share == doctest::Approx(1.0 / 3.0));
  CHECK(s.left == 2);
  CHECK(s.mean_seconds == doctest::Approx(4.0));
}
