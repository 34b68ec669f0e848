#pragma once
// A linked GLSL program built from a vertex and a fragment source, with errors that name the
// program, the stage and the compiler's log.

#include <string>
#include <string_view>

#include <glad/gl.h>
#include <glm/glm.hpp>

#include "core/base/result.h"

namespace ks::render {

/// A compiled and linked shader program; move-only, deleted with the handle.
class ShaderProgram {
 public:
  ShaderProgram() = default;
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  /// Compiles both stages and links them; the error names `name`, the failing stage and the
  /// driver's log. Needs a current GL context.
  static Result<ShaderProgram> build(std::string_view name, const char* vertex_source,
                                     const char* fragment_source);

  /// Makes this the current program.
  void use() const;
  /// The GL name of the program (0 when empty).
  GLuint id() const { return id_; }

  /// Sets a float uniform of this program, which must be in use; unknown names are ignored,
  /// as GL does.
  void set(const char* uniform, float value) const;
  /// Sets an int uniform of this program, which must be in use.
  void set(const char* uniform, int value) const;
  /// Sets a vec2 uniform of this program, which must be in use.
  void set(const char* uniform, const glm::vec2& value) const;
  /// Sets a vec3 uniform of this program, which must be in use.
  void set(const char* uniform, const glm::vec3& value) const;
  /// Sets a mat4 uniform of this program, which must be in use.
  void set(const char* uniform, const glm::mat4& value) const;

 private:
  GLuint id_ = 0;
};

}  // namespace ks::render
