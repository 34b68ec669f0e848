#pragma once
// A small RGBA8 texture for pictures the UI draws as images (the similarity maps): uploaded
// once when the picture changes, so a frame draws one quad instead of thousands of cells.

#include <glad/gl.h>

#include <cstdint>
#include <vector>

namespace ks::render {

/// One 2D texture, nearest-neighbour sampled; move-only, deleted with the handle.
class RgbaTexture {
 public:
  RgbaTexture() = default;
  ~RgbaTexture();
  RgbaTexture(RgbaTexture&& other) noexcept;
  RgbaTexture& operator=(RgbaTexture&& other) noexcept;
  RgbaTexture(const RgbaTexture&) = delete;
  RgbaTexture& operator=(const RgbaTexture&) = delete;

  /// Replaces the picture by `width` × `height` pixels, row-major from the top, each four
  /// bytes R, G, B, A in memory order. Needs a current GL context; creates the texture on
  /// first use. Ignored when the sizes do not match the pixels.
  void upload(int width, int height, const std::vector<uint32_t>& pixels);
  /// The GL name (0 before the first upload).
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace ks::render
