#include "advat/picture.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "advat/error.h"

namespace advat {

double track_marker_unit(const WorldSpec& spec, const TopDown& td) {
  if (spec.distance_unit == "cells") return td.pixels_per_unit;
  // A cell-sized mark on a metre world would be a metre wide: 11-pixel lines in a 10 m room.
  return std::max(td.image.width, td.image.height) / 42.0;
}

void draw_agents(TopDown& td, const WorldSpec& spec, const PerRole<Pose>& poses) {
  const double radius =
      std::max(2.0, 0.45 * td.pixels_per_unit * (spec.distance_unit == "m" ? 0.5 : 1.0));
  for (Role r : {Role::kTarget, Role::kTracker})
    td.image.fill_circle(td.px(poses[r].x), td.py(poses[r].y), radius, kAgentColor[r]);
}

void draw_tracks(TopDown& td, const WorldSpec& spec, const PerRole<std::vector<Pose>>& tracks) {
  constexpr Rgb kEnd{20, 20, 20};
  const double unit = track_marker_unit(spec, td);
  const int thick = std::max(1, int(std::lround(unit / 3)));
  for (Role r : {Role::kTarget, Role::kTracker}) {
    const std::vector<Pose>& track = tracks[r];
    if (track.empty()) continue;
    for (size_t i = 1; i < track.size(); ++i)
      td.image.draw_line(td.px(track[i - 1].x), td.py(track[i - 1].y), td.px(track[i].x),
                         td.py(track[i].y), kAgentColor[r], thick);
    td.image.fill_circle(td.px(track.front().x), td.py(track.front().y), unit * 0.9,
                         kAgentColor[r]);
    td.image.fill_circle(td.px(track.back().x), td.py(track.back().y), unit * 0.6, kEnd);
  }
}

Image top_down_with_agents(const World& world) {
  TopDown td = world.top_down();
  draw_agents(td, world.spec(), {world.pose(Role::kTracker), world.pose(Role::kTarget)});
  return std::move(td.image);
}

Image view_image(const World& world, Role r) {
  if (!world.has_view(r))
    throw Error("world '" + world.spec().name + "' has no view for the " + role_name(r) +
                "; draw its top-down map instead");
  const PictureSize size = world.spec().view[r];
  Image img(size.width, size.height);
  world.render_view(r, img.pixels.data());
  return img;
}

namespace {

// 5 x 7 glyphs, row by row from the top, '#' lit.
struct Glyph {
  char c;
  const char* rows;
};
constexpr Glyph kFont[] = {
    {'0', " ### #   ##  ### # ###  ##   # ### "}, {'1', "  #   ##    #    #    #    #   ### "},
    {'2', " ### #   #    #   #   #   #   #####"}, {'3', "#####   #   #     #     ##   # ### "},
    {'4', "   #   ##  # # #  # #####   #    # "}, {'5', "######    ####     #    ##   # ### "},
    {'6', "  ##  #   #    #### #   ##   # ### "}, {'7', "#####    #   #   #   #    #    #   "},
    {'8', " ### #   ##   # ### #   ##   # ### "}, {'9', " ### #   ##   # ####    #   #  ##  "},
    {'A', " ### #   ##   #######   ##   ##   #"}, {'B', "#### #   ##   ##### #   ##   ##### "},
    {'C', " ### #   ##    #    #    #   # ### "}, {'D', "###  #  # #   ##   ##   ##  # ###  "},
    {'E', "######    #    #### #    #    #####"}, {'F', "######    #    #### #    #    #    "},
    {'G', " ### #   ##    # ####   ##   # ####"}, {'H', "#   ##   ##   #######   ##   ##   #"},
    {'I', " ###   #    #    #    #    #   ### "}, {'J', "  ###   #    #    #    # #  #  ##  "},
    {'K', "#   ##  # # #  ##   # #  #  # #   #"}, {'L', "#    #    #    #    #    #    #####"},
    {'M', "#   ### ### # ## # ##   ##   ##   #"}, {'N', "#   ##   ###  ## # ##  ###   ##   #"},
    {'O', " ### #   ##   ##   ##   ##   # ### "}, {'P', "#### #   ##   ##### #    #    #    "},
    {'Q', " ### #   ##   ##   ## # ##  #  ## #"}, {'R', "#### #   ##   ##### # #  #  # #   #"},
    {'S', " #####    #     ###     #    ##### "}, {'T', "#####  #    #    #    #    #    #  "},
    {'U', "#   ##   ##   ##   ##   ##   # ### "}, {'V', "#   ##   ##   ##   ##   # # #   #  "},
    {'W', "#   ##   ##   ## # ## # ## # # # # "}, {'X', "#   ##   # # #   #   # # #   ##   #"},
    {'Y', "#   ##   # # #   #    #    #    #  "}, {'Z', "#####    #   #   #   #   #    #####"},
    {'.', "                          ##   ##  "}, {',', "                     ##    #   #   "},
    {'-', "               #####               "}, {'+', "       #    #  #####  #    #       "},
    {':', "      ##   ##        ##   ##       "}, {'/', "         #   #   #   #   #         "},
    {'=', "          #####     #####          "}, {'%', "##   ##  #   #   #   #   #  ##   ##"},
    {'(', "   #   #   #    #    #     #     # "}, {')', " #     #     #    #    #   #   #   "},
    {'_', "                              #####"}, {'?', " ### #   #    #   #   #         #  "},
    {' ', "                                   "},
};

const char* glyph(char c) {
  if (c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
  for (const Glyph& g : kFont)
    if (g.c == c) return g.rows;
  return glyph('?');
}

}  // namespace

Image enlarged(const Image& src, int min_width) {
  const int k = std::max(1, (min_width + src.width - 1) / std::max(1, src.width));
  Image img(src.width * k, src.height * k);
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) img.fill_rect(x * k, y * k, k, k, src.get(x, y));
  return img;
}

void blit(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) dst.set(x0 + x, y0 + y, src.get(x, y));
}

void draw_text(Image& img, int x, int y, std::string_view text, Rgb color, int scale) {
  for (size_t i = 0; i < text.size(); ++i) {
    const char* rows = glyph(text[i]);
    const int gx = x + int(i) * 6 * scale;
    for (int r = 0; r < 7; ++r)
      for (int c = 0; c < 5; ++c)
        if (rows[r * 5 + c] == '#')
          img.fill_rect(gx + c * scale, y + r * scale, scale, scale, color);
  }
}

}  // namespace advat
