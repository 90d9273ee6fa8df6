// Pictures of a world for people, drawn the same way by every caller (advat render and
// trace, render frames, Python's render()): the agents' colours and marks on a top-down map,
// their tracks, and a role's view through World::render_view.
#pragma once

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

}  // namespace advat
