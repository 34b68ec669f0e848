#include "core/io/export_frames.h"

#include <cmath>
#include <string>

#include "core/motion/resample.h"

namespace ks {

Status validate_clip(const Clip& clip, const std::string& what) {
  const int joints = clip.joint_count();
  if (joints == 0) return Error{what + ": the clip has no joints"};
  if (clip.frame_count <= 0) return Error{what + ": the clip has no frames"};
  if (!std::isfinite(clip.fps) || clip.fps <= 0)
    return Error{what + ": frame rate " + std::to_string(clip.fps) + " is not positive"};
  const size_t values = static_cast<size_t>(clip.frame_count) * joints;
  if (clip.translations.size() != values || clip.rotations.size() != values)
    return Error{what + ": the clip holds " + std::to_string(clip.translations.size()) +
                 " translations and " + std::to_string(clip.rotations.size()) +
                 " rotations, expected " + std::to_string(values) + " of each"};
  for (int j = 0; j < joints; ++j) {
    const int parent = clip.skeleton.joints[j].parent;
    if ((j == 0) != (parent < 0) || parent >= j)
      return Error{what + ": joint " + std::to_string(j) + " (" + clip.skeleton.joints[j].name +
                   ") does not come after its parent"};
  }
  for (size_t i = 0; i < values; ++i) {
    if (!clip.translations[i].allFinite() || !clip.rotations[i].coeffs().allFinite() ||
        clip.rotations[i].norm() < 1e-6)
      return Error{what + ": frame " + std::to_string(i / joints) + ", joint " +
                   clip.skeleton.joints[i % joints].name + " has no valid transform"};
  }
  return Ok{};
}

Result<Clip> select_frames(const Clip& clip, const FrameSelection& selection,
                           const std::string& what) {
  if (Status s = validate_clip(clip, what); !s) return s.error();
  const int last = selection.last < 0 ? clip.frame_count - 1 : selection.last;
  if (selection.first < 0 || selection.first > last || last >= clip.frame_count)
    return Error{what + ": frame range " + std::to_string(selection.first) + ":" +
                 std::to_string(selection.last) +
                 " is outside the clip's frames 0:" + std::to_string(clip.frame_count - 1)};
  if (!std::isfinite(selection.fps) || selection.fps < 0 || selection.fps > 1000)
    return Error{what + ": frame rate " + std::to_string(selection.fps) +
                 " is not between 0 (keep) and 1000"};

  Clip out;
  out.name = clip.name;
  out.path = clip.path;
  out.skeleton = clip.skeleton;
  out.fps = clip.fps;
  out.source_scale = clip.source_scale;
  out.frame_count = last - selection.first + 1;
  const size_t joints = clip.skeleton.joints.size();
  const auto begin = static_cast<std::ptrdiff_t>(selection.first * joints);
  const auto end = static_cast<std::ptrdiff_t>((last + 1) * joints);
  out.translations.assign(clip.translations.begin() + begin, clip.translations.begin() + end);
  out.rotations.assign(clip.rotations.begin() + begin, clip.rotations.begin() + end);
  for (Quat& q : out.rotations) q.normalize();
  if (selection.fps > 0) out = resample(out, selection.fps);
  return out;
}

}  // namespace ks
