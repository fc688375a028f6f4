#include "sim/render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "scenes/mesh.h"

namespace supportbench {

namespace {

// Near clipping plane of every view (m); the far plane is at infinity.
constexpr double kNearPlane_m = 0.05;

// One vertex of the scene mesh, in the world frame.
struct Vertex {
  float p_W[3];
  float n_W[3];
  float color[3];
  std::uint32_t label;
};

// Shaders: camera-frame position and normal out of the vertex stage; the fragment stage
// writes depth p_C.z as a float, |cos| of the incidence angle, the label and Lambert colour.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 p_W;
layout(location = 1) in vec3 n_W;
layout(location = 2) in vec3 color_in;
layout(location = 3) in uint label_in;
uniform mat3 R_CW;
uniform vec3 p_CoWo_C;
uniform mat4 clip_from_camera;
out vec3 p_C;
out vec3 n_C;
out vec3 color;
flat out uint label;
void main() {
  p_C = R_CW * p_W + p_CoWo_C;
  n_C = R_CW * n_W;
  color = color_in;
  label = label_in;
  gl_Position = clip_from_camera * vec4(p_C, 1.0);
}
)";

const char* kFullFragmentShader = R"(#version 330 core
in vec3 p_C;
in vec3 n_C;
in vec3 color;
flat in uint label;
layout(location = 0) out float out_depth;
layout(location = 1) out float out_cos;
layout(location = 2) out uint out_label;
layout(location = 3) out vec4 out_color;
void main() {
  float c = abs(dot(normalize(n_C), normalize(p_C)));
  out_depth = p_C.z;
  out_cos = c;
  out_label = label;
  out_color = vec4(color * (0.25 + 0.75 * c), 1.0);
}
)";

const char* kDepthFragmentShader = R"(#version 330 core
in vec3 p_C;
layout(location = 0) out float out_depth;
void main() { out_depth = p_C.z; }
)";

// Depth-buffer-only pass: no colour output; depth is linearised from reverse-z on the CPU.
const char* kEmptyFragmentShader = R"(#version 330 core
void main() {}
)";

GLuint CompileShader(GLenum type, const char* source) {
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("renderer: shader compile failed: ") + log);
  }
  return shader;
}

GLuint LinkProgram(const char* vs_source, const char* fs_source) {
  const GLuint vs = CompileShader(GL_VERTEX_SHADER, vs_source);
  const GLuint fs = CompileShader(GL_FRAGMENT_SHADER, fs_source);
  GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("renderer: shader link failed: ") + log);
  }
  return program;
}

void CheckGl(const char* where) {
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) {
    throw std::runtime_error(std::string("renderer: GL error ") + std::to_string(err) + " in " +
                             where);
  }
}

// Appends the mesh of one object (scenes/mesh.h), tessellated in its body frame and posed in W.
void AppendObject(const Object& object, std::uint32_t label, const Eigen::Vector3f& color,
                  std::vector<Vertex>* vertices, std::vector<std::uint32_t>* indices) {
  const Eigen::Isometry3d X_WB = object.X_WB();
  const auto base = static_cast<std::uint32_t>(vertices->size());
  const TriangleMesh mesh = TessellateShape(object.shape);
  for (std::size_t k = 0; k < mesh.p_B.size(); ++k) {
    const Eigen::Vector3d p_W = X_WB * mesh.p_B[k];
    const Eigen::Vector3d n_W = X_WB.linear() * mesh.n_B[k];
    Vertex v;
    for (int i = 0; i < 3; ++i) {
      v.p_W[i] = static_cast<float>(p_W[i]);
      v.n_W[i] = static_cast<float>(n_W[i]);
      v.color[i] = color[i];
    }
    v.label = label;
    vertices->push_back(v);
  }
  for (const std::uint32_t index : mesh.triangles) indices->push_back(base + index);
}

}  // namespace

Eigen::Vector3d ObjectColor(int index, bool is_static) {
  if (is_static) return {150, 150, 150};
  // Hue by the golden ratio, full saturation-ish, bright value.
  const double hue = std::fmod(0.1 + 0.61803398875 * index, 1.0) * 6.0;
  const double s = 0.75, v = 0.95;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  Eigen::Vector3d rgb;
  switch (sector) {
    case 0:
      rgb = {v, t, p};
      break;
    case 1:
      rgb = {q, v, p};
      break;
    case 2:
      rgb = {p, v, t};
      break;
    case 3:
      rgb = {p, q, v};
      break;
    case 4:
      rgb = {t, p, v};
      break;
    default:
      rgb = {v, p, q};
      break;
  }
  return 255.0 * rgb;
}

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> default_buffer = std::vector<unsigned char>(4 * 4 * 4);
  bool reverse_z = false;
  GLuint full_program = 0, depth_program = 0, empty_program = 0;
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei index_count = 0;
  GLuint fbo = 0, depth_rb = 0;
  GLuint color_rb[4] = {0, 0, 0, 0};  // depth_m, cos_incidence, label, rgba
  int fbo_width = 0, fbo_height = 0;
  std::vector<std::uint8_t> rgba;  // colour read-back scratch

  // Makes the context current on the calling thread.
  void MakeCurrent() {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, default_buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) {
      throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
    }
  }

  // (Re)allocates the framebuffer: float depth, float cos, 16-bit label, RGBA8, depth32F.
  void EnsureFramebuffer(int width, int height) {
    if (fbo && width == fbo_width && height == fbo_height) return;
    if (!fbo) {
      glGenFramebuffers(1, &fbo);
      glGenRenderbuffers(4, color_rb);
      glGenRenderbuffers(1, &depth_rb);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    const GLenum formats[4] = {GL_R32F, GL_R32F, GL_R16UI, GL_RGBA8};
    for (int i = 0; i < 4; ++i) {
      glBindRenderbuffer(GL_RENDERBUFFER, color_rb[i]);
      glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_RENDERBUFFER,
                                color_rb[i]);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("renderer: framebuffer incomplete, status " +
                               std::to_string(status));
    }
    CheckGl("framebuffer setup");
    fbo_width = width;
    fbo_height = height;
  }

  // Clears, sets the camera uniforms and draws the scene with `program` into `n` buffers.
  void Draw(const CameraView& view, GLuint program, int n_buffers) {
    const CameraIntrinsics& k = view.intrinsics;
    k.Validate();
    MakeCurrent();
    EnsureFramebuffer(k.width, k.height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    const GLenum buffers[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                               GL_COLOR_ATTACHMENT3};
    if (n_buffers > 0) {
      glDrawBuffers(n_buffers, buffers);
    } else {
      glDrawBuffer(GL_NONE);
    }
    glViewport(0, 0, k.width, k.height);
    // Background: depth 0, cos 0, label 0, black.
    const GLfloat zero_f[4] = {0, 0, 0, 0};
    const GLuint zero_u[4] = {0, 0, 0, 0};
    for (int i = 0; i < n_buffers; ++i) {
      if (i == 2) {
        glClearBufferuiv(GL_COLOR, i, zero_u);
      } else {
        glClearBufferfv(GL_COLOR, i, zero_f);
      }
    }
    const GLfloat clear_depth = reverse_z ? 0.0f : 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &clear_depth);
    if (index_count == 0) return;

    // Projection of OpenCV camera coordinates: GL window row j is image row v = j (so the
    // read-back needs no flip) and pixel centres sample u, v at integer values. Depth for
    // visibility only: reverse infinite z with [0, 1] clip depth, near plane 5 cm.
    const double W = k.width, H = k.height, near = kNearPlane_m;
    Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
    P(0, 0) = 2 * k.fx / W;
    P(0, 2) = (2 * k.cx + 1) / W - 1;
    P(1, 1) = 2 * k.fy / H;
    P(1, 2) = (2 * k.cy + 1) / H - 1;
    P(3, 2) = 1;
    if (reverse_z) {
      P(2, 3) = near;  // z_ndc = near / z in (0, 1]
    } else {
      const double far = 100.0;
      P(2, 2) = (far + near) / (far - near);
      P(2, 3) = -2 * far * near / (far - near);
    }
    const Eigen::Isometry3d X_CW = view.X_CW();
    const Eigen::Matrix4f P_f = P.cast<float>();
    const Eigen::Matrix3f R_CW = X_CW.linear().cast<float>();
    const Eigen::Vector3f p_CoWo_C = X_CW.translation().cast<float>();

    glUseProgram(program);
    glUniformMatrix3fv(glGetUniformLocation(program, "R_CW"), 1, GL_FALSE, R_CW.data());
    glUniform3fv(glGetUniformLocation(program, "p_CoWo_C"), 1, p_CoWo_C.data());
    glUniformMatrix4fv(glGetUniformLocation(program, "clip_from_camera"), 1, GL_FALSE, P_f.data());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(reverse_z ? GL_GREATER : GL_LESS);
    // Meshes are closed and counter-clockwise from outside; the y flip makes that clockwise.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);
    CheckGl("draw");
  }

  // Reads colour attachment `i` into `out` (tightly packed rows, row 0 = image row 0).
  void Read(int i, GLenum format, GLenum type, void* out, int width, int height) {
    glReadBuffer(GL_COLOR_ATTACHMENT0 + i);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, format, type, out);
    CheckGl("read-back");
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  // A GL 4.5 core context; its own 4x4 buffer is unused, all drawing goes to an FBO.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->context) {
    throw std::runtime_error("renderer: OSMesaCreateContextAttribs (GL 4.5 core) failed");
  }
  impl_->MakeCurrent();
  if (!glGetString(GL_VERSION)) {
    throw std::runtime_error(
        "renderer: GL_VERSION is null: gl* calls are not bound to OSMesa (is glvnd's libGL "
        "on the link line?)");
  }
  // Reverse-z needs glClipControl (GL 4.5), which libOSMesa does not export by name.
  using ClipControlFn = void (*)(GLenum, GLenum);
  auto clip_control = reinterpret_cast<ClipControlFn>(OSMesaGetProcAddress("glClipControl"));
  if (clip_control) {
    clip_control(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    impl_->reverse_z = glGetError() == GL_NO_ERROR;
  }
  // Programs and the (empty) vertex arrays.
  impl_->full_program = LinkProgram(kVertexShader, kFullFragmentShader);
  impl_->depth_program = LinkProgram(kVertexShader, kDepthFragmentShader);
  impl_->empty_program = LinkProgram(kVertexShader, kEmptyFragmentShader);
  glGenVertexArrays(1, &impl_->vao);
  glGenBuffers(1, &impl_->vbo);
  glGenBuffers(1, &impl_->ebo);
  glBindVertexArray(impl_->vao);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, impl_->ebo);
  const GLsizei stride = sizeof(Vertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(Vertex, p_W)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(Vertex, n_W)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(Vertex, color)));
  glEnableVertexAttribArray(3);
  glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, stride,
                         reinterpret_cast<void*>(offsetof(Vertex, label)));
  CheckGl("context setup");
}

Renderer::~Renderer() {
  if (!impl_->context) return;
  // Free GL objects with the context current, then the context itself.
  if (OSMesaMakeCurrent(impl_->context, impl_->default_buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    glDeleteProgram(impl_->full_program);
    glDeleteProgram(impl_->depth_program);
    glDeleteProgram(impl_->empty_program);
    glDeleteBuffers(1, &impl_->vbo);
    glDeleteBuffers(1, &impl_->ebo);
    glDeleteVertexArrays(1, &impl_->vao);
    if (impl_->fbo) {
      glDeleteFramebuffers(1, &impl_->fbo);
      glDeleteRenderbuffers(4, impl_->color_rb);
      glDeleteRenderbuffers(1, &impl_->depth_rb);
    }
  }
  OSMesaDestroyContext(impl_->context);
}

void Renderer::SetScene(const Scene& scene) {
  if (scene.objects.size() > 65535) {
    throw std::invalid_argument("renderer: at most 65535 objects fit 16-bit labels, got " +
                                std::to_string(scene.objects.size()));
  }
  // Tessellate every object in the world frame into one indexed mesh.
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    const Eigen::Vector3f color =
        (ObjectColor(static_cast<int>(i), o.is_static) / 255.0).cast<float>();
    AppendObject(o, static_cast<std::uint32_t>(i + 1), color, &vertices, &indices);
  }
  // Upload once; frames only change uniforms.
  impl_->MakeCurrent();
  glBindVertexArray(impl_->vao);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->vbo);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, impl_->ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(std::uint32_t), indices.data(),
               GL_STATIC_DRAW);
  impl_->index_count = static_cast<GLsizei>(indices.size());
  CheckGl("scene upload");
}

std::size_t Renderer::triangle_count() const { return impl_->index_count / 3; }

RenderedImages Renderer::Render(const CameraView& view, unsigned channels) {
  RenderedImages out;
  Render(view, channels, &out);
  return out;
}

void Renderer::Render(const CameraView& view, unsigned channels, RenderedImages* out) {
  const int W = view.intrinsics.width, H = view.intrinsics.height;
  out->width = W;
  out->height = H;
  // All four buffers are drawn; only the requested ones are read back.
  impl_->Draw(view, impl_->full_program, 4);
  const std::size_t n = static_cast<std::size_t>(W) * H;
  auto read_or_clear = [&](bool wanted, auto* buffer, std::size_t size, auto&& read) {
    if (!wanted) {
      buffer->clear();
      return;
    }
    buffer->resize(size);
    read(buffer->data());
  };
  const bool depth = channels & kRenderDepth;
  read_or_clear(depth, &out->depth_m, n,
                [&](float* p) { impl_->Read(0, GL_RED, GL_FLOAT, p, W, H); });
  read_or_clear(depth, &out->cos_incidence, n,
                [&](float* p) { impl_->Read(1, GL_RED, GL_FLOAT, p, W, H); });
  read_or_clear(channels & kRenderLabel, &out->label, n, [&](std::uint16_t* p) {
    impl_->Read(2, GL_RED_INTEGER, GL_UNSIGNED_SHORT, p, W, H);
  });
  // Colour: RGBA is the read-back format that needs no conversion; alpha is dropped here.
  read_or_clear(channels & kRenderColor, &out->rgb, 3 * n, [&](std::uint8_t* p) {
    impl_->rgba.resize(4 * n);
    impl_->Read(3, GL_RGBA, GL_UNSIGNED_BYTE, impl_->rgba.data(), W, H);
    for (std::size_t i = 0; i < n; ++i) {
      p[3 * i] = impl_->rgba[4 * i];
      p[3 * i + 1] = impl_->rgba[4 * i + 1];
      p[3 * i + 2] = impl_->rgba[4 * i + 2];
    }
  });
}

void Renderer::RenderDepth(const CameraView& view, std::vector<float>* depth_m) {
  const int W = view.intrinsics.width, H = view.intrinsics.height;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  depth_m->resize(n);
  if (!impl_->reverse_z) {
    // Without glClipControl: the float colour pass.
    impl_->Draw(view, impl_->depth_program, 1);
    impl_->Read(0, GL_RED, GL_FLOAT, depth_m->data(), W, H);
    return;
  }
  // Depth buffer only; reverse infinite z stores near / z, so z = near / d, with the
  // relative precision of a float (~1e-7 m at 1 m). Background (d = 0) stays 0.
  impl_->Draw(view, impl_->empty_program, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, depth_m->data());
  CheckGl("depth read-back");
  const float near = static_cast<float>(kNearPlane_m);
  for (float& d : *depth_m) d = d > 0 ? near / d : 0.0f;
}

Renderer& SharedRenderer() {
  static Renderer renderer;
  return renderer;
}

std::mutex& SharedRendererMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace supportbench
