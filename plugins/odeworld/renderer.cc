// OSMesa renderer. Speed comes from few draw calls (one for the whole static scene, one per
// agent), rendering at exactly the observation size into a small framebuffer object, and a
// shader with a handful of lights; llvmpipe runs in the calling thread (LP_NUM_THREADS=0 by
// default) because tiny frames do not pay for its worker threads, and a fork()ed child then
// inherits no rasteriser threads.
#define GL_GLEXT_PROTOTYPES 1
#include "odeworld/renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <numbers>

#include "advat/error.h"

namespace advat::odeworld {
namespace {

// All OpenGL work of the process is done under this lock, because llvmpipe (Mesa 22.3) is not
// safe with contexts rendering in several threads at once: before any CPU access to a resource
// (every glReadPixels, every upload) llvmpipe_flush_resource asks *every* context of the process
// whether one of its scenes references it, walking those scenes' resource lists while the
// threads that own them bin and retire them. A scene freed meanwhile is read after free: advat
// died of SIGSEGV in that walk (lp_scene_is_resource_referenced) about once per 20 minutes of
// two 3D worlds in two threads. The lock costs little: llvmpipe already rasterises one scene at
// a time per process (its screen's rast_mutex), and rasterising is most of a frame.
std::mutex& gl_lock() {
  static std::mutex m;
  return m;
}

struct Vertex {
  float p[3], n[3], uv[2], mat[2];  // mat = (texture layer, specular weight)
};

struct V3 {
  double x, y, z;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 normalized(V3 a) {
  const double l = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return l > 0 ? (1 / l) * a : a;
}

class Mesh {
 public:
  std::vector<Vertex> v;

  void vertex(V3 p, V3 n, double u, double w, int layer, float spec) {
    v.push_back({{float(p.x), float(p.y), float(p.z)},
                 {float(n.x), float(n.y), float(n.z)},
                 {float(u), float(w)},
                 {float(layer), spec}});
  }
  // Counter-clockwise seen from the side `n` points to; uv in metres along the edges.
  void quad(V3 c, V3 du, V3 dv, V3 n, int layer, float spec) {
    const double lu = std::sqrt(du.x * du.x + du.y * du.y + du.z * du.z);
    const double lv = std::sqrt(dv.x * dv.x + dv.y * dv.y + dv.z * dv.z);
    const V3 p[4] = {c - du - dv, c + du - dv, c + du + dv, c - du + dv};
    const double uv[4][2] = {{0, 0}, {2 * lu, 0}, {2 * lu, 2 * lv}, {0, 2 * lv}};
    for (int k : {0, 1, 2, 0, 2, 3}) vertex(p[k], n, uv[k][0], uv[k][1], layer, spec);
  }
  void box(V3 c, V3 size, int layer, bool bottom, float spec = 0) {
    const V3 hx{size.x / 2, 0, 0}, hy{0, size.y / 2, 0}, hz{0, 0, size.z / 2};
    quad(c + hx, hy, hz, {1, 0, 0}, layer, spec);
    quad(c - hx, -1 * hy, hz, {-1, 0, 0}, layer, spec);
    quad(c + hy, -1 * hx, hz, {0, 1, 0}, layer, spec);
    quad(c - hy, hx, hz, {0, -1, 0}, layer, spec);
    quad(c + hz, hx, hy, {0, 0, 1}, layer, spec);
    if (bottom) quad(c - hz, hx, -1 * hy, {0, 0, -1}, layer, spec);
  }
  // Upright cylinder from z0 to z0 + h (no bottom), or a cone when r_top = 0.
  void cylinder(V3 base, double r, double r_top, double h, int segments, int layer) {
    const double slope = (r - r_top) / h;
    for (int k = 0; k < segments; ++k) {
      const double a0 = 2 * std::numbers::pi * k / segments;
      const double a1 = 2 * std::numbers::pi * (k + 1) / segments;
      const V3 d0{std::cos(a0), std::sin(a0), 0}, d1{std::cos(a1), std::sin(a1), 0};
      const V3 n0 = normalized(d0 + V3{0, 0, slope}), n1 = normalized(d1 + V3{0, 0, slope});
      const V3 b0 = base + r * d0, b1 = base + r * d1;
      const V3 t0 = base + V3{0, 0, h} + r_top * d0, t1 = base + V3{0, 0, h} + r_top * d1;
      const double u0 = r * a0, u1 = r * a1;
      vertex(b0, n0, u0, 0, layer, 0), vertex(b1, n1, u1, 0, layer, 0);
      vertex(t1, n1, u1, h, layer, 0);
      vertex(b0, n0, u0, 0, layer, 0), vertex(t1, n1, u1, h, layer, 0);
      vertex(t0, n0, u0, h, layer, 0);
      if (r_top > 0) {  // top cap
        const V3 top = base + V3{0, 0, h};
        vertex(top, {0, 0, 1}, 0, 0, layer, 0);
        vertex(t0, {0, 0, 1}, r_top * d0.x, r_top * d0.y, layer, 0);
        vertex(t1, {0, 0, 1}, r_top * d1.x, r_top * d1.y, layer, 0);
      }
    }
  }
  void sphere(V3 c, double r, int segments, int rings, int layer) {
    auto at = [&](int k, int j, V3* p, V3* n) {
      const double a = 2 * std::numbers::pi * k / segments;
      const double e = std::numbers::pi * (double(j) / rings - 0.5);
      *n = {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
      *p = c + r * *n;
    };
    for (int j = 0; j < rings; ++j) {
      for (int k = 0; k < segments; ++k) {
        V3 p[4], n[4];
        at(k, j, &p[0], &n[0]), at(k + 1, j, &p[1], &n[1]);
        at(k + 1, j + 1, &p[2], &n[2]), at(k, j + 1, &p[3], &n[3]);
        const double u[4] = {double(k), double(k + 1), double(k + 1), double(k)};
        const double w[4] = {double(j), double(j), double(j + 1), double(j + 1)};
        for (int q : {0, 1, 2, 0, 2, 3}) {
          vertex(p[q], n[q], r * u[q] * 2 * std::numbers::pi / segments,
                 r * w[q] * std::numbers::pi / rings, layer, 0);
        }
      }
    }
  }
  // Gable roof over a box footprint: two slopes along x and two triangular ends.
  void roof(V3 base, double sx, double sy, double h, int layer) {
    const V3 ridge0 = base + V3{-sx / 2, 0, h}, ridge1 = base + V3{sx / 2, 0, h};
    const V3 a = base + V3{-sx / 2, -sy / 2, 0}, b = base + V3{sx / 2, -sy / 2, 0};
    const V3 c = base + V3{sx / 2, sy / 2, 0}, d = base + V3{-sx / 2, sy / 2, 0};
    auto tri = [&](V3 p, V3 q, V3 r) {
      const V3 n = normalized(cross(q - p, r - p));
      vertex(p, n, 0, 0, layer, 0), vertex(q, n, sx, 0, layer, 0), vertex(r, n, sx, h, layer, 0);
    };
    tri(a, b, ridge1), tri(a, ridge1, ridge0);  // south slope
    tri(c, d, ridge0), tri(c, ridge0, ridge1);  // north slope
    tri(b, c, ridge1), tri(d, a, ridge0);       // gable ends
  }
};

void add_ground(Mesh& m, const Scene& s) {
  if (s.bumps.empty()) {
    m.quad({s.size_x / 2, s.size_y / 2, 0}, {s.size_x / 2, 0, 0}, {0, s.size_y / 2, 0}, {0, 0, 1},
           kFloor, 0);
    return;
  }
  // A coarse height grid: enough for smooth bumps, cheap to rasterise.
  const int nx = std::max(4, int(std::ceil(s.size_x / 2.0)));
  const int ny = std::max(4, int(std::ceil(s.size_y / 2.0)));
  auto point = [&](int i, int j, V3* p, V3* n) {
    const double x = s.size_x * i / nx, y = s.size_y * j / ny, e = 0.05;
    const double dx = (s.ground_height(x + e, y) - s.ground_height(x - e, y)) / (2 * e);
    const double dy = (s.ground_height(x, y + e) - s.ground_height(x, y - e)) / (2 * e);
    *p = {x, y, s.ground_height(x, y)};
    *n = normalized({-dx, -dy, 1});
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      V3 p[4], n[4];
      point(i, j, &p[0], &n[0]), point(i + 1, j, &p[1], &n[1]);
      point(i + 1, j + 1, &p[2], &n[2]), point(i, j + 1, &p[3], &n[3]);
      for (int q : {0, 1, 2, 0, 2, 3}) m.vertex(p[q], n[q], p[q].x, p[q].y, kFloor, 0);
    }
  }
}

void add_solid(Mesh& m, const Solid& s) {
  const V3 c{s.x, s.y, s.z};
  switch (s.kind) {
    case Solid::Kind::kBox:
      m.box(c, {s.sx, s.sy, s.sz}, s.material, false);
      break;
    case Solid::Kind::kCylinder:
      m.cylinder(c - V3{0, 0, s.sz / 2}, s.sx, s.sx, s.sz, 12, s.material);
      break;
    case Solid::Kind::kCone:
      m.cylinder(c, s.sx, 0, s.sz, 10, s.material);
      break;
    case Solid::Kind::kSphere:
      m.sphere(c, s.sx, 8, 5, s.material);
      break;
    case Solid::Kind::kPatch:
      m.quad(c, {s.sx / 2, 0, 0}, {0, s.sy / 2, 0}, {0, 0, 1}, s.material, s.specular);
      break;
    case Solid::Kind::kRoof:
      m.roof(c, s.sx, s.sy, s.sz, s.material);
      break;
  }
}

// The agent: a body cylinder, a head and a nose that shows where it faces. Local frame: base
// at the origin, facing +x.
Mesh agent_mesh(double radius, double height) {
  Mesh m;
  const double head_r = 0.7 * radius, body_h = height - 2 * head_r;
  m.cylinder({0, 0, 0}, radius, radius, body_h, 12, 0);
  m.sphere({0, 0, height - head_r}, head_r, 8, 5, 0);
  m.box({radius, 0, height - head_r}, {0.5 * radius, 0.5 * radius, 0.3 * radius}, 0, true);
  return m;
}

const char* kVertexShader = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec2 a_mat;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform float u_layer_offset;
uniform float u_uv_scale[16];
out vec3 v_pos;
out vec3 v_normal;
out vec2 v_uv;
flat out float v_layer;
flat out float v_spec;
void main() {
  vec4 wp = u_model * vec4(a_pos, 1.0);
  v_pos = wp.xyz;
  v_normal = mat3(u_model) * a_normal;
  v_layer = a_mat.x + u_layer_offset;
  v_uv = a_uv * u_uv_scale[int(v_layer)];
  v_spec = a_mat.y;
  gl_Position = u_view_proj * wp;
}
)";

// NUM_LIGHTS is prepended as a #define: one program per light count, so the light loop has
// a constant bound and is unrolled; llvmpipe runs a loop with a uniform bound under a
// per-lane mask, which costs far more than the arithmetic.
const char* kFragmentShader = R"(
uniform sampler2DArray u_tex;
uniform vec3 u_ambient;
uniform vec3 u_sky;
uniform vec4 u_light_pos[4];
uniform vec4 u_light_col[4];  // rgb = colour * intensity, w = falloff
in vec3 v_pos;
in vec3 v_normal;
in vec2 v_uv;
flat in float v_layer;
flat in float v_spec;
out vec4 frag;
void main() {
  vec3 albedo = texture(u_tex, vec3(v_uv, v_layer)).rgb;
  vec3 n = normalize(v_normal);
  vec3 light = u_ambient;
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    vec3 l = u_light_pos[i].xyz - v_pos;
    float d2 = dot(l, l);
    float lambert = max(dot(n, l), 0.0) * inversesqrt(d2);
    light += u_light_col[i].rgb * (lambert / (1.0 + u_light_col[i].w * d2));
  }
  // Shiny surfaces (puddles) add a flat reflection of the sky instead of a costly highlight.
  frag = vec4(albedo * light + v_spec * 0.35 * u_sky, 1.0);
}
)";

unsigned compile(GLenum type, const char* src, int num_lights) {
  const std::string header =
      "#version 330 core\n#define NUM_LIGHTS " + std::to_string(num_lights) + "\n";
  const char* parts[2] = {header.c_str(), src};
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 2, parts, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error(std::string("odeworld renderer: shader does not compile: ") + log);
  }
  return s;
}

void setup_vertex_array(unsigned vao, unsigned vbo) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  const GLsizei stride = sizeof(Vertex);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(Vertex, p));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(Vertex, n));
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(Vertex, uv));
  glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(Vertex, mat));
  for (int i = 0; i < 4; ++i) glEnableVertexAttribArray(i);
}

// Column-major 4x4 matrices.
void multiply(const float* a, const float* b, float* out) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + r] * b[c * 4 + k];
      out[c * 4 + r] = s;
    }
  }
}

void model_matrix(const AgentDraw& a, float* m) {
  const double yaw = a.yaw_deg * std::numbers::pi / 180;
  const float c = float(std::cos(yaw)), s = float(std::sin(yaw));
  const float mm[16] = {c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, float(a.x), float(a.y), float(a.z), 1};
  std::memcpy(m, mm, sizeof mm);
}

constexpr float kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

}  // namespace

Renderer::Renderer(int width, int height, double agent_radius, double agent_height)
    : dummy_(4),
      width_(width),
      height_(height),
      agent_radius_(agent_radius),
      agent_height_(agent_height) {
  std::lock_guard<std::mutex> lock(gl_lock());
  // Respect the user's settings; otherwise rasterise in the calling thread with llvmpipe.
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  setenv("LP_NUM_THREADS", "0", 0);
  const int core[] = {OSMESA_FORMAT,
                      OSMESA_RGBA,
                      OSMESA_DEPTH_BITS,
                      0,
                      OSMESA_PROFILE,
                      OSMESA_CORE_PROFILE,
                      OSMESA_CONTEXT_MAJOR_VERSION,
                      3,
                      OSMESA_CONTEXT_MINOR_VERSION,
                      3,
                      0};
  ctx_ = OSMesaCreateContextAttribs(core, nullptr);
  profile_ = "core";
  if (!ctx_) {
    const int compat[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    ctx_ = OSMesaCreateContextAttribs(compat, nullptr);
    profile_ = "compatibility";
  }
  if (!ctx_) throw Error("odeworld renderer: OSMesa could not create an OpenGL context");
  make_current();
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw Error(std::string("odeworld renderer: OpenGL 3.3 needed, OSMesa offers ") +
                reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  }

  GLuint ids[2];
  glGenVertexArrays(2, ids);
  vao_ = ids[0], agent_vao_ = ids[1];
  glGenBuffers(2, ids);
  vbo_ = ids[0], agent_vbo_ = ids[1];
  setup_vertex_array(vao_, vbo_);
  const Mesh agent = agent_mesh(agent_radius, agent_height);
  agent_vertices_ = int(agent.v.size());
  setup_vertex_array(agent_vao_, agent_vbo_);
  glBufferData(GL_ARRAY_BUFFER, agent.v.size() * sizeof(Vertex), agent.v.data(), GL_STATIC_DRAW);

  glGenTextures(1, &texture_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  const int levels = int(std::log2(kTextureSize)) + 1;
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, levels, GL_RGBA8, kTextureSize, kTextureSize, kNumMaterials);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);

  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  make_target(view_target_, width_, height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

Renderer::~Renderer() {
  if (!ctx_) return;
  std::lock_guard<std::mutex> lock(gl_lock());
  make_current();
  free_target(view_target_);
  const GLuint vaos[2] = {vao_, agent_vao_}, vbos[2] = {vbo_, agent_vbo_};
  glDeleteVertexArrays(2, vaos);
  glDeleteBuffers(2, vbos);
  glDeleteTextures(1, &texture_);
  for (Program& p : programs_) {
    if (p.id) glDeleteProgram(p.id);
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void Renderer::make_current() {
  // Several worlds may share a thread, so the current context can be another world's.
  if (OSMesaGetCurrentContext() == static_cast<OSMesaContext>(ctx_)) return;
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), dummy_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    throw Error("odeworld renderer: OSMesaMakeCurrent failed");
  }
}

Renderer::Program& Renderer::program(int num_lights) {
  Program& p = programs_[num_lights - 1];
  if (p.id) return p;
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader, num_lights);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader, num_lights);
  p.id = glCreateProgram();
  glAttachShader(p.id, vs);
  glAttachShader(p.id, fs);
  glLinkProgram(p.id);
  GLint ok = 0;
  glGetProgramiv(p.id, GL_LINK_STATUS, &ok);
  if (!ok) throw Error("odeworld renderer: shader program does not link");
  glDeleteShader(vs);
  glDeleteShader(fs);
  glUseProgram(p.id);
  p.view_proj = glGetUniformLocation(p.id, "u_view_proj");
  p.model = glGetUniformLocation(p.id, "u_model");
  p.layer_offset = glGetUniformLocation(p.id, "u_layer_offset");
  p.ambient = glGetUniformLocation(p.id, "u_ambient");
  p.sky = glGetUniformLocation(p.id, "u_sky");
  p.light_pos = glGetUniformLocation(p.id, "u_light_pos");
  p.light_col = glGetUniformLocation(p.id, "u_light_col");
  p.uv_scale = glGetUniformLocation(p.id, "u_uv_scale");
  glUniform1i(glGetUniformLocation(p.id, "u_tex"), 0);
  return p;
}

void Renderer::make_target(Target& t, int w, int h) {
  t.w = w, t.h = h;
  glGenFramebuffers(1, &t.fbo);
  glGenRenderbuffers(1, &t.color);
  glGenRenderbuffers(1, &t.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, t.color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT16, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw Error("odeworld renderer: incomplete framebuffer of " + std::to_string(w) + "x" +
                std::to_string(h));
  }
}

void Renderer::free_target(Target& t) {
  glDeleteFramebuffers(1, &t.fbo);
  glDeleteRenderbuffers(1, &t.color);
  glDeleteRenderbuffers(1, &t.depth);
  t = Target{};
}

void Renderer::sync(const Scene& scene) {
  if (&scene != synced_scene_ || scene.geometry_version != geometry_version_) {
    upload_geometry(scene);
  }
  if (&scene != synced_scene_ || scene.look.version != look_version_) upload_look(scene);
  synced_scene_ = &scene;
}

void Renderer::upload_geometry(const Scene& scene) {
  Mesh m;
  auto is_wall = [](const Solid& s) { return s.material >= kWallN && s.material <= kWallW; };
  for (const Solid& s : scene.solids) {  // near-to-far on average: obstacles, walls, ground
    if (s.visible && !is_wall(s)) add_solid(m, s);
  }
  for (const Solid& s : scene.solids) {
    if (s.visible && is_wall(s)) add_solid(m, s);
  }
  add_ground(m, scene);
  floor_level_vertices_ = int(m.v.size());
  if (scene.ceiling) {
    const double cx = scene.size_x / 2, cy = scene.size_y / 2;
    m.quad({cx, cy, scene.wall_height}, {cx, 0, 0}, {0, -cy, 0}, {0, 0, -1}, kCeiling, 0);
  }
  static_vertices_ = int(m.v.size());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, m.v.size() * sizeof(Vertex), m.v.data(), GL_STATIC_DRAW);
  geometry_version_ = scene.geometry_version;
}

void Renderer::upload_look(const Scene& scene) {
  const Look& look = scene.look;
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, kTextureSize, kTextureSize, kNumMaterials,
                  GL_RGBA, GL_UNSIGNED_BYTE, look.texels.data());
  glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
  float pos[16] = {}, col[16] = {};
  const int n = std::min<int>(4, int(look.lights.size()));
  for (int i = 0; i < n; ++i) {
    const Light& l = look.lights[i];
    pos[4 * i] = l.x, pos[4 * i + 1] = l.y, pos[4 * i + 2] = l.z;
    col[4 * i] = l.r, col[4 * i + 1] = l.g, col[4 * i + 2] = l.b, col[4 * i + 3] = l.falloff;
  }
  if (n < 1) throw Error("odeworld renderer: a look needs 1 to 4 lights");
  current_ = &program(n);
  glUseProgram(current_->id);
  glUniform4fv(current_->light_pos, 4, pos);
  glUniform4fv(current_->light_col, 4, col);
  glUniform3f(current_->ambient, look.ambient, look.ambient, look.ambient);
  glUniform3fv(current_->sky, 1, look.sky.data());
  glUniform1fv(current_->uv_scale, kNumMaterials, look.uv_scale.data());
  look_version_ = look.version;
}

void Renderer::draw(const Scene& scene, const float* view_proj, const AgentDraw* agents, int n,
                    bool with_ceiling) {
  const Program& p = *current_;
  glClearColor(scene.look.sky[0], scene.look.sky[1], scene.look.sky[2], 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUniformMatrix4fv(p.view_proj, 1, GL_FALSE, view_proj);
  // Agents first, then obstacles, walls, ground: near things first lets the depth test
  // skip shading of what they hide.
  glBindVertexArray(agent_vao_);
  for (int i = 0; i < n; ++i) {
    float model[16];
    model_matrix(agents[i], model);
    glUniformMatrix4fv(p.model, 1, GL_FALSE, model);
    glUniform1f(p.layer_offset, float(agents[i].material));
    glDrawArrays(GL_TRIANGLES, 0, agent_vertices_);
  }
  glUniformMatrix4fv(p.model, 1, GL_FALSE, kIdentity);
  glUniform1f(p.layer_offset, 0);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, with_ceiling ? static_vertices_ : floor_level_vertices_);
}

void Renderer::render_view(const Scene& scene, const Camera& cam, const AgentDraw* agents, int n,
                           uint8_t* rgba) {
  std::lock_guard<std::mutex> lock(gl_lock());
  make_current();
  sync(scene);
  // Camera looking along the heading, z up: view rows are right, up, -forward.
  const double yaw = cam.yaw_deg * std::numbers::pi / 180;
  const float fx = float(std::cos(yaw)), fy = float(std::sin(yaw));
  const float ex = float(cam.x), ey = float(cam.y), ez = float(cam.z);
  const float view[16] = {
      fy, 0, -fx, 0, -fx, 0, -fy, 0, 0, 1, 0, 0, -(fy * ex - fx * ey), -ez, fx * ex + fy * ey, 1};
  const float f = float(1 / std::tan(cam.hfov_deg * std::numbers::pi / 360));
  const float aspect = float(width_) / float(height_);
  const float near = 0.05f, far = float(std::max(scene.size_x, scene.size_y) * 1.5 + 30);
  const float proj[16] = {f,
                          0,
                          0,
                          0,
                          0,
                          f * aspect,
                          0,
                          0,
                          0,
                          0,
                          (far + near) / (near - far),
                          -1,
                          0,
                          0,
                          2 * far * near / (near - far),
                          0};
  float view_proj[16];
  multiply(proj, view, view_proj);
  glBindFramebuffer(GL_FRAMEBUFFER, view_target_.fbo);
  glViewport(0, 0, width_, height_);
  draw(scene, view_proj, agents, n, true);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

Image Renderer::render_top_down(const Scene& scene, const AgentDraw* agents, int n,
                                double pixels_per_unit, double margin) {
  std::lock_guard<std::mutex> lock(gl_lock());
  make_current();
  sync(scene);
  const double span_x = scene.size_x + 2 * margin, span_y = scene.size_y + 2 * margin;
  const int w = std::max(1, int(std::lround(span_x * pixels_per_unit)));
  const int h = std::max(1, int(std::lround(span_y * pixels_per_unit)));
  Target t;
  make_target(t, w, h);
  // x in [-margin, size_x + margin] -> [-1, 1]; likewise y.
  const float sx = float(2 / span_x), sy = float(2 / span_y);
  const float tx = float(-1 + 2 * margin / span_x), ty = float(-1 + 2 * margin / span_y);
  const float top = 40, bottom = -1;  // z range, higher is nearer
  const float view_proj[16] = {sx,
                               0,
                               0,
                               0,
                               0,
                               sy,
                               0,
                               0,
                               0,
                               0,
                               -2 / (top - bottom),
                               0,
                               tx,
                               ty,
                               (top + bottom) / (top - bottom),
                               1};
  glViewport(0, 0, w, h);
  draw(scene, view_proj, agents, n, false);
  top_down_pixels_.resize(size_t(w) * h * 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, top_down_pixels_.data());
  free_target(t);
  glBindFramebuffer(GL_FRAMEBUFFER, view_target_.fbo);
  Image img(w, h);
  // GL row 0 is world y = 0, which is also the picture's row 0 (TopDown's mapping).
  for (int i = 0; i < w * h; ++i) {
    const uint8_t* p = &top_down_pixels_[size_t(i) * 4];
    img.pixels[size_t(i) * 3] = p[0], img.pixels[size_t(i) * 3 + 1] = p[1];
    img.pixels[size_t(i) * 3 + 2] = p[2];
  }
  return img;
}

}  // namespace advat::odeworld
