#pragma once
// Owning handles for OpenGL buffer and vertex-array objects, so a drawer's GL state is freed
// exactly once, when the drawer goes away.

#include <glad/gl.h>

namespace ks::render {

/// One OpenGL buffer object; move-only, deleted with the handle.
class GlBuffer {
 public:
  GlBuffer() = default;
  ~GlBuffer();
  GlBuffer(GlBuffer&& other) noexcept;
  GlBuffer& operator=(GlBuffer&& other) noexcept;
  GlBuffer(const GlBuffer&) = delete;
  GlBuffer& operator=(const GlBuffer&) = delete;

  /// Creates a buffer object; needs a current GL context.
  static GlBuffer create();
  /// The GL name of the buffer (0 when empty).
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

/// One OpenGL vertex-array object; move-only, deleted with the handle.
class GlVertexArray {
 public:
  GlVertexArray() = default;
  ~GlVertexArray();
  GlVertexArray(GlVertexArray&& other) noexcept;
  GlVertexArray& operator=(GlVertexArray&& other) noexcept;
  GlVertexArray(const GlVertexArray&) = delete;
  GlVertexArray& operator=(const GlVertexArray&) = delete;

  /// Creates a vertex-array object; needs a current GL context.
  static GlVertexArray create();
  /// The GL name of the vertex array (0 when empty).
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace ks::render
