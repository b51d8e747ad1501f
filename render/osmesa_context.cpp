// OffscreenContext on Mesa's OSMesa (llvmpipe). Linked against libOSMesa alone: libGL would route
// the GL calls through glvnd to no context, and nothing would draw (docs/render.md).
#include <GL/osmesa.h>

#include <array>
#include <stdexcept>

#include "gl_context.h"

namespace phplan::render {
namespace {

class OsmesaContext final : public OffscreenContext {
 public:
  explicit OsmesaContext(OSMesaContext context) : context_(context) {}
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current() override {
    // OSMesa binds a client colour buffer; we draw into framebuffer objects, so 1x1 suffices.
    if (!OSMesaMakeCurrent(context_, &unused_pixel_, GL_UNSIGNED_BYTE, 1, 1))
      throw std::runtime_error("render: OSMesaMakeCurrent failed");
  }
  GlProc proc_address(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }
  std::string backend_name() const override { return "OSMesa"; }

 private:
  OSMesaContext context_;
  unsigned int unused_pixel_ = 0;
};

}  // namespace

std::unique_ptr<OffscreenContext> OffscreenContext::create() {
  for (auto [major, minor] : std::array<std::array<int, 2>, 2>{{{4, 5}, {3, 3}}}) {
    const int attributes[] = {OSMESA_FORMAT,  OSMESA_RGBA,         OSMESA_DEPTH_BITS,
                              0,              OSMESA_STENCIL_BITS, 0,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION,
                              major,          OSMESA_CONTEXT_MINOR_VERSION,
                              minor,          0};
    if (OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr))
      return std::make_unique<OsmesaContext>(context);
  }
  throw std::runtime_error(
      "render: OSMesa could not create an OpenGL 3.3 core-profile context (is libosmesa6 "
      "installed, with a Mesa that still ships OSMesa?)");
}

}  // namespace phplan::render
