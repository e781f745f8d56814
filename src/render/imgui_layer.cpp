#include "imgui_layer.h"

#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <cmath>

namespace a3::render {

namespace {
constexpr float kDefaultFontPixels = 13.0f;  // ImGui's default font (ProggyClean) at scale 1
}

ImguiLayer::ImguiLayer() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini written into the current folder
  io.LogFilename = nullptr;
  ImGui_ImplOpenGL2_Init();
}

ImguiLayer::~ImguiLayer() {
  ImGui_ImplOpenGL2_Shutdown();
  ImGui::DestroyContext();
}

void ImguiLayer::setScale(float scale) {
  if (scale == scale_) return;
  scale_ = scale;
  // The font rasterized at its size (crisp), not the scale-1 atlas magnified (blurred).
  ImGuiIO& io = ImGui::GetIO();
  ImGui_ImplOpenGL2_DestroyFontsTexture();
  io.Fonts->Clear();
  ImFontConfig font;
  font.SizePixels = std::round(kDefaultFontPixels * scale);
  io.Fonts->AddFontDefault(&font);
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0.0f;
  style.WindowBorderSize = 0.0f;
  style.Colors[ImGuiCol_WindowBg].w = 1.0f;  // opaque: the scene is never seen through it
  style.ScaleAllSizes(scale);
}

void ImguiLayer::newFrame(int width, int height, double dt, float scale) {
  setScale(scale);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DeltaTime = dt > 0 ? float(dt) : 1.0f / 60.0f;
  ImGui_ImplOpenGL2_NewFrame();  // makes the font texture when there is none
  ImGui::NewFrame();
}

void ImguiLayer::render() {
  ImGui::Render();
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
}

void ImguiLayer::discard() { ImGui::EndFrame(); }

}  // namespace a3::render
