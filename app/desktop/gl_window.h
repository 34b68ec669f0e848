#pragma once
// The program's window: GLFW with a current OpenGL 3.3 core context, vsync on and the GL
// functions loaded, or an error that says why there is none.

#include "core/base/result.h"

struct GLFWwindow;

namespace ks::desktop {

/// Opens a window of `width` x `height` screen units (scaled to the monitor where screen units
/// are pixels) and makes its OpenGL 3.3 core context current. The error names what failed: no
/// display, no 3.3 core context, or no GL functions.
Result<GLFWwindow*> open_gl_window(const char* title, int width, int height);

/// Destroys the window and shuts GLFW down; every GL object must be gone before.
void close_gl_window(GLFWwindow* window);

}  // namespace ks::desktop
