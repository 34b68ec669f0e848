#include "core/io/gltf_export_buffer.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstring>

namespace ks::gltf {

// glTF buffers are little-endian; the data is copied as it lies in memory.
static_assert(std::endian::native == std::endian::little);

namespace {

int accessor_type(int components) {
  switch (components) {
    case 1:
      return TINYGLTF_TYPE_SCALAR;
    case 2:
      return TINYGLTF_TYPE_VEC2;
    case 3:
      return TINYGLTF_TYPE_VEC3;
    case 4:
      return TINYGLTF_TYPE_VEC4;
    case 16:
      return TINYGLTF_TYPE_MAT4;
  }
  assert(false && "unsupported accessor width");
  return TINYGLTF_TYPE_SCALAR;
}

}  // namespace

BufferBuilder::BufferBuilder(tinygltf::Model& model) : model_(model) {
  if (model_.buffers.empty()) model_.buffers.emplace_back();
}

int BufferBuilder::add_view(const void* data, size_t bytes, ViewTarget target) {
  std::vector<unsigned char>& buffer = model_.buffers[0].data;
  buffer.resize((buffer.size() + 3) & ~size_t{3}, 0);  // a view starts on a 4-byte boundary
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  if (target == ViewTarget::vertices) view.target = TINYGLTF_TARGET_ARRAY_BUFFER;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + bytes);
  // The binary chunk's length must be a multiple of 4: pad now, so the GLB has no extra bytes.
  buffer.resize((buffer.size() + 3) & ~size_t{3}, 0);
  model_.bufferViews.push_back(view);
  return static_cast<int>(model_.bufferViews.size()) - 1;
}

int BufferBuilder::add_floats(const std::vector<float>& values, int components, bool bounds,
                              ViewTarget target) {
  assert(components > 0 && values.size() % components == 0 && !values.empty());
  tinygltf::Accessor accessor;
  accessor.bufferView = add_view(values.data(), values.size() * sizeof(float), target);
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.count = values.size() / components;
  accessor.type = accessor_type(components);
  if (bounds) {
    std::vector<float> lo(values.begin(), values.begin() + components), hi = lo;
    for (size_t i = 0; i < values.size(); ++i) {
      const size_t c = i % components;
      lo[c] = std::min(lo[c], values[i]);
      hi[c] = std::max(hi[c], values[i]);
    }
    // float -> double is exact, so the JSON numbers round-trip to the very float32 values.
    accessor.minValues.assign(lo.begin(), lo.end());
    accessor.maxValues.assign(hi.begin(), hi.end());
  }
  model_.accessors.push_back(accessor);
  return static_cast<int>(model_.accessors.size()) - 1;
}

int BufferBuilder::add_u16x4(const std::vector<std::uint16_t>& values, ViewTarget target) {
  assert(values.size() % 4 == 0 && !values.empty());
  tinygltf::Accessor accessor;
  accessor.bufferView = add_view(values.data(), values.size() * sizeof(std::uint16_t), target);
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  accessor.count = values.size() / 4;
  accessor.type = TINYGLTF_TYPE_VEC4;
  model_.accessors.push_back(accessor);
  return static_cast<int>(model_.accessors.size()) - 1;
}

}  // namespace ks::gltf
