#include "ui/panels/font_atlas.h"

#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <cmath>

namespace semdp::ui {

namespace {
constexpr float kDefaultFontPx = 13;  // ImGui's built-in font
}  // namespace

float FontPxFor(float scale) {
  return std::round(kDefaultFontPx * scale);
}

float AtlasFontPx() {
  const ImGuiIO& io = ImGui::GetIO();
  return io.Fonts->Fonts.empty() ? kDefaultFontPx : io.Fonts->Fonts[0]->FontSize;
}

bool UseFontScale(float scale) {
  const float px = FontPxFor(scale);
  if (!(px >= 6) || px == AtlasFontPx()) return false;
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig config;
  config.SizePixels = px;
  io.Fonts->AddFontDefault(&config);
  // The backend uploads the new atlas; the old texture goes first.
  ImGui_ImplOpenGL2_DestroyFontsTexture();
  ImGui_ImplOpenGL2_CreateFontsTexture();
  return true;
}

}  // namespace semdp::ui
