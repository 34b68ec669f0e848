#pragma once
// Writing a clip (a baked dance, usually) to the file format its name asks for: .glb through
// gltf_export, .bvh through the BVH writer, both atomic. The one path the CLI and the desktop
// program share, so an export from either gives the same bytes.

#include <string>

#include "core/base/result.h"
#include "core/io/export_frames.h"
#include "core/motion/clip.h"

namespace ks {

/// The kinds of file a clip is exported as.
enum class ClipFileFormat { glb, bvh, unknown };

/// The format a path asks for, by its extension (case-insensitive).
ClipFileFormat clip_file_format(const std::string& path);

/// How a clip is written.
struct ClipExportOptions {
  /// Which frames to write and at which rate (0 keeps the clip's rate).
  FrameSelection frames;
  /// For .glb: write the skinned bone mesh.
  bool mesh = true;
  /// For .bvh: file units per metre.
  double units_per_metre = 1.0;
};

/// Selects the frames and writes the clip atomically as .glb or .bvh, by the extension of
/// `path`. Errors (an unknown extension, a bad range or rate, a failed write) name `path`.
Status save_clip_file(const Clip& clip, const std::string& path, const ClipExportOptions& options);

}  // namespace ks
