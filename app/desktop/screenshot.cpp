#include "app/desktop/screenshot.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <stb/stb_image_write.h>

namespace ks::desktop {

Status save_screenshot(const std::string& path, int width, int height) {
  if (width <= 0 || height <= 0) return Error{path + ": the window has no pixels to save"};
  const size_t row = static_cast<size_t>(width) * 3;
  std::vector<unsigned char> pixels(row * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // GL rows run bottom-up, PNG rows top-down.
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(row * y),
                     pixels.begin() + static_cast<std::ptrdiff_t>(row * (y + 1)),
                     pixels.begin() + static_cast<std::ptrdiff_t>(row * (height - 1 - y)));
  }
  if (stbi_write_png(path.c_str(), width, height, 3, pixels.data(), static_cast<int>(row)) == 0) {
    return Error{path + ": cannot write the PNG file"};
  }
  return Ok{};
}

int save_window_screenshot(GLFWwindow* window, const std::string& path) {
  bool gl_failed = false;
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
    std::fprintf(stderr, "kinesphere: OpenGL error 0x%04x while drawing\n", error);
    gl_failed = true;
  }
  if (gl_failed) return 1;
  int width = 0, height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  if (const Status saved = save_screenshot(path, width, height); !saved) {
    std::fprintf(stderr, "kinesphere: %s\n", saved.error().message.c_str());
    return 1;
  }
  return 0;
}

}  // namespace ks::desktop
