#include "core/motion/mirror.h"

#include <cmath>
#include <optional>
#include <utility>

#include "core/motion/forward_kinematics.h"
#include "core/motion/mirror_frames.h"

namespace ks {

namespace {

constexpr double kDegree = EIGEN_PI / 180.0;
// A left-right vector counts as horizontal within 25 degrees, and snaps to x or z within 5.
const double kHorizontalCosine = std::cos(25.0 * kDegree);
const double kSnapCosine = std::cos(5.0 * kDegree);

// Left minus right of the first side pair the map has (hips, else shoulders) in a pose.
std::optional<Vec3> left_minus_right(const JointMap& map, const std::vector<Vec3>& positions) {
  for (auto [l, r] :
       {std::pair{Role::l_hip, Role::r_hip}, std::pair{Role::l_shoulder, Role::r_shoulder}}) {
    const int a = map[l], b = map[r];
    if (a < 0 || b < 0 || a == b) continue;
    const Vec3 v = positions[a] - positions[b];
    if (v.norm() > 1e-9) return v;
  }
  return std::nullopt;
}

// The mirror plane's normal from a nearly horizontal left-right vector (else nothing).
std::optional<Vec3> horizontal_axis(const Vec3& v) {
  Vec3 h(v.x(), 0.0, v.z());
  if (h.norm() < kHorizontalCosine * v.norm()) return std::nullopt;
  h.normalize();
  for (const Vec3& axis : {Vec3(Vec3::UnitX()), Vec3(Vec3::UnitZ())})
    if (std::abs(h.dot(axis)) >= kSnapCosine) return axis;
  return h;
}

// The rest pose (offsets, no rotation) first; a rig whose rest pose lies flat is read from the
// first frame in which the hips (or shoulders) are side by side.
Result<Vec3> lateral_axis(const Clip& clip, const JointMap& map) {
  const size_t joints = clip.skeleton.joints.size();
  std::vector<Vec3> offsets(joints);
  for (size_t j = 0; j < joints; ++j) offsets[j] = clip.skeleton.joints[j].offset;
  const std::vector<Quat> none(joints, Quat::Identity());
  Pose pose;
  forward_kinematics(clip.skeleton, offsets.data(), none.data(), pose);
  const std::optional<Vec3> rest = left_minus_right(map, pose.positions);
  if (!rest) return Error{"the joint map has no left and right hips or shoulders"};
  if (std::optional<Vec3> n = horizontal_axis(*rest)) return *n;
  for (int f = 0; f < clip.frame_count; ++f) {
    forward_kinematics(clip, f, pose);
    if (std::optional<Vec3> v = left_minus_right(map, pose.positions))
      if (std::optional<Vec3> n = horizontal_axis(*v)) return *n;
  }
  return Error{"the hips are never side by side, so there is no left-right axis"};
}

Mat3 reflection(const Vec3& n) {
  return Mat3::Identity() - 2.0 * n * n.transpose();
}

}  // namespace

Result<MirrorPlan> plan_mirror(const Clip& clip, const JointMap& map) {
  const std::string& who = clip.path.empty() ? clip.name : clip.path;
  auto fail = [&](const Error& e) { return Error{who + ": cannot mirror: " + e.message}; };
  Result<std::vector<int>> partner = mirror_partners(clip.skeleton, map);
  if (!partner) return fail(partner.error());
  Result<Vec3> normal = lateral_axis(clip, map);
  if (!normal) return fail(normal.error());
  MirrorPlan plan;
  plan.partner = std::move(*partner);
  plan.normal = *normal;
  Result<std::vector<Mat3>> frame = mirror_frames(clip, plan.partner, reflection(plan.normal));
  if (!frame) return fail(frame.error());
  plan.frame = std::move(*frame);
  return plan;
}

Clip apply_mirror(const Clip& clip, const MirrorPlan& plan) {
  const int joints = clip.joint_count();
  // What multiplies a joint's translation and rotation on the left: its parent's Kᵀ, or M.
  std::vector<Mat3> left(joints);
  for (int j = 0; j < joints; ++j) {
    const int p = clip.skeleton.joints[j].parent;
    left[j] = p < 0 ? reflection(plan.normal) : Mat3(plan.frame[p].transpose());
  }
  Clip out = clip;
  for (int j = 0; j < joints; ++j) {
    const Joint& source = clip.skeleton.joints[plan.partner[j]];
    Joint& joint = out.skeleton.joints[j];
    joint.offset = left[j] * source.offset;
    if (joint.end_site && source.end_site)
      joint.end_site = Vec3(plan.frame[j].transpose() * *source.end_site);
  }
  for (int f = 0; f < clip.frame_count; ++f) {
    const size_t base = static_cast<size_t>(f) * joints;
    for (int j = 0; j < joints; ++j) {
      const size_t from = base + plan.partner[j];
      out.translations[base + j] = left[j] * clip.translations[from];
      const Mat3 r = left[j] * clip.rotations[from].toRotationMatrix() * plan.frame[j];
      out.rotations[base + j] = Quat(r).normalized();
    }
  }
  return out;
}

std::string mirrored_clip_name(const std::string& name) {
  return name + " (mirror)";
}

Result<Clip> mirror_clip(const Clip& clip, const JointMap& map) {
  Result<MirrorPlan> plan = plan_mirror(clip, map);
  if (!plan) return plan.error();
  Clip out = apply_mirror(clip, *plan);
  out.name = mirrored_clip_name(clip.name);
  return out;
}

Result<LoadedClip> mirror_loaded_clip(const LoadedClip& loaded) {
  Result<Clip> mirrored = mirror_clip(loaded.clip, loaded.map);
  if (!mirrored) return mirrored.error();
  LoadedClip out;
  out.clip = std::move(*mirrored);
  out.map = loaded.map;
  out.source_frames = loaded.source_frames;
  out.source_fps = loaded.source_fps;
  out.channel_count = loaded.channel_count;
  out.warnings = loaded.warnings;
  return out;
}

}  // namespace ks
