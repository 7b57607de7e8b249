#define GL_GLEXT_PROTOTYPES
#include "vesselsim/render/renderer.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>

#include "vesselsim/render/ned_to_gl.hpp"
#include "vesselsim/render/text_overlay.hpp"

namespace vesselsim::render {
namespace {

// Lambert plus ambient for the boat; for the water a Fresnel-like reflection of the sky and a
// specular sun glint; both fade into the sky colour with distance so that depth reads at a glance.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 view_projection;
out vec3 world_position;
out vec3 world_normal;
void main() {
  vec4 p = model * vec4(position, 1.0);
  world_position = p.xyz;
  world_normal = mat3(model) * normal;
  gl_Position = view_projection * p;
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
uniform vec3 color;
uniform vec3 eye;
uniform vec3 sun;
uniform vec3 sky;
uniform float alpha;
uniform int is_water;
uniform float fog_distance;
out vec4 fragment;
void main() {
  vec3 n = normalize(world_normal);
  vec3 v = normalize(eye - world_position);
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = max(dot(n, sun), 0.0);
  vec3 c;
  float a = alpha;
  if (is_water == 1) {
    float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
    vec3 h = normalize(sun + v);
    float glint = pow(max(dot(n, h), 0.0), 120.0);
    c = mix(color * (0.35 + 0.65 * diffuse), sky, fresnel) + vec3(glint);
    a = mix(alpha, 1.0, fresnel);
  } else {
    c = color * (0.28 + 0.72 * diffuse);
  }
  float fog = 1.0 - exp(-length(eye - world_position) / fog_distance);
  fragment = vec4(mix(c, sky, fog * fog), a);
}
)";

GLuint Compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw RenderError(std::string("shader compile failed: ") + log);
  }
  return s;
}

Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

// Flat-shaded triangles: each triangle's three vertices carry its face normal.
std::vector<float> FlatVertices(const hydro::TriangleMesh& mesh) {
  std::vector<float> out;
  out.reserve(mesh.triangles.size() * 18);
  for (const auto& t : mesh.triangles) {
    const hydro::Vec3 a = mesh.vertices[static_cast<std::size_t>(t[0])], b = mesh.vertices[static_cast<std::size_t>(t[1])],
                      c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const hydro::Vec3 n = (b - a).cross(c - a).normalized();
    for (const hydro::Vec3& p : {a, b, c}) {
      out.insert(out.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                             static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())});
    }
  }
  return out;
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0;
  GLsizei count = 0;
  Eigen::Vector3f color;
};

void SetupAttributes() {
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
}

}  // namespace

struct Renderer::Impl {
  int width, height;
  VesselVisual vessel;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer (the resolved image lands here)
  GLuint program = 0, fbo = 0, color_rb = 0, depth_rb = 0;
  GLuint water_vao = 0, water_vbo = 0, water_ibo = 0;
  GLsizei water_indices = 0;
  std::vector<GpuMesh> parts;
  static constexpr int kGrid = 128;  // water vertices per side
  static constexpr int kSamples = 2;  // multisampling: 4 costs llvmpipe 40 % more time than 2

  Impl(int w, int h, VesselVisual v) : width(w), height(h), vessel(std::move(v)) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    // VESSELSIM_OSMESA_DISABLE=1 makes the context fail as on a machine without a usable OSMesa, so
    // that the failure path can be tested and seen.
    const char* disable = std::getenv("VESSELSIM_OSMESA_DISABLE");
    context = disable && std::string(disable) == "1" ? nullptr : OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context) throw RenderError("OSMesa could not create an OpenGL 3.3 core context");
    buffer.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
      OSMesaDestroyContext(context);
      throw RenderError("OSMesa could not make a " + std::to_string(w) + "x" + std::to_string(h) + " buffer current");
    }
    const GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader), fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    // 4x multisampled target, resolved into OSMesa's buffer by a blit.
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, color_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
    glGenRenderbuffers(1, &depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("the multisampled framebuffer is incomplete");
    }
    for (const VisualPart& p : vessel.parts) {
      GpuMesh g;
      const std::vector<float> data = FlatVertices(p.mesh_B);
      glGenVertexArrays(1, &g.vao);
      glBindVertexArray(g.vao);
      glGenBuffers(1, &g.vbo);
      glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
      SetupAttributes();
      g.count = static_cast<GLsizei>(data.size() / 6);
      g.color = p.color;
      parts.push_back(g);
    }
    glGenVertexArrays(1, &water_vao);
    glBindVertexArray(water_vao);
    glGenBuffers(1, &water_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, water_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(kGrid * kGrid * 6 * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
    SetupAttributes();
    std::vector<GLuint> idx;
    for (int i = 0; i + 1 < kGrid; ++i) {
      for (int j = 0; j + 1 < kGrid; ++j) {
        const GLuint a = static_cast<GLuint>(i * kGrid + j), b = a + 1, c = a + kGrid, d = c + 1;
        idx.insert(idx.end(), {a, c, b, b, c, d});
      }
    }
    glGenBuffers(1, &water_ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, water_ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(GLuint)), idx.data(), GL_STATIC_DRAW);
    water_indices = static_cast<GLsizei>(idx.size());
  }

  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }

  // The water patch: a grid centred on the camera target whose spacing grows away from the centre
  // (fine near the boat, coarse towards the horizon), heights from the wave field, normals from
  // central differences of the heights.
  void UploadWater(const Frame& f, double half_extent) {
    std::vector<double> coord(kGrid);
    for (int i = 0; i < kGrid; ++i) {
      const double u = 2.0 * i / (kGrid - 1) - 1.0;  // -1 .. 1
      coord[static_cast<std::size_t>(i)] = half_extent * u * (0.25 + 0.75 * u * u);
    }
    const double cx = f.camera.target_N.x(), cy = f.camera.target_N.y();
    std::vector<double> eta(static_cast<std::size_t>(kGrid * kGrid), 0.0);
    if (f.waves && !f.waves->IsCalm()) {
      // Evaluating every wave component at every grid vertex is most of the frame's CPU time: two
      // threads share the rows (the field is immutable, so this is safe).
      const auto rows = [&](int from, int to) {
        for (int i = from; i < to; ++i) {
          for (int j = 0; j < kGrid; ++j) {
            eta[static_cast<std::size_t>(i * kGrid + j)] =
                f.waves->Elevation(cx + coord[static_cast<std::size_t>(i)], cy + coord[static_cast<std::size_t>(j)], f.t);
          }
        }
      };
      std::thread half(rows, 0, kGrid / 2);
      rows(kGrid / 2, kGrid);
      half.join();
    }
    std::vector<float> data(static_cast<std::size_t>(kGrid * kGrid * 6));
    const Eigen::Matrix3d C = NedToGlMatrix();
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        const auto at = [&](int a, int b) { return eta[static_cast<std::size_t>(a * kGrid + b)]; };
        const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, kGrid - 1), j0 = std::max(j - 1, 0), j1 = std::min(j + 1, kGrid - 1);
        const double dx = coord[static_cast<std::size_t>(i1)] - coord[static_cast<std::size_t>(i0)];
        const double dy = coord[static_cast<std::size_t>(j1)] - coord[static_cast<std::size_t>(j0)];
        const double sx = (at(i1, j) - at(i0, j)) / dx, sy = (at(i, j1) - at(i, j0)) / dy;
        // Surface z_N = -eta(x, y): the upward normal in NED is (sx, sy, -1) normalised.
        const Eigen::Vector3d n_N = Eigen::Vector3d(sx, sy, -1).normalized();
        const Eigen::Vector3d p_N(cx + coord[static_cast<std::size_t>(i)], cy + coord[static_cast<std::size_t>(j)], -at(i, j));
        const Eigen::Vector3d p = C * p_N, n = C * n_N;
        float* d = &data[static_cast<std::size_t>((i * kGrid + j) * 6)];
        for (int k = 0; k < 3; ++k) d[k] = static_cast<float>(p[k]), d[3 + k] = static_cast<float>(n[k]);
      }
    }
    glBindBuffer(GL_ARRAY_BUFFER, water_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data());
  }

  Image Render(const Frame& f) {
    OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height);
    const Eigen::Vector3f sky(0.70f, 0.80f, 0.90f);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, width, height);
    glClearColor(sky.x(), sky.y(), sky.z(), 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glUseProgram(program);
    const Eigen::Matrix4f vp = ToFloat(ProjectionMatrix(f.camera, static_cast<double>(width) / height) * ViewMatrix(f.camera));
    const Eigen::Vector3f eye = NedToGl(f.camera.eye_N).cast<float>();
    const Eigen::Vector3f sun = NedToGl(Eigen::Vector3d(-0.4, 0.5, -0.75).normalized()).cast<float>();
    const double distance = (f.camera.eye_N - f.camera.target_N).norm();
    const auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
    glUniformMatrix4fv(loc("view_projection"), 1, GL_FALSE, vp.data());
    glUniform3fv(loc("eye"), 1, eye.data());
    glUniform3fv(loc("sun"), 1, sun.data());
    glUniform3fv(loc("sky"), 1, sky.data());
    glUniform1f(loc("fog_distance"), static_cast<float>(std::max(8.0 * distance, 20.0)));

    Eigen::Matrix4d model_N = Eigen::Matrix4d::Identity();  // body -> GL world
    model_N.topLeftCorner<3, 3>() = NedToGlMatrix() * f.pose.R_NB;
    model_N.topRightCorner<3, 1>() = NedToGl(f.pose.p_NB_N);
    const Eigen::Matrix4f model = ToFloat(model_N);
    glUniformMatrix4fv(loc("model"), 1, GL_FALSE, model.data());
    glUniform1i(loc("is_water"), 0);
    glUniform1f(loc("alpha"), 1.0f);
    glDisable(GL_BLEND);
    for (const GpuMesh& g : parts) {
      glUniform3fv(loc("color"), 1, g.color.data());
      glBindVertexArray(g.vao);
      glDrawArrays(GL_TRIANGLES, 0, g.count);
    }

    UploadWater(f, std::max(60.0 * vessel.length, 3.0 * distance));
    const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
    glUniformMatrix4fv(loc("model"), 1, GL_FALSE, identity.data());
    glUniform1i(loc("is_water"), 1);
    glUniform1f(loc("alpha"), 0.72f);
    const Eigen::Vector3f water(0.05f, 0.22f, 0.30f);
    glUniform3fv(loc("color"), 1, water.data());
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glBindVertexArray(water_vao);
    glDrawElements(GL_TRIANGLES, water_indices, GL_UNSIGNED_INT, nullptr);
    glDepthMask(GL_TRUE);

    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glFinish();

    Image img;
    img.width = width;
    img.height = height;
    img.rgb.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
    for (int y = 0; y < height; ++y) {  // OSMesa's row 0 is the bottom
      const std::uint8_t* src = buffer.data() + static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) * 4;
      std::uint8_t* dst = img.At(0, y);
      for (int x = 0; x < width; ++x) {
        dst[3 * x] = src[4 * x];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x + 2];
      }
    }
    if (f.chart) DrawChart(img, f.camera, *f.chart);
    if (!f.overlay.empty()) DrawTextPanel(img, f.overlay, std::max(12, height / 40));
    return img;
  }
};

Renderer::Renderer(int width, int height, VesselVisual vessel) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw RenderError("a frame size from 16x16 to 8192x8192 pixels, not " + std::to_string(width) + "x" + std::to_string(height));
  }
  impl_ = std::make_unique<Impl>(width, height, std::move(vessel));
}
Renderer::~Renderer() = default;
Image Renderer::Render(const Frame& frame) { return impl_->Render(frame); }
int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }

}  // namespace vesselsim::render
