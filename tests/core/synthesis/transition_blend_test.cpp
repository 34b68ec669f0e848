// Tests of core/synthesis/transition_blend: placement along the dance, Kovar's weight, and
// continuity of root position and orientation across cuts.

#include "core/synthesis/transition_blend.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "tests/core/synthesis/synthesis_test_motions.h"
#include "tests/test_support.h"

namespace {

// The alignment that maps a clip placed by (phi, tx, tz) back onto the base placement:
// θ = −φ, (x0, z0) = −R_y(−φ)(tx, tz) (LMA_SPEC §11.6).
ks::CompositionTransition undo_placement(int a, int i, int b, int j, double phi, double tx,
                                         double tz) {
  ks::CompositionTransition t;
  t.src_clip = a;
  t.src_frame = i;
  t.dst_clip = b;
  t.dst_frame = j;
  t.theta = -phi;
  const ks::Vec3 o = -(ks::Quat(Eigen::AngleAxisd(-phi, ks::Vec3::UnitY())) * ks::Vec3(tx, 0, tz));
  t.x0 = o.x();
  t.z0 = o.z();
  return t;
}

// Largest per-frame root displacement and root rotation change of a clip.
struct Motion {
  double step = 0.0;
  double turn = 0.0;
};

Motion max_root_motion(const ks::Clip& c, int from = 1, int to = -1) {
  Motion m;
  if (to < 0) to = c.frame_count - 1;
  for (int f = std::max(1, from); f <= to; ++f) {
    m.step = std::max(m.step, (c.translation(f, 0) - c.translation(f - 1, 0)).norm());
    m.turn = std::max(m.turn, c.rotation(f, 0).angularDistance(c.rotation(f - 1, 0)));
  }
  return m;
}

}  // namespace

TEST_CASE("invalid blend options and compositions are rejected with an error") {
  const std::vector<ks::Clip> clips = {ks::test::dancer_clip(0, 100, 0, 0, 0)};
  ks::Composition c;
  c.segments.push_back({0, 20, 60});
  CHECK(ks::bake_composition(c, clips).ok());
  CHECK_FALSE(ks::validate_blend_options({0}).ok());
  CHECK_FALSE(ks::validate_blend_options({61}).ok());
  CHECK_FALSE(ks::bake_composition(c, clips, {0}).ok());
  CHECK_FALSE(ks::bake_composition(ks::Composition{}, clips).ok());  // nothing to bake
  ks::Composition bad = c;
  bad.segments[0].clip = 1;  // unknown clip
  CHECK_FALSE(ks::bake_composition(bad, clips).ok());
  bad = c;
  bad.segments[0].last = 100;  // past the clip's end
  CHECK_FALSE(ks::bake_composition(bad, clips).ok());
  // A second clip with another hierarchy cannot be joined.
  std::vector<ks::Clip> mixed = clips;
  mixed.push_back(clips[0]);
  mixed[1].skeleton.joints[2].parent = 0;
  ks::Composition two = c;
  two.transitions.push_back(undo_placement(0, 60, 1, 30, 0, 0, 0));
  two.segments.push_back({1, 31, 80});
  CHECK(ks::bake_composition(two, std::vector<ks::Clip>{clips[0], clips[0]}).ok());
  CHECK_FALSE(ks::bake_composition(two, mixed).ok());
}

TEST_CASE("Kovar's weight follows 2u^3 - 3u^2 + 1 with u = (p + 1) / k") {
  // k = 4: u = 1/4 → 2/64 − 3/16 + 1 = 0.84375; u = 1/2 → 0.5; u = 3/4 → 0.15625; u = 1 → 0.
  CHECK(ks::blend_weight(0, 4) == doctest::Approx(0.84375));
  CHECK(ks::blend_weight(1, 4) == doctest::Approx(0.5));
  CHECK(ks::blend_weight(2, 4) == doctest::Approx(0.15625));
  CHECK(ks::blend_weight(3, 4) == 0.0);
  CHECK(ks::blend_weight(-1, 4) == 1.0);
  CHECK(ks::blend_weight(7, 4) == 0.0);
  CHECK(ks::blend_weight(0, 1) == 0.0);
}

TEST_CASE("placements compose the alignments along the dance") {
  // Cut 1 rotates by +90° and shifts by (1, 0); cut 2 rotates by +90° and shifts by (0, 2).
  // Segment 2 is placed by T1∘T2: rotation 180°, offset T1((0, 2)) = R(90°)(0, 2) + (1, 0).
  // R(90°) maps (x, z) to (z, −x), so (0, 2) ↦ (2, 0) and the offset is (3, 0).
  ks::Composition c;
  c.segments = {{0, 20, 30}, {0, 60, 70}, {0, 40, 50}};
  ks::CompositionTransition t1, t2;
  t1.theta = EIGEN_PI / 2;
  t1.x0 = 1.0;
  t2.theta = EIGEN_PI / 2;
  t2.z0 = 2.0;
  c.transitions = {t1, t2};
  const auto p = ks::segment_placements(c);
  REQUIRE(p.size() == 3);
  CHECK(p[0].theta == 0.0);
  CHECK(p[1].theta == doctest::Approx(EIGEN_PI / 2));
  CHECK(p[1].x == doctest::Approx(1.0));
  CHECK(p[1].z == doctest::Approx(0.0));
  CHECK(std::abs(p[2].theta) == doctest::Approx(EIGEN_PI));
  CHECK(p[2].x == doctest::Approx(3.0));
  CHECK(p[2].z == doctest::Approx(0.0).epsilon(1e-12));
}

TEST_CASE("cuts between placed copies of one dance reproduce the dance exactly") {
  // Clip 0 shows base frames 0..199 in place; clip 1 base frames 150..349 rotated by 1 rad and
  // shifted by (3, −2); clip 2 base frames 300..499 rotated by −2.5 rad and shifted by (−4, 1).
  // Cuts 0@170 → 1@20 (both base frame 170) and 1@170 → 2@20 (both base frame 320). The dance
  // is base frames 17..420 in the base placement.
  const std::vector<ks::Clip> clips = {ks::test::dancer_clip(0, 200, 0, 0, 0),
                                       ks::test::dancer_clip(150, 200, 1.0, 3.0, -2.0),
                                       ks::test::dancer_clip(300, 200, -2.5, -4.0, 1.0)};
  ks::Composition c;
  c.segments = {{0, 17, 170}, {1, 21, 170}, {2, 21, 120}};
  // Alignment 0←1 undoes clip 1's placement (clip 0 is in base placement); 1←2 maps clip 2
  // onto clip 1, i.e. base placement of clip 2 followed by clip 1's placement.
  ks::CompositionTransition t01 = undo_placement(0, 170, 1, 20, 1.0, 3.0, -2.0);
  const ks::CompositionTransition undo2 = undo_placement(1, 170, 2, 20, -2.5, -4.0, 1.0);
  ks::CompositionTransition t12 = undo2;
  {
    // T_{1←2} = G1 ∘ G2⁻¹: rotations add, G2⁻¹'s offset is moved by G1.
    const ks::Quat g1(Eigen::AngleAxisd(1.0, ks::Vec3::UnitY()));
    t12.theta = 1.0 + undo2.theta;
    const ks::Vec3 o = g1 * ks::Vec3(undo2.x0, 0, undo2.z0) + ks::Vec3(3.0, 0, -2.0);
    t12.x0 = o.x();
    t12.z0 = o.z();
  }
  c.transitions = {t01, t12};
  for (int window : {1, 10}) {
    auto baked = ks::bake_composition(c, clips, {window});
    REQUIRE(baked.ok());
    REQUIRE(baked->frame_count == 154 + 150 + 100);
    std::vector<ks::Vec3> t(3);
    std::vector<ks::Quat> r(3);
    for (int d = 0; d < baked->frame_count; ++d) {
      ks::test::base_pose(17 + d, t.data(), r.data());
      CHECK((baked->translation(d, 0) - t[0]).norm() < 1e-9);
      CHECK(baked->rotation(d, 0).angularDistance(r[0]) < 1e-9);
      CHECK(baked->rotation(d, 1).angularDistance(r[1]) < 1e-9);
    }
  }
}

TEST_CASE("root position and orientation stay continuous across blended cuts") {
  // Clip 1 is the dance from base frame 150 with the spine tilted 0.3 rad more and the root
  // 6 cm off, placed elsewhere on the floor: after alignment the cut still jumps by 6 cm and
  // 0.3 rad unless it is blended.
  const ks::Vec3 off(0.04, 0.0, -0.045);
  const std::vector<ks::Clip> clips = {ks::test::dancer_clip(0, 200, 0, 0, 0),
                                       ks::test::dancer_clip(150, 200, 0.7, -1.0, 2.0, 0.3, off)};
  ks::Composition c;
  c.segments = {{0, 17, 170}, {1, 21, 180}};
  c.transitions = {undo_placement(0, 170, 1, 20, 0.7, -1.0, 2.0)};
  const Motion inside = max_root_motion(clips[0]);
  auto blended = ks::bake_composition(c, clips, {10});
  auto cut = ks::bake_composition(c, clips, {1});
  REQUIRE(blended.ok());
  REQUIRE(cut.ok());
  const int at = 154;  // dance frame of the first frame after the cut
  const Motion b = max_root_motion(*blended);
  CHECK(b.step <= 1.2 * inside.step);
  CHECK(b.turn <= 1.2 * inside.turn + 1e-9);
  // Without blending the root jumps by the offset at the cut.
  const double jump = (cut->translation(at, 0) - cut->translation(at - 1, 0)).norm();
  CHECK(jump > inside.step + 0.5 * off.norm());
  // The spine rotates at most a little more per frame than inside the clip with blending.
  double spine = 0.0, spine_inside = 0.0;
  for (int d = 1; d < blended->frame_count; ++d) {
    spine = std::max(spine, blended->rotation(d, 1).angularDistance(blended->rotation(d - 1, 1)));
  }
  for (int f = 1; f < clips[0].frame_count; ++f) {
    spine_inside = std::max(spine_inside,
                            clips[0].rotation(f, 1).angularDistance(clips[0].rotation(f - 1, 1)));
  }
  CHECK(spine <= spine_inside + 0.3 * 1.5 / 10 + 1e-6);  // 0.3 rad over a C¹ ramp of 10 frames
  // The blend ends exactly on the destination clip (aligned).
  const ks::Vec3 expect = clips[1].translation(21 + 10, 0);
  const ks::Quat g(Eigen::AngleAxisd(-0.7, ks::Vec3::UnitY()));
  const ks::Vec3 placed = g * expect + ks::Vec3(c.transitions[0].x0, 0, c.transitions[0].z0);
  CHECK((blended->translation(at + 10, 0) - placed).norm() < 1e-9);
}

TEST_CASE("per-cut blend windows: checked, and each cut blended with its own window") {
  ks::BlendOptions o;
  o.cuts = {{2, 5}, {0, 1}};
  CHECK(ks::validate_blend_options(o).ok());
  CHECK(o.window_of(2) == 5);
  CHECK(o.window_of(0) == 1);
  CHECK(o.window_of(1) == 10);
  o.cuts = {{-1, 5}};
  CHECK(ks::validate_blend_options(o).error().message == "blend: cut -1: cuts are numbered from 0");
  o.cuts = {{2, 0}};
  CHECK(ks::validate_blend_options(o).error().message ==
        "blend: cut 2: window must be 1 to 60 frames");
  o.cuts = {{2, 61}};
  CHECK_FALSE(ks::validate_blend_options(o).ok());
  o.cuts = {{2, 5}, {3, 5}, {2, 6}};
  CHECK(ks::validate_blend_options(o).error().message == "blend: cut 2 is given twice");
  CHECK_FALSE(ks::bake_composition(ks::Composition{{{0, 0, 10}}, {}}, {}, o).ok());

  // Two cuts that jump (clip 1 is offset 6 cm and tilted): with window 10 at cut 0 and a plain
  // cut at cut 1, segment 1 is as in the all-blended dance and segment 2 as in the all-plain one.
  const ks::Vec3 off(0.04, 0.0, -0.045);
  const std::vector<ks::Clip> clips = {ks::test::dancer_clip(0, 200, 0, 0, 0),
                                       ks::test::dancer_clip(150, 200, 0.7, -1.0, 2.0, 0.3, off)};
  ks::Composition c;
  c.segments = {{0, 17, 170}, {1, 21, 100}, {0, 121, 160}};
  c.transitions = {undo_placement(0, 170, 1, 20, 0.7, -1.0, 2.0),
                   undo_placement(1, 100, 0, 120, -0.7, 1.0, -2.0)};
  const auto blended = ks::bake_composition(c, clips, {10});
  const auto plain = ks::bake_composition(c, clips, {1});
  ks::BlendOptions mixed{10};
  mixed.cuts = {{1, 1}};
  const auto both = ks::bake_composition(c, clips, mixed);
  REQUIRE(blended.ok());
  REQUIRE(plain.ok());
  REQUIRE(both.ok());
  const int second = 154 + 80;  // dance frame where segment 2 starts
  int differ_first = 0, differ_second = 0;
  for (int d = 0; d < both->frame_count; ++d) {
    const ks::Clip& expect = d < second ? *blended : *plain;
    CHECK(both->translation(d, 0) == expect.translation(d, 0));
    CHECK(both->rotation(d, 1).coeffs() == expect.rotation(d, 1).coeffs());
    // The two cuts really differ between blended and plain, so the check above can fail.
    const bool differs = (blended->translation(d, 0) - plain->translation(d, 0)).norm() > 1e-6;
    (d < second ? differ_first : differ_second) += differs ? 1 : 0;
  }
  CHECK(differ_first > 0);
  CHECK(differ_second > 0);
}
