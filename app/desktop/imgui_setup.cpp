#include "app/desktop/imgui_setup.h"

#include <algorithm>
#include <filesystem>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/desktop/recent_projects.h"
#include "ui/panel_arrangement.h"

namespace ks::desktop {
namespace {

constexpr float kFontSize = 15.0f;
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

}  // namespace

std::string imgui_ini_path() {
  namespace fs = std::filesystem;
  const fs::path folder = config_folder();
  if (folder.empty()) return "kinesphere-imgui.ini";
  std::error_code ec;
  fs::create_directories(folder, ec);
  return (folder / "imgui.ini").string();
}

float start_imgui(GLFWwindow* window, const std::string& ini_file) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = ini_file.empty() ? nullptr : ini_file.c_str();
  io.ConfigWindowsMoveFromTitleBarOnly = true;  // dragging inside a panel never moves it
  ImGui::StyleColorsDark();
  ui::make_panels_opaque(ImGui::GetStyle());  // a panel dragged over another hides it

  // Hi-DPI: the content scale says how big text should be; the framebuffer may already be
  // larger than the window (macOS, Wayland), in which case ImGui scales the drawing itself.
  float content_scale = 1.0f, unused = 1.0f;
  glfwGetWindowContentScale(window, &content_scale, &unused);
  int window_width = 1, window_height = 1, framebuffer_width = 1, framebuffer_height = 1;
  glfwGetWindowSize(window, &window_width, &window_height);
  glfwGetFramebufferSize(window, &framebuffer_width, &framebuffer_height);
  const float pixel_ratio =
      window_width > 0 ? static_cast<float>(framebuffer_width) / window_width : 1.0f;
  const float ui_scale = std::max(content_scale / std::max(pixel_ratio, 1.0f), 1.0f);
  ImGui::GetStyle().ScaleAllSizes(ui_scale);
  ImGui::GetStyle().WindowRounding = 0.0f;
  std::error_code ec;
  if (std::filesystem::exists(kFontPath, ec)) {
    io.Fonts->AddFontFromFileTTF(kFontPath, kFontSize * content_scale);
  } else {
    ImFontConfig config;
    config.SizePixels = 13.0f * content_scale;
    io.Fonts->AddFontDefault(&config);
  }
  io.FontGlobalScale = 1.0f / std::max(pixel_ratio, 1.0f);

  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return ui_scale;
}

void stop_imgui() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

}  // namespace ks::desktop
