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
  /// For .glb: time of the first key, seconds (GltfExportOptions::start_seconds).
  double start_seconds = 0.0;
  /// For .bvh: file units per metre; 0 writes the clip's source unit (source_units_per_metre).
  double units_per_metre = 1.0;
};

/// File units per metre of the files a clip was read from: 1 / clip.source_scale (100 for a
/// clip read from centimetres), 1 when that scale is not a positive finite number.
double source_units_per_metre(const Clip& clip);

/// A plain name of a length unit given in file units per metre: "metres" (1), "centimetres"
/// (100), "millimetres" (1000), "inches" (1 / 0.0254), "CMU units" (0.45 / 0.0254), else
/// "units of X m".
std::string length_unit_name(double units_per_metre);

/// Selects the frames and writes the clip atomically as .glb or .bvh, by the extension of
/// `path`. Errors (an unknown extension, a bad range or rate, a failed write) name `path`.
Status save_clip_file(const Clip& clip, const std::string& path, const ClipExportOptions& options);

}  // namespace ks
