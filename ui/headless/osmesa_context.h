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
  // Makes this context current on the calling thread (several contexts, or a caller that moves
  // between threads, as a Python program may). Throws semdp::Error (runtime) if OSMesa cannot.
  void MakeCurrent();

 private:
  void* context_ = nullptr;
  int width_ = 0, height_ = 0;
  std::vector<unsigned char> buffer_;
};

}  // namespace semdp::ui
