// Scene layouts (paper 4.1: DR Room, Urban City, Snow Village, Parking Lot) and their looks.
#include "odeworld/scene.h"

#include <algorithm>
#include <cmath>

#include "advat/error.h"

namespace advat::odeworld {
namespace {

using Color = std::array<float, 3>;

struct Defaults {
  double size_x, size_y, wall_height;
  bool ceiling;
  int bumps, puddles;
  double snow;
};

Defaults defaults_of(SceneKind k) {
  switch (k) {
    case SceneKind::kDrRoom:
      return {10, 10, 3, true, 0, 0, 0};
    case SceneKind::kUrbanStreet:
      return {40, 12, 10, false, 0, 4, 0};
    case SceneKind::kSnowVillage:
      return {24, 24, 2.5, false, 14, 0, 0.01};
    case SceneKind::kParkingLot:
      return {24, 24, 3, true, 0, 0, 0};
  }
  return {10, 10, 3, true, 0, 0, 0};
}

Solid box(double x, double y, double z, double sx, double sy, double sz, int material) {
  Solid s;
  s.kind = Solid::Kind::kBox;
  s.x = x, s.y = y, s.z = z, s.sx = sx, s.sy = sy, s.sz = sz;
  s.material = material;
  return s;
}

Solid cylinder(double x, double y, double radius, double height, int material) {
  Solid s;
  s.kind = Solid::Kind::kCylinder;
  s.x = x, s.y = y, s.z = height / 2, s.sx = radius, s.sz = height;
  s.material = material;
  return s;
}

// Random placement of footprints (bounding circles) with a guaranteed gap between them and
// to the walls, so planners always find a way around.
class Placer {
 public:
  Placer(const Scene& scene, double clearance, Rng& rng)
      : scene_(scene), clearance_(clearance), rng_(rng) {
    for (const Solid& s : scene.solids) {
      if (!s.collides || is_wall(s)) continue;
      taken_.push_back({s.x, s.y, bounding_radius(s)});
    }
  }
  // Tries to place a footprint of bounding radius r; returns false after 200 failures.
  bool place(double r, double* x, double* y) {
    const double m = r + clearance_;
    if (2 * m >= scene_.size_x || 2 * m >= scene_.size_y) return false;
    for (int attempt = 0; attempt < 200; ++attempt) {
      const double cx = rng_.uniform(m, scene_.size_x - m);
      const double cy = rng_.uniform(m, scene_.size_y - m);
      bool ok = true;
      for (const Circle& c : taken_) {
        if (std::hypot(cx - c.x, cy - c.y) < c.r + r + clearance_) {
          ok = false;
          break;
        }
      }
      if (ok) {
        taken_.push_back({cx, cy, r});
        *x = cx, *y = cy;
        return true;
      }
    }
    return false;
  }
  void reserve(double x, double y, double r) { taken_.push_back({x, y, r}); }

  static double bounding_radius(const Solid& s) {
    if (s.kind == Solid::Kind::kBox) return 0.5 * std::hypot(s.sx, s.sy);
    return s.sx;
  }
  bool is_wall(const Solid& s) const {
    return s.x < 0 || s.y < 0 || s.x > scene_.size_x || s.y > scene_.size_y;
  }

 private:
  struct Circle {
    double x, y, r;
  };
  const Scene& scene_;
  double clearance_;
  Rng& rng_;
  std::vector<Circle> taken_;
};

void add_walls(Scene& s) {
  const double t = kWallThickness, h = s.wall_height;
  const double lx = s.size_x + 2 * t, ly = s.size_y + 2 * t;
  s.solids.push_back(box(s.size_x / 2, s.size_y + t / 2, h / 2, lx, t, h, kWallN));
  s.solids.push_back(box(s.size_x + t / 2, s.size_y / 2, h / 2, t, ly, h, kWallE));
  s.solids.push_back(box(s.size_x / 2, -t / 2, h / 2, lx, t, h, kWallS));
  s.solids.push_back(box(-t / 2, s.size_y / 2, h / 2, t, ly, h, kWallW));
}

void add_random_obstacles(Scene& s, int n, double clearance, Rng& rng) {
  Placer placer(s, clearance, rng);
  for (int i = 0; i < n; ++i) {
    double x, y;
    if (rng.bernoulli(0.5)) {
      const double sx = rng.uniform(0.4, 1.5), sy = rng.uniform(0.4, 1.5);
      const double sz = rng.uniform(0.8, std::min(2.5, s.wall_height));
      if (!placer.place(0.5 * std::hypot(sx, sy), &x, &y)) continue;
      s.solids.push_back(box(x, y, sz / 2, sx, sy, sz, kObstacleA));
    } else {
      const double r = rng.uniform(0.15, 0.4);
      if (!placer.place(r, &x, &y)) continue;
      s.solids.push_back(cylinder(x, y, r, s.wall_height, kObstacleB));
    }
  }
}

void build_urban_street(Scene& s, int puddles, double clearance, Rng& rng) {
  // Building fronts stick out of both long sides; the street between them stays open.
  const double max_depth = std::max(0.0, std::min(2.5, (s.size_y - 4 * clearance - 2) / 2));
  for (int side = 0; side < 2; ++side) {
    double x = rng.uniform(0, 2);
    int material = side == 0 ? kBuildingA : kBuildingB;
    while (x < s.size_x - 1) {
      const double w = std::min(rng.uniform(4, 9), s.size_x - x);
      const double d = rng.uniform(0.3, 1.0) * max_depth;
      const double h = rng.uniform(5, 14);
      if (d > 0.2) {
        const double y = side == 0 ? d / 2 : s.size_y - d / 2;
        s.solids.push_back(box(x + w / 2, y, h / 2, w, d, h, material));
      }
      material = material == kBuildingA ? kBuildingB : kBuildingA;
      x += w + rng.uniform(clearance + 0.5, clearance + 3);
    }
  }
  // Lamp posts on one sidewalk, thin occluders.
  for (double x = rng.uniform(3, 6); x < s.size_x - 2; x += rng.uniform(7, 10)) {
    Solid post = cylinder(x, max_depth + clearance + 0.5, 0.1, 4, kTrunk);
    s.solids.push_back(post);
  }
  Placer placer(s, 0.1, rng);
  for (int i = 0; i < puddles; ++i) {
    Solid p;
    p.kind = Solid::Kind::kPatch;
    p.sx = rng.uniform(1, 2.5), p.sy = rng.uniform(0.7, 1.8), p.sz = 0;
    if (!placer.place(0.5 * std::hypot(p.sx, p.sy), &p.x, &p.y)) continue;
    p.z = 0.01;
    p.collides = p.occludes = false;
    p.material = kPuddle;
    p.specular = 1;
    s.solids.push_back(p);
  }
}

void build_snow_village(Scene& s, int bumps, double clearance, Rng& rng) {
  for (int i = 0; i < bumps; ++i) {
    s.bumps.push_back({rng.uniform(0, s.size_x), rng.uniform(0, s.size_y), rng.uniform(0.05, 0.2),
                       rng.uniform(1.0, 3.0)});
  }
  Placer placer(s, clearance, rng);
  for (int i = 0; i < 3; ++i) {  // cabins
    const double sx = rng.uniform(3, 4), sy = rng.uniform(2.5, 3.5), h = 2.4;
    double x, y;
    if (!placer.place(0.5 * std::hypot(sx, sy), &x, &y)) continue;
    s.solids.push_back(box(x, y, h / 2, sx, sy, h, kBuildingA));
    Solid roof = box(x, y, h, sx + 0.4, sy + 0.4, 1.2, kRoof);
    roof.kind = Solid::Kind::kRoof;
    roof.collides = roof.occludes = false;
    s.solids.push_back(roof);
  }
  for (int i = 0; i < 10; ++i) {  // trees: trunk that blocks, canopy that occludes
    const double trunk_r = rng.uniform(0.12, 0.18), trunk_h = rng.uniform(1.4, 2.0);
    const double canopy_r = rng.uniform(0.7, 1.1), canopy_h = rng.uniform(1.8, 2.6);
    double x, y;
    if (!placer.place(trunk_r, &x, &y)) continue;
    s.solids.push_back(cylinder(x, y, trunk_r, trunk_h, kTrunk));
    Solid cone;
    cone.kind = Solid::Kind::kCone;
    cone.x = x, cone.y = y, cone.z = trunk_h - 0.3, cone.sx = canopy_r, cone.sz = canopy_h;
    cone.collides = cone.occludes = false;
    cone.material = kFoliage;
    s.solids.push_back(cone);
    Solid crown;  // the ray-cast stand-in for the cone
    crown.kind = Solid::Kind::kSphere;
    crown.x = x, crown.y = y, crown.z = cone.z + 0.35 * canopy_h, crown.sx = 0.75 * canopy_r;
    crown.collides = crown.visible = false;
    s.solids.push_back(crown);
  }
  for (int i = 0; i < 8; ++i) {  // bushes: low spheres, half sunk into the snow
    const double r = rng.uniform(0.45, 0.8);
    double x, y;
    if (!placer.place(r, &x, &y)) continue;
    Solid bush;
    bush.kind = Solid::Kind::kSphere;
    bush.x = x, bush.y = y, bush.z = 0.35 * r, bush.sx = r;
    bush.material = kFoliage;
    s.solids.push_back(bush);
  }
}

void build_parking_lot(Scene& s, double clearance, Rng& rng) {
  const double spacing = 6, side = 0.7;
  Placer placer(s, clearance, rng);
  for (double x = spacing / 2; x < s.size_x - 1; x += spacing) {
    for (double y = spacing / 2; y < s.size_y - 1; y += spacing) {
      s.solids.push_back(box(x, y, s.wall_height / 2, side, side, s.wall_height, kObstacleA));
      placer.reserve(x, y, 0.5 * std::hypot(side, side));
    }
  }
  for (int i = 0; i < 6; ++i) {  // parked cars, axis-aligned
    const bool along_x = rng.bernoulli(0.5);
    const double sx = along_x ? 4.2 : 1.8, sy = along_x ? 1.8 : 4.2, sz = 1.4;
    double x, y;
    if (!placer.place(0.5 * std::hypot(sx, sy), &x, &y)) continue;
    s.solids.push_back(box(x, y, sz / 2, sx, sy, sz, kObstacleB));
  }
}

// ---- textures ----

float hash01(uint32_t x, uint32_t y, uint32_t seed) {
  uint32_t h = x * 374761393u + y * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return float((h ^ (h >> 16)) & 0xffffff) / float(0xffffff);
}

// Tileable value noise with `cells` lattice cells per side.
float value_noise(int i, int j, int cells, uint32_t seed) {
  const float fx = float(i) * cells / kTextureSize, fy = float(j) * cells / kTextureSize;
  const int x0 = int(fx), y0 = int(fy);
  const float tx = fx - x0, ty = fy - y0;
  const float sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  auto at = [&](int x, int y) { return hash01(x % cells, y % cells, seed); };
  const float a = at(x0, y0) + sx * (at(x0 + 1, y0) - at(x0, y0));
  const float b = at(x0, y0 + 1) + sx * (at(x0 + 1, y0 + 1) - at(x0, y0 + 1));
  return a + sy * (b - a);
}

Color lerp(const Color& a, const Color& b, float t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

Color hsv(double h, double s, double v) {
  h = std::fmod(h, 1.0) * 6;
  const int i = int(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i) {
    case 0:
      return {float(v), float(t), float(p)};
    case 1:
      return {float(q), float(v), float(p)};
    case 2:
      return {float(p), float(v), float(t)};
    case 3:
      return {float(p), float(q), float(v)};
    case 4:
      return {float(t), float(p), float(v)};
    default:
      return {float(v), float(p), float(q)};
  }
}

Color random_color(Rng& rng) {
  return hsv(rng.uniform01(), rng.uniform(0.1, 0.9), rng.uniform(0.25, 1.0));
}

uint8_t* layer(Look& look, int material) {
  return look.texels.data() + size_t(material) * kTextureSize * kTextureSize * 4;
}

struct Surface {
  Pattern pattern;
  Color a, b;
  float uv_scale;
};

// The fixed (not randomised) look of each scene.
void fixed_surfaces(SceneKind kind, std::array<Surface, kNumMaterials>& m) {
  const Color white = {0.9f, 0.9f, 0.9f}, grey = {0.5f, 0.5f, 0.5f}, dark = {0.2f, 0.2f, 0.2f};
  const Color snow = {0.93f, 0.95f, 1.0f}, snow_shade = {0.8f, 0.84f, 0.9f};
  m.fill({Pattern::kNoise, grey, white, 0.5f});
  m[kTrackerSkin] = {Pattern::kStripes, {0.15f, 0.3f, 0.9f}, {0.1f, 0.15f, 0.5f}, 1.0f};
  m[kTargetSkin] = {Pattern::kPlain, {0.95f, 0.2f, 0.1f}, {0.95f, 0.2f, 0.1f}, 1.0f};
  m[kTrunk] = {Pattern::kStripes, {0.35f, 0.22f, 0.1f}, {0.25f, 0.15f, 0.07f}, 2.0f};
  m[kFoliage] = {Pattern::kNoise, {0.1f, 0.35f, 0.12f}, {0.2f, 0.5f, 0.2f}, 1.0f};
  m[kPuddle] = {Pattern::kNoise, {0.55f, 0.6f, 0.7f}, {0.75f, 0.8f, 0.9f}, 0.5f};
  m[kRoof] = {Pattern::kStripes, {0.45f, 0.15f, 0.1f}, {0.3f, 0.1f, 0.08f}, 1.0f};
  m[kObstacleA] = {Pattern::kBricks, {0.6f, 0.4f, 0.3f}, grey, 0.7f};
  m[kObstacleB] = {Pattern::kCheckers, {0.8f, 0.7f, 0.2f}, dark, 0.5f};
  m[kBuildingA] = {Pattern::kBricks, {0.6f, 0.3f, 0.2f}, {0.8f, 0.8f, 0.75f}, 0.5f};
  m[kBuildingB] = {Pattern::kStripes, {0.75f, 0.72f, 0.65f}, {0.3f, 0.35f, 0.45f}, 0.5f};
  switch (kind) {
    case SceneKind::kDrRoom:
      m[kFloor] = {Pattern::kCheckers, {0.7f, 0.7f, 0.7f}, {0.35f, 0.35f, 0.35f}, 0.25f};
      m[kCeiling] = {Pattern::kPlain, white, white, 0.2f};
      for (int w = kWallN; w <= kWallW; ++w) {
        m[w] = {Pattern::kBricks, {0.8f, 0.75f, 0.6f}, {0.5f, 0.5f, 0.45f}, 0.5f};
      }
      break;
    case SceneKind::kUrbanStreet:
      m[kFloor] = {Pattern::kNoise, {0.25f, 0.25f, 0.27f}, {0.4f, 0.4f, 0.42f}, 0.5f};
      for (int w = kWallN; w <= kWallW; ++w) {
        m[w] = {Pattern::kBricks, {0.55f, 0.5f, 0.45f}, {0.35f, 0.3f, 0.3f}, 0.3f};
      }
      break;
    case SceneKind::kSnowVillage:
      m[kFloor] = {Pattern::kNoise, snow_shade, snow, 0.3f};
      m[kBuildingA] = {Pattern::kStripes, {0.45f, 0.3f, 0.15f}, {0.35f, 0.22f, 0.1f}, 1.0f};
      m[kRoof] = {Pattern::kNoise, snow_shade, snow, 0.5f};
      m[kFoliage] = {Pattern::kNoise, {0.1f, 0.3f, 0.15f}, {0.75f, 0.8f, 0.85f}, 1.0f};
      for (int w = kWallN; w <= kWallW; ++w) {
        m[w] = {Pattern::kGradient, snow, {0.6f, 0.65f, 0.7f}, 0.25f};
      }
      break;
    case SceneKind::kParkingLot:
      m[kFloor] = {Pattern::kNoise, {0.3f, 0.3f, 0.3f}, {0.45f, 0.45f, 0.43f}, 0.5f};
      m[kCeiling] = {Pattern::kCheckers, {0.5f, 0.5f, 0.5f}, {0.4f, 0.4f, 0.4f}, 0.25f};
      m[kObstacleA] = {Pattern::kStripes, {0.7f, 0.7f, 0.65f}, {0.8f, 0.7f, 0.1f}, 1.0f};
      for (int w = kWallN; w <= kWallW; ++w) {
        m[w] = {Pattern::kNoise, {0.45f, 0.45f, 0.43f}, {0.6f, 0.6f, 0.58f}, 0.5f};
      }
      break;
  }
}

void fixed_lights(Scene& s) {
  Look& look = s.look;
  look.lights.clear();
  const float cx = float(s.size_x / 2), cy = float(s.size_y / 2);
  switch (s.kind) {
    case SceneKind::kDrRoom:
      look.ambient = 0.35f;
      look.lights.push_back({cx * 0.6f, cy, float(s.wall_height) - 0.2f, 0.8f, 0.8f, 0.8f, 0.02f});
      look.lights.push_back({cx * 1.4f, cy, float(s.wall_height) - 0.2f, 0.6f, 0.6f, 0.6f, 0.02f});
      break;
    case SceneKind::kUrbanStreet:
      look.ambient = 0.4f;
      look.sky = {0.55f, 0.7f, 0.9f};
      look.lights.push_back({cx * 0.5f, -20, 60, 0.9f, 0.88f, 0.8f, 0});
      break;
    case SceneKind::kSnowVillage:
      look.ambient = 0.5f;
      look.sky = {0.75f, 0.8f, 0.88f};
      look.lights.push_back({cx, cy * 0.3f, 40, 0.6f, 0.6f, 0.65f, 0});
      break;
    case SceneKind::kParkingLot:
      look.ambient = 0.1f;
      look.sky = {0.05f, 0.05f, 0.05f};
      for (int i = 0; i < 3; ++i) {  // pools of light, dark in between
        const float x = float(s.size_x) * (0.2f + 0.3f * i);
        const float y = float(s.size_y) * (i == 1 ? 0.7f : 0.3f);
        look.lights.push_back({x, y, float(s.wall_height) - 0.3f, 1.2f, 1.1f, 0.9f, 0.35f});
      }
      break;
  }
}

}  // namespace

SceneKind scene_kind_from_name(const std::string& name) {
  static const std::vector<std::string> names = {"dr_room", "urban_street", "snow_village",
                                                 "parking_lot"};
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<SceneKind>(i);
  }
  throw Error("odeworld: unknown scene '" + name + "'" + did_you_mean(name, names) +
              "; expected one of dr_room, urban_street, snow_village, parking_lot");
}

const char* scene_kind_name(SceneKind k) {
  switch (k) {
    case SceneKind::kDrRoom:
      return "dr_room";
    case SceneKind::kUrbanStreet:
      return "urban_street";
    case SceneKind::kSnowVillage:
      return "snow_village";
    case SceneKind::kParkingLot:
      return "parking_lot";
  }
  return "?";
}

double Scene::ground_height(double x, double y) const {
  double h = 0;
  for (const Bump& b : bumps) {
    const double dx = x - b.x, dy = y - b.y;
    h += b.a * std::exp(-(dx * dx + dy * dy) / (2 * b.s * b.s));
  }
  return h;
}

Scene build_scene(const SceneParams& p, double clearance, Rng& rng) {
  const Defaults d = defaults_of(p.kind);
  Scene s;
  s.kind = p.kind;
  s.size_x = p.size_x > 0 ? p.size_x : d.size_x;
  s.size_y = p.size_y > 0 ? p.size_y : d.size_y;
  s.wall_height = p.wall_height > 0 ? p.wall_height : d.wall_height;
  s.ceiling = d.ceiling;
  s.snow = p.snow >= 0 ? p.snow : d.snow;
  const int bumps = p.bumps >= 0 ? p.bumps : d.bumps;
  const int puddles = p.puddles >= 0 ? p.puddles : d.puddles;
  add_walls(s);
  switch (p.kind) {
    case SceneKind::kDrRoom:
      break;
    case SceneKind::kUrbanStreet:
      build_urban_street(s, puddles, clearance, rng);
      break;
    case SceneKind::kSnowVillage:
      build_snow_village(s, bumps, clearance, rng);
      break;
    case SceneKind::kParkingLot:
      build_parking_lot(s, clearance, rng);
      break;
  }
  if (p.kind != SceneKind::kSnowVillage) {
    for (int i = 0; i < bumps; ++i) {
      s.bumps.push_back({rng.uniform(0, s.size_x), rng.uniform(0, s.size_y), rng.uniform(0.05, 0.2),
                         rng.uniform(1.0, 3.0)});
    }
  }
  add_random_obstacles(s, p.obstacles, clearance, rng);
  return s;
}

void dress_scene(Scene& s, bool randomize, Rng& rng) {
  Look& look = s.look;
  look.texels.assign(size_t(kNumMaterials) * kTextureSize * kTextureSize * 4, 0);
  std::array<Surface, kNumMaterials> m;
  fixed_surfaces(s.kind, m);
  if (!randomize) {
    fixed_lights(s);
    Rng fixed(0x5eed0000u + uint64_t(s.kind));  // the fixed look has fixed noise too
    for (int i = 0; i < kNumMaterials; ++i) {
      make_texture(m[i].pattern, m[i].a, m[i].b, fixed, layer(look, i));
      look.uv_scale[i] = m[i].uv_scale;
    }
  } else {
    for (int i = 0; i < kNumMaterials; ++i) {
      const Pattern pattern = static_cast<Pattern>(rng.uniform_int(uint64_t(kNumPatterns)));
      const Color a = random_color(rng), b = random_color(rng);
      make_texture(pattern, a, b, rng, layer(look, i));
      look.uv_scale[i] = float(rng.uniform(0.3, 2.0)) * m[i].uv_scale;
    }
    look.ambient = float(rng.uniform(0.1, 0.5));
    look.sky = random_color(rng);
    look.lights.clear();
    const int n = int(rng.uniform_int(1, 4));
    const double top = s.ceiling ? s.wall_height - 0.1 : 8.0;
    for (int i = 0; i < n; ++i) {
      Light l;
      l.x = float(rng.uniform(0, s.size_x));
      l.y = float(rng.uniform(0, s.size_y));
      l.z = float(rng.uniform(1.5, top));
      const Color tint = hsv(rng.uniform01(), rng.uniform(0, 0.5), 1.0);
      const float intensity = float(rng.uniform(0.3, 1.2));
      l.r = tint[0] * intensity, l.g = tint[1] * intensity, l.b = tint[2] * intensity;
      l.falloff = float(rng.uniform(0.005, 0.1));
      look.lights.push_back(l);
    }
  }
  ++look.version;
}

void make_texture(Pattern pattern, std::array<float, 3> a, std::array<float, 3> b, Rng& rng,
                  uint8_t* out) {
  const int n = kTextureSize;
  const uint32_t seed = uint32_t(rng.next_u64());
  const int cells = 2 << rng.uniform_int(uint64_t(3));  // 2, 4 or 8
  const int stripes = int(rng.uniform_int(2, 8));
  const int dir = int(rng.uniform_int(uint64_t(4)));   // 0, 90, 45, 135 degrees
  const int rows = 4 << rng.uniform_int(uint64_t(2));  // bricks: 4 or 8 rows
  const int mortar = int(rng.uniform_int(1, 2));
  const float duty = float(rng.uniform(0.3, 0.7));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float u = float(i) / n, v = float(j) / n;
      Color c = a;
      switch (pattern) {
        case Pattern::kPlain:
          c = lerp(a, b, 0.5f);
          break;
        case Pattern::kNoise: {
          const float t = 0.65f * value_noise(i, j, cells * 2, seed) +
                          0.35f * value_noise(i, j, cells * 8, seed + 1);
          c = lerp(a, b, t);
          break;
        }
        case Pattern::kStripes: {
          const float w = dir == 0 ? u : dir == 1 ? v : dir == 2 ? u + v : u - v + 1;
          const float f = w * stripes - std::floor(w * stripes);
          c = f < duty ? a : b;
          break;
        }
        case Pattern::kCheckers:
          c = ((i * cells / n) + (j * cells / n)) % 2 ? a : b;
          break;
        case Pattern::kBricks: {
          const int row_h = n / rows, brick_w = 2 * row_h;
          const int row = j / row_h;
          const int shifted = i + (row % 2) * (brick_w / 2);
          const bool joint = j % row_h < mortar || shifted % brick_w < mortar;
          const float shade = 0.85f + 0.3f * hash01(uint32_t(shifted / brick_w) % (n / brick_w),
                                                    uint32_t(row), seed);
          c = joint ? b : Color{a[0] * shade, a[1] * shade, a[2] * shade};
          break;
        }
        case Pattern::kGradient:
          c = lerp(a, b, 1 - std::fabs(2 * v - 1));
          break;
      }
      const float grain = 0.94f + 0.12f * hash01(uint32_t(i), uint32_t(j), seed + 7);
      uint8_t* p = out + (size_t(j) * n + i) * 4;
      for (int k = 0; k < 3; ++k) {
        p[k] = uint8_t(std::clamp(c[k] * grain, 0.0f, 1.0f) * 255.0f + 0.5f);
      }
      p[3] = 255;
    }
  }
}

}  // namespace advat::odeworld
