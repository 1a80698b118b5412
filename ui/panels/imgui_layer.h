// Dear ImGui on the OpenGL2 backend (the one that works under OSMesa and in a GLFW window).
// The layer owns the ImGui context; the window's platform backend, if any, feeds input.
#pragma once

namespace semdp::ui {

class ImGuiLayer {
 public:
  // Precondition: a GL context is current.
  ImGuiLayer();
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Headless frames: no platform backend, so the display size and time step are set here.
  void BeginFrame(int width, int height, float dt_s);
  void EndFrame();  // renders the draw lists into the current framebuffer
  // Ends a frame without drawing it. ImGui lays new windows out over their first frame, so a
  // single headless frame (a screenshot) is preceded by one discarded frame.
  void DiscardFrame();
};

}  // namespace semdp::ui
