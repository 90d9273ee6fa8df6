// `advat render --frames` draws any world: from the observations when they are images, else
// through the world's view hook (World::render_view).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "e2e_support.h"

namespace {
namespace fs = std::filesystem;
using namespace advat::e2e;

// Width and height from a PNG's IHDR chunk, or {0, 0} if the file is not a PNG.
std::pair<int, int> png_size(const fs::path& p) {
  const std::string b = slurp(p);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](size_t i) {
    return int(uint8_t(b[i])) << 24 | int(uint8_t(b[i + 1])) << 16 | int(uint8_t(b[i + 2])) << 8 |
           int(uint8_t(b[i + 3]));
  };
  return {be32(16), be32(20)};
}

Result render(const std::string& name, const std::string& overrides) {
  const fs::path out = scratch() / name;
  return run_advat("render scenarios/grid_block_nav.yaml --out " + (out / "map.png").string() +
                       " --frames " + (out / "frames").string() +
                       " --every 10 episode.max_steps=20 " + overrides,
                   scratch());
}

TEST(RenderFrames, ImageObservationsAreTheFrames) {
  const Result r = render("obs", "");
  ASSERT_EQ(r.code, 0) << r.err;
  // The 13 x 13 window of cell codes, enlarged 13 times to reach 160 pixels.
  EXPECT_EQ(png_size(scratch() / "obs" / "frames" / "tracker_0000.png"), std::make_pair(169, 169));
  EXPECT_GT(png_size(scratch() / "obs" / "frames" / "contact_sheet.png").first, 0);
}

TEST(RenderFrames, OtherWorldsAreDrawnThroughTheirViews) {
  // A 5 x 5 window is too small to be a picture: the world's own drawing of it is used,
  // 12 pixels per cell (60), enlarged 3 times to reach 160 pixels.
  const Result r = render("view", "world.view=5");
  ASSERT_EQ(r.code, 0) << r.err;
  int tracker_frames = 0;
  for (const auto& e : fs::directory_iterator(scratch() / "view" / "frames")) {
    const std::string f = e.path().filename().string();
    if (f.rfind("tracker_", 0) != 0 && f.rfind("target_", 0) != 0) continue;
    tracker_frames += f.rfind("tracker_", 0) == 0;
    EXPECT_EQ(png_size(e.path()), std::make_pair(180, 180)) << f;
  }
  EXPECT_GE(tracker_frames, 2) << "the reset and the last step at least";
  EXPECT_GT(png_size(scratch() / "view" / "frames" / "contact_sheet.png").first, 0);
  EXPECT_GT(png_size(scratch() / "view" / "frames" / "top_down.png").first, 0);
}

}  // namespace
