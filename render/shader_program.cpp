#include "render/shader_program.h"

#include <utility>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

namespace ks::render {
namespace {

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(length > 0 ? length : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(length > 0 ? length : 1), '\0');
  glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

// Compiles one stage; on failure returns 0 and fills `error`.
GLuint compile(GLenum stage, const char* source, std::string_view program_name,
               std::string& error) {
  GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (compiled == GL_TRUE) return shader;
  const char* stage_name = stage == GL_VERTEX_SHADER ? "vertex" : "fragment";
  error = "shader program '" + std::string(program_name) + "': the " + stage_name +
          " shader does not compile:\n" + shader_log(shader);
  glDeleteShader(shader);
  return 0;
}

}  // namespace

Result<ShaderProgram> ShaderProgram::build(std::string_view name, const char* vertex_source,
                                           const char* fragment_source) {
  std::string error;
  GLuint vertex = compile(GL_VERTEX_SHADER, vertex_source, name, error);
  if (vertex == 0) return Error{error};
  GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_source, name, error);
  if (fragment == 0) {
    glDeleteShader(vertex);
    return Error{error};
  }

  ShaderProgram program;
  program.id_ = glCreateProgram();
  glAttachShader(program.id_, vertex);
  glAttachShader(program.id_, fragment);
  glLinkProgram(program.id_);
  // The program keeps what it needs; the stage objects can go now.
  glDetachShader(program.id_, vertex);
  glDetachShader(program.id_, fragment);
  glDeleteShader(vertex);
  glDeleteShader(fragment);

  GLint linked = GL_FALSE;
  glGetProgramiv(program.id_, GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    return Error{"shader program '" + std::string(name) + "': the stages do not link:\n" +
                 program_log(program.id_)};
  }
  return program;
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : id_(std::exchange(other.id_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

void ShaderProgram::use() const {
  glUseProgram(id_);
}

void ShaderProgram::set(const char* uniform, float value) const {
  glUniform1f(glGetUniformLocation(id_, uniform), value);
}

void ShaderProgram::set(const char* uniform, int value) const {
  glUniform1i(glGetUniformLocation(id_, uniform), value);
}

void ShaderProgram::set(const char* uniform, const glm::vec2& value) const {
  glUniform2fv(glGetUniformLocation(id_, uniform), 1, glm::value_ptr(value));
}

void ShaderProgram::set(const char* uniform, const glm::vec3& value) const {
  glUniform3fv(glGetUniformLocation(id_, uniform), 1, glm::value_ptr(value));
}

void ShaderProgram::set(const char* uniform, const glm::mat4& value) const {
  glUniformMatrix4fv(glGetUniformLocation(id_, uniform), 1, GL_FALSE, glm::value_ptr(value));
}

}  // namespace ks::render
