// The terminal tables of eval and experiment: columns sized to their content, so a long
// scenario or map name (urban_street) leaves the columns after it in line.
#include "advat/text_table.h"

#include <gtest/gtest.h>

#include <sstream>

#include "advat/evaluate.h"

namespace advat {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(TextTable, ColumnsAreAsWideAsTheirWidestCell) {
  TextTable t;
  t.header = {"Map", "Target", "AR"};
  t.right = {false, false, true};
  t.rows = {{"urban_street", "navigator", "12 ± 3"}, {"block", "ram", "-150 ± 41"}};
  EXPECT_EQ(t.str(),
            "Map           Target            AR\n"
            "urban_street  navigator     12 ± 3\n"
            "block         ram        -150 ± 41\n");
}

TEST(TextTable, UnicodeCountsAsOneCharacterAndShortRowsArePadded) {
  EXPECT_EQ(display_width("12 ± 3"), 6u);
  TextTable t;
  t.header = {"a", "b"};
  t.right = {true, true};
  t.rows = {{"±"}, {"xyz", "1"}};
  EXPECT_EQ(t.str(), "  a  b\n  ±\nxyz  1\n");
}

TEST(PrintSummary, LongNamesKeepTheColumnsAligned) {
  SettingResult a{"a_scenario_with_a_long_long_name",
                  "odeworld",
                  "urban_street",
                  "a_tracker_with_a_long_label",
                  "navigator",
                  {},
                  {}};
  SettingResult b{"grid", "gridworld", "block", "t", "ram", {}, {}};
  for (double v : {10.0, 20.0}) {
    EpisodeStats e;
    e.tracker_return = v;
    e.length = 500;
    a.stats.add(e);
    b.stats.add(e);
  }
  testing::internal::CaptureStdout();
  print_summary({a, b});
  const std::vector<std::string> l = lines(testing::internal::GetCapturedStdout());
  ASSERT_EQ(l.size(), 3u);
  // Every column starts at the same character in every line: the AR column's right edge.
  const size_t ar_end = l[0].find("AR") + 2;
  EXPECT_EQ(l[1].find("15 ± 5") + display_width("15 ± 5"), ar_end) << l[1];
  for (const auto& line : l) EXPECT_EQ(display_width(line), display_width(l[0])) << line;
  EXPECT_EQ(l[1].find("urban_street"), l[0].find("map"));
  EXPECT_EQ(l[2].find("block"), l[0].find("map"));
}

}  // namespace
}  // namespace advat
