// Tests of load_example (core/workflow/example_motion.h): an unreadable example is an error that
// names the file; a readable one comes back at 30 fps, read with the recipe's options.

#include "core/workflow/example_motion.h"

#include <doctest/doctest.h>

#include "tests/test_support.h"

using namespace ks;

TEST_CASE("load_example: unreadable, malformed and readable examples") {
  const AnalysisRecipe recipe;
  Result<CanonicalMotion> missing = load_example(recipe, {"/no/such/example.bvh"});
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().message.find("/no/such/example.bvh") != std::string::npos);
  const std::string garbage = test::test_data("bad/binary_garbage.bvh");
  Result<CanonicalMotion> bad = load_example(recipe, {garbage});
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find(garbage) != std::string::npos);

  KS_REQUIRE_CMU();
  // 01_01 has 2752 frames at 120 fps, 2751 / 120 s: 687.75 frame steps at 30 fps, 688 frames.
  Result<CanonicalMotion> walk = load_example(recipe, {test::cmu_bvh("01_01.bvh")});
  REQUIRE_MESSAGE(walk.ok(), (walk.ok() ? "" : walk.error().message));
  CHECK(walk->fps == 30.0);
  CHECK(walk->frame_count == 688);
  CHECK(walk->positions.size() == static_cast<size_t>(walk->frame_count) * kRoleCount);
}
