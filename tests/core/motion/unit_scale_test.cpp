// Unit detection from the rest height.

#include <doctest/doctest.h>

#include "core/motion/bvh.h"
#include "core/motion/unit_scale.h"
#include "tests/test_support.h"

using namespace ks;

TEST_CASE("degenerate heights fall back to metres") {
  CHECK(detect_scale(0) == 1.0);
  CHECK(detect_scale(-3) == 1.0);
  CHECK(detect_scale(std::nan("")) == 1.0);
}

TEST_CASE("a 1.45 m foot-to-head length is recognised in every unit") {
  CHECK(detect_scale(1.45) == 1.0);
  CHECK(detect_scale(145) == 0.01);
  CHECK(detect_scale(1450) == 0.001);
  CHECK(detect_scale(1.45 / 0.0254) == 0.0254);
  CHECK(detect_scale(1.45 / (0.0254 / 0.45)) == doctest::Approx(0.0254 / 0.45));
  // People are not all the same size: a 1.1 m child in cm, a 1.9 m (2.0 m joint path) adult in
  // inches.
  CHECK(detect_scale(110) == 0.01);
  CHECK(detect_scale(2.0 / 0.0254) == 0.0254);
}

TEST_CASE("rest height sums bone lengths foot -> pelvis -> head, whatever the rest pose") {
  // Legs 0.5 + 0.4 and spine 0.3 + 0.2, bones pointing along x (like Bandai's rest pose).
  Skeleton s;
  auto add = [&](const char* name, int parent, Vec3 offset) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    s.joints.push_back(j);
    return static_cast<int>(s.joints.size()) - 1;
  };
  const int pelvis = add("Hips", -1, Vec3(0, 0, 0));
  const int chest = add("Chest", pelvis, Vec3(0.3, 0, 0));
  const int head = add("Head", chest, Vec3(0.2, 0, 0));
  const int knee = add("LeftKnee", pelvis, Vec3(-0.5, 0, 0));
  const int foot = add("LeftFoot", knee, Vec3(0, 0, -0.4));
  JointMap m;
  m.joint[static_cast<int>(Role::pelvis)] = pelvis;
  m.joint[static_cast<int>(Role::head)] = head;
  m.joint[static_cast<int>(Role::l_foot)] = foot;
  CHECK(rest_height(s, m) == doctest::Approx(1.4));
}
