#pragma once
// Saving what the window shows as a PNG.

#include <string>

#include "core/base/result.h"

struct GLFWwindow;

namespace ks::desktop {

/// Reads the whole default framebuffer (width x height pixels, the back buffer before it is
/// swapped) and writes it to `path` as an RGB PNG, top row first.
Status save_screenshot(const std::string& path, int width, int height);

/// Saves what `window` shows to `path` (see save_screenshot) and returns the process exit code:
/// 0 when saved, 1 when drawing raised an OpenGL error (something was not drawn as intended)
/// or the file could not be written (both said on stderr).
int save_window_screenshot(GLFWwindow* window, const std::string& path);

}  // namespace ks::desktop
