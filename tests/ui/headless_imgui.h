#pragma once
// A Dear ImGui context for tests that draw panels without a window: there is no renderer, so
// ImGui only builds its draw lists.

#include <imgui.h>

namespace ks::test {

/// An ImGui context with a built font atlas, alive as long as this object.
struct HeadlessImGui {
  /// Creates the context with a `width` × `height` display and the `backend` flags set.
  HeadlessImGui(float width, float height, ImGuiBackendFlags backend = ImGuiBackendFlags_None) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(width, height);
    io.DeltaTime = 1.0f / 60.0f;
    io.BackendFlags |= backend;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  /// Destroys the context.
  ~HeadlessImGui() { ImGui::DestroyContext(); }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;
};

}  // namespace ks::test
