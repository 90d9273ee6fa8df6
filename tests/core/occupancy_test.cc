#include "advat/occupancy.h"

#include <gtest/gtest.h>

namespace advat {
namespace {

TEST(Occupancy, CellsFollowSizeAndOrigin) {
  const Occupancy o(4, 3, 0.5, -1.0, 2.0);
  EXPECT_EQ(o.cell_of(-1.0, 2.0), (Cell{0, 0}));
  EXPECT_EQ(o.cell_of(-0.51, 2.49), (Cell{0, 0}));
  EXPECT_EQ(o.cell_of(0.75, 3.2), (Cell{3, 2}));
  EXPECT_DOUBLE_EQ(o.center_x({3, 2}), 0.75);
  EXPECT_DOUBLE_EQ(o.center_y({3, 2}), 3.25);
  EXPECT_TRUE(o.blocked({4, 0})) << "off the grid counts as blocked";
  EXPECT_TRUE(o.blocked({0, -1}));
}

TEST(Occupancy, SegmentFreeSeesEveryBlockedCellOnTheLine) {
  Occupancy o(10, 5, 1.0);
  o.set_blocked({5, 2}, true);
  EXPECT_FALSE(o.segment_free(0.5, 2.5, 9.5, 2.5)) << "straight through the blocked cell";
  EXPECT_TRUE(o.segment_free(0.5, 1.5, 9.5, 1.5)) << "the row above is open";
  EXPECT_FALSE(o.segment_free(4.5, 0.5, 6.5, 4.5)) << "diagonal through (5, 2)";
  EXPECT_TRUE(o.segment_free(3.5, 3.5, 3.5, 3.5)) << "a point in a free cell";
  EXPECT_FALSE(o.segment_free(5.5, 2.5, 5.5, 2.5)) << "a point in the blocked cell";
  EXPECT_FALSE(o.segment_free(8.5, 2.5, 11.0, 2.5)) << "leaving the grid";
}

}  // namespace
}  // namespace advat
