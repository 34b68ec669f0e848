#include "core/synthesis/transition_blend.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/synthesis/skeleton_groups.h"

namespace ks {

namespace {

constexpr double kTwoPi = 6.283185307179586;

Quat yaw(double theta) {
  return Quat(Eigen::AngleAxisd(theta, Vec3::UnitY()));
}

}  // namespace

Vec3 place(const FloorTransform& t, const Vec3& p) {
  const double c = std::cos(t.theta), s = std::sin(t.theta);
  // Rotation about +y by θ (as Eigen's AngleAxis about UnitY), then the floor translation.
  return Vec3(c * p.x() + s * p.z() + t.x, p.y(), -s * p.x() + c * p.z() + t.z);
}

Status validate_blend_options(const BlendOptions& o) {
  if (o.window < 1 || o.window > 60) return Error{"blend: window must be 1 to 60 frames"};
  for (size_t k = 0; k < o.cuts.size(); ++k) {
    const CutBlend& c = o.cuts[k];
    const std::string cut = "blend: cut " + std::to_string(c.cut);
    if (c.cut < 0) return Error{cut + ": cuts are numbered from 0"};
    if (c.window < 1 || c.window > 60) return Error{cut + ": window must be 1 to 60 frames"};
    for (size_t i = 0; i < k; ++i) {
      if (o.cuts[i].cut == c.cut) return Error{cut + " is given twice"};
    }
  }
  return Ok{};
}

double blend_weight(int p, int k) {
  if (p < 0) return 1.0;
  if (p >= k - 1) return 0.0;
  const double u = static_cast<double>(p + 1) / k;
  return 2.0 * u * u * u - 3.0 * u * u + 1.0;
}

std::vector<FloorTransform> segment_placements(const Composition& c) {
  std::vector<FloorTransform> out(c.segments.size());
  for (size_t k = 1; k < c.segments.size(); ++k) {
    // T_k(p) = T_{k−1}(R(θ) p + a): rotations add, the offset is rotated by T_{k−1}.
    const FloorTransform& prev = out[k - 1];
    const CompositionTransition& t = c.transitions[k - 1];
    const Vec3 offset = place(prev, Vec3(t.x0, 0.0, t.z0));
    out[k] = {std::remainder(prev.theta + t.theta, kTwoPi), offset.x(), offset.z()};
  }
  return out;
}

Result<Clip> bake_composition(const Composition& c, std::span<const Clip> clips,
                              const BlendOptions& options, const std::string& name) {
  if (Status s = validate_blend_options(options); !s) return s.error();
  if (c.segments.empty()) return Error{"blend: the composition has no segment"};
  std::vector<int32_t> frame_counts;
  for (const Clip& clip : clips) frame_counts.push_back(clip.frame_count);
  if (Status s = validate_composition(c, frame_counts); !s) return s.error();
  const Clip& first = clips[c.segments[0].clip];
  const int joints = first.joint_count();
  if (joints == 0) return Error{"blend: clip '" + first.name + "' has no joint"};
  for (const CompositionSegment& s : c.segments) {
    const Clip& clip = clips[s.clip];
    if (!blendable(clip, first)) {
      return Error{"blend: clip '" + clip.name + "' has another skeleton or frame rate than '" +
                   first.name + "'"};
    }
    if (clip.translations.size() != static_cast<size_t>(clip.frame_count) * joints ||
        clip.rotations.size() != clip.translations.size()) {
      return Error{"blend: clip '" + clip.name + "' has incomplete frame data"};
    }
  }

  Clip out;
  out.name = name;
  out.skeleton = first.skeleton;
  out.fps = first.fps;
  out.source_scale = first.source_scale;
  const int64_t total = c.frame_count();
  out.frame_count = static_cast<int>(total);
  out.translations.resize(static_cast<size_t>(total) * joints);
  out.rotations.resize(out.translations.size());
  const std::vector<FloorTransform> placement = segment_placements(c);

  // Writes frame f of `clip`, placed by `t`, into dance frame `d`.
  auto write = [&](int64_t d, const Clip& clip, int f, const FloorTransform& t) {
    const size_t o = static_cast<size_t>(d) * joints;
    const size_t i = static_cast<size_t>(f) * joints;
    std::copy_n(clip.translations.begin() + i, joints, out.translations.begin() + o);
    std::copy_n(clip.rotations.begin() + i, joints, out.rotations.begin() + o);
    out.translations[o] = place(t, clip.translations[i]);
    out.rotations[o] = (yaw(t.theta) * clip.rotations[i]).normalized();
  };

  int64_t d = 0;
  for (size_t k = 0; k < c.segments.size(); ++k) {
    const CompositionSegment& s = c.segments[k];
    const Clip& clip = clips[s.clip];
    for (int f = s.first; f <= s.last; ++f) write(d + (f - s.first), clip, f, placement[k]);
    const int cut_window = k > 0 ? options.window_of(static_cast<int32_t>(k - 1)) : 1;
    if (cut_window > 1) {
      // Blend the start of this segment with the previous clip's continuation.
      const CompositionTransition& t = c.transitions[k - 1];
      const Clip& a = clips[t.src_clip];
      const int window = std::min({cut_window, s.length(), a.frame_count - 1 - t.src_frame});
      for (int p = 0; p < window; ++p) {
        const double alpha = blend_weight(p, window);
        if (alpha <= 0.0) continue;
        const int fa = t.src_frame + 1 + p;
        const size_t o = static_cast<size_t>(d + p) * joints;
        const size_t ia = static_cast<size_t>(fa) * joints;
        for (int j = 0; j < joints; ++j) {
          Vec3 ta = a.translations[ia + j];
          Quat qa = a.rotations[ia + j];
          if (j == 0) {
            ta = place(placement[k - 1], ta);
            qa = yaw(placement[k - 1].theta) * qa;
          }
          out.translations[o + j] = alpha * ta + (1.0 - alpha) * out.translations[o + j];
          out.rotations[o + j] = out.rotations[o + j].slerp(alpha, qa).normalized();
        }
      }
    }
    d += s.length();
  }
  return out;
}

}  // namespace ks
