// First-person and top-down pictures of a Scene, rendered with OSMesa (Mesa llvmpipe on the
// CPU, no display): one OpenGL 3.3 core context per Renderer, one merged vertex buffer for the
// static scene, one texture array for the procedural textures, one small Lambert shader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "advat/image.h"
#include "odeworld/scene.h"

namespace advat::odeworld {

// An agent as drawn: base position on the ground, heading, skin material.
struct AgentDraw {
  double x = 0, y = 0, z = 0, yaw_deg = 0;
  int material = kTrackerSkin;
};

struct Camera {
  double x = 0, y = 0, z = 0, yaw_deg = 0, hfov_deg = 90;
};

class Renderer {
 public:
  // Creates the context (core 3.3, else a compatibility context of at least 3.3) and the
  // render target of width x height pixels. Throws advat::Error if OSMesa cannot.
  Renderer(int width, int height, double agent_radius, double agent_height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the view from `cam` with `agents` (the camera's own agent left out by the
  // caller) and writes width*height RGBA bytes, OpenGL's row order (bottom row first), into `rgba`.
  // Uploads the scene's geometry or look first if they changed. Allocation-free once warmed up.
  void render_view(const Scene& scene, const Camera& cam, const AgentDraw* agents, int n,
                   uint8_t* rgba);
  // Orthographic picture from above of [-margin, size + margin] in x and y (the margin shows
  // the outer walls, which stand outside [0, size]); pixel row r covers world y in
  // [r / ppu - margin, (r + 1) / ppu - margin); no ceiling.
  Image render_top_down(const Scene& scene, const AgentDraw* agents, int n, double pixels_per_unit,
                        double margin);

  int width() const { return width_; }
  int height() const { return height_; }
  // "core" or "compatibility", for logs and the README's claims.
  const std::string& profile() const { return profile_; }

 private:
  struct Target {
    unsigned fbo = 0, color = 0, depth = 0;
    int w = 0, h = 0;
  };
  void make_current();
  void sync(const Scene& scene);
  void upload_geometry(const Scene& scene);
  void upload_look(const Scene& scene);
  void make_target(Target& t, int w, int h);
  void free_target(Target& t);
  struct Program {
    unsigned id = 0;
    int view_proj = -1, model = -1, layer_offset = -1, ambient = -1, sky = -1, light_pos = -1,
        light_col = -1, uv_scale = -1;
  };
  Program& program(int num_lights);  // compiled on first use
  void draw(const Scene& scene, const float* view_proj, const AgentDraw* agents, int n,
            bool with_ceiling);

  void* ctx_ = nullptr;         // OSMesaContext
  std::vector<uint8_t> dummy_;  // OSMesa's default framebuffer (unused, 1x1)
  int width_, height_;
  double agent_radius_, agent_height_;
  std::string profile_;
  Program programs_[4];  // by number of lights - 1
  Program* current_ = nullptr;
  unsigned vao_ = 0, vbo_ = 0, agent_vao_ = 0, agent_vbo_ = 0, texture_ = 0;
  int static_vertices_ = 0, floor_level_vertices_ = 0, agent_vertices_ = 0;
  Target view_target_;
  uint64_t geometry_version_ = ~0ull, look_version_ = ~0ull;
  const Scene* synced_scene_ = nullptr;
  std::vector<uint8_t> top_down_pixels_;
};

}  // namespace advat::odeworld
