// What a 3D scene is made of (solids, ground bumps, lights, procedural textures), built from
// parameters and an Rng. Physics, occupancy, ray casts and the renderer all read this one
// description, so they can never disagree about where an obstacle is.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "advat/rng.h"

namespace advat::odeworld {

enum class SceneKind { kDrRoom, kUrbanStreet, kSnowVillage, kParkingLot };
SceneKind scene_kind_from_name(const std::string& name);  // throws advat::Error
const char* scene_kind_name(SceneKind k);

// Texture layers of the renderer's texture array; every surface names one.
enum Material : int {
  kFloor,
  kCeiling,
  kWallN,
  kWallE,
  kWallS,
  kWallW,
  kTrackerSkin,
  kTargetSkin,
  kObstacleA,
  kObstacleB,
  kBuildingA,
  kBuildingB,
  kTrunk,
  kFoliage,
  kPuddle,
  kRoof,
  kNumMaterials
};

inline constexpr int kTextureSize = 64;        // texels per side of every procedural texture
inline constexpr double kWallThickness = 0.5;  // outer walls span [-t, 0] and [size, size + t]

// A static solid. Positions in metres, z up, (x, y) inside [0, size_x] x [0, size_y].
struct Solid {
  enum class Kind { kBox, kCylinder, kSphere, kCone, kPatch, kRoof };
  Kind kind = Kind::kBox;
  double x = 0, y = 0, z = 0;     // centre (cone, patch and roof: centre of the base)
  double sx = 0, sy = 0, sz = 0;  // box/patch/roof: full sizes; cylinder/cone: radius sx,
                                  // height sz; sphere: radius sx
  bool collides = true;           // blocks agents (physics, occupancy)
  bool occludes = true;           // blocks the tracker's line of sight (ray casts)
  bool visible = true;            // drawn by the renderer
  int material = kObstacleA;
  float specular = 0;  // 0 = matte; puddles are shiny
};

// A smooth bump of the ground: height a * exp(-d^2 / (2 s^2)) at distance d from (x, y).
struct Bump {
  double x = 0, y = 0, a = 0, s = 1;
};

struct Light {
  float x = 0, y = 0, z = 0;
  float r = 1, g = 1, b = 1;  // colour times intensity
  float falloff = 0.02f;      // attenuation 1 / (1 + falloff * d^2)
};

// Textures, lights and colours of one episode; replaced every episode under domain
// randomisation, fixed per scene otherwise.
struct Look {
  std::array<float, 3> sky = {0.6f, 0.7f, 0.9f};
  float ambient = 0.35f;
  std::vector<Light> lights;                    // 1 to 4
  std::array<float, kNumMaterials> uv_scale{};  // texture repeats per metre
  std::vector<uint8_t> texels;                  // kNumMaterials layers of kTextureSize^2 RGBA
  uint64_t version = 0;  // bumped whenever the look changes (renderer re-uploads)
};

// Parameters that shape the geometry; 0 / -1 mean "the scene's default".
struct SceneParams {
  SceneKind kind = SceneKind::kDrRoom;
  double size_x = 0, size_y = 0, wall_height = 0;
  int obstacles = 0;  // extra random boxes and pillars
  int bumps = -1;
  int puddles = -1;
  double snow = -1;  // fraction of image pixels turned into snowflakes per frame
};

struct Scene {
  SceneKind kind = SceneKind::kDrRoom;
  double size_x = 10, size_y = 10, wall_height = 3;
  bool ceiling = true;
  double snow = 0;
  std::vector<Solid> solids;  // walls first, then obstacles
  std::vector<Bump> bumps;
  Look look;
  uint64_t geometry_version = 0;  // bumped whenever solids or bumps change

  // Ground height at (x, y); 0 on flat scenes.
  double ground_height(double x, double y) const;
};

// Builds walls and obstacles of a scene kind (layout drawn from `rng`). Obstacles are kept
// clear of each other so that a free path of at least `clearance` metres exists around each.
Scene build_scene(const SceneParams& p, double clearance, Rng& rng);

// Sets the scene's look: the scene's own fixed palette and lights when !randomize, else
// domain-randomised textures on walls, floor and agents and 1-4 random lights.
void dress_scene(Scene& scene, bool randomize, Rng& rng);

// One procedural RGBA texture of kTextureSize^2 texels into `out`.
enum class Pattern { kPlain, kNoise, kStripes, kCheckers, kBricks, kGradient };
inline constexpr int kNumPatterns = 6;
void make_texture(Pattern pattern, std::array<float, 3> a, std::array<float, 3> b, Rng& rng,
                  uint8_t* out);

}  // namespace advat::odeworld
