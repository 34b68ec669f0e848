#pragma once
// Filling the single binary buffer of a .glb: every buffer view starts on a 4-byte boundary and
// holds one accessor, and every float accessor carries the exact float32 min/max of its data.
// Used by gltf_export.cpp only (it includes tinygltf, which core links privately).

#include <tiny_gltf.h>

#include <cstdint>
#include <vector>

namespace ks::gltf {

/// What a buffer view is bound to when drawn (glTF bufferView.target).
enum class ViewTarget { none, vertices };

/// Appends accessors and their buffer views to one tinygltf model, whose buffer 0 is the GLB
/// binary chunk.
class BufferBuilder {
 public:
  /// Starts (or continues) filling buffer 0 of `model`; the model must outlive the builder.
  explicit BufferBuilder(tinygltf::Model& model);

  /// Adds `values.size() / components` elements of `components` floats (1 = SCALAR, 3 = VEC3,
  /// 4 = VEC4, 16 = MAT4) and returns the accessor index. With `bounds`, min/max are the exact
  /// per-component extremes of the float32 data.
  int add_floats(const std::vector<float>& values, int components, bool bounds,
                 ViewTarget target = ViewTarget::none);

  /// Adds `values.size() / 4` VEC4 elements of unsigned 16-bit integers (skin joint indices)
  /// and returns the accessor index.
  int add_u16x4(const std::vector<std::uint16_t>& values, ViewTarget target);

 private:
  // Appends raw bytes as a new buffer view (4-byte aligned, padded) and returns its index.
  int add_view(const void* data, size_t bytes, ViewTarget target);

  tinygltf::Model& model_;
};

}  // namespace ks::gltf
