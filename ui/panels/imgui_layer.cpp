#include "ui/panels/imgui_layer.h"

#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include "ui/render/gl_headers.h"

namespace semdp::ui {

ImGuiLayer::ImGuiLayer() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // headless frames keep no layout file
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  ImGui_ImplOpenGL2_Init();
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL2_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::BeginFrame(int width, int height, float dt_s) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = dt_s > 0 ? dt_s : 1.0f / 30.0f;
  ImGui_ImplOpenGL2_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::EndFrame() {
  ImGui::Render();
  glActiveTexture(GL_TEXTURE0);  // MuJoCo leaves unit 1 active: panels would be invisible
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
}

void ImGuiLayer::DiscardFrame() {
  ImGui::Render();
}

}  // namespace semdp::ui
