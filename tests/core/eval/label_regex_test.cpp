// Tests of core/eval/label_regex: a label rule's std::regex within its bounds (pattern length and
// expansion, file name length, search steps), each bound met by a pattern that would overflow
// the stack or run for hours without it, and ECMAScript's own matches inside the bounds.

#include "core/eval/label_regex.h"

#include <doctest/doctest.h>

#include <chrono>

#include "core/eval/style_labels.h"
#include "tests/test_support.h"

namespace {

using ks::test::contains;

// The label `pattern` gives `name`, failing the test on an error.
std::string label_of(const std::string& pattern, const std::string& name) {
  ks::Result<std::regex> re = ks::compile_label_regex(pattern);
  REQUIRE_MESSAGE(re.ok(), re.error().message);
  ks::Result<std::optional<std::string>> label = ks::search_label(*re, pattern, name);
  REQUIRE_MESSAGE(label.ok(), label.error().message);
  return label->value_or("");
}

}  // namespace

TEST_CASE("label patterns keep ECMAScript's leftmost alternative and greedy repeats") {
  // ECMAScript takes the first alternative that matches, not the longest (POSIX would give
  // "ab"), and a greedy repeat as much as it can.
  CHECK(label_of("(a|ab)", "xabc") == "a");
  CHECK(label_of("(ab|a)", "xabc") == "ab");
  CHECK(label_of("_([a-z]+)", "dance_happy_01.bvh") == "happy");
  CHECK(label_of("_([a-z]+?)", "dance_happy_01.bvh") == "h");
  CHECK(label_of("^([0-9]{2})_", "05_01.bvh") == "05");
  CHECK(label_of("(x)?([0-9])", "7.bvh").empty());  // the first group did not take part
  CHECK(label_of("(q)", "05_01.bvh").empty());
}

TEST_CASE("a label pattern over 256 bytes or repeating over 4096 states is refused") {
  CHECK(ks::compile_label_regex("(" + std::string(254, 'a') + ")").ok());
  ks::Result<std::regex> re = ks::compile_label_regex("(" + std::string(255, 'a') + ")");
  REQUIRE_FALSE(re.ok());
  CHECK(re.error().message ==
        "labels: regular expression of 257 bytes, longer than the 256 accepted");
  // (a?){10000} is 11 bytes, but std::regex expands it to some 40000 states, and a search
  // through them recursed deeper than the stack.
  re = ks::compile_label_regex("(a?){10000}");
  REQUIRE_FALSE(re.ok());
  CHECK(re.error().message ==
        "labels: regular expression '(a?){10000}' repeats too much: its length times its {n,m} "
        "counts is over 4096");
  CHECK_FALSE(ks::compile_label_regex("((a?){20}){20}").ok());  // 14 * 20 * 20 = 5600
  CHECK(ks::compile_label_regex("((a?){15}){15}").ok());        // 14 * 15 * 15 = 3150
  CHECK_FALSE(ks::compile_label_regex("(a{500,})").ok());       // 9 * 501
  CHECK(ks::compile_label_regex("(a\\{300\\})").ok());          // an escaped brace is a letter
  CHECK(label_of("(a\\{300\\})", "a{300}.bvh") == "a{300}");
}

TEST_CASE("a file name over 255 bytes is not searched but named in the error") {
  const std::string longest(255, 'a');
  CHECK(label_of("(a+)", longest) == longest);
  ks::Result<std::regex> re = ks::compile_label_regex("(a+)");
  REQUIRE(re.ok());
  ks::Result<std::optional<std::string>> label = ks::search_label(*re, "(a+)", longest + "a");
  REQUIRE_FALSE(label.ok());
  CHECK(label.error().message == "labels: file name '" + std::string(40, 'a') +
                                     "...' is 256 bytes long, longer than the 255 a label rule "
                                     "is searched in");
}

TEST_CASE("an exponentially backtracking label pattern stops with an error, not a hang") {
  // (a|a)*c on 255 'a's tries 2^255 ways before failing; std::regex has no limit of its own.
  const auto start = std::chrono::steady_clock::now();
  ks::Result<ks::LabelRule> rule = ks::parse_label_spec("regex:(a|a)*c");
  REQUIRE(rule.ok());
  ks::Result<ks::ClipLabels> labels =
      ks::label_clips(*rule, {"/lib/ok_c.bvh", "/lib/" + std::string(255, 'a')});
  REQUIRE_FALSE(labels.ok());
  CHECK(contains(labels.error().message,
                 "labels: regular expression '(a|a)*c' takes more than "
                 "2000000 steps on the file name 'aaaa"));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
  // The same pattern on a short name is answered within the budget.
  CHECK(label_of("(a|a)*(c)", "aaaaaaaac") == "a");
}
