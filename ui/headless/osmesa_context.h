// A headless OpenGL context on OSMesa (Mesa's software rasteriser): no display, no GPU.
// MuJoCo renders into its own offscreen framebuffer inside it.
#pragma once
#include <vector>

namespace semdp::ui {

class OsMesaContext {
 public:
  // Creates and makes current a compatibility-profile context with a width x height RGBA
  // window buffer. Throws semdp::Error (runtime) if OSMesa cannot.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

 private:
  void* context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace semdp::ui
