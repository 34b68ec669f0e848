// Project files made to mislead or break the reader: relative paths whose ".." lead out of the
// project's folder (read, but listed for the user), absurd numbers (huge, negative, overflowing,
// NaN and infinities written as words), each refused with the file and the field named.

#include <doctest/doctest.h>

#include <string>

#include "core/io/project_file.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

const std::string kFile = "/home/ann/dances/proj.json";

// The error of parsing `text` as the project kFile.
std::string refusal(const std::string& text) {
  Result<Project> r = parse_project(text, kFile);
  REQUIRE_MESSAGE(!r, "parsed: " << text);
  return r.error().message;
}

// A version-2 project whose only other member is `member` (a "key": value text).
std::string project_with(const std::string& member) {
  return "{\"version\": 2, " + member + "}";
}

}  // namespace

TEST_CASE("hostile-paths: relative paths leading out of the project's folder are read and listed") {
  const std::string text = R"({"version": 2,
    "library": ["../shared/a.bvh", "takes/../../b.bvh", "takes/c.bvh", "/data/d.bvh",
                "takes/../e.bvh"],
    "analysis": "../../lib.ksa",
    "label_rule": "csv:../labels.csv",
    "policy": {"example": "../../../etc/walk.bvh"}})";
  Result<Project> r = parse_project(text, kFile);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  // Read like any other path, from where they lead.
  CHECK(r->library == std::vector<std::string>{"/home/ann/shared/a.bvh", "/home/ann/b.bvh",
                                               "/home/ann/dances/takes/c.bvh", "/data/d.bvh",
                                               "/home/ann/dances/e.bvh"});
  CHECK(r->analysis == "/home/lib.ksa");
  CHECK(r->label_rule == "csv:/home/ann/labels.csv");
  CHECK(r->example == "/etc/walk.bvh");
  // Listed, in the order of the file; an absolute path and one that stays inside are not.
  const std::string f = kFile + ": ";
  CHECK(r->outside_paths ==
        std::vector<std::string>{
            f + "/library/0: ../shared/a.bvh leads out of the project's folder, to "
                "/home/ann/shared/a.bvh",
            f + "/library/1: takes/../../b.bvh leads out of the project's folder, to "
                "/home/ann/b.bvh",
            f + "/analysis: ../../lib.ksa leads out of the project's folder, to /home/lib.ksa",
            f + "/label_rule: ../labels.csv leads out of the project's folder, to "
                "/home/ann/labels.csv",
            f + "/policy/example: ../../../etc/walk.bvh leads out of the project's folder, to "
                "/etc/walk.bvh"});
  // Saved again, they are absolute: the file no longer hides where it reads.
  Result<std::string> saved = encode_project(*r, kFile);
  REQUIRE(saved.ok());
  CHECK(!test::contains(*saved, ".."));
  Result<Project> again = parse_project(*saved, kFile);
  REQUIRE(again.ok());
  CHECK(again->outside_paths.empty());
  CHECK(again->library == r->library);
}

TEST_CASE("hostile-numbers: huge, negative and overflowing numbers are refused naming the field") {
  const std::string f = kFile + ": ";
  CHECK(refusal(project_with(R"("graph": {"t_mg": 1e300})")) ==
        f + "/graph/t_mg: expected a number in [0, 1], got 1e+300");
  CHECK(refusal(project_with(R"("graph": {"t_lma": -1e300})")) ==
        f + "/graph/t_lma: expected a number in [0, 1], got -1e+300");
  CHECK(refusal(project_with(R"("blend": {"window": -4})")) ==
        f + "/blend/window: expected an integer in [1, 60], got -4");
  CHECK(refusal(project_with(R"("blend": {"cuts": [{"cut": 1000000000000, "window": 5}]})")) ==
        f + "/blend/cuts/0/cut: expected an integer in [0, 2147483647], got 1000000000000");
  CHECK(refusal(project_with(R"("policy": {"min_interval": -1000000000})")) ==
        f + "/policy/min_interval: expected an integer in [1, 2147483647], got -1000000000");
  // Each weight is a finite number, but together they overflow the sum that normalises them.
  CHECK(refusal(project_with(
            R"("graph": {"weights": {"body": 1e308, "effort": 1e308, "shape": 1e308}})")) ==
        f + "/graph: graph: the style weights are too large to add up");
  CHECK(refusal(project_with(
            R"("compositions": [{"name": "d", "composition": {"segments": [{"clip": 0,
            "first": 0, "last": 10000000000}]}}])")) ==
        f + "/compositions/0/composition/segments/0/last: expected an integer in [0, "
            "2147483647], got 10000000000");
  CHECK(refusal(project_with(R"("policy": {"seed": 1e400})")) ==
        f + "/policy/seed: a number too large to read");
}

TEST_CASE("hostile-numbers: NaN and infinities written as words are refused naming the field") {
  const std::string f = kFile + ": ";
  CHECK(refusal(project_with(R"("graph": {"t_mg": NaN})")) ==
        f + "/graph/t_mg: expected a number, got NaN (not a number JSON can hold) at line 1:34");
  CHECK(refusal("{\"version\": 2,\n \"graph\": {\"weights\": {\"body\": -Infinity}}}") ==
        f + "/graph/weights/body: expected a number, got -Infinity (not a number JSON can hold) "
            "at line 2:32");
  CHECK(refusal(project_with(R"("blend": {"cuts": [{"cut": 0, "window": 3}, {"cut": inf}]})")) ==
        f + "/blend/cuts/1/cut: expected a number, got inf (not a number JSON can hold) at line "
            "1:68");
  // Other words are not taken for numbers.
  CHECK(refusal(project_with(R"("graph": {"t_mg": Nope})")) ==
        f + "not valid JSON (truncated or corrupt?) at line 1:34");
}
