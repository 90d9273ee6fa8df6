// The shared pictures (picture.h): agents and tracks in the one pair of colours, and a role's
// view only from worlds that declare one.
#include "advat/picture.h"

#include <gtest/gtest.h>

#include "advat/error.h"

namespace advat {
namespace {

bool same(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// A 10 x 10 cell world on a white 4-pixel-per-cell map; `with_view` gives each role a
// 2 x 1 picture: the role's index as red in the first pixel, then a fixed colour.
class SquareWorld : public World {
 public:
  explicit SquareWorld(bool with_view) {
    spec_.name = "square";
    spec_.observation = {Shape{1, 1, 1}, Shape{1, 1, 1}};
    spec_.num_actions = {1, 1};
    if (with_view) spec_.view = {{2, 1}, {2, 1}};
  }
  const WorldSpec& spec() const override { return spec_; }
  Pose pose(Role r) const override { return pose_[r]; }
  Relation relation() const override { return {}; }
  const Occupancy& occupancy() const override { return occ_; }
  int action_toward(Role, double, double) const override { return 0; }
  void reset(Rng&) override {}
  void step(const JointAction&) override {}
  void observe(Role, float* out) const override { out[0] = 0; }
  std::string map_kind() const override { return "square"; }
  TopDown top_down() const override { return {Image(40, 40, {255, 255, 255}), -0.5, -0.5, 4}; }
  void render_view(Role r, uint8_t* rgb) const override {
    const uint8_t px[6] = {uint8_t(index(r)), 0, 0, 7, 8, 9};
    std::copy(px, px + 6, rgb);
  }
  PerRole<Pose> pose_ = {{2, 3, 0}, {7, 8, 0}};

 private:
  WorldSpec spec_;
  Occupancy occ_{10, 10, 1.0, -0.5, -0.5};
};

TEST(Picture, AgentsAreDrawnInTheirColoursAtTheirPoses) {
  const SquareWorld w(false);
  const Image img = top_down_with_agents(w);
  EXPECT_TRUE(same(img.get(2 * 4 + 2, 3 * 4 + 2), kAgentColor.tracker));
  EXPECT_TRUE(same(img.get(7 * 4 + 2, 8 * 4 + 2), kAgentColor.target));
  EXPECT_TRUE(same(img.get(0, 0), {255, 255, 255}));
}

TEST(Picture, TheTrackerIsDrawnOverTheTarget) {
  SquareWorld w(false);
  w.pose_.target = w.pose_.tracker;
  const Image img = top_down_with_agents(w);
  EXPECT_TRUE(same(img.get(2 * 4 + 2, 3 * 4 + 2), kAgentColor.tracker));
}

TEST(Picture, TracksRunFromAStartDiscToADarkEnd) {
  const SquareWorld w(false);
  TopDown td = w.top_down();
  PerRole<std::vector<Pose>> tracks;
  tracks.tracker = {{1, 1, 0}, {1, 5, 0}, {1, 9, 0}};
  tracks.target = {{8, 1, 0}};  // never moved: its start and end are one point
  draw_tracks(td, w.spec(), tracks);
  EXPECT_TRUE(same(td.image.get(1 * 4 + 2, 5 * 4 + 2), kAgentColor.tracker)) << "the line";
  EXPECT_TRUE(same(td.image.get(1 * 4 + 2, 1 * 4 + 2), kAgentColor.tracker)) << "the start";
  EXPECT_TRUE(same(td.image.get(1 * 4 + 2, 9 * 4 + 2), {20, 20, 20})) << "the end";
  EXPECT_TRUE(same(td.image.get(8 * 4 + 2, 1 * 4 + 2), {20, 20, 20}));
  EXPECT_TRUE(same(td.image.get(8 * 4 + 2 + 3, 1 * 4 + 2), kAgentColor.target))
      << "the start disc is larger than the end dot";
  EXPECT_TRUE(same(td.image.get(5 * 4, 5 * 4), {255, 255, 255}));
}

TEST(Picture, ViewImageHasTheDeclaredSize) {
  const SquareWorld w(true);
  ASSERT_TRUE(w.has_view(Role::kTarget));
  const Image img = view_image(w, Role::kTarget);
  ASSERT_EQ(img.width, 2);
  ASSERT_EQ(img.height, 1);
  EXPECT_TRUE(same(img.get(0, 0), {1, 0, 0}));
  EXPECT_TRUE(same(img.get(1, 0), {7, 8, 9}));
}

TEST(Picture, AWorldWithoutAViewSaysSo) {
  const SquareWorld w(false);
  EXPECT_FALSE(w.has_view(Role::kTracker));
  try {
    view_image(w, Role::kTracker);
    FAIL() << "expected advat::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "world 'square' has no view for the tracker; draw its top-down map instead");
  }
}

}  // namespace
}  // namespace advat
