#include "gl_functions.h"

#include <stdexcept>
#include <string>

namespace phplan::render {

GlFunctions::GlFunctions(const OffscreenContext& context) {
#define PHPLAN_GL_LOAD(type, name)                                                   \
  name = reinterpret_cast<type>(context.proc_address("gl" #name));                  \
  if (!name)                                                                         \
    throw std::runtime_error("render: " + context.backend_name() +                  \
                             " provides no OpenGL entry point gl" #name);
  PHPLAN_GL_FUNCTIONS(PHPLAN_GL_LOAD)
#undef PHPLAN_GL_LOAD
}

}  // namespace phplan::render
