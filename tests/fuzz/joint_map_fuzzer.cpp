// Fuzzes the joint-map reader (analyze --joint-map): any text gives overrides or an Error, never
// a crash, a hang or an exception; overrides that read must apply to a skeleton.

#include "core/motion/joint_map.h"
#include "core/motion/skeleton.h"
#include "tests/fuzz/fuzz_target.h"

void ks::fuzz::joint_map(const std::uint8_t* data, std::size_t size) {
  ks::Result<ks::JointMapOverrides> overrides =
      ks::parse_joint_map_overrides(ks::fuzz::text_of(data, size), "map.json");
  if (!overrides) return;
  ks::Skeleton skeleton;
  skeleton.joints.push_back({});
  skeleton.joints[0].name = "Hips";
  skeleton.joints[0].parent = -1;
  (void)ks::map_joints(skeleton, *overrides);
}

KS_FUZZ_ENTRY(joint_map)
