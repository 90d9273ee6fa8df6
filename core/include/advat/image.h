// An 8-bit RGB raster for pictures (top-down maps, rendered frames) and PNG output.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace advat {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // row-major RGB, 3 bytes per pixel

  Image() = default;
  Image(int w, int h, Rgb fill = {}) : width(w), height(h), pixels(size_t(w) * h * 3) {
    for (int i = 0; i < w * h; ++i) set(i % w, i / w, fill);
  }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  void set(int x, int y, Rgb c) {
    if (!inside(x, y)) return;
    uint8_t* p = &pixels[(size_t(y) * width + x) * 3];
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
  }
  Rgb get(int x, int y) const {
    const uint8_t* p = &pixels[(size_t(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
  void fill_rect(int x0, int y0, int w, int h, Rgb c);
  // Line of the given thickness in pixels (Bresenham with a square brush).
  void draw_line(double x0, double y0, double x1, double y1, Rgb c, int thickness = 1);
  void fill_circle(double cx, double cy, double radius, Rgb c);
};

// Writes an RGB PNG (libpng) atomically; throws advat::Error naming the path on failure.
void write_png(const std::string& path, const Image& image);

// A top-down picture of a world plus the mapping from world coordinates to its pixels, so
// generic code can draw trajectories on any world's map.
struct TopDown {
  Image image;
  double origin_x = 0, origin_y = 0;  // world coordinates of pixel (0, 0)'s corner
  double pixels_per_unit = 1;
  double px(double x) const { return (x - origin_x) * pixels_per_unit; }
  double py(double y) const { return (y - origin_y) * pixels_per_unit; }
};

}  // namespace advat
