#include "rasterize.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "gl_context.h"
#include "gl_functions.h"

namespace phplan::render {
namespace {

constexpr int samples = 4;

constexpr const char* vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;  // figure pixels (y down), depth
layout(location = 1) in vec2 texel;
layout(location = 2) in vec4 color;
uniform vec2 figure_size;
out vec2 atlas_texel;
flat out vec4 shape_color;
void main() {
  gl_Position = vec4(2.0 * position.x / figure_size.x - 1.0, 1.0 - 2.0 * position.y / figure_size.y,
                     position.z, 1.0);
  atlas_texel = texel;
  shape_color = color;
}
)";

// Solid geometry reads a fully covered texel; glyph quads are pixel-aligned with their bitmaps,
// so texelFetch gives each pixel its glyph coverage exactly.
constexpr const char* fragment_shader = R"(#version 330 core
in vec2 atlas_texel;
flat in vec4 shape_color;
uniform sampler2D coverage;
out vec4 fragment;
void main() {
  float covered = texelFetch(coverage, ivec2(floor(atlas_texel)), 0).r;
  fragment = vec4(shape_color.rgb, shape_color.a * covered);
}
)";

// The 3D pass: vertices come projected and lit (scene3d.cpp), so the shaders only interpolate.
constexpr const char* solid_vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;  // figure pixels (y down), depth
layout(location = 1) in vec4 color;
uniform vec2 figure_size;
out vec4 vertex_color;
void main() {
  gl_Position = vec4(2.0 * position.x / figure_size.x - 1.0, 1.0 - 2.0 * position.y / figure_size.y,
                     position.z, 1.0);
  vertex_color = color;
}
)";

constexpr const char* solid_fragment_shader = R"(#version 330 core
in vec4 vertex_color;
out vec4 fragment;
void main() { fragment = vertex_color; }
)";

GLuint compile(const GlFunctions& gl, GLenum kind, const char* source) {
  const GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("render: shader does not compile: ") + log);
  }
  return shader;
}

GLuint link_program(const GlFunctions& gl, const char* vertex_source, const char* fragment_source) {
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, compile(gl, GL_VERTEX_SHADER, vertex_source));
  gl.AttachShader(program, compile(gl, GL_FRAGMENT_SHADER, fragment_source));
  gl.LinkProgram(program);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("render: shader program does not link: ") + log);
  }
  return program;
}

GLuint framebuffer(const GlFunctions& gl, int width, int height, int sample_count, bool with_depth) {
  GLuint fbo = 0, color = 0;
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.GenRenderbuffers(1, &color);
  gl.BindRenderbuffer(GL_RENDERBUFFER, color);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, sample_count, GL_RGBA8, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  if (with_depth) {
    GLuint depth = 0;
    gl.GenRenderbuffers(1, &depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, sample_count, GL_DEPTH_COMPONENT24, width,
                                      height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  }
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("render: the off-screen framebuffer is incomplete");
  return fbo;
}

// Uploads vertices into a new buffer bound to `vertex_array` (position and colour attributes).
void upload_solids(const GlFunctions& gl, GLuint vertex_array, const std::vector<Vertex3>& vertices) {
  GLuint buffer = 0;
  gl.BindVertexArray(vertex_array);
  gl.GenBuffers(1, &buffer);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex3)), vertices.data(),
                GL_STATIC_DRAW);
  constexpr auto stride = static_cast<GLsizei>(sizeof(Vertex3));
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex3, x)));
  gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(Vertex3, rgba)));
  gl.EnableVertexAttribArray(0);
  gl.EnableVertexAttribArray(1);
}

// Opaque triangles with depth writes, then the translucent ones farthest first with the depth
// test but no depth writes (mesh3d.h); the depth buffer is cleared afterwards for the overlay.
void draw_solids(const GlFunctions& gl, const Mesh3D& solids, int width, int height) {
  const GLuint program = link_program(gl, solid_vertex_shader, solid_fragment_shader);
  gl.UseProgram(program);
  gl.Uniform2f(gl.GetUniformLocation(program, "figure_size"), static_cast<float>(width),
               static_cast<float>(height));
  GLuint arrays[2] = {};
  gl.GenVertexArrays(2, arrays);
  const std::vector<Vertex3> translucent = solids.translucent_back_to_front();
  upload_solids(gl, arrays[0], solids.opaque());
  upload_solids(gl, arrays[1], translucent);
  gl.DepthFunc(GL_LESS);
  gl.BindVertexArray(arrays[0]);
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(solids.opaque().size()));
  gl.DepthMask(GL_FALSE);
  gl.BindVertexArray(arrays[1]);
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(translucent.size()));
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
}

}  // namespace

// GL objects are not deleted one by one: destroying the context at the end frees them all.
Image rasterize(Mesh& mesh, const GlyphAtlas& atlas, int width, int height, Rgba background, const Mesh3D* solids) {
  const std::unique_ptr<OffscreenContext> context = OffscreenContext::create();
  context->make_current();
  const GlFunctions gl(*context);

  GLint max_renderbuffer = 0, max_texture = 0, max_samples = 0;
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (width > max_renderbuffer || height > max_renderbuffer)
    throw std::runtime_error("render: a " + std::to_string(width) + "x" + std::to_string(height) +
                             " figure exceeds the GL limit of " + std::to_string(max_renderbuffer) +
                             " pixels a side");
  if (atlas.atlas_height() > max_texture)
    throw std::runtime_error("render: too much distinct text for one figure's glyph atlas");
  if (max_samples < samples)
    throw std::runtime_error("render: the GL context offers no 4x multisampling");

  const GLuint multisampled = framebuffer(gl, width, height, samples, true);
  const GLuint resolved = framebuffer(gl, width, height, 0, false);

  const GLuint program = link_program(gl, vertex_shader, fragment_shader);
  gl.UseProgram(program);
  gl.Uniform2f(gl.GetUniformLocation(program, "figure_size"), static_cast<float>(width),
               static_cast<float>(height));
  gl.Uniform1i(gl.GetUniformLocation(program, "coverage"), 0);

  GLuint texture = 0;
  gl.ActiveTexture(GL_TEXTURE0);
  gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, GlyphAtlas::atlas_width, atlas.atlas_height(), 0, GL_RED,
                GL_UNSIGNED_BYTE, atlas.texels().data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  const std::vector<DrawRun> runs = mesh.runs();
  const std::vector<Vertex> vertices = mesh.finish_vertices();
  GLuint vertex_array = 0, buffer = 0;
  gl.GenVertexArrays(1, &vertex_array);
  gl.BindVertexArray(vertex_array);
  gl.GenBuffers(1, &buffer);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                vertices.data(), GL_STATIC_DRAW);
  constexpr auto stride = static_cast<GLsizei>(sizeof(Vertex));
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, x)));
  gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                         reinterpret_cast<void*>(offsetof(Vertex, texel_x)));
  gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                         reinterpret_cast<void*>(offsetof(Vertex, rgba)));
  for (GLuint attribute : {0u, 1u, 2u}) gl.EnableVertexAttribArray(attribute);

  gl.BindFramebuffer(GL_FRAMEBUFFER, multisampled);
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f,
                background.a / 255.0f);
  gl.ClearDepth(1.0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.Enable(GL_DEPTH_TEST);
  if (solids) {
    draw_solids(gl, *solids, width, height);
    gl.UseProgram(program);
    gl.BindVertexArray(vertex_array);
  }
  gl.DepthFunc(GL_LESS);  // later shapes are nearer; a shape's own overlaps fail the test
  for (const DrawRun& run : runs) {
    if (run.clip) {
      // Scissor rectangles count rows from the bottom.
      gl.Enable(GL_SCISSOR_TEST);
      gl.Scissor(run.clip->x, height - run.clip->y - run.clip->height, run.clip->width,
                 run.clip->height);
    } else {
      gl.Disable(GL_SCISSOR_TEST);
    }
    gl.DrawArrays(GL_TRIANGLES, static_cast<GLint>(run.first), static_cast<GLsizei>(run.count));
  }
  gl.Disable(GL_SCISSOR_TEST);

  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, multisampled);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved);
  gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width) * height * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR)
    throw std::runtime_error("render: OpenGL error " + std::to_string(error) + " while drawing");

  Image image{width, height, std::vector<std::uint8_t>(bottom_up.size())};
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
  for (int row = 0; row < height; ++row)
    std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>(row * row_bytes), row_bytes,
                image.rgba.begin() + static_cast<std::ptrdiff_t>((height - 1 - row) * row_bytes));
  return image;
}

}  // namespace phplan::render
