// The off-screen OpenGL backend (docs/render.md): a core-profile context that draws only into
// framebuffer objects, so it needs no window and no size. Exactly one implementation is linked
// into phplan_render (osmesa_context.cpp today; an egl_context.cpp would define the same
// factory), and everything else reaches GL only through proc_address().
#pragma once

#include <memory>
#include <string>

namespace phplan::render {

using GlProc = void (*)();

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  // A GL 4.5 (or at least 3.3) core-profile context; std::runtime_error when none can be made.
  static std::unique_ptr<OffscreenContext> create();

  // Binds the context to the calling thread; GL calls go to it until it is destroyed.
  virtual void make_current() = 0;
  // A GL entry point by name (for example "glDrawArrays"), nullptr when there is none.
  virtual GlProc proc_address(const char* name) const = 0;
  // The backend's name for messages, for example "OSMesa".
  virtual std::string backend_name() const = 0;
};

}  // namespace phplan::render
