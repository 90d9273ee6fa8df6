// Pictures of a world for people, drawn the same way by every caller (advat render and
// trace, render frames, Python's render()): the agents' colours and marks on a top-down map,
// their tracks, and a role's view through World::render_view.
#pragma once

#include <string_view>
#include <vector>

#include "advat/image.h"
#include "advat/world.h"

namespace advat {

// Tracker blue, target red, in every picture.
inline constexpr PerRole<Rgb> kAgentColor = {{30, 90, 220}, {230, 60, 30}};

// Size of track marks on a top-down picture in pixels: one cell for cell worlds, else a
// fixed fraction of the picture so that metre worlds get agent-sized marks.
double track_marker_unit(const WorldSpec& spec, const TopDown& td);

// Both agents as discs in their colours at these poses, the tracker on top.
void draw_agents(TopDown& td, const WorldSpec& spec, const PerRole<Pose>& poses);

// Each role's track through its poses (the first is the start): a line, a disc in the role's
// colour at the start and a dark dot at the end, the tracker's drawn over the target's.
void draw_tracks(TopDown& td, const WorldSpec& spec, const PerRole<std::vector<Pose>>& tracks);

// The world's top-down map with both agents drawn where they are now.
Image top_down_with_agents(const World& world);

// What `r` sees as the world draws it (World::render_view). Throws advat::Error naming the
// world if it has no view (check World::has_view first to skip such worlds).
Image view_image(const World& world, Role r);

// src enlarged by the smallest integer factor (nearest neighbour) that makes it at least
// min_width pixels wide.
Image enlarged(const Image& src, int min_width);

// Copies src into dst with its top-left corner at (x0, y0), clipped to dst.
void blit(Image& dst, const Image& src, int x0, int y0);

// Text in a built-in 5 x 7 pixel font, each font pixel a scale x scale square, top-left
// corner at (x, y): digits, letters (lower case drawn as upper case), space and . , - + : / = %
// ( ) _ ; any other character is drawn as '?'.
void draw_text(Image& img, int x, int y, std::string_view text, Rgb color, int scale = 1);
// Pixels that draw_text covers: 6 * scale per character (one column of spacing), 7 * scale high.
inline int text_width(std::string_view text, int scale = 1) { return int(text.size()) * 6 * scale; }
inline int text_height(int scale = 1) { return 7 * scale; }

}  // namespace advat
