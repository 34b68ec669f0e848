#include "core/io/clip_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/io/gltf_export.h"
#include "core/motion/bvh.h"

namespace ks {

ClipFileFormat clip_file_format(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return ClipFileFormat::unknown;
  }
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == "glb"   ? ClipFileFormat::glb
         : ext == "bvh" ? ClipFileFormat::bvh
                        : ClipFileFormat::unknown;
}

Status save_clip_file(const Clip& clip, const std::string& path, const ClipExportOptions& options) {
  const ClipFileFormat format = clip_file_format(path);
  if (format == ClipFileFormat::unknown) {
    return Error{path + ": unknown export format (expected a .glb or .bvh file name)"};
  }
  Result<Clip> selected = select_frames(clip, options.frames, clip.name);
  if (!selected) return Error{path + ": " + selected.error().message};
  if (format == ClipFileFormat::glb) {
    GltfExportOptions gltf;
    gltf.mesh = options.mesh;
    gltf.start_seconds = options.start_seconds;
    return save_glb(*selected, path, gltf);
  }
  const double units =
      options.units_per_metre > 0.0 ? options.units_per_metre : source_units_per_metre(clip);
  return save_bvh(*selected, path, {units});
}

double source_units_per_metre(const Clip& clip) {
  const double s = clip.source_scale;
  return std::isfinite(s) && s > 0.0 && std::isfinite(1.0 / s) ? 1.0 / s : 1.0;
}

std::string length_unit_name(double units_per_metre) {
  struct Unit {
    double metres;
    const char* name;
  };
  const Unit units[] = {{1.0, "metres"},
                        {0.01, "centimetres"},
                        {0.001, "millimetres"},
                        {0.0254, "inches"},
                        {0.0254 / 0.45, "CMU units"}};
  const double metres = 1.0 / units_per_metre;
  for (const Unit& u : units) {
    if (std::fabs(metres - u.metres) <= 1e-9 * u.metres) return u.name;
  }
  char text[48];
  std::snprintf(text, sizeof text, "units of %.6g m", metres);
  return text;
}

}  // namespace ks
