// Fuzzes the BVH parser: any input must give a value or an Error, never a crash, a hang or an
// unbounded allocation; what parses must also convert, map, write and re-read.

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/motion/bvh.h"
#include "core/motion/forward_kinematics.h"
#include "core/motion/joint_map.h"
#include "core/motion/resample.h"
#include "core/motion/unit_scale.h"
#include "tests/fuzz/fuzz_target.h"

void ks::fuzz::bvh(const std::uint8_t* data, std::size_t size) {
  ks::BvhLimits limits;
  limits.max_frames = 10'000;  // keeps every run fast; the limit logic itself is what is tested
  limits.max_samples = 200'000;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  ks::Result<ks::BvhData> parsed = ks::parse_bvh(text, "fuzz.bvh", limits);
  if (!parsed) return;
  ks::Clip clip = ks::clip_from_bvh(*parsed, "fuzz.bvh");
  ks::JointMap map = ks::guess_joint_map(clip.skeleton);
  (void)ks::detect_scale(ks::rest_height(clip.skeleton, map));
  ks::Pose pose;
  ks::forward_kinematics(clip, 0, pose);
  ks::Clip resampled = ks::resample(clip, 30.0);
  if (resampled.frame_count != ks::resampled_frame_count(clip, 30.0)) std::abort();
  ks::Result<std::string> written = ks::write_bvh(clip);
  if (!written) std::abort();  // a parsed skeleton is always valid
  ks::Result<ks::BvhData> again = ks::parse_bvh(*written, "rewritten.bvh", limits);
  if (!again) std::abort();  // what Kinesphere writes, it must read
}

KS_FUZZ_ENTRY(bvh)
