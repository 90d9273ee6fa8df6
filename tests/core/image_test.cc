#include "advat/image.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "advat/error.h"

namespace advat {
namespace {

TEST(Image, DrawsAndWritesAValidPng) {
  Image img(20, 10, {255, 255, 255});
  img.fill_rect(2, 2, 3, 3, {255, 0, 0});
  img.draw_line(0, 9, 19, 9, {0, 0, 255});
  EXPECT_EQ(img.get(3, 3).r, 255);
  EXPECT_EQ(img.get(3, 3).g, 0);
  EXPECT_EQ(img.get(10, 9).b, 255);
  EXPECT_EQ(img.get(10, 9).r, 0);
  img.set(100, 100, {1, 2, 3});  // outside: ignored, no crash

  const auto path = (std::filesystem::temp_directory_path() / "advat_image_test.png").string();
  write_png(path, img);
  std::ifstream in(path, std::ios::binary);
  char sig[8];
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::filesystem::remove(path);
  EXPECT_THROW(write_png("/nonexistent_dir/a.png", img), Error);
}

}  // namespace
}  // namespace advat
