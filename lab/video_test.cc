// VideoWriter: what is written decodes to the frames given (count, size, change over time),
// for both formats, and every misuse is an error naming the file.
#include "advat/lab/video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <set>

#include "advat/error.h"
#include "advat/picture.h"
#ifdef ADVAT_HAVE_FFMPEG
#include "advat/lab/video_testing.h"
#endif

namespace advat::lab {
namespace {
namespace fs = std::filesystem;

const fs::path& scratch_dir() {
  static const fs::path d =
      fs::temp_directory_path() / ("advat_video_test_" + std::to_string(::getpid()));
  return d;
}
fs::path scratch(const std::string& name) {
  fs::create_directories(scratch_dir());
  return scratch_dir() / name;
}
class RemoveScratch : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(scratch_dir()); }
};
const auto* const kRemoveScratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

// A moving square with the frame's index written beside it.
Image frame(int i, int w, int h) {
  Image img(w, h, {20, 40, 60});
  img.fill_rect(2 + 3 * i, 10, 12, 12, {230, 60, 30});
  draw_text(img, 2, 30, std::to_string(i), {255, 255, 255});
  return img;
}

void write(const fs::path& p, int n, int w, int h) {
  VideoWriter v;
  v.open(p.string(), w, h, 10);
  for (int i = 0; i < n; ++i) v.add(frame(i, w, h));
  EXPECT_EQ(v.close(), n);
}

#ifdef ADVAT_HAVE_FFMPEG
void expect_decodes(const fs::path& p, int n, int w, int h) {
  const DecodedVideo d = decode_video(p.string());
  EXPECT_EQ(int(d.frame_hashes.size()), n) << p;
  EXPECT_EQ(d.width, w);
  EXPECT_EQ(d.height, h);
  EXPECT_EQ(std::set<uint64_t>(d.frame_hashes.begin(), d.frame_hashes.end()).size(), size_t(n))
      << "every frame shows the square elsewhere";
}
#endif

TEST(VideoWriter, Mp4DecodesToTheFramesWritten) {
  if (!video_support(".mp4")) GTEST_SKIP() << "built without FFmpeg";
  const fs::path p = scratch("a.mp4");
  write(p, 12, 64, 48);
#ifdef ADVAT_HAVE_FFMPEG
  expect_decodes(p, 12, 64, 48);
#endif
  EXPECT_FALSE(fs::exists(p.parent_path() / ".a.mp4.part"));
}

TEST(VideoWriter, GifDecodesToTheFramesWrittenExactly) {
  if (!video_support(".gif")) GTEST_SKIP() << "built without giflib";
  const fs::path p = scratch("a.gif");
  write(p, 12, 63, 47);  // odd sizes are fine for GIF
  // Readable by others as any file the program writes (giflib's own open makes it 0600).
  EXPECT_NE(fs::status(p).permissions() & fs::perms::others_read, fs::perms::none);
#ifdef ADVAT_HAVE_FFMPEG
  expect_decodes(p, 12, 63, 47);
  // Flat pictures of a few colours keep their exact colours.
  const Image first = frame(0, 63, 47);
  EXPECT_EQ(decode_video(p.string()).first_rgb, first.pixels);
#endif
}

TEST(VideoWriter, GifOfManyColoursUsesTheFixedPalette) {
  if (!video_support(".gif")) GTEST_SKIP() << "built without giflib";
  const fs::path p = scratch("ramp.gif");
  VideoWriter v;
  v.open(p.string(), 64, 64, 25);
  for (int i = 0; i < 3; ++i) {
    Image img(64, 64);
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) img.set(x, y, {uint8_t(4 * x), uint8_t(4 * y), uint8_t(80 * i)});
    v.add(img);
  }
  EXPECT_EQ(v.close(), 3);
#ifdef ADVAT_HAVE_FFMPEG
  EXPECT_EQ(decode_video(p.string()).frame_hashes.size(), 3u);
#endif
}

void expect_error(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one containing '" << part << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(VideoWriter, MisuseIsAnErrorNamingTheFile) {
  const std::string avi = scratch("x.avi").string();
  expect_error([&] { VideoWriter().open(avi, 64, 48, 10); }, avi + ": unknown video format");
  if (!video_support(".mp4")) {
    expect_error([&] { VideoWriter().open(scratch("x.mp4").string(), 64, 48, 10); },
                 "built without video support");
    return;
  }
  const std::string mp4 = scratch("x.mp4").string();
  expect_error([&] { VideoWriter().open(mp4, 65, 48, 10); }, mp4 + ": a 65x48 MP4");
  expect_error([&] { VideoWriter().open(mp4, 64, 48, 0); }, mp4 + ": 0 frames per second");
  expect_error([&] { VideoWriter().open("/nonexistent/dir/x.mp4", 64, 48, 10); },
               "/nonexistent/dir/x.mp4: cannot");
  expect_error(
      [&] {
        VideoWriter v;
        v.open(mp4, 64, 48, 10);
        v.add(Image(32, 48));
      },
      mp4 + ": frame 0 is 32x48, the video 64x48");
  // A writer dropped before close() leaves neither the file nor its temporary.
  EXPECT_FALSE(fs::exists(mp4));
  EXPECT_FALSE(fs::exists(fs::path(mp4).parent_path() / ".x.mp4.part"));
}

}  // namespace
}  // namespace advat::lab
