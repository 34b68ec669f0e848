#include "core/analysis/lma_kinematics.h"

#include <doctest/doctest.h>

#include <cmath>

#include "tests/core/analysis/lma_test_motions.h"

using namespace ks;
using ks::test::make_motion;
using ks::test::rest_pose;
using ks::test::translated_rest;
using ks::test::yaw;

TEST_CASE("invalid motions are rejected") {
  CanonicalMotion empty;
  CHECK_FALSE(compute_kinematics(empty).ok());
  CanonicalMotion one = translated_rest(1, 30.0, [](int) { return Vec3::Zero(); });
  CHECK_FALSE(compute_kinematics(one).ok());

  CanonicalMotion m = translated_rest(10, 30.0, [](int) { return Vec3::Zero(); });
  REQUIRE(compute_kinematics(m).ok());
  CanonicalMotion short_positions = m;
  short_positions.positions.pop_back();
  CHECK_FALSE(compute_kinematics(short_positions).ok());
  CanonicalMotion wrong_count = m;
  wrong_count.frame_count = 11;
  CHECK_FALSE(compute_kinematics(wrong_count).ok());
  CanonicalMotion bad_fps = m;
  bad_fps.fps = 0.0;
  CHECK_FALSE(compute_kinematics(bad_fps).ok());
  bad_fps.fps = std::nan("");
  CHECK_FALSE(compute_kinematics(bad_fps).ok());
  CanonicalMotion bad_rot = m;
  bad_rot.head_rotations.pop_back();
  CHECK_FALSE(compute_kinematics(bad_rot).ok());
  CanonicalMotion zero_rot = m;
  zero_rot.pelvis_rotations[3] = Quat(0, 0, 0, 0);
  CHECK_FALSE(compute_kinematics(zero_rot).ok());
  CanonicalMotion nan_pos = m;
  nan_pos.positions[37].y() = std::nan("");
  CHECK_FALSE(compute_kinematics(nan_pos).ok());
  KinematicsOptions bad_sigma;
  bad_sigma.smoothing_sigma = -1.0;
  CHECK_FALSE(compute_kinematics(m, bad_sigma).ok());
  // Rotations are optional.
  CanonicalMotion no_rot = m;
  no_rot.head_rotations.clear();
  no_rot.pelvis_rotations.clear();
  CHECK(compute_kinematics(no_rot).ok());
}

TEST_CASE("gradient is numpy.gradient with edge_order 1, times fps") {
  // numpy.gradient([1, 4, 9, 16]) = [3, 4, 6, 7].
  std::vector<Vec3> x = {Vec3(1, 0, 0), Vec3(4, 0, 0), Vec3(9, 0, 0), Vec3(16, 0, 0)};
  const auto g = gradient(x, 1, 10.0);
  CHECK(g[0].x() == doctest::Approx(30.0));
  CHECK(g[1].x() == doctest::Approx(40.0));
  CHECK(g[2].x() == doctest::Approx(60.0));
  CHECK(g[3].x() == doctest::Approx(70.0));
}

TEST_CASE(
    "point-reflected smoothing keeps constant and linear tracks exact and spreads an impulse") {
  std::vector<Vec3> line;
  for (int t = 0; t < 12; ++t) line.push_back(Vec3(2.0 + 0.5 * t, 3.0, -1.0 * t));
  const auto s = smooth_point_reflected(line, 1, 1.0);
  for (int t = 0; t < 12; ++t) CHECK((s[t] - line[t]).norm() < 1e-12);
  std::vector<Vec3> impulse(15, Vec3::Zero());
  impulse[7] = Vec3(1, 0, 0);
  const auto si = smooth_point_reflected(impulse, 1, 1.0);
  // Normalised taps of exp(-k^2/2), k = -3..3 (LMA_SPEC §8).
  CHECK(si[7].x() == doctest::Approx(0.399050).epsilon(1e-5));
  CHECK(si[8].x() == doctest::Approx(0.242036).epsilon(1e-5));
  CHECK(si[5].x() == doctest::Approx(0.054006).epsilon(1e-5));
  CHECK(si[10].x() == doctest::Approx(0.004433).epsilon(1e-4));
  CHECK(si[11].x() == 0.0);
}

TEST_CASE("heading of the rest pose is +z, and follows a yaw") {
  for (double angle : {0.0, 0.7, 2.0, -2.5}) {
    const Quat q = yaw(angle);
    CanonicalMotion m = make_motion(5, 30.0, [&](int) {
      auto p = rest_pose();
      for (Vec3& v : p) v = q * v;
      return p;
    });
    auto k = compute_kinematics(m);
    REQUIRE(k.ok());
    // R_y(angle) maps +z to (sin angle, 0, cos angle), so psi = angle.
    CHECK(k->forward[2].x() == doctest::Approx(std::sin(angle)));
    CHECK(k->forward[2].z() == doctest::Approx(std::cos(angle)));
    CHECK(k->heading[2] == doctest::Approx(angle));
  }
}

TEST_CASE("head facing uses the signed local axis that best matches the pelvis forward") {
  // The head's local -x axis points forward: a head rotation of +90 deg about y maps -x to +z.
  CanonicalMotion m = translated_rest(10, 30.0, [](int) { return Vec3::Zero(); });
  for (int t = 0; t < 10; ++t) m.head_rotations[t] = yaw(M_PI / 2) * yaw(t < 5 ? 0.0 : 0.5);
  auto k = compute_kinematics(m);
  REQUIRE(k.ok());
  CHECK(k->head_axis == 3);  // -x
  // Standing still: the path is the pelvis facing +z, so theta is the head yaw.
  CHECK(k->head_angle[2] == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(k->head_angle[7] == doctest::Approx(0.5));
  // Without rotations the shoulder line gives +z as well.
  m.head_rotations.clear();
  auto k2 = compute_kinematics(m);
  REQUIRE(k2.ok());
  CHECK(k2->head_axis == -1);
  CHECK(k2->head_forward[4].z() == doctest::Approx(1.0));
}

TEST_CASE("body path is the pelvis velocity above 0.1 m/s and the facing below") {
  // Moving along +x at 0.5 m/s while facing +z: theta = pi/2; at 0.05 m/s: theta = 0.
  for (double speed : {0.5, 0.05}) {
    CanonicalMotion m =
        translated_rest(10, 30.0, [&](int t) { return Vec3(speed * t / 30.0, 0, 0); });
    auto k = compute_kinematics(m);
    REQUIRE(k.ok());
    CHECK(k->head_angle[5] == doctest::Approx(speed > 0.1 ? M_PI / 2 : 0.0));
  }
}

TEST_CASE("velocities, accelerations and the centroid of a parabola") {
  // Pelvis-and-all x(t) = 0.5 g t^2 with g = 2 m/s^2: central differences are exact for a
  // parabola, so |v| = g t and |a| = g away from the two end frames.
  const double g = 2.0;
  CanonicalMotion m = translated_rest(20, 30.0, [&](int t) {
    const double s = t / 30.0;
    return Vec3(0.5 * g * s * s, 0, 0);
  });
  auto k = compute_kinematics(m);
  REQUIRE(k.ok());
  const int pelvis = static_cast<int>(Role::pelvis);
  CHECK(k->velocity[10 * kRoleCount + pelvis].x() == doctest::Approx(g * 10 / 30.0));
  CHECK(k->acceleration[10 * kRoleCount + pelvis].x() == doctest::Approx(g));
  CHECK(k->jerk[10] == doctest::Approx(0.0).epsilon(1e-9));
  // Speeding up never decelerates.
  for (double p : k->peak) CHECK(p == 0.0);
  // Centroid of the rest pose (hand-summed heights 17.16 / 16, depth 0.14 / 16).
  CHECK(k->centroid[0].y() == doctest::Approx(17.16 / 16));
  CHECK(k->centroid[0].z() == doctest::Approx(0.14 / 16));
  CHECK(k->centroid[0].x() == doctest::Approx(0.0));
}

TEST_CASE("hand levels compare hand height with head and chest") {
  // Left hand raised above the head (1.7 > 1.6), right hand dropped below the chest (1.2 < 1.3).
  CanonicalMotion m = make_motion(3, 30.0, [](int t) {
    auto p = rest_pose();
    if (t == 1) {
      p[static_cast<int>(Role::l_hand)].y() = 1.7;
      p[static_cast<int>(Role::r_hand)].y() = 1.2;
    }
    if (t == 2) p[static_cast<int>(Role::l_hand)].y() = 1.6;  // equal to the head: middle
    return p;
  });
  auto k = compute_kinematics(m);
  REQUIRE(k.ok());
  CHECK(k->left_level[0] == HandLevel::middle);
  CHECK(k->left_level[1] == HandLevel::upper);
  CHECK(k->right_level[1] == HandLevel::low);
  CHECK(k->left_level[2] == HandLevel::middle);
}

TEST_CASE("options: pelvis-rotation heading, torso centroid, root-relative limbs, 3D head angle") {
  CanonicalMotion m = translated_rest(12, 30.0, [](int t) { return Vec3(t / 30.0, 0, 0); });
  for (Quat& q : m.pelvis_rotations) q = yaw(0.5);
  KinematicsOptions o;
  o.heading = HeadingSource::pelvis_rotation;
  auto k = compute_kinematics(m, o);
  REQUIRE(k.ok());
  // The pelvis local +z matches the hip line (+z) best; its image is yawed by 0.5.
  CHECK(k->heading[6] == doctest::Approx(0.5));
  CHECK(k->head_axis == 2);  // the head's axis is still chosen against the hip line
  o = {};
  o.centroid = CentroidJoints::torso;
  CHECK(compute_kinematics(m, o)->centroid[0].y() == doctest::Approx((2 * 1.45 + 2 * 0.95) / 4));
  o = {};
  o.root_relative_velocity = true;
  auto rel = compute_kinematics(m, o);
  REQUIRE(rel.ok());
  CHECK(rel->velocity[6 * kRoleCount + static_cast<int>(Role::l_hand)].norm() < 1e-12);
  CHECK(rel->velocity[6 * kRoleCount].x() == doctest::Approx(1.0));  // the pelvis stays world
  // Head pitched down by 0.3 rad while standing still: yaw-only angle 0, 3D angle 0.3.
  CanonicalMotion still = translated_rest(12, 30.0, [](int) { return Vec3::Zero(); });
  for (Quat& q : still.head_rotations) q = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()));
  CHECK(compute_kinematics(still)->head_angle[5] == doctest::Approx(0.0).epsilon(1e-9));
  o = {};
  o.head_angle_3d = true;
  CHECK(compute_kinematics(still, o)->head_angle[5] == doctest::Approx(0.3));
}

TEST_CASE("options: jerk source and pre-smoothing scope") {
  // Both hands move as x = c s^3 (s in seconds), the rest stands still: the third central
  // difference of a cubic is exact (6c), also after symmetric Gaussian smoothing, in the interior.
  const double c = 0.7;
  CanonicalMotion m = make_motion(30, 30.0, [&](int t) {
    auto p = rest_pose();
    const double s = t / 30.0;
    p[static_cast<int>(Role::l_hand)].x() += c * s * s * s;
    p[static_cast<int>(Role::r_hand)].x() += c * s * s * s;
    return p;
  });
  auto pelvis = compute_kinematics(m);
  REQUIRE(pelvis.ok());
  CHECK(pelvis->jerk[15] == 0.0);
  KinematicsOptions o;
  o.jerk = JerkSource::end_effectors;
  CHECK(compute_kinematics(m, o)->jerk[15] == doctest::Approx(2 * 6 * c / 5));
  // Pre-smoothing reaches velocities only under `all`. A symmetric kernel with variance
  // v = sum g_k k^2 = 2 (0.242036 + 4 x 0.054006 + 9 x 0.004433) = 0.995914 frames^2 turns the
  // cubic c s^3 into c s^3 + 3 c s v / fps^2, so the velocity grows by 3 c v / fps^2 and the
  // acceleration (6 c s) is unchanged.
  o = {};
  o.smoothing = PreSmoothing::none;
  auto none = compute_kinematics(m, o);
  o.smoothing = PreSmoothing::all;
  auto all = compute_kinematics(m, o);
  REQUIRE(none.ok());
  REQUIRE(all.ok());
  const size_t lh = 15 * kRoleCount + static_cast<int>(Role::l_hand);
  CHECK(none->acceleration[lh].x() == doctest::Approx(6 * c * 0.5));
  CHECK(all->acceleration[lh].x() == doctest::Approx(6 * c * 0.5));
  CHECK(none->jerk[15] == 0.0);
  CHECK(all->velocity[lh].x() - pelvis->velocity[lh].x() ==
        doctest::Approx(3 * c * 0.995914 / 900).epsilon(1e-5));
  CHECK(none->velocity[lh].x() == pelvis->velocity[lh].x());
}
