#include "render/gl_objects.h"

#include <utility>

namespace ks::render {

GlBuffer GlBuffer::create() {
  GlBuffer buffer;
  glGenBuffers(1, &buffer.id_);
  return buffer;
}

GlBuffer::~GlBuffer() {
  if (id_ != 0) glDeleteBuffers(1, &id_);
}

GlBuffer::GlBuffer(GlBuffer&& other) noexcept : id_(std::exchange(other.id_, 0)) {}

GlBuffer& GlBuffer::operator=(GlBuffer&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteBuffers(1, &id_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

GlVertexArray GlVertexArray::create() {
  GlVertexArray array;
  glGenVertexArrays(1, &array.id_);
  return array;
}

GlVertexArray::~GlVertexArray() {
  if (id_ != 0) glDeleteVertexArrays(1, &id_);
}

GlVertexArray::GlVertexArray(GlVertexArray&& other) noexcept : id_(std::exchange(other.id_, 0)) {}

GlVertexArray& GlVertexArray::operator=(GlVertexArray&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteVertexArrays(1, &id_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

}  // namespace ks::render
