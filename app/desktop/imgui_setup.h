#pragma once
// Dear ImGui for the program's window: its context, fonts and style at the window's content
// scale, and the GLFW and OpenGL 3 backends.

#include <string>

struct GLFWwindow;

namespace ks::desktop {

/// Creates the ImGui context for `window` and returns the UI scale (1 on a normal screen).
/// The panel arrangement is kept in `ini_file`, which must outlive the context; an empty
/// `ini_file` keeps none (a screenshot always shows the default layout).
float start_imgui(GLFWwindow* window, const std::string& ini_file);

/// Shuts the backends down and destroys the context.
void stop_imgui();

/// Where ImGui keeps the user's panel arrangement between runs (in the settings folder, created
/// if needed; in the current folder when there is none).
std::string imgui_ini_path();

}  // namespace ks::desktop
