#include "core/io/clip_export.h"

#include <algorithm>
#include <cctype>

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
    return save_glb(*selected, path, gltf);
  }
  return save_bvh(*selected, path, {options.units_per_metre});
}

}  // namespace ks
