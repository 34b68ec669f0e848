#pragma once
// glTF 2.0 binary (.glb) export of a clip (a composition is baked into a clip first).
//
// What is written:
// - Nodes 0..J-1 are the skeleton's joints, same order and names, each with its frame-0 local
//   translation and rotation; node J (unless the mesh is skipped) holds the skinned bone mesh at
//   the scene root, untransformed, as the glTF skinning rules require.
// - One skin over all joints. The bind pose is the skeleton's rest pose: every local rotation is
//   the identity and every local translation is the joint's translation at the first exported
//   frame (its OFFSET unless a position channel overrides it). The inverse bind matrices are
//   the inverses of those world transforms.
// - One animation, LINEAR, one key per frame, t_k = start + k / fps, from start = 0 unless a
//   dance to music starts at its section's offset in the track; every channel uses the
//   same time accessor. Rotations on every joint (unit x y z w, each key in the hemisphere of
//   the one before); translations on the root and on every joint whose translation moves by
//   more than a micrometre (the others keep their constant translation in the node).
// - Metres, y up, one buffer in the GLB binary chunk, every buffer view 4-byte aligned, exact
//   float32 min/max on every float accessor that needs bounds.

#include <string>

#include "core/base/result.h"
#include "core/io/export_frames.h"
#include "core/motion/clip.h"

namespace ks {

/// How a clip is exported to glTF.
struct GltfExportOptions {
  /// Write the skinned bone mesh (false leaves only the joint nodes and the animation).
  bool mesh = true;
  /// Which frames to write and at which rate.
  FrameSelection frames;
  /// Name of the animation; empty uses the clip's name (or "motion" when it has none).
  std::string animation_name;
  /// Time of the first key, seconds (finite, ≥ 0): 0, or for a dance to music the track time
  /// its section starts at, so that the animation lines up with the track played from its start.
  double start_seconds = 0.0;
};

/// Exports a clip (metres, y up) to the bytes of a .glb file. Errors (an empty or inconsistent
/// clip, a bad range or rate) are values naming the clip.
Result<std::string> export_glb(const Clip& clip, const GltfExportOptions& options = {});

/// Exports a clip to a .glb file atomically (temporary file, fsync, rename). Errors name `path`.
Status save_glb(const Clip& clip, const std::string& path, const GltfExportOptions& options = {});

}  // namespace ks
