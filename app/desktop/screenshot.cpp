#include "app/desktop/screenshot.h"

#include <algorithm>
#include <vector>

#include <glad/gl.h>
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

}  // namespace ks::desktop
