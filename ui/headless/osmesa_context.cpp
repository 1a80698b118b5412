#include "ui/headless/osmesa_context.h"

#include <GL/osmesa.h>

#include "engine/core/error.h"

namespace semdp::ui {

OsMesaContext::OsMesaContext(int width, int height) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx == nullptr) ThrowRuntime("OSMesa could not create an OpenGL context");
  buffer_.assign(4 * static_cast<size_t>(width) * height, 0);
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    ThrowRuntime("OSMesa could not make its context current");
  }
  context_ = ctx;
  width_ = width;
  height_ = height;
}

void OsMesaContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_))
    ThrowRuntime("OSMesa could not make its context current");
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

}  // namespace semdp::ui
